# The Python package: pure-Python files from python/swarmform/ plus the extension swarmform._core,
# which CMake builds (python/CMakeLists.txt). SWARMFORM_BUILD_DIR=DIR reuses a configured tree (the
# test suite's, so the libraries are not compiled twice); otherwise build/pip is configured with
# the tests and benchmarks off. The extension is built for the Python running pip.
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("SWARMFORM_BUILD_DIR")
        if build_dir:
            build_dir = os.path.abspath(build_dir)
        else:
            build_dir = os.path.join(ROOT, "build", "pip")
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DSWARMFORM_BUILD_TESTS=OFF", "-DSWARMFORM_BUILD_BENCH=OFF",
                                   f"-DPython_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("SWARMFORM_BUILD_JOBS", str(os.cpu_count() or 2))
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "swarmform_python", "-j", jobs])
        built = glob.glob(os.path.join(build_dir, "python", "swarmform", "_core*.so"))
        if not built:
            sys.exit(f"error: {build_dir}: the build made no python/swarmform/_core*.so "
                     "(expected a tree configured with pybind11-dev installed)")
        dest = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copyfile(built[0], dest)


# setuptools' own scratch files stay out of the CMake tree's top level and out of the sources.
os.makedirs(os.path.join(ROOT, "build", "setuptools"), exist_ok=True)
setup(
    packages=["swarmform"],
    package_dir={"swarmform": "python/swarmform"},
    package_data={"swarmform": ["*.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("swarmform._core")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build/setuptools"}},
)
