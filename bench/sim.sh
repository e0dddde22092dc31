#!/usr/bin/env bash
# sim.sh BUILD_DIR: whole-process timing of the simulation benchmark
# (docs/benchmarks.md, "Simulation: 4 s at V = 50 m/s, k = -10"):
# scipy solve_ivp DOP853 (bench/sim_scipy.py) against the real CLI
#   shimmy simulate --set k=-10 --init psi=0.01 --t-end 4 --dt 0.001
#                   --rtol 1e-8 --atol 1e-10 --method taylor --out FILE
# (parameters, integration, outputs, 4001 CSV rows written; "cli" with the
# Taylor integrator, "cli-dopri5" with the default one) and against
# bench_sim (integration into memory) with taylor, dopri5, dop853 and cvode,
# all at rtol = 1e-8, atol = 1e-10, 4001 samples, in the same run.
# Uses hyperfine if installed, else a loop timed with date +%s%N.
# Environment: PYTHON (default /usr/bin/python3, which has scipy),
# RUNS_C (default 50), RUNS_PY (default 5), BASE (optional: the shimmy
# binary of an older build, timed as "cli-base" for before/after, with the
# extra arguments BASE_ARGS, e.g. "--method taylor").
set -euo pipefail
BUILD=${1:?usage: bench/sim.sh BUILD_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
PY=${PYTHON:-/usr/bin/python3}
SIM=$BUILD/bench/bench_sim
CLI=$BUILD/shimmy
RUNS_C=${RUNS_C:-50}
RUNS_PY=${RUNS_PY:-5}
for b in "$SIM" "$CLI"; do
  [ -x "$b" ] || { echo "sim.sh: $b not built (cmake --build $BUILD)" >&2; exit 2; }
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
ARGS="simulate --set k=-10 --init psi=0.01 --t-end 4 --dt 0.001 --rtol 1e-8 --atol 1e-10"

names=(scipy cli cli-dopri5 taylor dopri5 dop853 cvode)
cmds=("$PY $HERE/sim_scipy.py" "$CLI $ARGS --method taylor --out $TMP/cli.csv"
      "$CLI $ARGS --method dopri5 --out $TMP/cli-dopri5.csv" "$SIM taylor" "$SIM dopri5"
      "$SIM dop853" "$SIM cvode")
runs=("$RUNS_PY" "$RUNS_C" "$RUNS_C" "$RUNS_C" "$RUNS_C" "$RUNS_C" "$RUNS_C")
if [ -n "${BASE:-}" ]; then
  names+=(cli-base)
  cmds+=("$BASE $ARGS ${BASE_ARGS:-} --out $TMP/cli-base.csv")
  runs+=("$RUNS_C")
fi

# Mean whole-process wall time [s] of command $1 over $2 runs, its standard
# deviation, and the mean user + system CPU time.
time_cmd() {
  if command -v hyperfine >/dev/null; then
    hyperfine -N -w 3 -r "$2" --export-json "$TMP/h.json" "$1" >/dev/null 2>&1
    "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"][0]; print(r["mean"], r["stddev"] or 0, r["user"] + r["system"])' "$TMP/h.json"
  else
    local t0 t1
    t0=$(date +%s%N)
    for ((i = 0; i < $2; i++)); do $1 >/dev/null; done
    t1=$(date +%s%N)
    echo "$(( (t1 - t0) / $2 ))e-9 0 0"
  fi
}

# The final state line of a run: bench_sim and scipy print it; for the CLI
# it is the last CSV row (t, psi, psi_dot, y1, ...).
final_of() {
  case $1 in
    cli*) tail -n 1 "$TMP/$1.csv" | awk -F, '{print "final", $2, $3, $4}' ;;
    *) grep '^final' "$TMP/$1.out" ;;
  esac
}

echo "# tool: $(command -v hyperfine >/dev/null && hyperfine --version || echo 'date loop')"
echo "# host: $(uname -srm), $(nproc) cpus, load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-10s %10s %8s %10s  %s\n' run mean_ms sd_ms cpu_ms "final state (psi, psi_dot, y1)"
for i in "${!names[@]}"; do
  n=${names[$i]}
  ${cmds[$i]} > "$TMP/$n.out"
  final_of "$n" > "$TMP/$n.final"
  read -r mean sd cpu < <(time_cmd "${cmds[$i]}" "${runs[$i]}")
  echo "$mean" > "$TMP/$n.time"
  printf '%-10s %10.3f %8.3f %10.3f  %s\n' "$n" "$("$PY" -c "print($mean*1e3)")" \
    "$("$PY" -c "print($sd*1e3)")" "$("$PY" -c "print($cpu*1e3)")" "$(cut -d' ' -f2- "$TMP/$n.final")"
done
"$PY" - "$TMP" "${names[@]}" <<'PYEOF'
import sys
d, names = sys.argv[1], sys.argv[2:]
def final(n):
    return [float(v) for v in open(f"{d}/{n}.final").read().split()[1:]]
amp = next([float(v) for v in l.split()[1:]] for l in open(f"{d}/scipy.out")
           if l.startswith("amplitude "))
t = {n: float(open(f"{d}/{n}.time").read()) for n in names}
ref = final("scipy")
for n in names[1:]:
    diff = max(abs(a - b) / s for a, b, s in zip(final(n), ref, amp))
    print(f"scipy / {n:10s} whole-process time ratio: {t['scipy'] / t[n]:8.1f}x"
          f"   final state vs scipy: max |diff| / amplitude = {diff:.2e}")
PYEOF
