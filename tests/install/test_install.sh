#!/usr/bin/env bash
# test_install.sh: install shimmy into a temporary prefix and use it as a
# program outside this source tree would.
#   bash tests/install/test_install.sh BUILD_DIR SOURCE_DIR CMAKE CC
# 1. `cmake --install BUILD_DIR --prefix P` lays out the library with its
#    soname links, the headers, shimmy.pc, the CMake package, the CLI (which
#    finds the library through its RUNPATH) and the manual page.
# 2. examples/c/*.c, copied out of the tree, compile and link with nothing
#    but `pkg-config --cflags --libs shimmy` (PKG_CONFIG_PATH=P/lib/pkgconfig).
# 3. Their printed numbers against values found otherwise:
#    simulate  the state at t = 4 s equals the last row of the installed
#              CLI's CSV for the same run (`shimmy simulate --set k=-10
#              --init psi=0.01`);
#    critical  the critical speed at k = -10 against the closed-form Hurwitz
#              condition of somieski's cubic, a2 a1 - a0 = 0 (20.511049178860
#              m/s, derived by tests/test_study_critical.c by bisection on
#              the closed-form coefficients), and the damping needed up to
#              100 m/s against the minimum of the closed-form k_crit(V) over
#              [5, 100] m/s (-49.79153489 N m s/rad at V = 100 m/s, same test);
#    cycles    the cycle amplitude at V = 50 m/s, k = -10 against the largest
#              |psi| of the 4 s simulation (another method: time integration
#              against shooting); decay below and cycles above the critical
#              speed at k = -10; every amplitude of the map against the CLI's
#              `shimmy limit-cycle` CSV for the same arguments.
# 4. A CMake project (examples/c/CMakeLists.txt, copied) finds the package
#    with find_package(shimmy) and CMAKE_PREFIX_PATH=P only, builds the same
#    programs against shimmy::shimmy, and they print the same numbers.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) cmake=$3 cc=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
pass=0 fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
check() { local what=$1; shift; if "$@"; then ok; else bad "$what"; fi; }
# |a - b| <= tol * max(|b|, 1e-300)
close() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
          m = b < 0 ? -b : b; exit !(d <= t * m) }'; }

# ---- 1. the layout ---------------------------------------------------------
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log"
version=$("$prefix/bin/shimmy" --version | awk '{print $2}')
major=${version%%.*}
check "libshimmy.so.$version installed" test -f "$prefix/lib/libshimmy.so.$version"
check "soname link libshimmy.so.$major" test "$(readlink "$prefix/lib/libshimmy.so.$major")" = "libshimmy.so.$version"
check "development link libshimmy.so" test "$(readlink "$prefix/lib/libshimmy.so")" = "libshimmy.so.$major"
for h in "$src"/include/shimmy/*.h shimmy/version.h; do
  h=$(basename "$h")
  check "header shimmy/$h installed" test -f "$prefix/include/shimmy/$h"
  [ "$h" = shimmy.h ] && continue
  check "shimmy.h includes $h" grep -q "#include \"shimmy/$h\"" "$prefix/include/shimmy/shimmy.h"
done
check "shimmy.pc" test -f "$prefix/lib/pkgconfig/shimmy.pc"
check "shimmyConfig.cmake" test -f "$prefix/lib/cmake/shimmy/shimmyConfig.cmake"
check "shimmyConfigVersion.cmake" test -f "$prefix/lib/cmake/shimmy/shimmyConfigVersion.cmake"
check "manual page" test -f "$prefix/share/man/man1/shimmy.1"
# The installed CLI runs on the installed library, found by its RUNPATH.
lib_of_cli=$(env -u LD_LIBRARY_PATH ldd "$prefix/bin/shimmy" | awk '/libshimmy/ {print $3}')
check "the CLI loads $prefix/lib/libshimmy.so.$major (got '$lib_of_cli')" \
  test "$(realpath "$lib_of_cli")" = "$(realpath "$prefix/lib/libshimmy.so.$major")"
# The manual page renders: its sections and one line from each command's help.
MANWIDTH=100 man -l "$prefix/share/man/man1/shimmy.1" 2>/dev/null >"$work/man.txt" || true
for s in NAME SYNOPSIS DESCRIPTION OPTIONS COMMANDS "EXIT STATUS"; do
  check "man page section $s" grep -q "^$s" "$work/man.txt"
done
for cmd in $("$prefix/bin/shimmy" --help | awk '/^commands:/ {on = 1; next} on && /^  [a-z]/ {print $1}'); do
  line=$("$prefix/bin/shimmy" "$cmd" --help | sed -n 3p)
  check "man page: '$cmd' and its summary" grep -qF -- "$line" "$work/man.txt"
done

# ---- 2. the examples through pkg-config ------------------------------------
cp "$src"/examples/c/*.c "$work/"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
flags=$(pkg-config --cflags --libs shimmy)
case "$flags" in *"$src"*|*"$build"*) bad "pkg-config points into the tree: $flags" ;; *) ok ;; esac
check "pkg-config --modversion = $version" test "$(pkg-config --modversion shimmy)" = "$version"
for ex in simulate critical cycles; do
  # shellcheck disable=SC2086 # the flags are words
  if "$cc" -std=c17 -Wall -Wextra -Wpedantic -Werror "$work/$ex.c" $flags -o "$work/$ex" 2>"$work/$ex.cc.log"; then
    ok
  else
    bad "$ex.c does not compile against the installed library:"; cat "$work/$ex.cc.log" >&2
  fi
done
run() { env LD_LIBRARY_PATH="$prefix/lib" "$@"; }
check "the examples load the installed library" \
  grep -q "$prefix/lib/libshimmy.so.$major" <(run ldd "$work/critical")
run "$work/simulate" >"$work/simulate.out"
run "$work/critical" >"$work/critical.out"
run "$work/cycles" >"$work/cycles.out"
cat "$work/simulate.out" "$work/critical.out" "$work/cycles.out"

# ---- 3. the numbers ----------------------------------------------------------
value() { awk -v k="$2" '$1 == k && $2 == "=" {print $3; exit}' "$1"; }
"$prefix/bin/shimmy" simulate --set k=-10 --init psi=0.01 | grep -v '^#' | tail -1 >"$work/cli_last.csv"
IFS=, read -r t_cli psi_cli psidot_cli y1_cli _ <"$work/cli_last.csv"
check "simulate: t = $(value "$work/simulate.out" t) against $t_cli" close "$(value "$work/simulate.out" t)" "$t_cli" 0
for pair in "psi $psi_cli" "psi_dot $psidot_cli" "y1 $y1_cli"; do
  set -- $pair
  got=$(value "$work/simulate.out" "$1")
  check "simulate: $1 = $got against the CLI's $2" close "$got" "$2" 0
done

v_crit=$(sed -nE 's/.*critical speed V = ([0-9.eE+-]+) m\/s.*/\1/p' "$work/critical.out" | head -1)
check "critical speed $v_crit m/s against the Hurwitz closed form 20.511049178860" close "$v_crit" 20.511049178860 1e-10
k_need=$(sed -nE 's/.*k from [0-9.eE+-]+ to ([0-9.eE+-]+) N m s\/rad.*/\1/p' "$work/critical.out" | head -1)
check "damping needed $k_need against the closed form -49.79153489" close "$k_need" -49.79153489 1e-8
check "critical at V = 100 m/s" grep -q "critical at V = 100.000000 m/s" "$work/critical.out"

peak=$(sed -nE 's/^max \|psi\| = ([0-9.]+) rad.*/\1/p' "$work/simulate.out")
amp=$(sed -nE 's/^at V = 50 m\/s, k = -10 N m s\/rad: psi amplitude ([0-9.]+) rad.*/\1/p' "$work/cycles.out")
check "cycle amplitude $amp against the simulation's peak $peak (1e-5)" close "$amp" "$peak" 1e-5
row=$(awk '$1 == "-10"' "$work/cycles.out")
check "k = -10: decays at 10 and 20 m/s, below the critical speed ($row)" test "$(echo "$row" | awk '{print $2 $3}')" = "--"
check "k = -10: cycles from 30 m/s on, above the critical speed ($row)" \
  awk -v r="$row" 'BEGIN { n = split(r, f, " "); for (i = 4; i <= n; i++) if (f[i] + 0 <= 0) exit 1 }'
"$prefix/bin/shimmy" limit-cycle --sweep V=10:100:10 --sweep k=-40:-10:4 --start small --warm \
  --polish --settle-tol 1e-3 | grep -v '^#' >"$work/cycles.csv"
differ=$(awk -F, 'NR == FNR { if (FNR > 1) amp[$1 "," $2] = ($4 == "cycle") ? sprintf("%.6f", $5) : "-"; next }
  /^-?[0-9]/ && NF == 11 { for (i = 2; i <= 11; i++) { key = (10 * (i - 1)) "," $1; n++;
                             if (amp[key] != $i) { bad++; print key ": " $i " vs " amp[key] > "/dev/stderr" } } }
  END { print n + 0, bad + 0 }' "$work/cycles.csv" FS=' ' "$work/cycles.out")
check "cycles: the 40 amplitudes against the CLI's CSV ($differ: compared, differing)" test "$differ" = "40 0"

# ---- 4. find_package(shimmy) ---------------------------------------------------
mkdir -p "$work/cmake-project"
cp "$src"/examples/c/CMakeLists.txt "$src"/examples/c/*.c "$work/cmake-project/"
if env -u PKG_CONFIG_PATH "$cmake" -S "$work/cmake-project" -B "$work/cmake-build" \
     -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_COMPILER="$cc" >"$work/cmake.log" 2>&1 &&
   "$cmake" --build "$work/cmake-build" >>"$work/cmake.log" 2>&1; then
  ok
else
  bad "the find_package(shimmy) project does not build:"; cat "$work/cmake.log" >&2
fi
check "the CMake project used the installed package" \
  grep -q "shimmy_DIR:PATH=$prefix/lib/cmake/shimmy" "$work/cmake-build/CMakeCache.txt"
for ex in simulate critical cycles; do
  if [ -x "$work/cmake-build/$ex" ]; then
    check "$ex built by CMake prints the same" cmp -s <("$work/cmake-build/$ex") "$work/$ex.out"
  else
    bad "no $ex from the CMake project"
  fi
done

echo "test_install: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
