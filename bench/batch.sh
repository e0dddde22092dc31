#!/bin/bash
# batch.sh: batch throughput (gears per second for the critical speeds, the
# damping needed up to 90 m/s and cycles at three speeds) and the scaling from
# one MPI rank to two. Usage: bench/batch.sh path/to/shimmy [N_GEARS]
set -eu
SHIMMY="$1"
N="${2:-40}"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
{ echo id,k; for i in $(seq 1 "$N"); do echo "g$i,-$((5 + i % 60))"; done; } > "$TMP/fleet.csv"
args=(batch --gears "$TMP/fleet.csv" --require-stable V=0:90 --speeds 40,60,80 --threads 1)
run() { # label, command...: wall and CPU seconds
  local label="$1"; shift
  /usr/bin/time -f "$label wall %e s, user %U s, sys %S s" "$@" >/dev/null 2>"$TMP/t" || true
  tail -1 "$TMP/t"
}
run "threads 1, no MPI:" "$SHIMMY" "${args[@]}" --out "$TMP/a.csv"
if command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  for n in 1 2; do
    run "mpirun -n $n:" mpirun --oversubscribe -n "$n" "$SHIMMY" "${args[@]}" --out "$TMP/m$n.csv"
  done
  cmp -s "$TMP/a.csv" "$TMP/m2.csv" && echo "mpirun -n 2: identical output" || echo "DIFFERENT"
fi
echo "$N gears"
