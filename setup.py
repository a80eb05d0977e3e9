"""pip install --no-build-isolation .  — builds the Python package vfbeam with CMake.

Uses Debian's setuptools and pip only (nothing from the network): the extension module is
built by the project's own CMake build (Release, without tests and benchmarks) for the
interpreter that runs pip, then the assembled package folder is copied into the wheel.
"""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def version():
    for line in (ROOT / "CMakeLists.txt").read_text().splitlines():
        if line.startswith("project(vfbeam VERSION"):
            return line.split()[2]
    raise RuntimeError("no project version in CMakeLists.txt")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                               "-DVFBEAM_BUILD_TESTS=OFF", "-DVFBEAM_BUILD_BENCH=OFF",
                               f"-DPYTHON_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "vfbeam_python",
                               "-j", str(os.cpu_count() or 1)])
        package = build / "python" / "vfbeam"
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).parent
        target.mkdir(parents=True, exist_ok=True)
        for f in package.rglob("*"):
            if f.is_file() and "__pycache__" not in f.parts:
                (target / f.relative_to(package)).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(f, target / f.relative_to(package))


setup(
    name="vfbeam",
    version=version(),
    description="Prephonatory glottal shapes from a composite vocal-fold beam model",
    packages=["vfbeam", "vfbeam.atlas"],
    package_dir={"vfbeam": "python/vfbeam", "vfbeam.atlas": "python/vfbeam/atlas"},
    ext_modules=[Extension("vfbeam._vfbeam", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.9",
    install_requires=["numpy"],
    # vfbeam.atlas needs Dask's distributed scheduler, Zarr, xarray and SciPy (Debian's python3-distributed,
    # python3-zarr, python3-xarray, python3-scipy).
    extras_require={"atlas": ["distributed", "zarr", "xarray", "scipy"]},
    zip_safe=False,
)
