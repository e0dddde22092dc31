/* params.c: the landing model's parameters, representative of the nose gear
 * of a 10 t civil aircraft (Somieski's MBS data were never published). Each
 * description gives the source or the engineering reasoning; docs/landing.md
 * has the derivations. The torsion and lateral-tyre values are Somieski's
 * Table 1 so that the model reduces to `somieski` when the vertical and
 * bending dynamics are frozen. */
#include <stdio.h>

#include "internal.h"

#define INF HUGE_VAL
#define LO SHM_PARAM_LO_OPEN
#define HI SHM_PARAM_HI_OPEN

/* name, symbol, unit, to_si, default, lo, hi, flags, description */
const shm_param_info lnd_params[SHM_LND_NPARAMS] = {
    /* ---- scenario */
    [SHM_LND_V] = {"V", "V", "m/s", 1, 50, 0, INF, LO,
                   "touchdown speed (Fig. 17: 50 m/s); the speed at t = 0 that the linear "
                   "analyses freeze"},
    [SHM_LND_A_BRAKE] = {"a_brake", "a_b", "m/s^2", 1, 2, 0, INF, 0,
                         "deceleration from braking, V(t) = max(V - a_brake t, V_min); 2 m/s^2 "
                         "~ 0.2 g, moderate wheel braking (Currey ch. 10); 0: constant speed"},
    [SHM_LND_V_MIN] = {"V_min", "V_min", "m/s", 1, 5, 0, INF, LO,
                       "speed at which braking ends (taxi speed)"},
    [SHM_LND_V_SINK] = {"v_sink", "w0", "m/s", 1, 1.0, 0, INF, 0,
                        "sink rate of the sprung mass at touchdown; 1 m/s: nose gear impact "
                        "during derotation (well below the 3.05 m/s main-gear limit of CS "
                        "25.473)"},
    [SHM_LND_PSI0] = {"psi0", "psi0", "rad", 1, 0.01, -INF, INF, 0,
                      "initial yaw disturbance at touchdown (Somieski's small start)"},
    [SHM_LND_OMEGA0] = {"omega0", "omega0", "rad/s", 1, 0, 0, INF, 0,
                        "wheel spin at touchdown (0: no pre-spin, spin-up from tyre drag)"},
    [SHM_LND_LIFT] = {"lift", "L/W", "1", 1, 0, 0, 1, HI,
                      "share of the sprung weight carried by wing lift at the touchdown "
                      "speed, scaled by (V(t)/V)^2; 0: the nose is fully lowered onto the "
                      "gear (after derotation)"},
    /* ---- masses */
    [SHM_LND_MB] = {"m_b", "m_b", "kg", 1, 867.74, 0, INF, LO,
                    "sprung mass: the aircraft's mass share on the nose gear; 10 t with ~9 % "
                    "on the nose gear (Currey ch. 3: 8-15 %) less the unsprung mass, so that "
                    "the tyres carry Somieski's Fz = 9000 N at rest"},
    [SHM_LND_MU] = {"m_u", "m_u", "kg", 1, 50, 0, INF, LO,
                    "unsprung mass: sliding tube, axle, two wheels with tyres (2 x 15 kg) and "
                    "torque links"},
    [SHM_LND_G] = {"g", "g", "m/s^2", 1, 9.80665, 0, INF, 0, "gravitational acceleration"},
    /* ---- torsion and lateral tyre: Somieski, Table 1 */
    [SHM_LND_IZ] = {"Iz", "Iz", "kg m^2", 1, 1, 0, INF, LO,
                    "yaw inertia of the lower gear (Somieski; ~ two 15 kg wheels at b = 0.18 m)"},
    [SHM_LND_C] = {"c", "c", "N m/rad", 1, -1e5, -INF, INF, 0,
                   "torsional spring rate (Somieski; negative restores)"},
    [SHM_LND_K] = {"k", "k", "N m s/rad", 1, -10, -INF, INF, 0,
                   "torsional damping (Somieski; negative damps; Fig. 17: -10)"},
    [SHM_LND_KAPPA] = {"kappa", "κ", "N m^2/rad", 1, -270, -INF, INF, SHM_PARAM_DERIVED,
                       "tread-width moment constant of the gear at the static load, "
                       "-0.15 a^2 cFa Fz_static unless set (Somieski eq. 7); tyre i gets "
                       "kappa Fz_i/Fz_static (Fig. 17: 0)"},
    [SHM_LND_E] = {"e", "e", "m", 1, 0.1, -INF, INF, 0, "caster length (Somieski)"},
    [SHM_LND_A] = {"a", "a", "m", 1, 0.1, 0, INF, 0, "half contact length (Somieski)"},
    [SHM_LND_SIGMA] = {"sigma", "σ", "m", 1, 0.3, 0, INF, LO,
                       "lateral relaxation length (Somieski, 3a)"},
    [SHM_LND_CFA] = {"cFa", "cFα", "1/rad", 1, 20, 0, INF, 0,
                     "side-force derivative per unit Fz of each tyre (Somieski)"},
    [SHM_LND_CMA] = {"cMa", "cMα", "m/rad", 1, -2, -INF, INF, 0,
                     "aligning-moment derivative per unit Fz of each tyre (Somieski)"},
    [SHM_LND_DELTA] = {"delta", "δ", "deg", LND_DEG, 5, 0, 90, LO | HI,
                       "limiting slip angle of the side force (Somieski)"},
    [SHM_LND_ALPHA_G] = {"alpha_g", "αg", "deg", LND_DEG, 10, 0, 90, LO | HI,
                         "limiting slip angle of the aligning moment (Somieski)"},
    /* ---- wheels and tyres */
    [SHM_LND_WHEELS] = {"wheels", "-", "1", 1, 2, 0, 2, SHM_PARAM_INTEGER,
                         "wheel arrangement: 0 a single wheel in the centre plane (b has no "
                         "effect), 1 twin wheels at +-b each spinning freely, 2 twin wheels "
                         "co-rotating on a common axle; twin wheels' differential drag damps "
                         "the yaw (docs/landing.md)"},
    [SHM_LND_B] = {"b", "b", "m", 1, 0.15, 0, INF, 0,
                   "half the distance between the two wheels' centre planes: 0.30 m track, "
                   "0.16 m between two 0.14 m wide tyres (twin nose wheels: 0.25-0.35 m)"},
    [SHM_LND_R] = {"R", "R", "m", 1, 0.25, 0, INF, LO,
                   "unloaded tyre radius (a 20 x 5.5 in class nose tyre); rolling radius "
                   "R - deflection/3 (Pacejka 2012, s. 7.2)"},
    [SHM_LND_IW] = {"Iw", "Iw", "kg m^2", 1, 0.5, 0, INF, LO,
                    "spin inertia of one wheel with tyre (15 kg, radius of gyration 0.18 m)"},
    [SHM_LND_KT] = {"kt", "kt", "N/m", 1, 6e5, 0, INF, LO,
                    "vertical stiffness of one tyre: 4500 N at 7.5 mm (aircraft tyres rated "
                    "at ~32 % deflection carry far more; Currey ch. 7)"},
    [SHM_LND_CT] = {"ct", "ct", "N s/m", 1, 300, 0, INF, 0,
                    "vertical damping of one tyre (~4 % of critical on the unsprung mass)"},
    [SHM_LND_MU_X] = {"mu", "μ", "1", 1, 0.8, 0, INF, 0,
                      "friction coefficient of the longitudinal tyre force (dry runway; "
                      "spin-up drag at touchdown)"},
    [SHM_LND_CKAPPA] = {"C_kappa", "C_κ", "1", 1, 20, 0, INF, LO,
                        "longitudinal slip stiffness per unit Fz, Fx = Fz mu sat(C_kappa "
                        "slip/mu) (Pacejka: 15-30 for aircraft tyres)"},
    [SHM_LND_SIGMA_X] = {"sigma_x", "σ_x", "m", 1, 0.2, 0, INF, LO,
                         "longitudinal relaxation length (Pacejka: ~ tyre radius)"},
    /* ---- oleo-pneumatic shock absorber */
    [SHM_LND_AREA] = {"A", "A", "m^2", 1, 1.5e-3, 0, INF, LO,
                      "piston area (44 mm bore: ~6 MPa static pressure at 8.5 kN, Currey ch. 5)"},
    [SHM_LND_P0] = {"p0", "p0", "Pa", 1, 2.0e6, 0, INF, LO,
                    "absolute gas pressure fully extended (static/extended pressure ~2.9; "
                    "Currey recommends ~4 for main gears)"},
    [SHM_LND_VOL0] = {"V0", "V0", "m^3", 1, 4.1e-4, 0, INF, LO,
                      "gas volume fully extended: 12/11 A s_max (compressed:static:extended "
                      "volumes 1:3:12, Currey ch. 5)"},
    [SHM_LND_N] = {"n", "n", "1", 1, 1.1, 1, 2, 0,
                   "polytropic exponent (Currey: 1.1 for a landing with oil and gas mixed, "
                   "1.35 separated, 1 isothermal at rest)"},
    [SHM_LND_PATM] = {"p_atm", "p_atm", "Pa", 1, 101325, 0, INF, 0,
                      "atmospheric pressure on the piston's outer side"},
    [SHM_LND_S_MAX] = {"s_max", "s_max", "m", 1, 0.25, 0, INF, LO,
                       "stroke limit (nose gears of regional aircraft: 0.2-0.3 m)"},
    [SHM_LND_C_COMP] = {"c_comp", "c_c", "N s^2/m^2", 1, 1.0e4, 0, INF, 0,
                        "orifice damping in compression, F = c s'|s'| (10 kN at 1 m/s: about "
                        "the static load)"},
    [SHM_LND_C_REB] = {"c_reb", "c_r", "N s^2/m^2", 1, 3.0e4, 0, INF, 0,
                       "orifice damping in extension (rebound), ~3 x compression against "
                       "bouncing"},
    [SHM_LND_C_LIN] = {"c_lin", "c_l", "N s/m", 1, 2000, 0, INF, 0,
                       "linear (laminar, seal) damping of the strut, ~10 % of critical on the "
                       "gas spring"},
    [SHM_LND_F_FRIC] = {"F_fric", "F_f", "N", 1, 0, 0, INF, 0,
                        "strut seal friction, F_fric sat(s'/v_fric) (optional; a few hundred N "
                        "is typical)"},
    [SHM_LND_V_FRIC] = {"v_fric", "v_f", "m/s", 1, 0.01, 0, INF, LO,
                        "velocity over which the strut friction reaches its full value"},
    [SHM_LND_K_STOP] = {"k_stop", "k_stop", "N/m", 1, 1e8, 0, INF, LO,
                        "stiffness of the top-out (s = 0) and bottoming (s = s_max) stops"},
    /* ---- bending */
    [SHM_LND_L] = {"L", "L", "m", 1, 1.2, 0, INF, LO,
                   "length of the leg from its bending root (fuselage attachment) to the axle"},
    [SHM_LND_IX] = {"Ix", "Ix", "kg m^2", 1, 100, 0, INF, LO,
                    "lateral-bending inertia of the leg about its root (unsprung mass at L "
                    "plus the leg, ~ m_u L^2 + leg)"},
    [SHM_LND_C_PHI] = {"c_phi", "c_φ", "N m/rad", 1, 2.5e6, 0, INF, LO,
                       "lateral bending stiffness at the root (1.7e6 N/m at the axle; first "
                       "lateral mode ~25 Hz)"},
    [SHM_LND_K_PHI] = {"k_phi", "k_φ", "N m s/rad", 1, 600, 0, INF, 0,
                       "lateral bending damping (~2 % of critical, structural)"},
    [SHM_LND_IG] = {"Ig", "I_γ", "kg m^2", 1, 1.5, 0, INF, LO,
                    "roll inertia of the axle with both wheels about the axle centre (2 x 15 "
                    "kg at b plus the wheels' diametral inertia)"},
    [SHM_LND_C_GAM] = {"c_gam", "c_γ", "N m/rad", 1, 3.6e6, 0, INF, LO,
                       "roll stiffness of the axle relative to the leg (axle bending: a 60/40 "
                       "mm steel tube, 3 EI/b^3 at each wheel)"},
    [SHM_LND_K_GAM] = {"k_gam", "k_γ", "N m s/rad", 1, 50, 0, INF, 0,
                       "axle bending damping (~1 % of critical)"},
    [SHM_LND_IY] = {"Iy", "Iy", "kg m^2", 1, 100, 0, INF, LO,
                    "fore-aft bending inertia of the leg about its root"},
    [SHM_LND_C_THETA] = {"c_theta", "c_θ", "N m/rad", 1, 4e6, 0, INF, LO,
                         "fore-aft bending stiffness at the root (drag brace; ~32 Hz)"},
    [SHM_LND_K_THETA] = {"k_theta", "k_θ", "N m s/rad", 1, 800, 0, INF, 0,
                         "fore-aft bending damping (~2 % of critical)"},
    /* ---- switches */
    [SHM_LND_VERTICAL] = {"vertical", "-", "1", 1, 1, 0, 1, SHM_PARAM_INTEGER,
                          "1: vertical dynamics (sprung mass, strut) live; 0: frozen at the "
                          "starting values (derivatives zero)"},
    [SHM_LND_BENDING] = {"bending", "-", "1", 1, 1, 0, 1, SHM_PARAM_INTEGER,
                         "1: leg bending and axle roll live; 0: frozen"},
};

double lnd_strut_load(const double *p) {
  return p[SHM_LND_MB] * p[SHM_LND_G] * (1.0 - p[SHM_LND_LIFT]);
}

double lnd_tyre_load(const double *p) {
  return lnd_strut_load(p) + p[SHM_LND_MU] * p[SHM_LND_G];
}

void lnd_derive(double *p, const unsigned char *given, void *user) {
  (void)user;
  if (!given[SHM_LND_KAPPA])
    p[SHM_LND_KAPPA] =
        -0.15 * p[SHM_LND_A] * p[SHM_LND_A] * p[SHM_LND_CFA] * lnd_tyre_load(p);
}

int lnd_check(const double *p, char *msg, size_t len, void *user) {
  (void)user;
  const double A = p[SHM_LND_AREA], V0 = p[SHM_LND_VOL0], smax = p[SHM_LND_S_MAX];
  if (!(V0 > A * smax)) {
    snprintf(msg, len,
             "gas volume V0 = %g m^3 is not larger than A s_max = %g m^3: the strut "
             "would compress the gas to nothing before its stroke limit",
             V0, A * smax);
    return 1;
  }
  if (!(p[SHM_LND_P0] > p[SHM_LND_PATM])) {
    snprintf(msg, len, "gas pressure p0 = %g Pa must exceed p_atm = %g Pa (the strut would "
             "not extend)", p[SHM_LND_P0], p[SHM_LND_PATM]);
    return 1;
  }
  const double load = lnd_strut_load(p);
  const double s = shm_landing_static_stroke(p, load);
  if (s >= 0.95 * smax) {
    snprintf(msg, len,
             "strut fully compressed at rest: the static load %g N needs stroke %g m, "
             "beyond 95 %% of s_max = %g m (raise p0, V0 or A, or lower m_b)",
             load, s, smax);
    return 1;
  }
  const double dt = lnd_tyre_load(p) / (2.0 * p[SHM_LND_KT]);
  if (dt >= 0.5 * p[SHM_LND_R]) {
    snprintf(msg, len,
             "tyres flat at rest: static deflection %g m is half the radius R = %g m or "
             "more (raise kt)",
             dt, p[SHM_LND_R]);
    return 1;
  }
  return 0;
}
