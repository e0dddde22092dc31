#!/usr/bin/env python3
"""The simulation benchmark of docs/benchmarks.md, in scipy.

Somieski 1997 nose gear (docs/model.md section 1) at the Table 1 defaults,
V = 50 m/s, k = -10 N m s/rad, kappa = -0.15 a^2 cFa Fz = -270 N m^2/rad,
x0 = (psi, psi_dot, y1) = (0.01 rad, 0, 0), t in [0, 4] s, output every
1e-3 s via t_eval (4001 samples), solve_ivp with DOP853, rtol = 1e-8,
atol = 1e-10 (the C benchmark's tolerances). The tyre laws exactly as
docs/model.md: Fy = cFa Fz sat_delta(alpha), Mz = cMa Fz (alpha_g/pi)
sin(pi alpha/alpha_g) for |alpha| <= alpha_g, else 0; alpha = atan(y1/sigma).
Prints the final state and the largest |x_i| over the samples, as bench_sim
does.
"""
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

V, a, e, Iz, Fz = 50.0, 0.1, 0.1, 1.0, 9000.0
c, cFa, cMa, k = -1e5, 20.0, -2.0, -10.0
kappa = -0.15 * a * a * cFa * Fz
sigma = 0.3
delta = math.radians(5.0)
alpha_g = math.radians(10.0)


def rhs(t, x):
    psi, psi_dot, y1 = x
    alpha = math.atan(y1 / sigma)
    sat = alpha if abs(alpha) <= delta else math.copysign(delta, alpha)
    Fy = cFa * Fz * sat
    Mz = cMa * Fz * (alpha_g / math.pi) * math.sin(math.pi * alpha / alpha_g) \
        if abs(alpha) <= alpha_g else 0.0
    M = c * psi + (k + kappa / V) * psi_dot + Mz - e * Fy
    return [psi_dot, M / Iz, V * psi + (e - a) * psi_dot - (V / sigma) * y1]


def main():
    t_end = 4.0
    t_eval = np.linspace(0.0, t_end, 4001)
    sol = solve_ivp(rhs, (0.0, t_end), [0.01, 0.0, 0.0], method="DOP853",
                    t_eval=t_eval, rtol=1e-8, atol=1e-10)
    if not sol.success:
        print("sim_scipy: " + sol.message, file=sys.stderr)
        return 1
    xf = sol.y[:, -1]
    print("method scipy-DOP853 samples %d" % sol.t.size)
    amp = np.max(np.abs(sol.y), axis=1)
    print("final %.12e %.12e %.12e" % (xf[0], xf[1], xf[2]))
    print("amplitude %.12e %.12e %.12e" % (amp[0], amp[1], amp[2]))
    print("rhs %d" % sol.nfev)
    return 0


if __name__ == "__main__":
    sys.exit(main())
