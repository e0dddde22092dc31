"""gear5d_design.py: a design study of a main gear with torsion and lateral
bending (the gear5d model, docs/gear5d.md; not the paper's nose gear), from
Python with matplotlib figures.

    python3 examples/python/gear5d_design.py [OUT_DIR] [--coarse]

The questions a designer asks, in order:
  1. At which speeds does the gear as designed shimmy? (its critical speeds)
  2. How much torsional damping k_psi does it need to be stable at every
     speed up to 100 m/s? (the critical damping k_psi_crit(V), and the
     damping needed over the whole range)
  3. How large is the shimmy where it is unstable? (the amplitude map of
     the limit cycles over speed and damping)
  4. How are the cycles born and do they end? (the bifurcation diagram by
     continuation: Hopf points, cycle branches and their stability)
It writes critical_damping.png, amplitude_map.png and bifurcation.png into
OUT_DIR (default gear5d-design) and prints the answers. --coarse: smaller
grids (seconds instead of a minute)."""
import os
import sys

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import shimmy  # noqa: E402

SPEEDS = "V=2:100"          # the speed range the gear must be stable over [m/s]
DAMPING = "k_psi=0:2000"    # the torsional damping searched [N m s/rad]


def study(out_dir="gear5d-design", coarse=False):
    """Run the four questions on gear5d's nominal gear; the figures go into
    out_dir; returns the answers (a dict of numbers and arrays)."""
    os.makedirs(out_dir, exist_ok=True)
    gear = shimmy.Gear("gear5d")
    ans = {}

    # 1. Critical speeds of the gear as designed (k_psi = 110 N m s/rad).
    cr = shimmy.critical(gear, range="V=0:200")
    ans["critical_speeds"] = cr.value
    ans["critical_changes"] = list(cr.change)

    # 2. The critical damping along the speed, and the damping needed up to 100 m/s.
    n_v = 25 if coarse else 99
    kc = shimmy.critical(gear, solve=DAMPING, sweep="V=2:100:%d" % n_v)
    need = shimmy.critical(gear, solve=DAMPING, require_stable=SPEEDS)
    ans["damping_needed"] = need.intervals[0, 0]
    ans["damping_needed_at_speed"] = need.critical_value[0, 0]
    # more damping than this destabilises the gear at low speed
    ans["damping_most"] = need.intervals[0, 1]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(kc.sweep_value, kc.value, ".", ms=3, label="critical damping $k_{\\psi,crit}(V)$")
    ax.axhline(ans["damping_needed"], color="C3", lw=1,
               label="needed up to 100 m/s: %.1f N m s/rad" % ans["damping_needed"])
    ax.axhline(gear["k_psi"], color="k", ls=":", lw=1, label="as designed")
    ax.set_xlabel("V [m/s]")
    ax.set_ylabel("$k_\\psi$ [N m s/rad]")
    ax.set_title("gear5d: torsional damping for stability")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "critical_damping.png"), dpi=100)
    plt.close(fig)

    # 3. The amplitude of the cycle reached from a torsion of 0.05 rad, each
    # cycle refined by shooting (polish) and kept if its Floquet multipliers
    # say it is stable.
    n1, n2 = (8, 6) if coarse else (24, 17)
    lc = shimmy.limit_cycles(gear, sweep=["V=5:100:%d" % n1, "k_psi=50:450:%d" % n2],
                             start="small", small={"psi": 0.05}, t_max=20, settle_tol=1e-3,
                             decay_tol=1e-2,
                             polish=True)
    # a settled cycle's amplitude, 0 where the motion decays, NaN (blank) where
    # it had not settled within t_max
    out = lc.outcome[..., 0]
    amp = np.where(out == "cycle", lc.section_amp[..., 0], np.where(out == "decayed", 0.0, np.nan))
    ans["map_speeds"], ans["map_damping"] = lc.axes[0][1], lc.axes[1][1]
    ans["map_amplitude"] = amp
    fig, ax = plt.subplots(figsize=(6, 4))
    mesh = ax.pcolormesh(lc.axes[0][1], lc.axes[1][1], np.degrees(amp).T, shading="nearest",
                         cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="torsion amplitude [deg]")
    ax.plot(kc.sweep_value, kc.value, "w.", ms=2)
    ax.set_xlim(lc.axes[0][1][0], lc.axes[0][1][-1])
    ax.set_ylim(lc.axes[1][1][0], lc.axes[1][1][-1])
    ax.set_xlabel("V [m/s]")
    ax.set_ylabel("$k_\\psi$ [N m s/rad]")
    ax.set_title("gear5d: shimmy amplitude (white: the stability boundary;\n"
                 "blank: not settled in 20 s)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "amplitude_map.png"), dpi=100)
    plt.close(fig)

    # 4. The bifurcation diagram along the speed.
    co = shimmy.continuation(gear, param=SPEEDS, max_points=150 if coarse else 500)
    ans["hopf_speeds"] = co.hopf.param
    ans["hopf_l1"] = co.hopf.l1
    fig, ax = plt.subplots(figsize=(6, 4))
    for br in co.branches:
        if br.kind != "cycle":
            continue
        a = np.degrees(br.amp[:, 0])
        for stable, style in ((True, "-"), (False, "--")):
            ax.plot(br.param, np.where(br.stable == stable, a, np.nan), "C0" + style)
    ax.plot(co.hopf.param, np.zeros(len(co.hopf)), "rs", label="Hopf points (HB)")
    other = (co.special.kind == "cycle") & np.isin(co.special.type, ["LP", "PD", "NS", "BP"])
    ax.plot(co.special.param[other], np.degrees(co.special.amp[other, 0]), "kd",
            label="LP, PD, NS, BP on cycles")
    ax.set_xlabel("V [m/s]")
    ax.set_ylabel("torsion amplitude [deg]")
    ax.set_title("gear5d: cycles (solid stable, dashed unstable)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "bifurcation.png"), dpi=100)
    plt.close(fig)
    return ans


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--coarse"]
    a = study(args[0] if args else "gear5d-design", coarse="--coarse" in sys.argv[1:])
    print("critical speeds [m/s]:", ", ".join("%.3f (%s)" % vc for vc in
                                             zip(a["critical_speeds"], a["critical_changes"])))
    print("damping needed up to 100 m/s: %.2f <= k_psi <= %.2f N m s/rad (the lower end set "
          "by V = %.2f m/s)" % (a["damping_needed"], a["damping_most"],
                                a["damping_needed_at_speed"]))
    print("largest shimmy amplitude on the map: %.2f deg" % np.degrees(np.nanmax(a["map_amplitude"])))
    print("Hopf points [m/s]:", ", ".join("%.3f (l1 %.3g)" % h for h in
                                         zip(a["hopf_speeds"], a["hopf_l1"])))
