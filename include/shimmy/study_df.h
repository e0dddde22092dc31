/* study_df.h: describing-function limit cycles over sweeps and a family.
 *
 * What it answers. At each point of a grid of parameter values (up to two
 * sweeps and a family, the first sweep varying fastest), which limit cycles
 * the harmonic balance predicts (df.h: every static nonlinearity of the
 * model replaced by its describing function at the amplitude A of its
 * input), their amplitude, frequency, stability and state amplitudes; with
 * the exact describing functions or with even polynomial fits of them (the
 * paper's route, Somieski 1997 s. VI). Optionally, at each point, the cycle
 * reached by simulation from a small and a large start (settle.h), for
 * comparison. It also tabulates the describing functions themselves, exact
 * and fitted, at the base parameters (Fig. 14).
 *
 *   shm_df_options o = shm_df_options_default();
 *   o.n_sweeps = 1; o.sweeps = &v_sweep;        // shm_sweep_parse(...)
 *   o.family = &k_family;                       // or NULL
 *   shm_df_result *r = NULL;
 *   if (shm_df_run(ps, &o, &r, &err) == SHM_OK) {
 *     for (size_t k = 0; k < r->n_points; k++)
 *       for (size_t c = 0; c < r->n_cycles[k]; c++)
 *         ... r->cycles[r->first_cycle[k] + c].amplitude ...
 *     shm_df_free(r);
 *   }
 *
 * The grid. Points are numbered k = 0 .. n_points - 1, the first sweep
 * fastest and the family (if any) slowest: dimension s of the grid is
 * sweeps[s] for s < n_sweeps, then the family. Point k's parameters are the
 * base parameter set with the grid's values substituted (shm_params_eval:
 * derived parameters follow).
 *
 * Polynomial describing functions (approx = SHM_DF_APPROX_POLY). At every
 * point each law whose describing function is finite at A = 0
 * (shm_df_model_finite_at_zero) is fitted at that point's parameters by
 * shm_df_model_poly_fit with `fit` (over fit.a_lo .. fit.a_hi if
 * fit_range_given, else over 0 .. the law's amp_fit); a law infinite at
 * A = 0 (a relay, e.g. dry friction: no polynomial in A) keeps its exact
 * describing function.
 *
 * Comparison with simulation (compare_sim). Each point is also simulated
 * from the equilibrium with the section state offset by sim_start[0] (the
 * small start) and by sim_start[1] (the large start), by shm_settle with
 * `settle`, `method` and `ode`, as `shimmy limit-cycle` does; the measured
 * amplitude is that of the first nonlinearity's input (the model's output of
 * that name), to compare with the predicted A. The simulation's amplitude
 * agrees with the exact harmonic balance to within 0.65 % for the nominal
 * somieski gear at k = -20..-40 N m s/rad, V = 50..100 m/s (docs/df.md).
 *
 * Ownership. The options only point to the caller's sweeps (read during
 * shm_df_run, not kept). The result owns all its arrays; shm_df_free
 * releases it (NULL-safe).
 *
 * Across machines: under MPI (shimmy/distribute.h) every rank calls
 * shm_df_run alike; the grid points are spread over the ranks and only rank
 * 0's result is complete (the other ranks' hold their own points; the
 * tables are computed on every rank).
 *
 * Thread safety. shm_df_run does not modify ps or the options and may run
 * concurrently with other studies; points run in parallel on
 * control.threads OpenMP threads, and the numbers are identical whatever
 * the count (each point is computed on its own). */
#ifndef SHIMMY_STUDY_DF_H
#define SHIMMY_STUDY_DF_H

#include <stddef.h>

#include "shimmy/df.h"
#include "shimmy/ode.h"
#include "shimmy/params.h"
#include "shimmy/settle.h"
#include "shimmy/status.h"
#include "shimmy/study.h"
#include "shimmy/sweep.h"

#ifdef __cplusplus
extern "C" {
#endif

/* At most this many sweeps (the family is one more dimension). */
#define SHM_DF_MAX_SWEEPS 2
#define SHM_DF_MAX_DIMS (SHM_DF_MAX_SWEEPS + 1)
/* At most this many predicted cycles per point (more: the point fails with
 * SHM_ERANGE). */
#define SHM_DF_MAX_CYCLES 8

enum { SHM_DF_APPROX_EXACT = 0, SHM_DF_APPROX_POLY = 1 };

typedef struct {
  /* The grid: n_sweeps (0 .. SHM_DF_MAX_SWEEPS) sweeps, first fastest, and
   * optionally a family (NULL: none), slowest. No parameter twice. Default:
   * none (one point, the base parameters). */
  size_t n_sweeps;
  const shm_sweep *sweeps;
  const shm_sweep *family;

  /* Describing functions: SHM_DF_APPROX_EXACT (default) or _POLY. */
  int approx;
  /* The polynomial fits (degree 2, 200 samples, N(0) pinned: see
   * shm_df_fit_options); fit.a_lo/a_hi (input units) are used only if
   * fit_range_given (default 0: over 0 .. amp_fit of each law). These also
   * give the fitted column of the tables, whatever `approx`. */
  shm_df_fit_options fit;
  int fit_range_given;

  /* The harmonic balance: amplitude range hb.a_min .. hb.a_max (input units;
   * a_max <= 0: the first law's amp_max, e.g. 1.5 rad), hb.n_scan scan points
   * (default 1000), refinement as shm_hb_options_default. hb.df is ignored
   * (set by the study for the polynomial fits). */
  shm_hb_options hb;

  /* Comparison with simulation (default 0: off). */
  int compare_sim;
  double sim_start[2];        /* offsets of the section state, small and large
                                 start (its unit, e.g. rad); default 0.01, 1 */
  shm_settle_options settle;  /* t_max [s] (20), settle_tol (1e-7), n_agree,
                                 decay_tol as shm_settle_options_default;
                                 section_state and amp_output are ignored: */
  long sim_section_state;     /* the section state; -1 (default): the model's
                                 torsion angle (SHM_ROLE_TORSION_ANGLE), else
                                 state 0 */
  long sim_amp_output;        /* the measured output; -1 (default): the output
                                 named as the first law's input (e.g. alpha) */
  const shm_ode_method *method; /* NULL (default): "taylor" where the model
                                 gives Taylor coefficients, else "dopri5" */
  shm_ode_options ode;        /* shm_ode_options_default */

  /* Tables of the describing functions at the base parameters:
   * table_samples amplitudes equally spaced over 0 .. table_a_max, both ends
   * included (default 301; at least 2); table_a_max <= 0 (default): 1.5
   * times the widest fit range (fit.a_hi if fit_range_given, else amp_fit)
   * among the laws on the first law's input that are finite at A = 0. */
  size_t table_samples;
  double table_a_max;

  shm_study_control control;
} shm_df_options;

/* Every field at its default (above). */
shm_df_options shm_df_options_default(void);

typedef struct {
  /* The grid. */
  size_t n_dims;                       /* n_sweeps + (family ? 1 : 0) */
  int has_family;                      /* dimension n_dims - 1 is the family */
  size_t dim_param[SHM_DF_MAX_DIMS];   /* parameter index of each dimension */
  size_t dim_n[SHM_DF_MAX_DIMS];       /* its number of values */
  size_t n_points;                     /* product of dim_n (1 without dims) */
  double *point_value;                 /* [n_points * n_dims] SI value of
                                          dimension s at point k:
                                          point_value[k * n_dims + s] */
  /* Per point. */
  shm_error *point_error;              /* [n_points]: status SHM_OK, or why
                                          the point failed (its cycles and
                                          simulations are then absent) */
  size_t *n_cycles;                    /* [n_points] predicted cycles, 0 .. 8 */
  size_t *first_cycle;                 /* [n_points] index of its first cycle */
  size_t n_cycles_total;
  shm_hb_cycle *cycles;                /* [n_cycles_total], per point ascending
                                          in amplitude (df.h, shm_hb_cycle:
                                          amplitude in input units, omega
                                          rad/s, stable, state_amp, ...) */
  size_t n_states;                     /* the model's (state_amp entries) */
  /* With compare_sim (else 0 and NULL). */
  int compare_sim;
  size_t sim_section_state;            /* the state offset and sectioned */
  long sim_amp_output;                 /* the output measured */
  double sim_start[2];
  char *note;                          /* NULL, or what the simulations changed: a
                                          speed falling with time held constant
                                          (study_cycles.h, Non-autonomous models) */
  shm_settle_result *sim;              /* [n_points * 2]: sim[2 k] small start,
                                          sim[2 k + 1] large (alpha_amp: of the
                                          measured output; omega rad/s, 0 unless
                                          a cycle was seen; outcome) */
  /* Tables of the describing functions at the base parameters. */
  size_t n_laws;                       /* the model's n_nonlin */
  size_t n_table;                      /* table_samples */
  double *table_amp;                   /* [n_table] amplitudes (input units) */
  double *table_exact;                 /* [n_laws * n_table] exact N_j(A),
                                          row j; NAN where undefined (A = 0 of
                                          a relay) */
  double *table_fit;                   /* [n_laws * n_table] the fit at A;
                                          NAN where law_fit_error[j] fails */
  int *law_finite_at_zero;             /* [n_laws] N_j(0) finite: fitted */
  shm_df_poly *law_fit;                /* [n_laws] the fits (degree, c, a_lo,
                                          a_hi, max_err), where finite at 0 */
  shm_error *law_fit_error;            /* [n_laws] status SHM_OK, or why the
                                          fit failed (or SHM_EINVAL: not finite
                                          at 0) */
} shm_df_result;

/* Run the study on the base parameters ps. SHM_OK: *out holds the result
 * (points that failed are marked in point_error). Errors, naming the
 * option: SHM_EINVAL (ps, o or out NULL; a model without nonlinearities;
 * more than SHM_DF_MAX_SWEEPS sweeps; a parameter swept twice; a sweep
 * without values; approx not one of the two; compare_sim with a model
 * lacking the measured output or a method that needs Taylor coefficients
 * the model does not give), SHM_ERANGE (an amplitude range that is negative
 * or empty; n_scan < 2; sim_section_state out of range; table_samples < 2;
 * with approx poly, a fit that fails at the base parameters: its message
 * names the law), SHM_ENOMEM, SHM_ECANCELED (the progress callback
 * cancelled: no result). */
shm_status shm_df_run(const shm_params *ps, const shm_df_options *o, shm_df_result **out,
                      shm_error *err);

void shm_df_free(shm_df_result *r); /* NULL-safe */

/* The CSV of `shimmy df` (src/output/df_csv.c): provenance, then one row per
 * predicted cycle (columns: the grid's parameters in display units, cycle,
 * amplitude, omega, stable, <state>_amp ...; with compare_sim also
 * sim_small_amplitude, sim_small_omega, sim_small_outcome and the same for
 * the large start, and a row "cycle 0" for a point without a cycle). ps and
 * o must be those of the run. path NULL or "-": standard output; a file is
 * written atomically. Errors: SHM_EINVAL for a result with failed points,
 * I/O failures. */
shm_status shm_df_write_csv(const shm_df_result *r, const shm_params *ps,
                            const shm_df_options *o, const char *path, shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
