/* orbit.h: periodic orbits by single shooting, with Floquet multipliers.
 *
 * The flow. shm_flow integrates x' = f(x; p) of a model over [0, T] from x0
 * together with its variational equations
 *     Phi' = J(x) Phi,  Phi(0) = I          (the monodromy M = Phi(T))
 * and, optionally, the sensitivity to one parameter direction dp
 *     z' = J(x) z + (df/dp) dp,  z(0) = 0   (z(T) = d x(T) / d mu)
 * as one augmented system of size n + n^2 (+ n) on the ode.h integrators.
 * The model's switching surfaces are switching surfaces of the augmented
 * system, so no step straddles a kink of the right-hand side; there the
 * Jacobian changes branch and, because f is continuous, the saltation matrix
 * is the identity. Where a hybrid model's mode changes at a surface (its
 * right-hand side jumps, e.g. dry friction), the flow applies the saltation
 * matrix
 *     S = I + (f+ - f-) grad(g)^T / (grad(g) . f-)
 * to Phi and z (Aizerman & Gantmakher 1958; Leine & Nijmeijer, Dynamics and
 * Bifurcations of Non-Smooth Mechanical Systems, Springer 2004, s. 3.4), with
 * f- and f+ the right-hand sides in the old and the new mode at the switching
 * point and grad(g) by central differences. The parameter dependence of the
 * switching time (a term in dg/dp) is not included in z: exact when the
 * surfaces do not move with the parameter, as for the somieski kinks in V.
 *
 * Amplitudes. While integrating, the flow can locate the extrema of every
 * state and every model output over [0, T] as events: state i is extremal
 * where f_i(x) = 0, output y_k where its rate along the flow, by a central
 * difference of y_k in the direction f, is zero. The amplitude of a cycle in
 * a variable is HALF ITS PEAK-TO-PEAK over one period, (max - min) / 2; for
 * the somieski model psi_amp is that of the state psi and alpha_amp that of
 * the output alpha = atan(y1/sigma). (For the symmetric cycles of somieski
 * this equals max |.|.)
 *
 * Shooting. shm_orbit_shoot solves for (x0, T)
 *     x(T; x0) - x0 = 0,   phase(x0) = 0
 * by Newton's method on the (n+1) x (n+1) system
 *     [ M - I        f(x(T)) ] [dx0]   = -[ x(T) - x0 ]
 *     [ dphase/dx0   0       ] [dT ]      [ phase     ]
 * with the phase condition either orthogonality to the guess's velocity,
 * <x0 - xg, f(xg)> = 0 (default), or a Poincare section through an extremum
 * of one state, f_j(x0) = 0. Quadratic convergence from a guess close
 * enough; the converged orbit is integrated once more for its monodromy,
 * Floquet multipliers and extrema. Reference: R. Seydel, Practical
 * Bifurcation and Stability Analysis, 3rd ed., Springer 2010, s. 7.3.
 *
 * Floquet multipliers are the eigenvalues of M (LAPACK dgeev). One of them,
 * the trivial one, is 1 for an exact periodic orbit of an autonomous system
 * (the flow direction); the one closest to 1 is taken as trivial and its
 * distance |mu - 1| is reported as a check of the whole computation. The
 * orbit is stable when every other multiplier has modulus < 1. */
#ifndef SHIMMY_ORBIT_H
#define SHIMMY_ORBIT_H

#include <stddef.h>

#include "shimmy/model.h"
#include "shimmy/ode.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most states an orbit computation supports. */
#define SHM_ORBIT_MAX_STATES 32

/* ---- The flow with its variational equations ---------------------------- */

typedef struct shm_flow shm_flow;

/* A workspace for `model` (n_states <= SHM_ORBIT_MAX_STATES) integrated with
 * `method` (NULL: default) and `opt` (NULL: defaults; the same tolerances
 * apply to the variational components); the caller owns it
 * (shm_flow_destroy). "taylor" (for a model with Taylor coefficients)
 * integrates the states alone: a run that asks for M or xmu then fails. NULL with the reason in err: SHM_EINVAL for a model the
 * flow does not support (no rhs, 0 or too many states or outputs), SHM_ENOMEM. */
shm_flow *shm_flow_create(const shm_model *model, const shm_ode_method *method,
                          const shm_ode_options *opt, shm_error *err);
void shm_flow_destroy(shm_flow *flow); /* NULL-safe */

/* What shm_flow_run computes besides x(T). Pointers may be NULL (not
 * wanted). */
typedef struct {
  double *M;    /* [n*n] monodromy Phi(T), row-major */
  double *xmu;  /* [n] d x(T) / d mu along dp (needs dp) */
  const double *dp; /* [n_params] direction d p / d mu in SI, or NULL */
  double dp_h;  /* step of the central difference of f in mu (> 0) */
  double *xmin, *xmax; /* [n_states + n_outputs]: extrema over [0, T] */
} shm_flow_want;

/* Integrate from x0 (mode from shm_model_initial_mode) over [0, T] (T > 0)
 * at parameters p (SI), into xT[n] and what `want` asks for (NULL: x(T)
 * only). Integrator failures are returned with the reason in err. */
shm_status shm_flow_run(shm_flow *flow, const double *p, const double *x0, double T,
                        double *xT, const shm_flow_want *want, shm_error *err);

/* Counters of the last run (steps, rhs evaluations, switches). */
void shm_flow_stats(const shm_flow *flow, shm_ode_stats *stats);

/* ---- Floquet multipliers --------------------------------------------------- */

typedef struct {
  double re[SHM_ORBIT_MAX_STATES], im[SHM_ORBIT_MAX_STATES]; /* sorted by modulus, largest first */
  size_t n;
  size_t trivial;     /* index of the trivial multiplier (closest to 1) */
  double trivial_dev; /* |mu_trivial - 1| */
  double max_abs;     /* largest modulus among the non-trivial ones (0 if n = 1) */
  int stable;         /* 1 if every non-trivial multiplier has modulus < 1 */
} shm_floquet;

/* Multipliers of the n x n monodromy M (row-major). */
shm_status shm_floquet_compute(size_t n, const double *M, shm_floquet *fq, shm_error *err);

/* ---- Shooting -------------------------------------------------------------- */

typedef enum {
  SHM_PHASE_ORTHOGONAL = 0, /* <x0 - x_guess, f(x_guess)> = 0 */
  SHM_PHASE_SECTION         /* f_j(x0) = 0: start at an extremum of state j */
} shm_phase_kind;

typedef struct {
  const shm_ode_method *method; /* NULL: default (dopri5) */
  shm_ode_options ode;          /* defaults with rtol 1e-10, atol 1e-12 */
  double tol;      /* Newton: stop when |dx0_i| <= tol max(|x0|_inf, tol_floor) and
                      |dT| <= tol T; default 1e-9 */
  double tol_floor; /* default 1e-12 (state units): see tol */
  int max_iter;    /* Newton iterations, default 30 */
  shm_phase_kind phase; /* default SHM_PHASE_ORTHOGONAL */
  size_t phase_state;   /* j for SHM_PHASE_SECTION */
  double min_amplitude; /* reject a solution whose largest state half-range is below
                           this (it is the equilibrium); default 1e-9 */
} shm_orbit_options;

void shm_orbit_options_default(shm_orbit_options *opt);

/* A periodic orbit. */
typedef struct {
  size_t n, n_out;                 /* states, outputs */
  double x0[SHM_ORBIT_MAX_STATES]; /* initial point (on the phase condition) */
  double T;                        /* period [s] */
  double M[SHM_ORBIT_MAX_STATES * SHM_ORBIT_MAX_STATES]; /* monodromy */
  shm_floquet floquet;
  double xmin[2 * SHM_ORBIT_MAX_STATES], xmax[2 * SHM_ORBIT_MAX_STATES]; /* states, outputs */
  int iterations;  /* Newton iterations taken */
  double residual; /* |x(T) - x0|_inf at the solution */
} shm_orbit;

/* Half peak-to-peak of variable i (states first, then outputs). */
double shm_orbit_amplitude(const shm_orbit *orb, size_t i);

/* Solve for the periodic orbit of `model` at p (SI) near (x_guess, T_guess).
 * Returns SHM_OK; SHM_EINVAL for bad arguments (T_guess <= 0, too many
 * states or outputs); SHM_ENOCONV when Newton does not converge within
 * max_iter iterations (the message gives the iterations, the last residual
 * and step) or converges to the equilibrium; SHM_ESOLVER for a singular
 * Newton matrix; integrator failures as shm_flow_run. */
shm_status shm_orbit_shoot(const shm_model *model, const double *p, const double *x_guess,
                           double T_guess, const shm_orbit_options *opt, shm_orbit *orb,
                           shm_error *err);

/* Integrate the orbit (x0, T) once for its monodromy, multipliers and
 * extrema (no Newton). */
shm_status shm_orbit_evaluate(const shm_model *model, const double *p, const double *x0,
                              double T, const shm_orbit_options *opt, shm_orbit *orb,
                              shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
