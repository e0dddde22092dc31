/* somieski.c: Somieski's nose gear (1997) as a plugin model, the built-in
 * model `somieski` written again against the public header <shimmy/model.h>
 * alone: an example of every part a plugin may give, and a check that a
 * plugin computes what a built-in model does (tests/cli/test_plugin_cli.sh
 * compares the commands' outputs byte for byte).
 *
 * Build and use:
 *   cc -O2 -shared -fPIC $(pkg-config --cflags shimmy) somieski.c -o somieski.so
 *   shimmy eig --model ./somieski.so --sweep V=5:85:81
 *
 * State x = (psi, psi_dot, y1): the yaw angle of the lower gear, its rate,
 * and the lateral shift of the tyre's leading contact point (stretched
 * string, relaxation length sigma):
 *   Iz psi'' = c psi + (k + kappa/V) psi' + Fz [Mz(alpha) - e Fy(alpha)] + M5
 *   y1'      = V psi + (e - a) psi' - (V/sigma) y1,   alpha = atan(y1/sigma)
 * with the tyre laws per unit Fz
 *   Fy/Fz = cFa sat_delta(alpha)                      (linear, saturating at delta)
 *   Mz/Fz = cMa (alpha_g/pi) sin(pi alpha/alpha_g)    (|alpha| <= alpha_g, else 0)
 * kappa = -0.15 a^2 cFa Fz (Somieski's eq. 7) unless set, and the dry
 * friction moment M5 = -Md sign(psi_dot) of the torsional bearing. Signs are
 * the paper's: c < 0 restores, k < 0 damps.
 *
 * Reference: G. Somieski, Shimmy analysis of a simple aircraft nose landing
 * gear model using different mathematical methods, Aerospace Science and
 * Technology 1(8), 1997, 545-555.
 *
 * Non-smooth terms. f has kinks at |alpha| = delta and |alpha| = alpha_g:
 * four switching functions, written in y1 (atan is increasing, so
 * y1 - sigma tan(delta) has the signs and zeros of alpha - delta). Dry
 * friction makes the model hybrid, with the modes FREE (the reference mode:
 * M5 of the sign of psi_dot itself), SLIP_POS, SLIP_NEG (M5 = -Md, +Md) and
 * STICK (psi_dot = 0 held while |M_other| <= Md), and two more switching
 * functions; with Md = 0 the mode is always FREE and they are the constant 1.
 *
 * What the built-in model has and this plugin leaves out: the Taylor
 * coefficients (the `taylor` integrator; here simulations default to
 * dopri5), the closed-form describing functions of the tyre laws (the
 * describing-function analysis projects the laws numerically instead), and
 * the closed-form stability boundaries (model_ext.h). */
#include <math.h>
#include <shimmy/model.h>

#ifndef M_PI /* not in ISO C: -std=c17 hides it */
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)

enum { V, A, E, IZ, FZ, C, CFA, CMA, K, KAPPA, SIGMA, DELTA, ALPHA_G, MD, N_PARAMS };
enum { PSI, PSI_DOT, Y1, N_STATES };
enum { FREE, SLIP_POS, SLIP_NEG, STICK };
enum { SW_FRICTION = 4, SW_FRICTION_NEG = 5, N_SWITCH = 6 };

static const shm_var_info states[] = {
    {"psi", "rad", "yaw (torsion) angle of the lower gear"},
    {"psi_dot", "rad/s", "yaw rate"},
    {"y1", "m", "lateral shift of the tyre's leading contact point"},
};

static const shm_var_info outputs[] = {
    {"alpha", "rad", "slip angle, atan(y1/sigma)"},
    {"Fy", "N", "tyre side force"},
    {"Mz", "N m", "tyre aligning moment"},
};

/* name, symbol, unit, to_si, default, lo, hi, flags, description */
static const shm_param_info params[] = {
    [V] = {"V", "V", "m/s", 1, 50, 0, HUGE_VAL, SHM_PARAM_LO_OPEN, "forward velocity"},
    [A] = {"a", "a", "m", 1, 0.1, 0, HUGE_VAL, 0, "half contact length"},
    [E] = {"e", "e", "m", 1, 0.1, -HUGE_VAL, HUGE_VAL, 0, "caster length"},
    [IZ] = {"Iz", "Iz", "kg m^2", 1, 1, 0, HUGE_VAL, SHM_PARAM_LO_OPEN,
            "moment of inertia about the vertical axis"},
    [FZ] = {"Fz", "Fz", "N", 1, 9000, 0, HUGE_VAL, 0, "vertical force on the tyre"},
    [C] = {"c", "c", "N m/rad", 1, -1e5, -HUGE_VAL, HUGE_VAL, 0,
           "torsional spring rate (negative restores)"},
    [CFA] = {"cFa", "cFα", "1/rad", 1, 20, 0, HUGE_VAL, 0, "side-force derivative per unit Fz"},
    [CMA] = {"cMa", "cMα", "m/rad", 1, -2, -HUGE_VAL, HUGE_VAL, 0,
             "aligning-moment derivative per unit Fz"},
    [K] = {"k", "k", "N m s/rad", 1, -10, -HUGE_VAL, HUGE_VAL, 0,
           "torsional damping constant (negative damps)"},
    [KAPPA] = {"kappa", "κ", "N m^2/rad", 1, -270, -HUGE_VAL, HUGE_VAL, SHM_PARAM_DERIVED,
               "tread-width moment constant, -0.15 a^2 cFa Fz unless set"},
    [SIGMA] = {"sigma", "σ", "m", 1, 0.3, 0, HUGE_VAL, SHM_PARAM_LO_OPEN, "relaxation length"},
    [DELTA] = {"delta", "δ", "deg", DEG, 5, 0, 90, SHM_PARAM_LO_OPEN | SHM_PARAM_HI_OPEN,
               "limiting slip angle of the side force"},
    [ALPHA_G] = {"alpha_g", "αg", "deg", DEG, 10, 0, 90, SHM_PARAM_LO_OPEN | SHM_PARAM_HI_OPEN,
                 "limiting slip angle of the aligning moment"},
    [MD] = {"Md", "Md", "N m", 1, 0, 0, HUGE_VAL, 0,
            "dry (Coulomb) friction moment of the torsional bearing, -Md sign(psi_dot) (0: none)"},
};

static const char *const switch_names[] = {
    "alpha=+delta",   "alpha=-delta", "alpha=+alpha_g", "alpha=-alpha_g",
    "friction: psi_dot=0 (slip), M_other=+Md (stick)", "friction: M_other=-Md (stick)"};

static void derive(double *p, const unsigned char *given, void *user) {
  (void)user;
  if (!given[KAPPA])
    p[KAPPA] = -0.15 * p[A] * p[A] * p[CFA] * p[FZ];
}

/* The tyre laws per unit Fz. */
static double side_force(const double *p, double alpha) {
  const double d = p[DELTA];
  const double s = fabs(alpha) <= d ? alpha : copysign(d, alpha);
  return p[CFA] * s;
}

static double aligning_moment(const double *p, double alpha) {
  const double ag = p[ALPHA_G];
  if (fabs(alpha) > ag)
    return 0.0;
  return p[CMA] * (ag / M_PI) * sin(M_PI * alpha / ag);
}

/* The moments other than friction: c psi + (k + kappa/V) psi_dot + Mz - e Fy. */
static double moment_other(const double *p, const double *x) {
  const double alpha = atan(x[Y1] / p[SIGMA]);
  const double Fy = p[FZ] * side_force(p, alpha);
  const double Mz = p[FZ] * aligning_moment(p, alpha);
  return p[C] * x[PSI] + (p[K] + p[KAPPA] / p[V]) * x[PSI_DOT] + Mz - p[E] * Fy;
}

/* The friction moment M5 in `mode` (FREE: of the sign of psi_dot). */
static double friction_moment(const double *p, const double *x, unsigned mode) {
  const double Md = p[MD];
  if (Md == 0.0)
    return 0.0;
  switch (mode) {
  case SLIP_POS: return -Md;
  case SLIP_NEG: return Md;
  case STICK: return 0.0;
  default: return x[PSI_DOT] > 0.0 ? -Md : x[PSI_DOT] < 0.0 ? Md : 0.0;
  }
}

static int rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
               void *user) {
  (void)t;
  (void)user;
  if (mode == STICK) { /* psi_dot = 0 held */
    dx[PSI] = 0.0;
    dx[PSI_DOT] = 0.0;
    dx[Y1] = p[V] * x[PSI] - (p[V] / p[SIGMA]) * x[Y1];
    return 0;
  }
  double M = moment_other(p, x);
  if (p[MD] != 0.0)
    M += friction_moment(p, x, mode);
  dx[PSI] = x[PSI_DOT];
  dx[PSI_DOT] = M / p[IZ];
  dx[Y1] = p[V] * x[PSI] + (p[E] - p[A]) * x[PSI_DOT] - (p[V] / p[SIGMA]) * x[Y1];
  return 0;
}

/* Row-major J[i*3 + j] = df_i/dx_j; on a kink the inner (|alpha| <= limit)
 * branch. */
static int jacobian(double t, const double *x, double *J, const double *p, unsigned mode,
                    void *user) {
  (void)t;
  (void)user;
  if (mode == STICK) {
    for (int i = 0; i < 9; i++)
      J[i] = 0.0;
    J[6] = p[V];
    J[8] = -p[V] / p[SIGMA];
    return 0;
  }
  const double sigma = p[SIGMA], Fz = p[FZ], ag = p[ALPHA_G];
  const double r = x[Y1] / sigma, alpha = atan(r);
  const double dalpha = 1.0 / (sigma * (1.0 + r * r));
  const double dFy = fabs(alpha) <= p[DELTA] ? Fz * p[CFA] : 0.0;
  const double dMz = fabs(alpha) <= ag ? Fz * p[CMA] * cos(M_PI * alpha / ag) : 0.0;
  J[0] = 0.0;
  J[1] = 1.0;
  J[2] = 0.0;
  J[3] = p[C] / p[IZ];
  J[4] = (p[K] + p[KAPPA] / p[V]) / p[IZ];
  J[5] = (dMz - p[E] * dFy) * dalpha / p[IZ];
  J[6] = p[V];
  J[7] = p[E] - p[A];
  J[8] = -p[V] / sigma;
  return 0;
}

static void output(double t, const double *x, const double *p, unsigned mode, double *y,
                   void *user) {
  (void)t;
  (void)mode;
  (void)user;
  const double alpha = atan(x[Y1] / p[SIGMA]);
  y[0] = alpha;
  y[1] = p[FZ] * side_force(p, alpha);
  y[2] = p[FZ] * aligning_moment(p, alpha);
}

static void switching(double t, const double *x, const double *p, unsigned mode, double *g,
                      void *user) {
  (void)t;
  (void)user;
  const double ytd = p[SIGMA] * tan(p[DELTA]), ytg = p[SIGMA] * tan(p[ALPHA_G]);
  g[0] = x[Y1] - ytd;
  g[1] = x[Y1] + ytd;
  g[2] = x[Y1] - ytg;
  g[3] = x[Y1] + ytg;
  if (p[MD] == 0.0) {
    g[SW_FRICTION] = g[SW_FRICTION_NEG] = 1.0;
  } else if (mode == STICK) {
    const double Mo = moment_other(p, x);
    g[SW_FRICTION] = Mo - p[MD];
    g[SW_FRICTION_NEG] = Mo + p[MD];
  } else {
    g[SW_FRICTION] = x[PSI_DOT];
    g[SW_FRICTION_NEG] = 1.0;
  }
}

/* At rest (psi_dot = 0): stick if |M_other| <= Md, else slip towards M_other. */
static unsigned mode_at_rest(const double *p, double *x) {
  x[PSI_DOT] = 0.0;
  const double Mo = moment_other(p, x);
  if (fabs(Mo) <= p[MD])
    return STICK;
  return Mo > 0.0 ? SLIP_POS : SLIP_NEG;
}

/* The mode after surface `which` (or at the start, which = (size_t)-1). */
static unsigned mode_at(double t, double *x, const double *p, unsigned mode, size_t which,
                        void *user) {
  (void)t;
  (void)user;
  if (p[MD] == 0.0)
    return FREE;
  if (which == (size_t)-1)
    return x[PSI_DOT] > 0.0 ? SLIP_POS : x[PSI_DOT] < 0.0 ? SLIP_NEG : mode_at_rest(p, x);
  if (which != SW_FRICTION && which != SW_FRICTION_NEG)
    return mode; /* a tyre kink: the friction state is unchanged */
  if (mode == STICK) {
    x[PSI_DOT] = 0.0;
    return moment_other(p, x) >= 0.0 ? SLIP_POS : SLIP_NEG;
  }
  return mode_at_rest(p, x);
}

/* The nonlinearities of the describing-function analysis: Mz/Fz and Fy/Fz
 * of the slip angle, and the friction moment of the yaw rate (a relay). */
static double slip_angle(const double *x, const double *p, void *user) {
  (void)user;
  return atan(x[Y1] / p[SIGMA]);
}
static double yaw_rate(const double *x, const double *p, void *user) {
  (void)p;
  (void)user;
  return x[PSI_DOT];
}
static double mz_law(double u, const double *p, void *user) {
  (void)user;
  return aligning_moment(p, u);
}
static double fy_law(double u, const double *p, void *user) {
  (void)user;
  return side_force(p, u);
}
static double friction_law(double u, const double *p, void *user) {
  (void)user;
  return u > 0.0 ? -p[MD] : u < 0.0 ? p[MD] : 0.0;
}
static size_t mz_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[ALPHA_G];
  return 1;
}
static size_t fy_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[DELTA];
  return 1;
}
/* The relay's describing function, -4 Md/(pi A) (it has no finite slope to
 * project at A = 0). */
static double friction_df(double A_, const double *p, void *user) {
  (void)user;
  return p[MD] == 0.0 ? 0.0 : -4.0 * p[MD] / (M_PI * A_);
}

static const shm_nonlinearity nonlin[] = {
    {"Mz", "alpha", "rad", "aligning moment per unit Fz, Mz/Fz [m]", slip_angle, mz_law,
     mz_kinks, NULL, 1.5, 0.2},
    {"Fy", "alpha", "rad", "side force per unit Fz, Fy/Fz [-]", slip_angle, fy_law, fy_kinks,
     NULL, 1.5, 0.2},
    {"Mf", "psi_dot", "rad/s", "dry friction moment -Md sign(psi_dot) [N m]", yaw_rate,
     friction_law, NULL, friction_df, 500.0, 100.0},
};

/* f with Mz = Fz gain[0] alpha, Fy = Fz gain[1] alpha, M5 = gain[2] psi_dot. */
static int rhs_quasi(double t, const double *x, double *dx, const double *p, const double *gain,
                     void *user) {
  (void)t;
  (void)user;
  const double alpha = atan(x[Y1] / p[SIGMA]);
  const double M = p[C] * x[PSI] + (p[K] + p[KAPPA] / p[V]) * x[PSI_DOT] +
                   p[FZ] * (gain[0] - p[E] * gain[1]) * alpha + gain[2] * x[PSI_DOT];
  dx[PSI] = x[PSI_DOT];
  dx[PSI_DOT] = M / p[IZ];
  dx[Y1] = p[V] * x[PSI] + (p[E] - p[A]) * x[PSI_DOT] - (p[V] / p[SIGMA]) * x[Y1];
  return 0;
}

/* What the analyses need to know of the names (model.h, shm_role): c, k and
 * kappa are negative for a restoring stiffness and a damping (sign -1). */
static const shm_role_binding roles[] = {
    {SHM_ROLE_SPEED, "V", 1},
    {SHM_ROLE_TORSION_DAMPING, "k", -1},
    {SHM_ROLE_TORSION_STIFFNESS, "c", -1},
    {SHM_ROLE_CASTER, "e", 1},
    {SHM_ROLE_RELAXATION_LENGTH, "sigma", 1},
    {SHM_ROLE_VERTICAL_LOAD, "Fz", 1},
    {SHM_ROLE_TREAD_DAMPING, "kappa", -1},
    {SHM_ROLE_FRICTION_MOMENT, "Md", 1},
    {SHM_ROLE_TORSION_ANGLE, "psi", 1},
    {SHM_ROLE_TORSION_RATE, "psi_dot", 1},
    {SHM_ROLE_TYRE_DEFLECTION, "y1", 1},
    {SHM_ROLE_SLIP_ANGLE, "alpha", 1},
    {SHM_ROLE_SIDE_FORCE, "Fy", 1},
};

static const shm_model model = {
    .name = "somieski-plugin",
    .description = "Somieski 1997 nose gear as a plugin (examples/plugin/somieski.c)",
    .n_states = N_STATES,
    .states = states,
    .n_params = N_PARAMS,
    .params = params,
    .n_outputs = 3,
    .outputs = outputs,
    .derive = derive,
    .rhs = rhs,
    .jacobian = jacobian,
    .output = output,
    .n_switch = N_SWITCH,
    .switch_names = switch_names,
    .switching = switching,
    .mode_at = mode_at,
    .n_nonlin = 3,
    .nonlin = nonlin,
    .rhs_quasi = rhs_quasi,
    .n_roles = sizeof roles / sizeof roles[0],
    .roles = roles,
};

SHM_PLUGIN_EXPORT const int shm_plugin_abi = SHM_MODEL_ABI;
SHM_PLUGIN_EXPORT const shm_model *shm_plugin_model(void) { return &model; }
