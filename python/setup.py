"""setup.py: `pip install ./python`, the shimmy package with its cffi module
compiled against libshimmy.

    pip install --no-build-isolation --no-index ./python

(--no-build-isolation: build with Debian's setuptools, cffi and numpy
instead of fetching them; --no-index: from no package index.) The library is
found, in this order:
  1. SHIMMY_BUILD=DIR: a CMake build folder of shimmy (DIR/libshimmy.so,
     the headers of the source tree it was configured from and
     DIR/include);
  2. pkg-config shimmy: an installed libshimmy (PKG_CONFIG_PATH for a
     prefix of your own, e.g. PREFIX/lib/pkgconfig);
  3. ../build: the build folder of the source tree this folder is in.
The module finds the library at run time where it was built against (its
RUNPATH)."""
import os
import re
import subprocess
import sys

from setuptools import setup

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "shimmy"))
from _build import builder  # noqa: E402


def build_tree(build):
    build = os.path.abspath(build)
    if not os.path.exists(os.path.join(build, "libshimmy.so")):
        sys.exit("shimmy: SHIMMY_BUILD=%s holds no libshimmy.so (build the library first: "
                 "cmake -S . -B build && cmake --build build)" % build)
    src = os.path.dirname(HERE)
    cache = os.path.join(build, "CMakeCache.txt")
    if os.path.exists(cache):  # the source tree the build folder was made from
        with open(cache) as f:
            found = re.findall(r"^shimmy_SOURCE_DIR:STATIC=(.*)$", f.read(), re.M)
        src = found[0] if found else src
    return [os.path.join(src, "include"), os.path.join(build, "include")], build


def pkg_config():
    """(include dirs, lib dir) of an installed shimmy, or None."""
    found = []
    for var in ("includedir", "libdir"):
        try:
            out = subprocess.run(["pkg-config", "--variable=" + var, "shimmy"],
                                 capture_output=True, text=True)
        except OSError:
            return None
        if out.returncode != 0 or not out.stdout.strip():
            return None
        found.append(os.path.realpath(out.stdout.strip()))
    return [found[0]], found[1]


def find_library():
    if os.environ.get("SHIMMY_BUILD"):
        return build_tree(os.environ["SHIMMY_BUILD"])
    found = pkg_config()
    if found:
        return found
    default = os.path.join(os.path.dirname(HERE), "build")
    if os.path.exists(os.path.join(default, "libshimmy.so")):
        return build_tree(default)
    sys.exit("shimmy: libshimmy not found: set SHIMMY_BUILD to a CMake build folder, or "
             "install the library (cmake --install) where pkg-config finds shimmy.pc")


def version(include_dirs):
    """The library's version, from its <shimmy/version.h>."""
    for d in include_dirs:
        path = os.path.join(d, "shimmy", "version.h")
        if os.path.exists(path):
            with open(path) as f:
                v = re.findall(r"#define SHM_VERSION_(MAJOR|MINOR|PATCH) (\d+)", f.read())
            return ".".join(n for _, n in v)
    sys.exit("shimmy: no shimmy/version.h in %s" % ", ".join(include_dirs))


include_dirs, lib_dir = find_library()
ffi = builder(include_dirs, lib_dir, [lib_dir])

setup(
    name="shimmy",
    version=version(include_dirs),
    description="Shimmy analysis of aircraft landing gears (the shimmy library from Python)",
    packages=["shimmy"],
    ext_modules=[ffi.distutils_extension(os.path.join("build", "cffi"))],
    install_requires=["numpy", "cffi"],
    python_requires=">=3.9",
    zip_safe=False,
)
