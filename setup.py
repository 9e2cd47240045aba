"""pip install --no-build-isolation .  (docs/python.md): builds the _vprbench extension with CMake (only that
target: the module libraries and the binding, no tests) and installs the package of python/vprbench. Debian's
setuptools and pybind11 are enough: nothing is downloaded. VPRBENCH_PIP_BUILD_DIR names the CMake build folder
(default build-pip/ beside this file, reused by the next install)."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
VERSION = re.search(r"project\(vprbench VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("VPRBENCH_PIP_BUILD_DIR", ROOT / "build-pip"))
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                                   "-DVPRBENCH_PYTHON=ON", "-DVPRBENCH_BUILD_TESTS=OFF", "-DVPRBENCH_BUILD_BENCH=OFF",
                                   f"-DPython_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_vprbench", "--parallel",
                               str(os.cpu_count() or 1)])
        built = next((build / "python" / "vprbench").glob("_vprbench*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(
    name="vprbench",
    version=VERSION,
    description="Visual Place Recognition benchmark: the vprbench engine from Python",
    packages=["vprbench"],
    package_dir={"vprbench": "python/vprbench"},
    package_data={"vprbench": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("vprbench._vprbench", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.9",
    install_requires=["numpy"],
    options={"build": {"build_base": str(ROOT / "build-pip" / "setuptools")}, "egg_info": {"egg_base": str(ROOT / "build-pip")}},
    zip_safe=False,
)
