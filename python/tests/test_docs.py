"""docs/python.md's example runs as written."""

import re

from conftest import ROOT


def test_the_example_in_docs_python_md_runs(capsys):
    text = (ROOT / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "no python block in docs/python.md"
    exec(compile(blocks[0], "docs/python.md", "exec"), {})
    out = capsys.readouterr().out
    assert "thirdeye:" in out and "corner error" in out
    assert "cv2.aruco" in out  # the comparison, or the message saying why it is skipped
