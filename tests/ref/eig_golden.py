#!/usr/bin/env python3
"""eig_golden.py: the golden of tests/cli/test_golden_cli.sh, computed
independently of shimmy: the characteristic polynomial of docs/model.md eq. 13
from Table 1, its roots by Durand-Kerner iteration in complex arithmetic
(pure Python), sorted as shimmy sorts (descending real part, positive
imaginary part first), with each root's damping ratio -Re/|z| and frequency
Im/(2 pi) in Hz. Writes the CSV of
    shimmy eig --set k=-10 --sweep V=5:85:17
to standard output (numbers to 17 digits)."""
import cmath

Iz, c, cFa, cMa, Fz, e, a, sigma = 1.0, -1e5, 20.0, -2.0, 9000.0, 0.1, 0.1, 0.3
k = -10.0
kappa = -0.15 * a * a * cFa * Fz


def roots(V):
    c1 = c / Iz
    c2 = k / Iz + kappa / (Iz * V)
    c3 = (cMa - e * cFa) * Fz / (Iz * sigma)
    c4 = e - a
    c5 = -V / sigma
    a2 = -(c2 + c5)
    a1 = c2 * c5 - c1 - c3 * c4
    a0 = c1 * c5 - V * c3
    p = lambda z: ((z + a2) * z + a1) * z + a0
    z = [(0.4 + 0.9j) ** i * 300 for i in range(3)]
    for _ in range(500):
        z = [zi - p(zi) / ((zi - z[(i + 1) % 3]) * (zi - z[(i + 2) % 3])) for i, zi in enumerate(z)]
    z = [complex(w.real, 0.0) if abs(w.imag) < 1e-9 * abs(w) else w for w in z]
    # a conjugate pair gets one real part (as LAPACK returns it), then sort
    pair = [w for w in z if w.imag != 0]
    if len(pair) == 2:
        re, im = (pair[0].real + pair[1].real) / 2, abs(pair[0].imag)
        z = [w for w in z if w.imag == 0] + [complex(re, im), complex(re, -im)]
    return sorted(z, key=lambda w: (-w.real, -w.imag))


print("V,re_1,im_1,re_2,im_2,re_3,im_3,max_re,stable,n_unstable,zeta_1,f_1,zeta_2,f_2,zeta_3,f_3")
for i in range(17):
    V = 5 + i * 5.0
    r = roots(V)
    fields = [repr(V)]
    for w in r:
        fields += [repr(w.real), repr(w.imag)]
    fields += [repr(r[0].real), "1" if r[0].real < 0 else "0", str(sum(w.real > 0 for w in r))]
    for w in r:
        fields += [repr(-w.real / abs(w)), repr(w.imag / (2 * cmath.pi))]
    print(",".join(fields))
