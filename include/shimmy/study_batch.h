/* study_batch.h: many gears in one run (the study behind `shimmy batch`).
 *
 * What it answers, for every gear of a list (a fleet, or the samples of a
 * tolerance study, shimmy/sample.h), what a designer asks:
 *   - the critical speeds in a speed range: every speed where stability
 *     changes (shm_crossings_find, as shimmy/study_critical.h's crossings),
 *     the lowest where the gear turns unstable, and the largest Re lambda
 *     of the linearised gear over the range's scan points (so "unstable
 *     somewhere in the range" is known even without a crossing);
 *   - with require_stable: the torsional damping that keeps the gear stable
 *     at every speed of a range (shm_require_stable: the first interval of
 *     damping values, its ends, and whether a boundary limits each end);
 *   - at chosen speeds: the limit cycle from the small and from the large
 *     disturbance (shimmy/study_cycles.h: outcome, amplitude of the section
 *     state, frequency), bistability flagged where the two end differently;
 *   - with dry friction (the model has SHM_ROLE_FRICTION_MOMENT and the
 *     gear's value is > 0): the fold speed, the lowest speed with a limit
 *     cycle, by bisection on settled cycles from the large disturbance
 *     between the range's low end (no cycle) and the lowest speed found
 *     with one (the chosen speeds that gave a cycle from the large start,
 *     else just above the lowest critical speed, else the range's high
 *     end), to fold_tol. It assumes that the speeds with a cycle form one
 *     interval from the fold up.
 *
 * The gears. n_gears rows of overrides on the study's parameter set: row i
 * sets parameter column[j] to value[i * n_columns + j] (display units, as
 * shm_params_set takes them; NAN: keep the set's value), then the set is
 * finished (derived values, the model's check). A row whose value is out
 * of range, or whose set fails the check, fails alone: its status and
 * message (naming the column) say why, the other rows are computed.
 *
 *   shm_batch_options o = shm_batch_options_default();
 *   o.n_gears = 3; o.n_columns = 1; o.column = cols; o.value = vals;
 *   o.n_speeds = 2; o.speed[0] = 60; o.speed[1] = 90;   // SI
 *   shm_batch_result *r = NULL;
 *   if (shm_batch_run(ps, &o, &r, &err) == SHM_OK)
 *     for (size_t i = 0; i < r->n_gears; i++) ... r->gear[i].v_crit ...
 *   shm_batch_free(r);
 *
 * Options (defaults from shm_batch_options_default; SI unless said):
 *   n_gears, n_columns, column[n_columns], value[n_gears * n_columns]: the
 *                 gears (borrowed; see above). n_gears >= 1; n_columns may
 *                 be 0 (every gear the set itself). Default none.
 *   reject        optional [n_gears]: gears the caller found bad (e.g. a cell
 *                 that is no number) fail with its message; default NULL.
 *   speed_param   SHM_BATCH_BY_ROLE (default): the model's SHM_ROLE_SPEED.
 *   lo, hi        the speed range; both NAN (default): display 0 ... 200,
 *                 an end on an open bound moved inside by 1e-3 of the range
 *                 (shm_boundary_clip_axis), as `shimmy critical`.
 *   n_scan        crossings' scan points (also where max Re lambda is
 *                 taken), 2 ... 10000000, default 401.
 *   require_stable  0 (default) or 1: the damping needed.
 *   require_lo, require_hi  the speeds that must all be stable; NAN: lo, hi.
 *   damping_param SHM_BATCH_BY_ROLE (default): SHM_ROLE_TORSION_DAMPING.
 *   damping_lo, damping_hi  its search range; NAN (default):
 *                 shm_critical_default_range of the base set's value.
 *   grid_nodes    require-stable's nodes per axis, 3 ... 2000, default 41.
 *   n_speeds, speed[SHM_BATCH_MAX_SPEEDS]: the cycle speeds; default 0.
 *   cycles        the settling options of the cycles (shimmy/study_cycles.h;
 *                 its sweeps, starts, on_point and control are ignored);
 *                 default shm_cycles_options_default().
 *   fold          1 (default): the fold speed where it applies; 0: never.
 *   fold_tol      the bisection's width, > 0; NAN (default): 1e-3 (hi - lo).
 *   first         gears before it are not computed (resuming a run whose
 *                 first rows are written); default 0.
 *   chunk         gears per request across MPI ranks (shimmy/distribute.h),
 *                 default 1.
 *   on_gear       optional: called for every gear from `first` on, in
 *                 order, on the calling thread (of rank 0), once it and all
 *                 before it are done; non-zero cancels. point_user its user.
 *   control       threads (gears run in parallel, dynamic schedule; each
 *                 gear's analyses on one thread: the numbers do not depend
 *                 on the thread count, nor on the number of MPI ranks) and
 *                 progress (counted in gears).
 *
 * Result (shm_batch_free frees it): the options as used (ranges resolved)
 * and gear[n_gears] (plain data): see shm_batch_gear. Under MPI with more
 * than one rank, only rank 0's result is complete; the other ranks' gears
 * are those they computed.
 *
 * Errors of the run: SHM_EINVAL (no gears, a column or parameter index out
 * of range, a model without the role asked for, too many speeds, a scan
 * size out of bounds), SHM_ERANGE (a range empty, not finite or outside the
 * valid values), SHM_ENOMEM, SHM_ECANCELED. The message names the option.
 *
 * Thread safety: as every study (shimmy/study.h). */
#ifndef SHIMMY_STUDY_BATCH_H
#define SHIMMY_STUDY_BATCH_H

#include <stddef.h>

#include "shimmy/csv.h"
#include "shimmy/params.h"
#include "shimmy/settle.h"
#include "shimmy/status.h"
#include "shimmy/study.h"
#include "shimmy/study_cycles.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SHM_BATCH_BY_ROLE ((size_t)-1)
#define SHM_BATCH_MAX_SPEEDS 16
#define SHM_BATCH_MAX_CROSSINGS 16

typedef struct shm_batch_result shm_batch_result;
typedef int (*shm_batch_gear_fn)(void *user, const shm_batch_result *r, size_t gear);

typedef struct {
  size_t n_gears, n_columns;
  const size_t *column;
  const double *value;
  const char *const *reject; /* [n_gears] or NULL: a non-NULL entry fails that gear with
                                this message, uncomputed (bad input the caller found) */
  size_t speed_param;
  double lo, hi;
  size_t n_scan;
  int require_stable;
  double require_lo, require_hi;
  size_t damping_param;
  double damping_lo, damping_hi;
  size_t grid_nodes;
  size_t n_speeds;
  double speed[SHM_BATCH_MAX_SPEEDS];
  shm_cycles_options cycles;
  int fold;
  double fold_tol;
  size_t first;
  size_t chunk;
  shm_batch_gear_fn on_gear;
  void *point_user;
  shm_study_control control;
} shm_batch_options;

/* One gear's answers (SI; NAN where there is none). */
typedef struct {
  shm_status status;   /* SHM_OK; or why the gear failed (then only message holds) */
  char message[768];   /* "" when OK */
  int computed;        /* 0: before `first`, not run */
  /* critical speeds */
  size_t n_crossings;  /* every crossing found; the first SHM_BATCH_MAX_CROSSINGS stored */
  double crossing[SHM_BATCH_MAX_CROSSINGS];       /* speed */
  double crossing_omega[SHM_BATCH_MAX_CROSSINGS]; /* rad/s, 0 for a real crossing */
  int crossing_below[SHM_BATCH_MAX_CROSSINGS], crossing_above[SHM_BATCH_MAX_CROSSINGS];
                       /* unstable eigenvalues just below and above */
  double v_crit;       /* lowest crossing to more unstable eigenvalues; NAN: none */
  double omega_crit;   /* its frequency */
  double max_re;       /* largest Re lambda over the scan points [1/s] */
  double max_re_speed; /* where */
  int unstable;        /* 1: unstable somewhere in the range (max_re > 0 or a crossing) */
  /* damping needed */
  size_t n_intervals;  /* stable damping intervals; 0: none works (or not asked) */
  double damping_min, damping_max;    /* the first interval */
  int damping_min_critical, damping_max_critical; /* 1: a boundary limits that end */
  double damping_min_speed, damping_max_speed;    /* the critical speed there */
  /* cycles at speed[j], start 0 small, 1 large */
  shm_settle_outcome outcome[SHM_BATCH_MAX_SPEEDS][2];
  shm_status cycle_status[SHM_BATCH_MAX_SPEEDS][2];
  double amp[SHM_BATCH_MAX_SPEEDS][2];   /* half peak-to-peak of the section state */
  double omega[SHM_BATCH_MAX_SPEEDS][2]; /* rad/s; NAN: no full cycle */
  int bistable[SHM_BATCH_MAX_SPEEDS];
  /* fold */
  int fold_applies;    /* dry friction > 0 and fold asked */
  double fold_speed;   /* NAN: not found (fold_note says why) */
  char fold_note[640];
} shm_batch_gear;

struct shm_batch_result {
  size_t n_gears;
  size_t speed_param, damping_param;
  double lo, hi;
  size_t n_scan;
  int require_stable;
  double require_lo, require_hi, damping_lo, damping_hi;
  size_t grid_nodes;
  size_t n_speeds;
  double speed[SHM_BATCH_MAX_SPEEDS];
  size_t section_state; /* the cycles' section state */
  int has_friction;     /* the model has SHM_ROLE_FRICTION_MOMENT */
  size_t friction_param;
  double fold_tol;
  shm_batch_gear *gear; /* [n_gears] */
  size_t n_failed;      /* computed gears whose status is not SHM_OK */
};

shm_batch_options shm_batch_options_default(void);

shm_status shm_batch_run(const shm_params *ps, const shm_batch_options *o,
                         shm_batch_result **out, shm_error *err);

void shm_batch_free(shm_batch_result *r); /* NULL-safe */

/* ---- CSV (src/output/batch_csv.c) ------------------------------------------
 * A row per gear in input order: id (the gear's identifier: ids[i], or its
 * number from 1 when ids is NULL), the gear's columns (display units, as
 * given; empty where the set's value was kept), status (ok or failed),
 * reason (empty, or why the row failed: its fields are then empty);
 * n_crossings, crossings (the critical speeds, space-separated), V_crit,
 * omega_crit, max_re, max_re_V, unstable (0/1); with require_stable:
 * n_intervals, k_min, k_max, k_min_critical, k_max_critical, k_min_V,
 * k_max_V; for each cycle speed v: outcome_small@v, amp_small@v,
 * omega_small@v, the same for large, bistable@v; with friction and fold:
 * V_fold, fold_note. (V, k, amp stand for the speed, the damping and the
 * section state's names; parameters in display units.) '#' provenance
 * first, then the settings. The head is the same for a resumed run. */
shm_status shm_batch_write_csv(const shm_batch_result *r, const shm_params *ps,
                               const shm_batch_options *o, const char *const *ids,
                               const char *path, shm_error *err);
/* Streaming: the part before the rows; one gear's row. */
void shm_batch_csv_head(shm_csv *csv, const shm_batch_result *r, const shm_params *ps,
                        const shm_batch_options *o);
void shm_batch_csv_gear(shm_csv *csv, const shm_batch_result *r, const shm_params *ps,
                        const shm_batch_options *o, const char *const *ids, size_t gear);

/* ---- Tolerance summary (src/study/tolerance.c) -----------------------------
 * For a batch whose gears are the samples of a tolerance study (the columns
 * are the sampled parameters): the probability of shimmy in the speed
 * range, k / n with k the computed gears unstable somewhere in the range
 * (shm_batch_gear.unstable) and n the computed gears without failure, with
 * its Wilson score interval at normal quantile z (shimmy/sample.h); and the
 * sensitivity of each sampled parameter: Spearman's rank correlation with
 * max Re lambda over the range and with the critical speed (gears without
 * one left out), ranked by |rho| with max Re lambda, largest first. */
#define SHM_TOLERANCE_MAX_PARAMS 64
typedef struct {
  size_t n, n_unstable, n_failed;
  double z, p, p_lo, p_hi;
  size_t n_params;
  size_t param[SHM_TOLERANCE_MAX_PARAMS];     /* the columns' parameters */
  double rho_max_re[SHM_TOLERANCE_MAX_PARAMS];
  double rho_v_crit[SHM_TOLERANCE_MAX_PARAMS]; /* NAN: fewer than 3 gears with one */
  size_t order[SHM_TOLERANCE_MAX_PARAMS];     /* column indices, most important first */
} shm_tolerance_summary;

/* SHM_EINVAL: no computed gear without failure, more than
 * SHM_TOLERANCE_MAX_PARAMS columns, z <= 0. */
shm_status shm_tolerance_summarize(const shm_batch_result *r, const shm_batch_options *o,
                                   double z, shm_tolerance_summary *s, shm_error *err);

/* Its CSV (src/output/tolerance_csv.c): provenance, then the columns item,
 * parameter, value, ci_lo, ci_hi, spearman_max_re, spearman_crit (with the critical speed), rank:
 * a row "p_shimmy" (value, its interval; parameter empty) and a row
 * "sensitivity" per sampled parameter in ranking order; notes as comments. */
shm_status shm_tolerance_write_csv(const shm_tolerance_summary *s, const shm_batch_result *r,
                                   const shm_params *ps, const char *const *notes,
                                   size_t n_notes, const char *path, shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
