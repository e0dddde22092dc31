#!/usr/bin/env bash
# fig17.sh: Somieski 1997 Fig. 17, a shimmying landing, on the `landing`
# model: V = 50 m/s, k = -10 N m s/rad, kappa = 0, from the small initial
# yaw disturbance psi0 = 0.01 rad of the model's touchdown (co-rotating twin
# wheels, the default: docs/landing.md). Writes OUT/fig17.csv and
# OUT/fig17.svg (yaw angle, left tyre's lateral deflection, stroke, both
# tyres' Fz against time over the first second).
#   usage: scripts/fig17.sh [SHIMMY] [OUT]
set -eu
SHIMMY=${1:-build/shimmy}
OUT=${2:-out}
mkdir -p "$OUT"
"$SHIMMY" simulate --model landing --set k=-10 --set kappa=0 --set V=50 --set psi0=0.01 \
  --t-end 1 --dt 0.0005 --out "$OUT/fig17.csv" --plot "$OUT/fig17.svg" \
  --plot-vars psi,y1_L,s,Fz_L,Fz_R
python3 - "$OUT/fig17.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
for k in ("psi", "y1_L", "s", "Fz_L", "Fz_R"):
    v = [float(r[k]) for r in rows]
    print(f"{k:6s} min {min(v): .4g}  max {max(v): .4g}")
PY
