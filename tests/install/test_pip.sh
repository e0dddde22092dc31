#!/usr/bin/env bash
# test_pip.sh: the README's Python install, `pip install ./python` with
# Debian's pip into a virtual environment that sees Debian's numpy and cffi
# (python3 -m venv --system-site-packages), from no package index:
#   bash tests/install/test_pip.sh BUILD_DIR SOURCE_DIR CMAKE
# 1. against the build tree (SHIMMY_BUILD=BUILD_DIR);
# 2. against the library installed into a temporary prefix, found by
#    pkg-config (PKG_CONFIG_PATH=P/lib/pkgconfig).
# Each time python/ is copied out of the tree first (pip builds in the folder
# it is given), and the installed package, imported from outside the tree
# without PYTHONPATH, loads the library it was built against and gives the
# critical speed at k = -10 of the closed-form Hurwitz condition of
# somieski's cubic (20.511049178860 m/s, tests/test_study_critical.c).
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) cmake=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
check() { local what=$1; shift; if "$@"; then ok; else bad "$what"; fi; }
close() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
          m = b < 0 ? -b : b; exit !(d <= t * m) }'; }

# install ROUTE ENV...: a fresh venv, pip install, then the checks; the
# library the package must load is $expect.
install() {
  local route=$1; shift
  local venv=$work/venv-$route pkgsrc=$work/src-$route
  cp -r "$src/python" "$pkgsrc"
  rm -rf "$pkgsrc/build" "$pkgsrc"/*.egg-info
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  if ! (cd "$work" && env -u PYTHONPATH "$@" "$venv/bin/pip" install --no-build-isolation \
          --no-index "$pkgsrc" >"$work/pip-$route.log" 2>&1); then
    bad "$route: pip install failed"; cat "$work/pip-$route.log" >&2; return
  fi
  ok
  out=$(cd "$work" && env -u PYTHONPATH -u LD_LIBRARY_PATH "$venv/bin/python" -c '
import shimmy
v = shimmy.critical(shimmy.Gear("somieski", k=-10)).value
lib = [l.split()[-1] for l in open("/proc/self/maps") if "libshimmy.so" in l][0]
print(shimmy.__file__, lib, "%.12f" % v[0], len(v))')
  set -- $out
  check "$route: imports the venv's package (got $1)" \
    test "$1" = "$(ls -d "$venv"/lib/python3*/site-packages)/shimmy/__init__.py"
  check "$route: loads $expect (got $2)" test "$(readlink -f "$2")" = "$(readlink -f "$expect")"
  check "$route: critical speed $3 m/s against 20.511049178860 (crossings: $4)" \
    close "$3" 20.511049178860 1e-12
  check "$route: one crossing" test "$4" = 1
}

expect=$build/libshimmy.so
install build-tree SHIMMY_BUILD="$build"

prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log"
expect=$prefix/lib/libshimmy.so
install pkg-config PKG_CONFIG_PATH="$prefix/lib/pkgconfig"

echo "test_pip: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
