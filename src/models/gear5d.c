/* gear5d.c: nose gear with torsion and lateral bending, Thota, Krauskopf &
 * Lowenberg, Nonlinear Dynamics 57 (2009) 455-467, as written by the group's
 * public AUTO implementation (the `nlgshimmy` demo of the Dynamical Systems
 * Toolbox, file 5d.f); docs/model.md s. 7, docs/gear5d.md.
 *
 * State x = (psi, psi_dot, delta, delta_dot, lambda): torsion (yaw) angle of
 * the lower gear, lateral bending angle of the strut, lateral deflection of
 * the tyre's leading contact point. With the rake angle phi, th = psi cos phi,
 * e_eff = e cos phi + (R + e sin phi) tan phi and alpha = atan(lambda/sigma):
 *
 *   Iz psi''  = -c_psi psi - k_psi psi' - e_eff Fy + Mz - kappa cos(phi) psi'/V
 *               + Fz sin(phi) e_eff sin(th)
 *   Ix delta'' = -c_delta delta - k_delta delta' - Fy L cos(phi) cos(th) cos(delta)
 *               + Fz e_eff sin(th)
 *   lambda'   = V sin(th) + (e_eff - a) psi' cos(phi) cos(th) - (V/sigma) lambda cos(th)
 *               + L cos(delta) delta'
 *
 * Stiffnesses, dampings, kappa and cMa are positive magnitudes (restoring),
 * as the source writes them, so that its published values can be typed as
 * they stand; Somieski's model (somieski.c) writes the same moments with
 * negative c, k, kappa and cMa. Each such parameter's description says so,
 * and the roles (shm_role_binding.sign) tell the analyses. Tyre laws (per unit Fz): a Magic-Formula-like side force
 * Fy/Fz = s atan(B tan alpha) cos(C atan(B tan alpha)) = s u cos(C u) with
 * u = atan(B lambda/sigma) (smooth), and the sine-arch aligning moment
 * Mz/Fz = -cMa (alpha_g/pi) sin(pi alpha/alpha_g), zero beyond alpha_g (a
 * kink at |alpha| = alpha_g: the two switching surfaces, written linearly in
 * lambda as lambda = +-sigma tan(alpha_g)). The origin is the equilibrium
 * for every phi. */
#include "shimmy/gear5d.h"

#include <math.h>

#include "shimmy/df.h"
#include "shimmy/model_ext.h"

#define DEG (M_PI / 180.0)

static const shm_var_info g5_states[] = {
    {"psi", "rad", "torsion (yaw) angle of the lower gear"},
    {"psi_dot", "rad/s", "torsion rate"},
    {"delta", "rad", "lateral bending angle of the strut"},
    {"delta_dot", "rad/s", "lateral bending rate"},
    {"lambda", "m", "lateral deflection of the tyre's leading contact point"},
};

static const shm_var_info g5_outputs[] = {
    {"alpha", "rad", "slip angle, atan(lambda/sigma)"},
    {"Fy", "N", "tyre side force"},
    {"Mz", "N m", "tyre aligning moment (restoring: opposes alpha)"},
};

#define TKL "demo 5d.f"

/* name, symbol, unit, to_si, default, lo, hi, flags, description */
static const shm_param_info g5_params[] = {
    [SHM_G5_V] = {"V", "V", "m/s", 1, 30, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
                  "forward velocity (demo 5d.f continues it from 0.001 up; default "
                  "30 m/s: inside the torsional-shimmy range at Fz = 6e4)"},
    [SHM_G5_FZ] = {"Fz", "Fz", "N", 1, 6e4, 0, HUGE_VAL, 0,
                   "vertical force on the tyre (" TKL ": 6e4)"},
    [SHM_G5_E] = {"e", "e", "m", 1, 0.16, -HUGE_VAL, HUGE_VAL, 0,
                  "caster (mechanical trail) length (" TKL ": 0.16)"},
    [SHM_G5_A] = {"a", "a", "m", 1, 0.1, 0, HUGE_VAL, 0,
                  "half contact length of the tyre (" TKL ": 0.1)"},
    [SHM_G5_R] = {"R", "R", "m", 1, 0.362, 0, HUGE_VAL, 0,
                  "tyre radius, enters e_eff (" TKL ": 0.362)"},
    [SHM_G5_L] = {"L", "L", "m", 1, 2.5, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
                  "strut length, lever of the side force on the bending (" TKL ": 2.5)"},
    [SHM_G5_PHI] = {"phi", "φ", "rad", 1, 0.2571, -M_PI / 2, M_PI / 2,
                    SHM_PARAM_LO_OPEN | SHM_PARAM_HI_OPEN,
                    "rake angle of the strut (" TKL ": 0.2571 rad = 14.7 deg)"},
    [SHM_G5_IZ] = {"Iz", "Iz", "kg m^2", 1, 100, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
                   "moment of inertia of the lower gear in torsion (" TKL ": 100)"},
    [SHM_G5_IX] = {"Ix", "Ix", "kg m^2", 1, 600, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
                   "moment of inertia of the gear in lateral bending (" TKL ": 600)"},
    [SHM_G5_CPSI] = {"c_psi", "cψ", "N m/rad", 1, 3e5, 0, HUGE_VAL, 0,
                     "torsional stiffness, positive restores (somieski writes c = -c_psi) ("
                     TKL ": 3e5)"},
    [SHM_G5_KPSI] = {"k_psi", "kψ", "N m s/rad", 1, 110, 0, HUGE_VAL, 0,
                     "torsional damping, positive damps (somieski writes k = -k_psi) ("
                     TKL ": 110)"},
    [SHM_G5_CDELTA] = {"c_delta", "cδ", "N m/rad", 1, 3.24e6, 0, HUGE_VAL, 0,
                       "lateral-bending stiffness, positive restores (" TKL ": 3.24e6)"},
    [SHM_G5_KDELTA] = {"k_delta", "kδ", "N m s/rad", 1, 1, 0, HUGE_VAL, 0,
                       "lateral-bending damping, positive damps (" TKL ": 1, i.e. "
                       "nearly undamped)"},
    [SHM_G5_KAPPA] = {"kappa", "κ", "N m^2/rad", 1, 570, 0, HUGE_VAL, 0,
                      "tread-width moment constant, positive damps (somieski: kappa < 0); fixed, it does not "
                      "follow Fz (" TKL ": 570; Somieski's 0.15 a^2 cFa Fz with cFa = 7/rad "
                      "gives 630)"},
    [SHM_G5_SIGMA] = {"sigma", "σ", "m", 1, 0.3, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
                      "relaxation length of the tyre (" TKL ": 0.3)"},
    [SHM_G5_CMA] = {"cMa", "cMα", "m/rad", 1, 1, 0, HUGE_VAL, 0,
                    "aligning-moment slope per unit Fz, positive restores (somieski: cMa < 0) ("
                    TKL ": 1)"},
    [SHM_G5_ALPHA_G] = {"alpha_g", "αg", "deg", DEG, 10, 0, 90,
                        SHM_PARAM_LO_OPEN | SHM_PARAM_HI_OPEN,
                        "slip angle where the aligning moment vanishes (" TKL ": 10)"},
    [SHM_G5_FYS] = {"Fy_s", "s", "1", 1, 0.01, 0, HUGE_VAL, 0,
                    "side-force scale: Fy/Fz = s atan(B tan a) cos(C atan(B tan a)) (demo "
                    "5d.f and 7d.f: 0.01, which reproduces the group's published picture; "
                    "a physical tyre has s ~ 1 (peak 0.59 Fz, slope 7/rad): docs/gear5d.md)"},
    [SHM_G5_FYB] = {"Fy_B", "B", "1", 1, 7, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
                    "side-force stiffness factor, slope at 0 = s B per unit Fz (" TKL ": 7)"},
    [SHM_G5_FYC] = {"Fy_C", "C", "1", 1, 0.95, 0, HUGE_VAL, 0,
                    "side-force shape factor (" TKL ": 0.95)"},
};

static const char *const g5_switch_names[] = {"alpha=+alpha_g", "alpha=-alpha_g"};

double shm_gear5d_e_eff(const double *p) {
  const double e = p[SHM_G5_E], phi = p[SHM_G5_PHI];
  return e * cos(phi) + (p[SHM_G5_R] + e * sin(phi)) * tan(phi);
}

double shm_gear5d_side_force(const double *p, double alpha) {
  const double u = atan(p[SHM_G5_FYB] * tan(alpha));
  return p[SHM_G5_FYS] * u * cos(p[SHM_G5_FYC] * u);
}

double shm_gear5d_aligning_moment(const double *p, double alpha) {
  const double ag = p[SHM_G5_ALPHA_G];
  if (fabs(alpha) > ag)
    return 0.0;
  return -p[SHM_G5_CMA] * (ag / M_PI) * sin(M_PI * alpha / ag);
}

/* The tyre at lambda: alpha, Fy, Mz [N, N m] and their lambda-derivatives. */
typedef struct {
  double alpha, Fy, Mz, dFy, dMz;
} tyre;

static tyre tyre_at(const double *p, double lambda) {
  tyre t;
  const double sg = p[SHM_G5_SIGMA], Fz = p[SHM_G5_FZ], B = p[SHM_G5_FYB], C = p[SHM_G5_FYC];
  const double r = lambda / sg, ag = p[SHM_G5_ALPHA_G];
  t.alpha = atan(r);
  /* tan(alpha) = lambda/sigma exactly, so u = atan(B lambda/sigma). */
  const double u = atan(B * r), du = (B / sg) / (1.0 + B * B * r * r);
  t.Fy = Fz * p[SHM_G5_FYS] * u * cos(C * u);
  t.dFy = Fz * p[SHM_G5_FYS] * (cos(C * u) - C * u * sin(C * u)) * du;
  const double dalpha = 1.0 / (sg * (1.0 + r * r));
  if (fabs(t.alpha) <= ag) {
    t.Mz = -Fz * p[SHM_G5_CMA] * (ag / M_PI) * sin(M_PI * t.alpha / ag);
    t.dMz = -Fz * p[SHM_G5_CMA] * cos(M_PI * t.alpha / ag) * dalpha;
  } else {
    t.Mz = t.dMz = 0.0;
  }
  return t;
}

/* The right-hand side with given tyre force and moment [N, N m]. */
static void g5_eval(const double *x, double *dx, const double *p, double Fy, double Mz) {
  const double V = p[SHM_G5_V], Fz = p[SHM_G5_FZ], phi = p[SHM_G5_PHI];
  const double cp = cos(phi), sp = sin(phi), ee = shm_gear5d_e_eff(p), L = p[SHM_G5_L];
  const double psi = x[SHM_G5_PSI], psid = x[SHM_G5_PSI_DOT];
  const double del = x[SHM_G5_DELTA], deld = x[SHM_G5_DELTA_DOT], lam = x[SHM_G5_LAMBDA];
  const double th = psi * cp, sth = sin(th), cth = cos(th);
  const double Mpsi = -p[SHM_G5_CPSI] * psi - p[SHM_G5_KPSI] * psid - ee * Fy + Mz -
                      p[SHM_G5_KAPPA] * cp * psid / V + Fz * sp * ee * sth;
  const double Mdel = -p[SHM_G5_CDELTA] * del - p[SHM_G5_KDELTA] * deld -
                      Fy * L * cp * cth * cos(del) + Fz * ee * sth;
  dx[SHM_G5_PSI] = psid;
  dx[SHM_G5_PSI_DOT] = Mpsi / p[SHM_G5_IZ];
  dx[SHM_G5_DELTA] = deld;
  dx[SHM_G5_DELTA_DOT] = Mdel / p[SHM_G5_IX];
  dx[SHM_G5_LAMBDA] = V * sth + (ee - p[SHM_G5_A]) * psid * cp * cth -
                      (V / p[SHM_G5_SIGMA]) * lam * cth + L * cos(del) * deld;
}

static int g5_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                  void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const tyre ty = tyre_at(p, x[SHM_G5_LAMBDA]);
  g5_eval(x, dx, p, ty.Fy, ty.Mz);
  return 0;
}

/* Analytic Jacobian, row-major 5 x 5; on |alpha| = alpha_g the inner branch. */
static int g5_jacobian(double t, const double *x, double *J, const double *p, unsigned mode,
                       void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const double V = p[SHM_G5_V], Fz = p[SHM_G5_FZ], phi = p[SHM_G5_PHI];
  const double cp = cos(phi), sp = sin(phi), ee = shm_gear5d_e_eff(p), L = p[SHM_G5_L];
  const double Iz = p[SHM_G5_IZ], Ix = p[SHM_G5_IX], sg = p[SHM_G5_SIGMA];
  const double psi = x[SHM_G5_PSI], psid = x[SHM_G5_PSI_DOT];
  const double del = x[SHM_G5_DELTA], deld = x[SHM_G5_DELTA_DOT], lam = x[SHM_G5_LAMBDA];
  const double th = psi * cp, sth = sin(th), cth = cos(th), sd = sin(del), cd = cos(del);
  const tyre ty = tyre_at(p, lam);
  const size_t n = SHM_G5_NSTATES;
  for (size_t i = 0; i < n * n; i++)
    J[i] = 0.0;
#define JJ(i, j) J[(size_t)(i) * n + (size_t)(j)]
  JJ(SHM_G5_PSI, SHM_G5_PSI_DOT) = 1.0;
  JJ(SHM_G5_PSI_DOT, SHM_G5_PSI) = (-p[SHM_G5_CPSI] + Fz * sp * ee * cp * cth) / Iz;
  JJ(SHM_G5_PSI_DOT, SHM_G5_PSI_DOT) = (-p[SHM_G5_KPSI] - p[SHM_G5_KAPPA] * cp / V) / Iz;
  JJ(SHM_G5_PSI_DOT, SHM_G5_LAMBDA) = (-ee * ty.dFy + ty.dMz) / Iz;
  JJ(SHM_G5_DELTA, SHM_G5_DELTA_DOT) = 1.0;
  JJ(SHM_G5_DELTA_DOT, SHM_G5_PSI) = (ty.Fy * L * cp * cp * sth * cd + Fz * ee * cp * cth) / Ix;
  JJ(SHM_G5_DELTA_DOT, SHM_G5_DELTA) = (-p[SHM_G5_CDELTA] + ty.Fy * L * cp * cth * sd) / Ix;
  JJ(SHM_G5_DELTA_DOT, SHM_G5_DELTA_DOT) = -p[SHM_G5_KDELTA] / Ix;
  JJ(SHM_G5_DELTA_DOT, SHM_G5_LAMBDA) = -ty.dFy * L * cp * cth * cd / Ix;
  JJ(SHM_G5_LAMBDA, SHM_G5_PSI) =
      V * cp * cth - (ee - p[SHM_G5_A]) * psid * cp * cp * sth + (V / sg) * lam * cp * sth;
  JJ(SHM_G5_LAMBDA, SHM_G5_PSI_DOT) = (ee - p[SHM_G5_A]) * cp * cth;
  JJ(SHM_G5_LAMBDA, SHM_G5_DELTA) = -L * sd * deld;
  JJ(SHM_G5_LAMBDA, SHM_G5_DELTA_DOT) = L * cd;
  JJ(SHM_G5_LAMBDA, SHM_G5_LAMBDA) = -(V / sg) * cth;
#undef JJ
  return 0;
}

static void g5_output(double t, const double *x, const double *p, unsigned mode, double *y,
                      void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const tyre ty = tyre_at(p, x[SHM_G5_LAMBDA]);
  y[0] = ty.alpha;
  y[1] = ty.Fy;
  y[2] = ty.Mz;
}

static void g5_switching(double t, const double *x, const double *p, unsigned mode, double *g,
                         void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const double lg = p[SHM_G5_SIGMA] * tan(p[SHM_G5_ALPHA_G]);
  g[0] = x[SHM_G5_LAMBDA] - lg;
  g[1] = x[SHM_G5_LAMBDA] + lg;
}

/* Nonlinearities for the describing-function analyses (df.h), per unit Fz,
 * both of alpha: [0] Mz/Fz (sine arch, closed form with slope -cMa), [1]
 * Fy/Fz (smooth, numerical projection). */
static double g5_alpha(const double *x, const double *p, void *user) {
  (void)user;
  return atan(x[SHM_G5_LAMBDA] / p[SHM_G5_SIGMA]);
}

static double nl_mz_law(double u, const double *p, void *user) {
  (void)user;
  return shm_gear5d_aligning_moment(p, u);
}
static double nl_fy_law(double u, const double *p, void *user) {
  (void)user;
  return shm_gear5d_side_force(p, u);
}

static size_t nl_mz_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[SHM_G5_ALPHA_G];
  return 1;
}

static double nl_mz_df(double A, const double *p, void *user) {
  (void)user;
  return shm_df_sine_arch(A, -p[SHM_G5_CMA], p[SHM_G5_ALPHA_G]);
}

static const shm_nonlinearity g5_nonlin[] = {
    {"Mz", "alpha", "rad", "aligning moment per unit Fz, Mz/Fz [m] (sine arch)", g5_alpha,
     nl_mz_law, nl_mz_kinks, nl_mz_df, 1.5, 0.2},
    {"Fy", "alpha", "rad", "side force per unit Fz, Fy/Fz [-] (Magic-Formula-like, smooth)",
     g5_alpha, nl_fy_law, NULL, NULL, 1.5, 0.2},
};

/* The quasi-linear rhs: Mz = Fz gain[0] alpha, Fy = Fz gain[1] alpha. */
static int g5_rhs_quasi(double t, const double *x, double *dx, const double *p, const double *gain,
                        void *user) {
  (void)t;
  const double Fz = p[SHM_G5_FZ], alpha = g5_alpha(x, p, user);
  g5_eval(x, dx, p, Fz * gain[1] * alpha, Fz * gain[0] * alpha);
  return 0;
}

/* What the analyses need to know of this model's names (model.h, shm_role):
 * stiffnesses and dampings are positive magnitudes here (sign +1). */
static const shm_role_binding g5_roles[] = {
    {SHM_ROLE_SPEED, "V", 1},
    {SHM_ROLE_TORSION_DAMPING, "k_psi", 1},
    {SHM_ROLE_TORSION_STIFFNESS, "c_psi", 1},
    {SHM_ROLE_CASTER, "e", 1},
    {SHM_ROLE_RELAXATION_LENGTH, "sigma", 1},
    {SHM_ROLE_VERTICAL_LOAD, "Fz", 1},
    {SHM_ROLE_TREAD_DAMPING, "kappa", 1},
    {SHM_ROLE_TORSION_ANGLE, "psi", 1},
    {SHM_ROLE_TORSION_RATE, "psi_dot", 1},
    {SHM_ROLE_TYRE_DEFLECTION, "lambda", 1},
    {SHM_ROLE_SLIP_ANGLE, "alpha", 1},
    {SHM_ROLE_SIDE_FORCE, "Fy", 1},
};

/* The motions of the states, for the names of the modes. */
static const char *const g5_motion[SHM_G5_NSTATES] = {"torsion", "torsion", "lateral bending",
                                                      "lateral bending", "tyre lag"};

static const struct shm_model_ext g5_ext = {.state_motion = g5_motion};

const shm_model shm_model_gear5d = {
    .name = "gear5d",
    .description = "Thota, Krauskopf & Lowenberg 2009 nose gear: torsion and lateral "
                   "bending with rake angle, stretched-string tyre (5 states)",
    .n_states = SHM_G5_NSTATES,
    .states = g5_states,
    .n_params = SHM_G5_NPARAMS,
    .params = g5_params,
    .n_outputs = 3,
    .outputs = g5_outputs,
    .derive = NULL,
    .check = NULL,
    .rhs = g5_rhs,
    .jacobian = g5_jacobian,
    .output = g5_output,
    .n_switch = 2,
    .switch_names = g5_switch_names,
    .switching = g5_switching,
    .mode_at = NULL,
    .equilibrium = NULL,
    .n_nonlin = 2,
    .nonlin = g5_nonlin,
    .rhs_quasi = g5_rhs_quasi,
    .n_roles = sizeof g5_roles / sizeof g5_roles[0],
    .roles = g5_roles,
    .ext = &g5_ext,
};
