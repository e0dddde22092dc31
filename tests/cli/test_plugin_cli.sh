#!/usr/bin/env bash
# CLI: plugin models (docs/writing-a-model.md). The example plugins are built
# here from examples/plugin/ with the C compiler against the source tree's
# include/. (a) The somieski plugin gives every command's output of the
# built-in somieski byte for byte ('#' lines aside). (b) The freeplay plugin
# at beta = 0 does too; at beta > 0 its cycles below the linear critical
# speed against the describing function's closed form, shooting against
# simulation, amplitude against beta (docs/freeplay.md states the
# tolerances). (c) Faulty plugins exit 2 naming the file.
. "$(dirname "$0")/lib.sh"
CC=${CC:-cc}
INC="$TESTS/../include"
EXAMPLES="$TESTS/../examples/plugin"
build() { "$CC" -O2 -shared -fPIC -I"$INC" "$@"; }
build "$EXAMPLES/somieski.c" -o "$TMP/somieski.so" && ok || bad "build the somieski plugin"
build "$EXAMPLES/freeplay.c" -o "$TMP/freeplay.so" && ok || bad "build the freeplay plugin"
SOM="$TMP/somieski.so"
FP="$TMP/freeplay.so"

# same_as_builtin PLUGIN ARGS...: the command on the plugin and on the
# built-in somieski: the same exit status and the same CSV but for '#' lines.
same_as_builtin() {
  local plugin="$1"
  shift
  "$SHIMMY" "$@" --out "$TMP/builtin.csv" 2>/dev/null
  local ra=$?
  "$SHIMMY" "$@" --model "$plugin" --out "$TMP/plugin.csv" 2>/dev/null
  local rb=$?
  if [ "$ra" -eq "$rb" ] && [ "$ra" -eq 0 ] &&
    cmp -s <(grep -v '^#' "$TMP/builtin.csv") <(grep -v '^#' "$TMP/plugin.csv"); then ok; else
    bad "$(basename "$plugin") differs from somieski (exit $ra / $rb): $*"
    diff <(grep -v '^#' "$TMP/builtin.csv") <(grep -v '^#' "$TMP/plugin.csv") | head -4 >&2
  fi
}

# The argument sets: every kind of run of eig, critical, limit-cycle and
# continue (simulations with dopri5: the plugins give no Taylor series).
runs=(
  "eig --sweep V=5:85:33 --sweep e=-0.5:0.5:11"
  "critical --range V=0:180"
  "critical --solve k=-200:50 --sweep V=20:90:8"
  "critical --require-stable V=0:90 --solve k=-200:50 --set sigma=0.1"
  "limit-cycle --method dopri5 --sweep V=30:90:4"
  "limit-cycle --method dopri5 --sweep V=10:100:4 --sweep k=-60:0:3 --start small --warm --polish --settle-tol 1e-3"
  "continue --param V=5:150"
  "continue --param V=5:150 --param2 k=-60:0 --set k=-10 --curves hopf,lp"
  "simulate --set k=-10 --init psi=0.01 --t-end 1 --dt 0.002 --method dopri5"
)
for r in "${runs[@]}"; do
  # shellcheck disable=SC2086
  same_as_builtin "$SOM" $r
  # shellcheck disable=SC2086
  same_as_builtin "$FP" $r
done
# The somieski plugin's dry friction (hybrid modes) too.
same_as_builtin "$SOM" limit-cycle --method dopri5 --set Md=10 --sweep V=40,60
same_as_builtin "$SOM" simulate --set Md=20 --init psi=0.05 --t-end 2 --dt 0.002 --method dopri5
same_as_builtin "$SOM" eig --sweep V=20:80:4 --set Md=20

# The minimal plugin of docs/writing-a-model.md, as printed there, builds and
# is Somieski's gear with linear tyre laws: somieski with a = 0, kappa = 0
# and the tyre limits far out has the same critical speed (a second route:
# the built-in model with its own equations).
python3 - "$TESTS/../docs/writing-a-model.md" "$TMP/mygear.c" <<'PY'
import sys
s = open(sys.argv[1]).read()
i = s.index("```c\n/* mygear.c */") + 5
open(sys.argv[2], "w").write(s[i:s.index("```", i)])
PY
build -Wall -Wextra -Werror "$TMP/mygear.c" -o "$TMP/mygear.so" && ok || bad "the documented plugin builds"
expect_status 0 "documented plugin" -- "$SHIMMY" critical --model "$TMP/mygear.so" --out "$TMP/my.csv"
expect_status 0 "somieski, linear tyre" -- "$SHIMMY" critical --set a=0 --set kappa=0 --set delta=89 \
  --set alpha_g=89 --out "$TMP/lin.csv"
compare "$TMP/my.csv" "$TMP/lin.csv" 1e-12 "the documented plugin's critical speed"

# models --model describes a plugin; params lists its parameters.
expect_status 0 "models --model plugin" -- "$SHIMMY" models --model "$FP" --out "$TMP/m.csv"
expect_contains "$TMP/m.csv" "kind,name,unit,default,range,role,description" "description header"
expect_contains "$TMP/m.csv" "parameter,beta,deg,0,[0; 90),," "beta with unit and range"
expect_contains "$TMP/m.csv" "parameter,c,N m/rad,-100000,any,torsional stiffness (sign -1)," "c's role"
expect_contains "$TMP/m.csv" "state,psi,rad,,,torsion angle," "psi's role"
expect_contains "$TMP/m.csv" "switching,psi=+beta" "the freeplay's switching surfaces"
expect_contains "$TMP/m.csv" "nonlinearity,Mc,rad,,,,of psi;" "the dead-zone spring"
expect_status 0 "models list unchanged" -- "$SHIMMY" models --out "$TMP/list.csv"
[ "$(grep -vc '^#' "$TMP/list.csv")" -eq 4 ] && ok || bad "models lists the three built-in models"
expect_status 0 "params of a plugin" -- "$SHIMMY" params --model "$FP" --set beta=0.5 --out "$TMP/p.csv"
expect_contains "$TMP/p.csv" "beta,0.5,deg,--set" "params --set on a plugin"
# A path without '/' is the file in the working folder, not a library search.
shimmy_abs=$(realpath "$SHIMMY")
(cd "$TMP" && "$shimmy_abs" eig --model freeplay.so >"$TMP/local.csv" 2>"$TMP/local.err") && ok ||
  bad "--model freeplay.so in the working folder: $(cat "$TMP/local.err")"

# (b) Freeplay: the origin lies in the gap, where the spring has no
# stiffness: the linearisation is somieski's with c = 0, bit for bit.
"$SHIMMY" eig --model "$FP" --set beta=0.5 --sweep V=1:40:14 --out "$TMP/fe.csv" &&
  "$SHIMMY" eig --set c=0 --sweep V=1:40:14 --out "$TMP/se.csv" &&
  cmp -s <(grep -v '^#' "$TMP/fe.csv") <(grep -v '^#' "$TMP/se.csv") && ok ||
  bad "freeplay eig at the origin equals somieski with c = 0"

# Below somieski's linear critical speed (20.511049178860 m/s at k = -10)
# the gear without freeplay decays from both starts; with beta = 0.5 deg a
# stable cycle is reached from a start inside the gap and from a large one.
expect_status 0 "somieski below critical" -- "$SHIMMY" critical --out "$TMP/crit.csv"
python3 - "$TMP/crit.csv" <<'PY' && ok || bad "somieski's critical speed at k = -10"
import sys
rows = [l.strip().split(",") for l in open(sys.argv[1]) if not l.startswith("#")]
V = float(rows[1][rows[0].index("V")])
assert abs(V - 20.511049178860) < 1e-9, V
PY
expect_status 0 "somieski V=15" -- "$SHIMMY" limit-cycle --set V=15 --method dopri5 --out "$TMP/s15.csv"
[ "$(csv_col "$TMP/s15.csv" outcome | sort -u)" = "decayed" ] && ok || bad "somieski decays at V = 15"
VS=5,10,15,19
expect_status 0 "freeplay cycles" -- "$SHIMMY" limit-cycle --model "$FP" --set beta=0.5 --sweep V=$VS \
  --small psi=0.001 --t-max 40 --polish --out "$TMP/fc.csv"
expect_status 0 "freeplay cycles, no shooting" -- "$SHIMMY" limit-cycle --model "$FP" --set beta=0.5 \
  --sweep V=$VS --small psi=0.001 --t-max 40 --out "$TMP/fs.csv"
expect_status 0 "freeplay, half the gap" -- "$SHIMMY" limit-cycle --model "$FP" --set beta=0.25 \
  --sweep V=$VS --small psi=0.001 --t-max 40 --start small --out "$TMP/fh.csv"
expect_status 0 "freeplay df" -- "$SHIMMY" df --model "$FP" --set beta=0.5 --sweep V=$VS --out "$TMP/fd.csv"
expect_status 0 "critical stiffness" -- "$SHIMMY" critical --solve c=-100000:0 --sweep V=$VS --out "$TMP/cc.csv"
expect_status 0 "free gear's critical speed" -- "$SHIMMY" critical --set c=0 --out "$TMP/c0.csv"
python3 - "$TMP" <<'PY' && ok || bad "freeplay cycles against the describing function"
import math, sys
d = sys.argv[1]
def table(name):
    rows = [l.rstrip("\n").split(",") for l in open(f"{d}/{name}") if not l.startswith("#")]
    return [dict(zip(rows[0], r)) for r in rows[1:]]
c, beta = -1e5, 0.5 * math.pi / 180
sim, shot, half = table("fs.csv"), table("fc.csv"), table("fh.csv")
hb, crit = table("fd.csv"), table("cc.csv")
V0 = float(table("c0.csv")[0]["V"])  # the free gear (c = 0): unstable above V0
assert 1.0 < V0 < 2.0, V0
# N(A) of the dead zone (Gelb & Vander Velde), written out here.
N = lambda A: 0.0 if A <= beta else c * (1 - 2 / math.pi * (math.asin(beta / A) + beta / A * math.sqrt(1 - (beta / A) ** 2)))
for i, V in enumerate([5, 10, 15, 19]):
    assert V0 < V < 20.511049178860
    # a stable cycle from both starts (the small one inside the gap)
    rows = [r for r in sim if float(r["V"]) == V]
    assert [r["outcome"] for r in rows] == ["cycle", "cycle"], rows
    A_sim, w_sim = float(rows[0]["psi_amp"]), float(rows[0]["omega"])
    assert abs(float(rows[1]["psi_amp"]) / A_sim - 1) < 1e-5
    # the shooting refinement: the same cycle, its multipliers inside the circle
    s = [r for r in shot if float(r["V"]) == V][0]
    assert s["refined"] == "1" and abs(float(s["max_mult"])) < 1, s
    assert abs(float(s["psi_amp"]) / A_sim - 1) < 1e-5, (s["psi_amp"], A_sim)
    assert abs(float(s["omega"]) / w_sim - 1) < 1e-5
    # the amplitude grows in proportion to the gap while the tyre stays in
    # its linear range (at 19 m/s alpha reaches 0.019 rad, where the sine
    # arch's gain is 1.5 % below its slope: the ratio is 1.92)
    A_half = float([r for r in half if float(r["V"]) == V][0]["psi_amp"])
    if V <= 15:
        assert abs(A_sim / A_half - 2) < 2 * 0.01, (V, A_sim / A_half)
    # closed form: N(A) equals the stiffness at which the gear is critical at V
    c_crit = float([r for r in crit if float(r["V"]) == V][0]["c"])
    lo, hi = beta * (1 + 1e-12), 100 * beta
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if N(mid) > c_crit else (lo, mid)
    A_cf = 0.5 * (lo + hi)
    h = [r for r in hb if float(r["V"]) == V]
    assert len(h) == 1 and h[0]["stable"] == "1", h
    A_hb, w_hb = float(h[0]["amplitude"]), float(h[0]["omega"])
    w_crit = float([r for r in crit if float(r["V"]) == V][0]["omega"])
    # (the closed form takes the tyre laws as linear: true to 0.5 % while
    # alpha stays below 0.01 rad, i.e. up to 15 m/s; at 19 m/s it is 6 % off)
    if V <= 15:
        assert abs(A_hb / A_cf - 1) < 0.005, (V, A_hb, A_cf)
        assert abs(w_hb / w_crit - 1) < 0.001, (V, w_hb, w_crit)
    # the describing function's prediction against simulation (docs/freeplay.md)
    assert abs(A_hb / A_sim - 1) < 0.03, (V, A_hb, A_sim)
    assert abs(w_hb / w_sim - 1) < 0.04, (V, w_hb, w_sim)
    print(f"V={V}: A sim {A_sim:.6g} shoot {float(s['psi_amp']):.6g} hb {A_hb:.6g} closed form {A_cf:.6g}; "
          f"omega sim {w_sim:.6g} hb {w_hb:.6g} crit {w_crit:.6g}; A(beta)/A(beta/2) {A_sim / A_half:.5f}", file=sys.stderr)
PY
# Below the free gear's critical speed every start decays.
expect_status 0 "freeplay V=1" -- "$SHIMMY" limit-cycle --model "$FP" --set beta=0.5 --set V=1 --t-max 60 --out "$TMP/f1.csv"
[ "$(csv_col "$TMP/f1.csv" outcome | sort -u)" = "decayed" ] && ok || bad "freeplay decays at V = 1"

# The report on a plugin.
expect_status 0 "report on a plugin" -- "$SHIMMY" report --model "$SOM" --speeds 5:40 --quiet --out "$TMP/rep"
expect_contains "$TMP/rep/index.html" "somieski-plugin" "the report names the plugin's model"

# (c) Faulty plugins: exit 2, the file named, nothing written.
BAD="$TESTS/plugin/bad_plugin.c"
for fault in ABI NO_ENTRY NO_STATES DUP_PARAM DUP_STATE ROLE; do
  build -w -DFAULT_$fault "$BAD" -o "$TMP/bad_$fault.so" || bad "build bad_$fault"
done
echo "not a shared object" >"$TMP/text.so"
expect_error "$TMP/bad_ABI.so: built for model ABI 2" "ABI mismatch" -- "$SHIMMY" eig --model "$TMP/bad_ABI.so"
expect_error "$TMP/bad_NO_ENTRY.so: no function shm_plugin_model" "no entry point" -- "$SHIMMY" eig --model "$TMP/bad_NO_ENTRY.so"
expect_error "$TMP/text.so: not a loadable shared object" "text file" -- "$SHIMMY" eig --model "$TMP/text.so" --out "$TMP/x.csv"
expect_no_file "$TMP/x.csv" "text file"
expect_error "$TMP/bad_NO_STATES.so: model 'decay': no states" "no states" -- "$SHIMMY" simulate --model "$TMP/bad_NO_STATES.so"
expect_error "$TMP/bad_DUP_PARAM.so: model 'decay': parameter name 'r' used twice" "duplicate parameter" -- "$SHIMMY" params --model "$TMP/bad_DUP_PARAM.so"
expect_error "$TMP/bad_DUP_STATE.so: model 'decay': state or output name 'x' used twice" "duplicate state/output" -- "$SHIMMY" models --model "$TMP/bad_DUP_STATE.so"
expect_error "$TMP/bad_ROLE.so: model 'decay': role 'forward speed' names parameter 'U'" "role naming nothing" -- "$SHIMMY" critical --model "$TMP/bad_ROLE.so"
expect_error "$TMP/missing.so: cannot open the plugin" "no such file" -- "$SHIMMY" eig --model "$TMP/missing.so"
expect_error "$TMP/text.so: not a loadable" "report on a bad plugin" -- "$SHIMMY" report --model "$TMP/text.so" --out "$TMP/rep2"
expect_no_file "$TMP/rep2" "report on a bad plugin"
# A valid plugin without the role a command needs: the command names the
# role, and the file.
build -w -DNO_ROLES "$BAD" -o "$TMP/noroles.so" || bad "build noroles"
expect_error "has no forward speed parameter" "missing role" -- "$SHIMMY" critical --model "$TMP/noroles.so"
expect_contains "$TMP/stderr" "(model 'decay' is the plugin $TMP/noroles.so)" "missing role names the file"
finish
