#!/usr/bin/env bash
# inproc.sh BUILD [REV]: the in-process benchmarks against a previous build in
# the same run.
#   1. The 4 s simulation through the library against scipy's solve_ivp
#      DOP853 inside one Python process (sim_inproc.py), this build's and
#      REV's library side by side.
#   2. Whole studies, this build's CLI against REV's, alternating: the
#      README's 100 x 100 (V, k) map and the report on the nominal gear.
# REV (default: the commit before the library-first redesign, ac03a27) is
# built in a temporary folder; its library is timed in-process by its own
# bench_sim (the same run, repeated inside one process), beside this build's
# library in the Python process.
set -euo pipefail
BUILD=$(cd "${1:?usage: bench/inproc.sh BUILD [REV]}" && pwd)
REV=${2:-ac03a27}
HERE=$(cd "$(dirname "$0")" && pwd)
TOP=$(git -C "$HERE" rev-parse --show-toplevel)
RUNS=${RUNS:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --build "$BUILD" --target shimmy bench_inproc >/dev/null
git -C "$TOP" archive "$REV" | tar -x -C "$tmp"
cmake -S "$tmp" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/build" -j "$(nproc)" --target shimmy bench_sim >/dev/null
prev=$("$tmp/build/bench/bench_sim" taylor 200 | awk '/time_per_run_s/ { print $2 }')
echo "== simulation in one Python process (this build), and $REV's library in its own"
/usr/bin/python3 "$HERE/sim_inproc.py" "$BUILD/bench/libbench_inproc.so" --previous-seconds "$prev"
echo
map=(limit-cycle --sweep V=10:100:100 --sweep k=-60:0:100 --start small --warm --polish
     --settle-tol 1e-3)
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
for study in map report; do
  echo "== $study: wall seconds, this build / $REV, alternating ($RUNS runs each)"
  for r in $(seq "$RUNS"); do
    for which in new old; do
      exe="$BUILD/shimmy"; [ $which = old ] && exe="$tmp/build/shimmy"
      if [ $study = map ]; then
        s=$(wall "$exe" "${map[@]}" --out "$tmp/map-$which.csv")
      else
        rm -rf "$tmp/rep-$which"; s=$(wall "$exe" report --quiet --out "$tmp/rep-$which")
      fi
      printf '%s %s %s\n' "$study" "$which" "$s"
    done
  done | awk '{ t[$2] = t[$2] " " $3; if (!($2 in m) || $3 < m[$2]) m[$2] = $3 }
              END { printf "  this build:%s   best %.2f s\n  %s:%s   best %.2f s\n  ratio of the best: %.3f\n",
                    t["new"], m["new"], "'"$REV"'", t["old"], m["old"], m["new"] / m["old"] }'
done
