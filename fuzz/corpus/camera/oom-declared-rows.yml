%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 30000
   cols: 30000
   dt: d
   data: [ 1. ]
