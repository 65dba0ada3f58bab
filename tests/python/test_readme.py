# The README's Python example runs as written (matplotlib with its Agg backend), on the
# demo's files where `facedrive demo` puts them.
import os
import re
import shutil
import subprocess
import sys


def readme_example():
    text = open(os.environ["FACEDRIVE_README"]).read()
    section = text[text.index("## From Python"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs(demo, tmp_path):
    shutil.copytree(demo, tmp_path / "facedrive_demo")
    (tmp_path / "example.py").write_text(readme_example())
    done = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True, timeout=120,
                          env={**os.environ, "MPLBACKEND": "Agg"})
    assert done.returncode == 0, done.stdout + done.stderr
    assert (tmp_path / "lip.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "face.glb").read_bytes()[:4] == b"glTF"
