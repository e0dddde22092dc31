/* study_critical.h: the critical values an engineer asks for (the study
 * behind `shimmy critical`).
 *
 * Two questions, on the equilibrium's eigenvalues (the linearised gear):
 *
 *  SHM_CRITICAL_CROSSINGS: every value of one parameter in a range where an
 *    eigenvalue crosses the imaginary axis, i.e. where stability changes:
 *    the critical speeds (param = the speed); with a sweep of a second
 *    parameter, the same at each of its values, e.g. the critical damping
 *    k_crit(V) (param = the torsional damping, sweep = the speed). Method:
 *    shm_crossings_find (shimmy/boundary.h): a scan of n_scan points, sign
 *    changes of det J and of the bialternate-product determinant, bordered
 *    Newton. Two crossings within one scan interval can be missed.
 *
 *  SHM_CRITICAL_REQUIRE_STABLE: the values of one parameter q (param, e.g.
 *    the damping) for which the gear is stable at EVERY value of another, p
 *    (require_param, e.g. every speed up to V_max): the damping needed, as
 *    disjoint intervals of q with, at each end, whether a boundary limits it
 *    there and at which p. Method: shm_require_stable (the boundary curves
 *    in the (p, q) box, grid_nodes per axis; the extrema of q along them).
 *
 *   shm_critical_options o = shm_critical_options_default();
 *   o.param = (size_t)shm_model_role(m, SHM_ROLE_SPEED);
 *   o.lo = 0.1; o.hi = 180;                 // SI
 *   shm_critical_result *r = NULL;
 *   if (shm_critical_run(ps, &o, &r, &err) == SHM_OK)
 *     for (size_t j = 0; j < r->n_crossings; j++)
 *       ... r->crossing[j].value, .omega, shm_crossing_change(&r->crossing[j]) ...
 *   shm_critical_free(r);
 *
 * Options (defaults from shm_critical_options_default):
 *   question      SHM_CRITICAL_CROSSINGS (default) or SHM_CRITICAL_REQUIRE_STABLE.
 *   param         the parameter searched (crossings) or solved for (require-
 *                 stable), an index into the model's parameters; default
 *                 SHM_CRITICAL_BY_ROLE: the model's forward speed
 *                 (SHM_ROLE_SPEED) for crossings, its torsional damping
 *                 (SHM_ROLE_TORSION_DAMPING) for require-stable.
 *   lo, hi        its range, SI, lo < hi inside the valid range; both NAN
 *                 (default): shm_critical_default_range, widened tenfold up
 *                 to three times (v +- 1e4 max(|v|, 1)) while the question
 *                 finds nothing (no interval; no crossing at any value); the
 *                 result's lo, hi say the range searched.
 *   sweep         crossings only: the values of a second parameter at each
 *                 of which the crossings are found (shimmy/sweep.h; read
 *                 during the run only, the result keeps a copy); n = 0
 *                 (default): none. Not param.
 *   n_scan        crossings: scan points, 2 ... 10000000, default 401.
 *   require_param require-stable: p, the parameter over whose whole range
 *                 the gear must be stable; default SHM_CRITICAL_BY_ROLE: the
 *                 forward speed. Not param.
 *   require_lo, require_hi  its range, SI; both NAN (default):
 *                 shm_critical_default_range.
 *   grid_nodes    require-stable: boundary scan nodes per axis, 3 ... 2000,
 *                 default 41.
 *   control       threads (the sweep's values in parallel; the numbers do not
 *                 depend on the count) and progress (shimmy/study.h), counted
 *                 in sweep values (crossings) or one step (require-stable).
 *
 * Result (owned by the result; shm_critical_free frees it):
 *   question, param, lo, hi, n_scan, require_param, require_lo, require_hi,
 *   grid_nodes: the options as used (defaults resolved; SI).
 *   Crossings:
 *     has_sweep, sweep   whether a sweep was given, and its copy.
 *     n_values           sweep.n, or 1 without a sweep.
 *     first[n_values+1]  the crossings at sweep value i are
 *                        crossing[first[i]] ... crossing[first[i+1] - 1],
 *                        sorted by value.
 *     n_crossings, crossing  (shimmy/boundary.h's shm_crossing: value SI,
 *                        omega rad/s (0 for a real crossing), kind, the
 *                        numbers of unstable eigenvalues just below and above).
 *     status[i], message[i]  SHM_OK (message NULL), or why the crossings at
 *                        sweep value i could not be found (then none are
 *                        listed for it); n_failed counts them. The run still
 *                        returns SHM_OK; the command line refuses it.
 *   Require-stable:
 *     friction_applies, friction_q, friction_omega, friction_note: with dry
 *                        friction (the model's friction moment > 0, param
 *                        its torsional damping) the linear answer ignores
 *                        the friction, which keeps small disturbances at
 *                        rest; the friction-aware damping needed is the one
 *                        at which the fold of the friction-induced cycles
 *                        (the lowest speed with a cycle) reaches
 *                        require_hi. Found as the damping at which a cycle
 *                        first appears from the large disturbance of
 *                        shimmy/study_cycles.h at require_hi (bisection from
 *                        the linear answer towards less damping, to 1e-4 of
 *                        it); it assumes, as the batch's fold speed, that
 *                        the speeds with a cycle form one interval from the
 *                        fold up.
 *     n_intervals, interval  the intervals of q, increasing (shm_stable_interval:
 *                        at each end q SI, critical 1 if a boundary touches
 *                        there (then p SI, omega rad/s and kind say where), 0
 *                        if it is the end of q's range). n_intervals = 0: no
 *                        value of q in the range works (still SHM_OK).
 *
 * Errors of the run: SHM_EINVAL (an unknown question, a parameter index out
 * of range, a model without the default role, the same parameter twice, a
 * sweep with require-stable, a scan size out of its bounds), SHM_ERANGE (a
 * range empty, inverted, not finite or outside the valid values), SHM_ENOMEM,
 * SHM_ECANCELED; require-stable's own failures (shm_require_stable). The
 * message names the option (e.g. "critical: require_lo: ...").
 *
 * Thread safety: as every study (shimmy/study.h). */
#ifndef SHIMMY_STUDY_CRITICAL_H
#define SHIMMY_STUDY_CRITICAL_H

#include <stddef.h>

#include "shimmy/boundary.h"
#include "shimmy/params.h"
#include "shimmy/status.h"
#include "shimmy/study.h"
#include "shimmy/sweep.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { SHM_CRITICAL_CROSSINGS = 0, SHM_CRITICAL_REQUIRE_STABLE = 1 } shm_critical_question;

/* A parameter option's default: the parameter of the question's role. */
#define SHM_CRITICAL_BY_ROLE ((size_t)-1)

typedef struct {
  shm_critical_question question;
  size_t param;
  double lo, hi;
  shm_sweep sweep;
  size_t n_scan;
  size_t require_param;
  double require_lo, require_hi;
  size_t grid_nodes;
  shm_study_control control;
} shm_critical_options;

typedef struct {
  shm_critical_question question;
  size_t param;
  double lo, hi;
  size_t n_scan;
  /* crossings */
  int has_sweep;
  shm_sweep sweep;
  size_t n_values;
  size_t *first;
  size_t n_crossings;
  shm_crossing *crossing;
  shm_status *status;
  char **message;
  size_t n_failed;
  /* at a value without crossings: the eigenvalues with Re > 0 at the
   * middle of the range (the same throughout it), and how many of them are
   * real; 0 where there are crossings */
  size_t *n_unstable_throughout, *n_real_unstable_throughout;
  /* require-stable */
  size_t require_param;
  double require_lo, require_hi;
  size_t grid_nodes;
  size_t n_intervals;
  shm_stable_interval *interval;
  /* require-stable with dry friction (the model's SHM_ROLE_FRICTION_MOMENT
   * > 0) and param the torsional damping: the damping at which the fold
   * speed of the friction-induced cycles reaches require_hi (friction_q, SI;
   * NAN if not found, friction_note says why), the frequency of the cycle
   * born there (friction_omega, rad/s) */
  int friction_applies;
  double friction_q, friction_omega;
  char friction_note[640];
} shm_critical_result;

shm_critical_options shm_critical_options_default(void);

shm_status shm_critical_run(const shm_params *ps, const shm_critical_options *o,
                            shm_critical_result **out, shm_error *err);

void shm_critical_free(shm_critical_result *r); /* NULL-safe */

/* The search range used when none is given: the parameter's value v in
 * display units, v +- 10 max(|v|, 1), an end beyond the valid range (or on an
 * excluded bound) moved inside it by 1e-3 of the range; into lo, hi (SI). */
void shm_critical_default_range(const shm_params *ps, size_t param, double *lo, double *hi);

/* How stability changes through a crossing, with increasing value:
 * "stable->unstable", "unstable->stable" or "unstable->unstable". */
const char *shm_crossing_change(const shm_crossing *c);

/* The CSV of `shimmy critical` (path NULL or "-": standard output; written
 * atomically, shimmy/csv.h), with n_notes "note: ..." comments after the
 * provenance (notes may be NULL when n_notes is 0).
 * Crossings: the columns [swept parameter] param, omega, kind,
 * n_unstable_below, n_unstable_above, change (parameters in display units), a
 * row per crossing; a comment for a sweep value without crossings (or whose
 * search failed). Require-stable: comments stating each interval, then the
 * columns interval, end (min/max), q, critical, critical_P (P: p's name),
 * omega, kind: two rows per interval. */
shm_status shm_critical_write_csv(const shm_critical_result *r, const shm_params *ps,
                                  const char *const *notes, size_t n_notes, const char *path,
                                  shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
