# pip's way in, offline with Debian's setuptools (no build isolation, nothing fetched):
#   pip install --no-build-isolation ./host/python
# It builds the module with the project's CMake (a build of its own in build-python/ at
# the top of the source tree, or the configured build tree FACEDRIVE_BUILD_DIR names) and
# installs the package into the running interpreter's environment.
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FACEDRIVE_SOURCE_DIR") or os.path.join(HERE, "..", "..")
VERSION = re.search(r"project\(facedrive VERSION ([0-9.]+)", open(os.path.join(ROOT, "CMakeLists.txt")).read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("FACEDRIVE_BUILD_DIR")
        if not build:
            build = os.path.join(ROOT, "build-python")
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", f"-DPython_EXECUTABLE={sys.executable}",
                                   "-DFACEDRIVE_BUILD_PYTHON=ON", "-DFACEDRIVE_BUILD_TESTS=OFF", "-DFACEDRIVE_BUILD_TOOLS=OFF"])
        subprocess.check_call(["cmake", "--build", build, "--target", "_facedrive", "-j", str(os.cpu_count() or 2)])
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy(os.path.join(build, "python", "facedrive", os.path.basename(target)), target)


setup(
    name="facedrive",
    version=VERSION,
    description="A 3D face mesh animated from sparse facial motion-capture markers",
    packages=["facedrive"],
    package_data={"facedrive": ["_facedrive.pyi", "py.typed"]},
    ext_modules=[Extension("facedrive._facedrive", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.9",
    install_requires=["numpy"],
)
