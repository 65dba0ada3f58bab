# The pip route, offline: `pip install --no-build-isolation` of host/python into a fresh
# virtual environment (Debian's python3 with its system packages for numpy and
# setuptools, no index), the module taken from the configured build tree; the installed
# package imports from the environment and loads a rig.
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))


def test_pip_installs_the_package_offline(demo, tmp_path):
    shutil.copytree(os.path.join(ROOT, "host", "python"), tmp_path / "source")  # setuptools builds in the source folder
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", tmp_path / "venv"], check=True, timeout=120)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(FACEDRIVE_SOURCE_DIR=ROOT, FACEDRIVE_BUILD_DIR=os.environ["FACEDRIVE_BUILD_DIR"], PIP_NO_INDEX="1")
    python = str(tmp_path / "venv" / "bin" / "python")
    done = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--quiet", tmp_path / "source"],
                          capture_output=True, text=True, timeout=600, env=env)
    assert done.returncode == 0, done.stdout + done.stderr
    check = subprocess.run([python, "-c", "import sys, facedrive; print(facedrive.__file__); print(facedrive.load_rig(sys.argv[1]).vertex_count)",
                            demo / "rig.json"], capture_output=True, text=True, timeout=120, env=env, cwd=tmp_path)
    assert check.returncode == 0, check.stderr
    where, vertices = check.stdout.split()
    assert where.startswith(str(tmp_path / "venv")) and vertices == "5379"
