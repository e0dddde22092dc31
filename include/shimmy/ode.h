/* ode.h: integrators behind one interface, with dense output and events.
 *
 * Layers (after GSL odeiv2): a method takes single steps with an error
 * estimate and keeps a dense-output interpolant of its last step; the driver
 * here (src/ode/driver.c) owns step acceptance around events, output
 * sampling from the interpolant and restarts at switching surfaces.
 *
 * Two kinds of events, both located on the interpolant to `event_tol`:
 *  - switching surfaces of the system (kinks or jumps of the right-hand
 *    side): no step is allowed to straddle one. The step that crosses is
 *    retaken so that it ends at the surface, the system's on_switch hook may
 *    change its mode, and the method restarts on the far side;
 *  - user events g_i(t, x) = 0 with a direction, reported to the caller
 *    (periods, Poincare sections) without disturbing the integration.
 *
 * Methods (shm_ode_method_find):
 *   "dopri5"      inline Dormand-Prince 5(4), FSAL, 4th-order dense output
 *                 (Hairer, Norsett & Wanner, Solving ODEs I, II.5-6); the
 *                 default: small non-stiff systems.
 *   "dop853"      inline Dormand-Prince 8(5,3), FSAL, 7th-order dense output
 *                 made lazily on the first interpolation in a step (Hairer,
 *                 Norsett & Wanner, II.5 and their code DOP853): tight
 *                 tolerances.
 *   "taylor"      Taylor series of high order from the system's taylor
 *                 callback (automatic differentiation, taylor.h), step from
 *                 the last two coefficients (Jorba & Zou 2005), the series
 *                 itself as dense output; a step that crosses a switching
 *                 surface ends on it without a retake, the crossings found
 *                 on the switching functions' own series when the system
 *                 gives them (taylor_switching). Smooth or kinked systems
 *                 of a few states.
 *   "cvode"       SUNDIALS CVODE, BDF with Newton and a dense direct solver
 *                 (stiff problems); "cvode-adams": Adams-Moulton, fixed point.
 */
#ifndef SHIMMY_ODE_H
#define SHIMMY_ODE_H

#include <stddef.h>

#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A first-order system x' = f(t, x). Callbacks return 0 / >0 / <0 (see model.h). */
typedef struct {
  size_t n;
  int (*rhs)(double t, const double *x, double *dx, void *user);
  /* Optional analytic Jacobian (row-major n x n), used by implicit methods. */
  int (*jacobian)(double t, const double *x, double *jac, void *user);
  /* Switching surfaces: n_switch functions, zero on the surface. */
  size_t n_switch;
  void (*switching)(double t, const double *x, double *g, void *user);
  /* Called at a located switching surface `which` with the state there; may
   * change the system's mode (kept in *user) and project x. Return nonzero if
   * the mode changed (the switching functions are then re-evaluated). NULL:
   * nothing to do but restart. */
  int (*on_switch)(double t, double *x, size_t which, void *user);
  void *user;
  /* Optional: the Taylor coefficients of the solution through (t, x) to
   * `order`, c[k n + i] = x_i^(k)(t) / k! (c[0..n-1] = x), with each side of
   * a switching surface continued analytically past it (taylor.h). Return
   * as rhs. Required by the "taylor" method, unused by the others. */
  /* gc: NULL, or (if taylor_switching is set) the series along the
   * solution of the switching functions, or of functions with the same
   * signs and zeros, gc[k (order + 1) + j]. */
  int (*taylor)(double t, const double *x, size_t order, double *c, double *gc, void *user);
  /* 1 if taylor fills gc: the taylor method then finds the crossings of a
   * step on these polynomials (none missed between samples); else it checks
   * samples of the state. */
  int taylor_switching;
} shm_system;

/* User events: n functions g[n] at (t, x); direction[i] = +1 rising only,
 * -1 falling only, 0 both. */
typedef void (*shm_event_fn)(double t, const double *x, double *g, void *user);

typedef struct {
  double t;      /* time of the event (the first point past the root, to event_tol) */
  size_t which;  /* index of the event function */
  int direction; /* +1 rising, -1 falling */
} shm_ode_event;

/* Integrator settings, with documented defaults (shm_ode_options_default). */
typedef struct {
  double rtol;       /* relative tolerance, default 1e-8 */
  double atol;       /* absolute tolerance, default 1e-10 */
  double h_init;     /* first step [s]; 0: chosen by the method. Default 0 */
  double h_max;      /* largest step [s]; 0: unbounded. Default 0 */
  long max_steps;    /* accepted steps per call of shm_ode_advance; default 1000000 */
  double event_tol;  /* time tolerance of event location [s], default 1e-12
                        (relative to max(1, |t|)) */
  int order;         /* taylor: order of the series, 0 (default): from the
                        tolerances (src/ode/taylor.c) */
} shm_ode_options;

void shm_ode_options_default(shm_ode_options *opt);

/* Counters since shm_ode_init. */
typedef struct {
  long steps;          /* accepted steps */
  long rejected;       /* rejected steps (error test or failed rhs), including
                          the retakes below */
  long rhs_evals;      /* right-hand side evaluations */
  long switches;       /* switching surfaces crossed */
  long events;         /* user events reported */
  long retakes;        /* steps that crossed a switching surface, discarded and
                          retaken to end on it (added with the driver) */
} shm_ode_stats;

typedef struct shm_ode_method shm_ode_method;

size_t shm_ode_method_count(void);
const shm_ode_method *shm_ode_method_at(size_t i);
const shm_ode_method *shm_ode_method_find(const char *name); /* NULL if unknown */
/* The default method ("dopri5"); also what a NULL method means in create. */
const shm_ode_method *shm_ode_method_default(void);
const char *shm_ode_method_name(const shm_ode_method *m);
const char *shm_ode_method_description(const shm_ode_method *m);
/* 1 if the method needs the system's Taylor coefficients (shm_system.taylor):
 * "taylor". */
int shm_ode_method_needs_series(const shm_ode_method *m);

typedef struct shm_ode shm_ode;

/* Create an integrator for `sys` (copied; sys->user must outlive the
 * integrator) with `method` (NULL: shm_ode_method_default()) and `opt`
 * (copied; NULL: the defaults); the caller owns it (shm_ode_destroy). NULL
 * with the reason in err: SHM_EINVAL if sys has no rhs, has switching
 * surfaces without a switching function, or lacks the Taylor coefficients
 * the method needs; SHM_ENOMEM. */
shm_ode *shm_ode_create(const shm_ode_method *method, const shm_system *sys,
                        const shm_ode_options *opt, shm_error *err);
void shm_ode_destroy(shm_ode *ode); /* NULL-safe */

/* User events (may be called before shm_ode_init; n = 0 removes them).
 * `direction` is copied. Returns SHM_OK; SHM_EINVAL (n > 0 without g),
 * SHM_ENOMEM, with the reason in err. */
shm_status shm_ode_set_events(shm_ode *ode, size_t n, shm_event_fn g, const int *direction,
                              void *user, shm_error *err);

/* Start at (t0, x0). Integration runs forward in time. `t_stop` is a hard
 * limit the method never steps past (e.g. the end of the run, or where a
 * time-dependent model stops being defined); HUGE_VAL for none. Returns
 * SHM_OK; SHM_EINVAL (t0 not finite, t_stop before t0), SHM_ENONFINITE (a
 * non-finite x0) or the method's own failure, with the reason in err. */
shm_status shm_ode_init(shm_ode *ode, double t0, const double *x0, double t_stop,
                        shm_error *err);

/* Advance to t_out (>= the current time, <= t_stop) and write x(t_out) from
 * dense output: SHM_OK. Steps are never shortened for t_out (they may end
 * past it, never past t_stop); t_out outside [current time, t_stop] or a
 * call before shm_ode_init: SHM_EINVAL. If a user event comes first, stop there instead and
 * return SHM_EEVENT with *ev and x(ev->t) (ev may be NULL only if no events
 * are set); the next call continues past it. On failure returns SHM_EMAXSTEPS,
 * SHM_ESTEPSIZE, SHM_ENONFINITE, SHM_ERHS or SHM_ESOLVER with the reason and
 * time in err (SHM_ESOLVER: with CVODE's flag name); SHM_EEVENT leaves err
 * untouched. After SHM_EMAXSTEPS the next call continues; after the others
 * the integrator needs shm_ode_init again. */
shm_status shm_ode_advance(shm_ode *ode, double t_out, double *x, shm_ode_event *ev,
                           shm_error *err);

/* Current time (where the caller is: the last t_out or event time). */
double shm_ode_time(const shm_ode *ode);
void shm_ode_get_stats(const shm_ode *ode, shm_ode_stats *stats);

#ifdef __cplusplus
}
#endif
#endif
