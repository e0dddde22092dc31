/* dopri5.c: the Dormand-Prince 5(4) explicit Runge-Kutta method, on the
 * embedded Runge-Kutta core (rk.h, rk.c).
 *
 * Method: the 7-stage, FSAL pair of Dormand & Prince (1980), advancing with
 * the 5th-order solution (local extrapolation); the 7th stage is the
 * derivative at the new solution (its weights are those of the solution), so
 * an accepted step costs 6 evaluations. Error estimate: the difference of the
 * 5th- and the embedded 4th-order solutions, h sum_j e_j k_j, in the RMS
 * norm of the core's weights, err = sqrt(sum_i (h (e . k)_i / w_i)^2 / n).
 * Step-size control: the core's PI controller with Hairer's DOPRI5 constants
 * (safety 0.9, step ratio in [0.2, 10], beta = 0.04, exponent 1/5 - 0.75
 * beta). Dense output: Hairer's 4th-order continuous extension (one row d on
 * the stages beyond the cubic Hermite part, no extra evaluation; CONTD5).
 * Accuracy: local error O(h^5) per step; global error roughly proportional
 * to rtol for a smooth rhs (observed order 5, tests/test_ode.c).
 * Reference: E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary
 * Differential Equations I, 2nd ed., Springer 1993, II.4-II.6 (Table 5.2,
 * eq. (4.13), (6.12)-(6.13)) and the code DOPRI5 listed there. */
#include <math.h>

#include "ode/rk.h"

/* Nodes (Hairer et al. I, Table 5.2): stage s at t + c[s] h. */
static const double dp5_c[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};

/* Rows a[s] (0-based stages; the nonzero entries); a[6] = the 5th-order
 * weights b, its stage the FSAL derivative. */
static const shm_rk_row dp5_a[7] = {
    [1] = {1, {0}, {1.0 / 5}, 1},
    [2] = {2, {0, 1}, {3.0 / 40, 9.0 / 40}, 0},
    [3] = {3, {0, 1, 2}, {44.0 / 45, -56.0 / 15, 32.0 / 9}, 0},
    [4] = {4, {0, 1, 2, 3}, {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729}, 0},
    [5] = {5,
           {0, 1, 2, 3, 4},
           {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
           0},
    [6] = {5,
           {0, 2, 3, 4, 5},
           {35.0 / 384, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
           0},
};

/* Error weights: the 5th minus the 4th order weights. */
static const shm_rk_row dp5_e = {
    6,
    {0, 2, 3, 4, 5, 6},
    {71.0 / 57600, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40},
    0};

/* Dense output (Hairer's DOPRI5, CONTD5). */
static const shm_rk_row dp5_d[1] = {
    {6,
     {0, 2, 3, 4, 5, 6},
     {-12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0, -10690763975.0 / 1880347072.0,
      701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0},
     0},
};

/* RMS norm of the local error estimate h (e . k), weighted. */
static double dp5_error(const shm_rk *w, double h) {
  double s = 0;
  for (size_t i = 0; i < w->n; i++) {
    const double d = h * shm_rk_dot(&dp5_e, w->k, i);
    const double sk = shm_rk_weight(w, i);
    s += (d / sk) * (d / sk);
  }
  return sqrt(s / (double)(w->n ? w->n : 1));
}

#define SHM_DP5_BETA 0.04 /* PI-control (Lund) stabilisation */

static int dp5_trial(shm_rk *w, double h);
static int dp5_dense(shm_rk *w);
static void dp5_eval(const shm_rk *w, double s, double *x);

static const shm_rk_tableau dp5_tableau = {
    .order = 5,
    .stages = 7,
    .fsal = 6,
    .c = dp5_c,
    .a = dp5_a,
    .hermite_stage = 6,
    .error = dp5_error,
    .dense_stages = 0,
    .dense_rows = 1,
    .d = dp5_d,
    .safe = 0.9,
    .fac_min = 0.2,
    .fac_max = 10.0,
    .beta = SHM_DP5_BETA,
    .expo = 0.2 - SHM_DP5_BETA * 0.75,
    .kink_margin = 1e-3,
    .trial = dp5_trial,
    .dense = dp5_dense,
    .eval = dp5_eval,
};

/* The core's kernels with this tableau's constants (rk.h). */
static int dp5_trial(shm_rk *w, double h) { return shm_rk_trial(w, &dp5_tableau, h); }
static int dp5_dense(shm_rk *w) { return shm_rk_dense(w, &dp5_tableau); }
static void dp5_eval(const shm_rk *w, double s, double *x) {
  shm_rk_dense_eval(w, &dp5_tableau, s, x);
}

static void *dp5_create(const shm_system *sys, const shm_ode_options *opt) {
  return shm_rk_create(&dp5_tableau, sys, opt);
}

const shm_ode_method shm_ode_dopri5 = {
    .name = "dopri5",
    .description = "Dormand-Prince 5(4), FSAL, PI step control, 4th-order dense output "
                   "(Hairer's DOPRI5); small non-stiff systems (default)",
    .create = dp5_create,
    .destroy = shm_rk_destroy,
    .reset = shm_rk_reset,
    .step = shm_rk_step,
    .state = shm_rk_state,
    .interpolate = shm_rk_interpolate,
    .stats = shm_rk_stats,
};
