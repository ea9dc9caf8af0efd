"""The Python blocks of docs/python.md run as written, each in a fresh interpreter in an empty
folder, and leave what they say they write."""

import os
import re
import subprocess
import sys

from conftest import SOURCE


def python_blocks(page):
    text = (SOURCE / page).read_text()
    return [(text[: m.start()].count("\n") + 2, m.group(1))
            for m in re.finditer(r"^```python\n(.*?)^```", text, re.S | re.M)]


def test_every_python_block_of_the_guide_runs(tmp_path):
    blocks = python_blocks("docs/python.md")
    assert len(blocks) >= 2
    env = dict(os.environ, MPLBACKEND="Agg")
    for line, code in blocks:
        out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                             capture_output=True, text=True)
        assert out.returncode == 0, f"docs/python.md:{line}:\n{out.stderr}"
    assert (tmp_path / "study.png").stat().st_size > 0
