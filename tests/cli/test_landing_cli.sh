#!/usr/bin/env bash
# CLI: the landing model through every analysis command: params, eig,
# simulate (Fig. 17, --start equilibrium, --plot-vars), limit-cycle, df,
# boundary; physical checks and bad input.
. "$(dirname "$0")/lib.sh"

expect_status 0 "models lists landing" -- "$SHIMMY" models
expect_contains "$TMP/stdout" "landing,18," "landing in the registry with 18 states"
expect_status 0 "params" -- "$SHIMMY" params --model landing --out "$TMP/p.csv"
python3 - "$TMP/p.csv" <<'PY' && ok || bad "54 documented parameters"
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
assert len(rows) == 54, len(rows)
assert all(len(r["description"]) > 15 for r in rows), [r["name"] for r in rows if len(r["description"]) <= 15]
v = {r["name"]: float(r["value"]) for r in rows}
# kappa derived from the static load, -0.15 a^2 cFa (m_b + m_u) g
assert abs(v["kappa"] + 0.15 * 0.01 * 20 * (867.74 + 50) * 9.80665) < 1e-9, v["kappa"]
PY

# eig at the equilibrium, V = 50, k = -10: twin wheels spinning freely at
# b = 0.18 m are stable (their drag difference damps the yaw); the default,
# co-rotating twin wheels at b = 0.15 m (the paper's case), is unstable.
expect_status 0 "eig twin free" -- "$SHIMMY" eig --model landing --set k=-10 --set kappa=0 --set wheels=1 --set b=0.18 --out "$TMP/e.csv"
expect_status 0 "eig default" -- "$SHIMMY" eig --model landing --set k=-10 --set kappa=0 --out "$TMP/e2.csv"
python3 - "$TMP/e.csv" "$TMP/e2.csv" <<'PY' && ok || bad "eig: 18 eigenvalues, stable / unstable"
import csv, sys
a = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))[0]
b = list(csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#")))[0]
assert "re_18" in a and "re_19" not in a
assert a["stable"] == "1" and float(a["max_re"]) < 0, a["max_re"]
assert b["stable"] == "0" and float(b["max_re"]) > 0, b["max_re"]
PY

# Fig. 17: V = 50 m/s, k = -10, kappa = 0, from the small yaw disturbance 0.01 rad.
expect_status 0 "fig17" -- bash "$TESTS/../scripts/fig17.sh" "$SHIMMY" "$TMP/f17"
[ -s "$TMP/f17/fig17.svg" ] && ok || bad "fig17 figure"
expect_contains "$TMP/f17/fig17.csv" "t,psi,psi_dot,phi,phi_dot,gam,gam_dot,theta,theta_dot,zb,vb,s,s_dot,y1_L,y1_R,u1_L,u1_R,omega_L,omega_R,V,Fz_L,Fz_R" "simulate header"
python3 - "$TMP/f17/fig17.csv" <<'PY' && ok || bad "Fig. 17 ranges (paper: yaw within ~0.4 rad, y1 within ~0.06 m)"
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
col = lambda k: [float(r[k]) for r in rows]
t, psi, y1, s, fzl, V = col("t"), col("psi"), col("y1_L"), col("s"), col("Fz_L"), col("V")
assert len(rows) == 2001 and t[-1] == 1.0
late = [abs(p) for tt, p in zip(t, psi) if tt > 0.5]
assert abs(psi[0] - 0.01) < 1e-15                # a small start
assert 0.35 < max(late) < 0.45, max(late)        # grows to a sustained shimmy of ~0.4 rad
assert 0.04 < max(abs(v) for v in y1) < 0.07, max(abs(v) for v in y1)
assert fzl[0] == 0 and max(fzl) > 4500           # touchdown: no load, then the impact
assert 0.17 < max(s) < 0.25, max(s)              # the strut works, without bottoming
assert abs(V[-1] - 48.0) < 1e-12                 # braking at 2 m/s^2
PY

# From the equilibrium nothing moves; its stroke is the gas law's, by hand.
expect_status 0 "start equilibrium" -- "$SHIMMY" simulate --model landing --start equilibrium --set a_brake=0 --t-end 0.2 --dt 0.1 --out "$TMP/eq.csv"
python3 - "$TMP/eq.csv" <<'PY' && ok || bad "static stroke by hand"
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
A, V0, p0, patm, n, W = 1.5e-3, 4.1e-4, 2.0e6, 101325, 1.1, 867.74 * 9.80665
s = V0 / A * (1 - (p0 / (patm + W / A)) ** (1 / n))
for r in rows:
    assert abs(float(r["s"]) - s) < 1e-9, (r["s"], s)
    assert abs(float(r["Fz_L"]) + float(r["Fz_R"]) - (W + 50 * 9.80665)) < 1e-5
PY

expect_error "has no state or output 'yaw'" "unknown plot variable" -- "$SHIMMY" simulate --model landing --t-end 0.01 --plot "$TMP/x.svg" --plot-vars psi,yaw
expect_no_file "$TMP/x.svg" "unknown plot variable"
expect_error "needs --plot" "--plot-vars alone" -- "$SHIMMY" simulate --model landing --t-end 0.01 --plot-vars psi

# limit-cycle at constant speed, twin wheels spinning freely (b = 0.18 m):
# the small disturbance dies out, the large one settles on the outer cycle
# (offsets from the equilibrium).
TF="--set wheels=1 --set b=0.18"
expect_status 0 "limit-cycle" -- "$SHIMMY" limit-cycle --model landing --set k=-10 --set kappa=0 $TF --set a_brake=0 --large psi=0.3 --out "$TMP/lc.csv"
# df: describing functions of the tyre laws and the longitudinal force's
# saturation: an inner unstable and an outer stable cycle.
expect_status 0 "df" -- "$SHIMMY" df --model landing --set k=-10 --set kappa=0 $TF --out "$TMP/df.csv"
python3 - "$TMP/lc.csv" "$TMP/df.csv" <<'PY' && ok || bad "limit cycle: simulation and describing function agree within 2 %"
import csv, sys
small, lc = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
assert small["start"] == "small" and small["outcome"] == "decayed", small["outcome"]
assert -25 < float(small["growth_rate"]) < -15, small["growth_rate"]
df = list(csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#")))
assert lc["outcome"] == "cycle", lc["outcome"]
assert [d["stable"] for d in df] == ["0", "1"], [d["stable"] for d in df]
a_sim, a_df = float(lc["psi_amp"]), float(df[1]["psi_amp"])
assert abs(a_sim - a_df) < 0.02 * a_sim, (a_sim, a_df)
assert abs(float(lc["omega"]) - float(df[1]["omega"])) < 0.02 * float(lc["omega"])
assert 0.08 < float(df[0]["psi_amp"]) < 0.13, df[0]["psi_amp"]
PY

# boundary: the Hopf curve in the (V, k) plane, k -> 0 near 104 m/s.
expect_status 0 "boundary" -- "$SHIMMY" boundary --model landing --set kappa=0 $TF --x V=20:160 --y k=-60:0 --out "$TMP/b.csv"
python3 - "$TMP/b.csv" <<'PY' && ok || bad "boundary crosses k = 0 between 95 and 115 m/s"
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
assert len(rows) > 20
top = max(rows, key=lambda r: float(r["k"]))
assert float(top["k"]) > -0.5 and 95 < float(top["V"]) < 115, (top["V"], top["k"])
PY

# The braking landing is not autonomous: limit-cycle holds the speed
# constant, says so on stderr and in the CSV, and gives the cycle of the
# constant-speed run (the same as with --set a_brake=0, without the note).
expect_status 0 "limit-cycle braking" -- "$SHIMMY" limit-cycle --model landing --set k=-10 --set kappa=0 --start large --large psi=0.3 --out "$TMP/lcb.csv"
expect_contains "$TMP/stderr" "a_brake = 2 m/s^2 (the deceleration of the speed) is held at 0" "the hold named on stderr"
expect_contains "$TMP/lcb.csv" "# note: a_brake = 2 m/s^2" "the hold noted in the CSV"
expect_status 0 "limit-cycle constant speed" -- "$SHIMMY" limit-cycle --model landing --set k=-10 --set kappa=0 --set a_brake=0 --start large --large psi=0.3 --out "$TMP/lc0.csv"
python3 - "$TMP/lcb.csv" "$TMP/lc0.csv" <<'PY' && ok || bad "held speed: the constant-speed cycle"
import sys
rows = lambda f: [l for l in open(f) if not l.startswith("#")]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert a == b, (a, b)
assert ",cycle," in a[1], a[1]
assert not any("note" in l for l in open(sys.argv[2]))
PY

# Bad input: not physical -> exit 2, the reason named, no output.
expect_error "m_b" "negative mass" -- "$SHIMMY" eig --model landing --set m_b=-1 --out "$TMP/bad.csv"
expect_no_file "$TMP/bad.csv" "negative mass"
expect_error "strut fully compressed at rest" "weak gas spring" -- "$SHIMMY" simulate --model landing --set p0=3e5 --out "$TMP/bad.csv"
expect_no_file "$TMP/bad.csv" "weak gas spring"
expect_error "V0" "gas volume too small" -- "$SHIMMY" eig --model landing --set V0=3e-4
expect_error "tyres flat at rest" "soft tyres" -- "$SHIMMY" eig --model landing --set kt=1e4
expect_error "vertical" "switch not 0/1" -- "$SHIMMY" eig --model landing --set vertical=0.5
expect_error "--start" "bad --start" -- "$SHIMMY" simulate --model landing --start rest

finish
