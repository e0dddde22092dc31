#!/usr/bin/env bash
# CLI: shimmy boundary and shimmy critical against independent Python
# evaluations of the characteristic polynomial (docs/model.md s. 2-3); bad input.
. "$(dirname "$0")/lib.sh"

# The cubic's coefficients, written here independently of the library.
cat >"$TMP/som.py" <<'PY'
import math
def pars(**kw):
    p = dict(V=50, a=0.1, e=0.1, Iz=1, Fz=9000, c=-1e5, cFa=20, cMa=-2, k=-10, sigma=0.3)
    p.update(kw)
    if 'kappa' not in kw:
        p['kappa'] = -0.15 * p['a'] ** 2 * p['cFa'] * p['Fz']
    return p
def charpoly(p):
    V, Iz, s = p['V'], p['Iz'], p['sigma']
    c1 = p['c'] / Iz; c2 = p['k'] / Iz + p['kappa'] / (Iz * V)
    c3 = (p['cMa'] - p['e'] * p['cFa']) * p['Fz'] / (Iz * s); c4 = p['e'] - p['a']; c5 = -V / s
    return -(c2 + c5), c2 * c5 - c1 - c3 * c4, c1 * c5 - V * c3
def hopf_residual(p):
    a2, a1, a0 = charpoly(p)
    return (a2 * a1 - a0) / (abs(a2 * a1) + abs(a0)), a1
def rows(path):
    lines = [l.rstrip("\n").split(",") for l in open(path) if not l.startswith("#")]
    h = lines[0]
    return [dict(zip(h, r)) for r in lines[1:]]
PY
export PYTHONPATH="$TMP"

# Fig. 4: (V, e) plane, family c; V = 0 is clipped with a note.
expect_status 0 "boundary V-e" -- "$SHIMMY" boundary --x V=0:180 --y e=-0.5:0.5 --family c=-50000,-100000,-150000 --out "$TMP/ve.csv" --plot "$TMP/ve.svg"
grep -q "^shimmy: note: --x V=0:180: V must be > 0" "$TMP/stderr" && ok || bad "clipping note on stderr"
expect_contains "$TMP/ve.csv" "family,kind,branch,point,V,e,omega,normal_x,normal_y,n_unstable_lo,n_unstable_hi" "boundary header"
expect_contains "$TMP/ve.csv" "# note: V must be > 0 (m/s); the box is clipped to V = 0.18:180" "clipping note in the CSV"
[ -s "$TMP/ve.svg" ] && ok || bad "boundary figure"
python3 - "$TMP/ve.csv" <<'PY' && ok || bad "V-e points against the characteristic polynomial"
import sys, math
from som import *
R = rows(sys.argv[1])
fams = sorted({float(r['family']) for r in R})
assert fams == [-150000, -100000, -50000], fams
real = [r for r in R if r['kind'] == 'real']
# Real-root boundary only for c = -50000: e = (cMa Fz + c)/(cFa Fz).
assert real and all(float(r['family']) == -50000 for r in real)
for r in real:
    assert abs(float(r['e']) - (-2 * 9000 - 50000) / (20 * 9000)) < 1e-12, r
    assert float(r['omega']) == 0
for r in R:
    if r['kind'] != 'complex':
        continue
    p = pars(V=float(r['V']), e=float(r['e']), c=float(r['family']))
    res, a1 = hopf_residual(p)
    assert abs(res) < 1e-9, (r, res)
    assert abs(float(r['omega']) - math.sqrt(a1)) < 1e-8 * math.sqrt(a1), r
    assert int(r['n_unstable_hi']) - int(r['n_unstable_lo']) == 2
assert min(float(r['V']) for r in R) == 0.18 and max(float(r['V']) for r in R) == 180
PY

# Figs. 5-6: (V, k) plane, families sigma and Fz (kappa follows Fz).
expect_status 0 "boundary V-k sigma" -- "$SHIMMY" boundary --x V=0:90 --y k=-60:10 --family sigma=0.05,0.1,0.2,0.3,0.4 --threads 1 --out "$TMP/vk1.csv"
expect_status 0 "boundary V-k sigma, 2 threads" -- "$SHIMMY" boundary --x V=0:90 --y k=-60:10 --family sigma=0.05,0.1,0.2,0.3,0.4 --threads 2 --out "$TMP/vk2.csv" --plot "$TMP/vk.png"
cmp -s "$TMP/vk1.csv" "$TMP/vk2.csv" && ok || bad "thread count changed the boundary output"
expect_status 0 "boundary V-k Fz" -- "$SHIMMY" boundary --x V=0:90 --y k=-60:10 --family Fz=4500,9000,13500,18000 --out "$TMP/fz.csv"
python3 - "$TMP/vk1.csv" "$TMP/fz.csv" <<'PY' && ok || bad "V-k points against the characteristic polynomial"
import sys
from som import *
for path, name in ((sys.argv[1], 'sigma'), (sys.argv[2], 'Fz')):
    R = rows(path)
    assert len({r['family'] for r in R}) == (5 if name == 'sigma' else 4)
    for r in R:
        assert r['kind'] == 'complex'
        p = pars(V=float(r['V']), k=float(r['k']), **{name: float(r['family'])})
        res, a1 = hopf_residual(p)
        assert abs(res) < 1e-9 and a1 > 0, (r, res)
PY

# Closed forms: the spurious (large positive k) root is labelled, not dropped.
expect_status 0 "closed form" -- "$SHIMMY" boundary --x V=0:90 --y k=-60:10 --closed-form --points 91 --out "$TMP/cf.csv" --plot "$TMP/cf.svg"
python3 - "$TMP/cf.csv" <<'PY' && ok || bad "closed-form output"
import sys
from som import *
R = rows(sys.argv[1])
sp = [r for r in R if r['valid'] == '0']
assert len(sp) == 91 and all(float(r['k']) > 0 and 'spurious' in r['note'] for r in sp)
for r in R:
    res, a1 = hopf_residual(pars(V=float(r['V']), k=float(r['k'])))
    assert abs(res) < 1e-9 and (a1 > 0) == (r['valid'] == '1'), r
PY

# critical: speeds, k_crit(V), damping needed up to 90 m/s.
expect_status 0 "critical speed" -- "$SHIMMY" critical --range V=0:180 --out "$TMP/cs.csv"
python3 - "$TMP/cs.csv" <<'PY' && ok || bad "critical speed against Hurwitz bisection"
import sys
from som import *
R = rows(sys.argv[1])
assert len(R) == 1 and R[0]['kind'] == 'complex' and R[0]['change'] == 'stable->unstable', R
def stable(V):
    a2, a1, a0 = charpoly(pars(V=V))
    return a2 > 0 and a0 > 0 and a2 * a1 > a0
lo, hi = 5.0, 85.0
for _ in range(200):
    mid = 0.5 * (lo + hi)
    lo, hi = (mid, hi) if stable(mid) else (lo, mid)
assert abs(float(R[0]['V']) - lo) < 1e-9 * lo, (R[0]['V'], lo)
PY
expect_status 0 "critical sweep" -- "$SHIMMY" critical --solve k=-200:50 --sweep V=20:90:8 --out "$TMP/kc.csv"
python3 - "$TMP/kc.csv" <<'PY' && ok || bad "k_crit(V) against the characteristic polynomial"
import sys
from som import *
R = rows(sys.argv[1])
assert len(R) == 8, len(R)
for r in R:
    res, a1 = hopf_residual(pars(V=float(r['V']), k=float(r['k'])))
    assert abs(res) < 1e-9 and r['change'] == 'stable->unstable', r  # stable below k_crit
PY
expect_status 0 "require stable" -- "$SHIMMY" critical --require-stable V=0:90 --solve k=-200:50 --set sigma=0.1 --out "$TMP/rs.csv"
python3 - "$TMP/rs.csv" <<'PY' && ok || bad "required damping against the closed-form minimum"
import sys, math
from som import *
R = rows(sys.argv[1])
assert len(R) == 2 and R[0]['end'] == 'min' and R[1]['end'] == 'max', R
assert float(R[0]['k']) == -200 and R[0]['critical'] == '0'
# Independent: k_crit(V) is the lower root of a2 a1 = a0 in k; minimise over V.
def kcrit(V):
    lo, hi = -200.0, 0.0  # a2 a1 - a0 changes sign once here (stable below)
    f = lambda k: (lambda a: a[0] * a[1] - a[2])(charpoly(pars(V=V, k=k, sigma=0.1)))
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return lo
best = min((kcrit(V), V) for V in [20 + 0.05 * i for i in range(800)])
assert abs(float(R[1]['k']) - best[0]) < 1e-5 * abs(best[0]), (R[1], best)
assert abs(float(R[1]['critical_V']) - best[1]) < 0.1, (R[1], best)
PY

# Bad input: exit 2, a message, nothing written.
expect_error "no parameter 'W'" "unknown parameter" -- "$SHIMMY" boundary --x W=0:1 --y e=-0.5:0.5 --out "$TMP/bad.csv"
expect_no_file "$TMP/bad.csv" "unknown parameter"
expect_error "empty or inverted" "inverted box" -- "$SHIMMY" boundary --x V=90:10 --y e=-0.5:0.5 --out "$TMP/bad.csv"
expect_no_file "$TMP/bad.csv" "inverted box"
expect_error "empty or inverted" "empty box" -- "$SHIMMY" boundary --x V=10:90 --y e=0.1:0.1
expect_error "V must be > 0" "box outside the range" -- "$SHIMMY" boundary --x V=-10:90 --y e=-0.5:0.5
expect_error "same parameter 'e'" "x and y the same" -- "$SHIMMY" boundary --x e=0:1 --y e=-0.5:0.5
expect_error "'V' is already the x axis" "family equals x" -- "$SHIMMY" boundary --x V=1:90 --y e=-0.5:0.5 --family V=1,2
expect_error "'e' is already the y axis" "family equals y" -- "$SHIMMY" boundary --x V=1:90 --y e=-0.5:0.5 --family e=1,2 --out "$TMP/bad.csv"
expect_no_file "$TMP/bad.csv" "family equals y"
expect_error "required" "missing --y" -- "$SHIMMY" boundary --x V=1:90
expect_error "closed forms only in the (x, y) planes (V, k), (V, e)" "closed form in another plane" -- "$SHIMMY" boundary --x V=1:90 --y c=-2e5:-1e4 --closed-form
expect_error "no parameter 'kk'" "critical unknown solve" -- "$SHIMMY" critical --require-stable V=0:90 --solve kk=-1:0
expect_error "same parameter 'V'" "critical same parameter" -- "$SHIMMY" critical --require-stable V=0:90 --solve V=1:2
expect_error "empty or inverted" "critical inverted range" -- "$SHIMMY" critical --range V=50:10
expect_error "needs --solve" "require-stable without solve" -- "$SHIMMY" critical --require-stable V=0:90
finish
