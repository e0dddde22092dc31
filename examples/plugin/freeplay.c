/* freeplay.c: Somieski's nose gear with torsional freeplay, a plugin model.
 *
 * Build and use:
 *   cc -O2 -shared -fPIC $(pkg-config --cflags shimmy) freeplay.c -o freeplay.so
 *   shimmy limit-cycle --model ./freeplay.so --set beta=0.5 --set V=15
 *
 * The gear of examples/plugin/somieski.c (Somieski 1997; without dry
 * friction) whose torsional spring has a backlash of +-beta: the strut's
 * torsional moment is a dead-zone spring,
 *   M_c(psi) = c (psi - beta sign psi)   for |psi| > beta,
 *   M_c(psi) = 0                          for |psi| <= beta,
 * written as c (psi - clamp(psi, -beta, beta)). With x = (psi, psi_dot, y1):
 *   Iz psi'' = M_c(psi) + (k + kappa/V) psi' + Fz [Mz(alpha) - e Fy(alpha)]
 *   y1'      = V psi + (e - a) psi' - (V/sigma) y1,   alpha = atan(y1/sigma)
 * and the tyre laws of Somieski (Fy/Fz = cFa sat_delta(alpha), Mz/Fz a sine
 * arch to alpha_g). Signs are the paper's: c < 0 restores, k < 0 damps.
 * beta = 0 is the gear without freeplay, computed by the same operations as
 * the built-in `somieski` (with Md = 0), so every output is the same.
 *
 * Parameters: those of `somieski` without Md, and beta [deg], the half
 * width of the freeplay (0 <= beta < 90).
 *
 * Non-smooth terms: M_c has kinks at psi = +-beta, two switching functions
 * psi -+ beta (constants 1 when beta = 0: no kink), besides the tyre laws'
 * four kinks at |alpha| = delta, alpha_g. The Jacobian on a kink is the
 * inner branch: at the equilibrium psi = 0, inside the freeplay, the spring
 * has no stiffness, so the linear analyses (eig, critical, boundary) see the
 * gear without its spring when beta > 0.
 *
 * Describing function (harmonic balance, `shimmy df`): the dead-zone spring
 * is a nonlinearity of psi, with the closed form (Gelb & Vander Velde,
 * Multiple-Input Describing Functions and Nonlinear System Design, 1968,
 * ch. 2: the dead zone is the identity minus a saturation)
 *   N(A) = 0                                              (A <= beta),
 *   N(A) = c [1 - (2/pi)(asin r + r sqrt(1 - r^2))],  r = beta/A  (A > beta).
 * N rises from 0 to c with the amplitude: a cycle sits where N(A) equals the
 * stiffness at which the gear is critical at its speed. The gear being
 * unstable at lower speeds the softer its spring (the critical speed at
 * k = -10 is 20.5 m/s at c = -1e5 N m/rad, 1.5 m/s at c = 0), freeplay gives
 * limit cycles below the linear critical speed, of an amplitude proportional
 * to beta while the tyre stays in its linear range; this is the classic
 * behaviour of freeplay in flutter (e.g. Conner, Tang, Dowell & Virgin,
 * Nonlinear behavior of a typical airfoil section with control surface
 * freeplay, J. Fluids Struct. 11, 1997, 89-109). docs/freeplay.md gives the
 * numbers. */
#include <math.h>
#include <shimmy/model.h>

#ifndef M_PI /* not in ISO C: -std=c17 hides it */
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)

enum { V, A, E, IZ, FZ, C, CFA, CMA, K, KAPPA, SIGMA, DELTA, ALPHA_G, BETA, N_PARAMS };
enum { PSI, PSI_DOT, Y1, N_STATES };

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
           "torsional spring rate outside the freeplay (negative restores)"},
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
    [BETA] = {"beta", "β", "deg", DEG, 0, 0, 90, SHM_PARAM_HI_OPEN,
              "half width of the torsional freeplay: no spring moment for |psi| <= beta"},
};

static const char *const switch_names[] = {"alpha=+delta",   "alpha=-delta", "alpha=+alpha_g",
                                           "alpha=-alpha_g", "psi=+beta",    "psi=-beta"};

static void derive(double *p, const unsigned char *given, void *user) {
  (void)user;
  if (!given[KAPPA])
    p[KAPPA] = -0.15 * p[A] * p[A] * p[CFA] * p[FZ];
}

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

/* The dead-zone spring moment M_c(psi) = c (psi - clamp(psi, -beta, beta)). */
static double spring(const double *p, double psi) {
  return p[C] * (psi - fmax(-p[BETA], fmin(psi, p[BETA])));
}

static int rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
               void *user) {
  (void)t;
  (void)mode;
  (void)user;
  const double alpha = atan(x[Y1] / p[SIGMA]);
  const double Fy = p[FZ] * side_force(p, alpha);
  const double Mz = p[FZ] * aligning_moment(p, alpha);
  const double M = spring(p, x[PSI]) + (p[K] + p[KAPPA] / p[V]) * x[PSI_DOT] + Mz - p[E] * Fy;
  dx[PSI] = x[PSI_DOT];
  dx[PSI_DOT] = M / p[IZ];
  dx[Y1] = p[V] * x[PSI] + (p[E] - p[A]) * x[PSI_DOT] - (p[V] / p[SIGMA]) * x[Y1];
  return 0;
}

/* On a kink the inner branch (inside the freeplay: no stiffness). */
static int jacobian(double t, const double *x, double *J, const double *p, unsigned mode,
                    void *user) {
  (void)t;
  (void)mode;
  (void)user;
  const double sigma = p[SIGMA], Fz = p[FZ], ag = p[ALPHA_G];
  const double r = x[Y1] / sigma, alpha = atan(r);
  const double dalpha = 1.0 / (sigma * (1.0 + r * r));
  const double dFy = fabs(alpha) <= p[DELTA] ? Fz * p[CFA] : 0.0;
  const double dMz = fabs(alpha) <= ag ? Fz * p[CMA] * cos(M_PI * alpha / ag) : 0.0;
  const double dMc = p[BETA] == 0.0 || fabs(x[PSI]) > p[BETA] ? p[C] : 0.0;
  J[0] = 0.0;
  J[1] = 1.0;
  J[2] = 0.0;
  J[3] = dMc / p[IZ];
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
  (void)mode;
  (void)user;
  const double ytd = p[SIGMA] * tan(p[DELTA]), ytg = p[SIGMA] * tan(p[ALPHA_G]);
  g[0] = x[Y1] - ytd;
  g[1] = x[Y1] + ytd;
  g[2] = x[Y1] - ytg;
  g[3] = x[Y1] + ytg;
  g[4] = p[BETA] == 0.0 ? 1.0 : x[PSI] - p[BETA];
  g[5] = p[BETA] == 0.0 ? 1.0 : x[PSI] + p[BETA];
}

/* The nonlinearities: the spring of psi first (the harmonic balance's
 * amplitude A is then that of psi), Mz/Fz and Fy/Fz of the slip angle. */
static double slip_angle(const double *x, const double *p, void *user) {
  (void)user;
  return atan(x[Y1] / p[SIGMA]);
}
static double torsion(const double *x, const double *p, void *user) {
  (void)p;
  (void)user;
  return x[PSI];
}
static double mz_law(double u, const double *p, void *user) {
  (void)user;
  return aligning_moment(p, u);
}
static double fy_law(double u, const double *p, void *user) {
  (void)user;
  return side_force(p, u);
}
static double spring_law(double u, const double *p, void *user) {
  (void)user;
  return spring(p, u);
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
static size_t spring_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[BETA];
  return p[BETA] > 0.0;
}
/* The dead zone's describing function (header comment). */
static double spring_df(double amp, const double *p, void *user) {
  (void)user;
  const double beta = p[BETA];
  if (beta == 0.0)
    return p[C];
  if (amp <= beta)
    return 0.0;
  const double r = beta / amp;
  return p[C] * (1.0 - (2.0 / M_PI) * (asin(r) + r * sqrt(1.0 - r * r)));
}

static const shm_nonlinearity nonlin[] = {
    {"Mc", "psi", "rad", "dead-zone torsional spring moment [N m]", torsion, spring_law,
     spring_kinks, spring_df, 1.0, 0.2},
    {"Mz", "alpha", "rad", "aligning moment per unit Fz, Mz/Fz [m]", slip_angle, mz_law,
     mz_kinks, NULL, 1.5, 0.2},
    {"Fy", "alpha", "rad", "side force per unit Fz, Fy/Fz [-]", slip_angle, fy_law, fy_kinks,
     NULL, 1.5, 0.2},
};

/* f with M_c = gain[0] psi, Mz = Fz gain[1] alpha, Fy = Fz gain[2] alpha. */
static int rhs_quasi(double t, const double *x, double *dx, const double *p, const double *gain,
                     void *user) {
  (void)t;
  (void)user;
  const double alpha = atan(x[Y1] / p[SIGMA]);
  const double M = gain[0] * x[PSI] + (p[K] + p[KAPPA] / p[V]) * x[PSI_DOT] +
                   p[FZ] * (gain[1] - p[E] * gain[2]) * alpha;
  dx[PSI] = x[PSI_DOT];
  dx[PSI_DOT] = M / p[IZ];
  dx[Y1] = p[V] * x[PSI] + (p[E] - p[A]) * x[PSI_DOT] - (p[V] / p[SIGMA]) * x[Y1];
  return 0;
}

static const shm_role_binding roles[] = {
    {SHM_ROLE_SPEED, "V", 1},
    {SHM_ROLE_TORSION_DAMPING, "k", -1},
    {SHM_ROLE_TORSION_STIFFNESS, "c", -1},
    {SHM_ROLE_CASTER, "e", 1},
    {SHM_ROLE_RELAXATION_LENGTH, "sigma", 1},
    {SHM_ROLE_VERTICAL_LOAD, "Fz", 1},
    {SHM_ROLE_TREAD_DAMPING, "kappa", -1},
    {SHM_ROLE_TORSION_ANGLE, "psi", 1},
    {SHM_ROLE_TORSION_RATE, "psi_dot", 1},
    {SHM_ROLE_TYRE_DEFLECTION, "y1", 1},
    {SHM_ROLE_SLIP_ANGLE, "alpha", 1},
    {SHM_ROLE_SIDE_FORCE, "Fy", 1},
};

static const shm_model model = {
    .name = "somieski-freeplay",
    .description = "Somieski 1997 nose gear with torsional freeplay +-beta "
                   "(examples/plugin/freeplay.c)",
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
    .n_switch = 6,
    .switch_names = switch_names,
    .switching = switching,
    .n_nonlin = 3,
    .nonlin = nonlin,
    .rhs_quasi = rhs_quasi,
    .n_roles = sizeof roles / sizeof roles[0],
    .roles = roles,
};

SHM_PLUGIN_EXPORT const int shm_plugin_abi = SHM_MODEL_ABI;
SHM_PLUGIN_EXPORT const shm_model *shm_plugin_model(void) { return &model; }
