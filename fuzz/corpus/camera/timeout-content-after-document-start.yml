%YAML:1.0
---., 2orage>.:0.0
--, -
iò