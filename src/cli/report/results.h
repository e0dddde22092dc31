/* results.h: what the report's studies found, kept in memory for the later
 * sections and the validation (no CSV is read back), and the views the
 * validation reads them through: the points of boundary curves and the rows
 * of describing-function and continuation results, in the order their CSV
 * lists them. Every value is SI (the parameters the report compares have
 * display unit = SI unit). */
#ifndef SHIMMY_CLI_REPORT_RESULTS_H
#define SHIMMY_CLI_REPORT_RESULTS_H

#include <stddef.h>

#include "report.h"
#include "shimmy/study_boundary.h"
#include "shimmy/study_continue.h"
#include "shimmy/study_critical.h"
#include "shimmy/study_cycles.h"
#include "shimmy/simulate.h"
#include "shimmy/study_df.h"
#include "shimmy/study_eig.h"

typedef struct rep_results {
  shm_eig_sweep_result *eig_V;   /* eig_vs_V: over the speed range */
  shm_eig_sweep_result *eig_Ve;  /* eig_V_e: the (V, e) plane */
  shm_critical_result *crit;     /* critical_speeds */
  shm_critical_result *damping;  /* damping_needed */
  shm_boundary_study_result *bnd_Ve_c, *bnd_Vk_sigma, *bnd_Vk_Fz;
  shm_df_result *df_exact, *df_poly;
  shm_continue_result *cont, *hopf;
  shm_history *sim_damped, *sim_small, *sim_large; /* Figs. 7-9 */
  shm_cycles_result *cycles;                       /* limit_cycles_sim */
} rep_results;

void rep_results_free(rep_results *res); /* NULL-safe */

/* A boundary point with its curve: the family value, the kind, the branch
 * (its index within the family), x and y of the plane (SI). */
typedef struct {
  double family;
  shm_boundary_kind kind;
  size_t branch;
  double xy[2];
} rep_bpt;

/* Every point of the numerical result's curves, family by family, branch by
 * branch (malloc'd, *n set; NULL for a NULL result). */
rep_bpt *rep_boundary_points(const shm_boundary_study_result *b, size_t *n);

/* A row of a describing-function result: a predicted cycle (cycle >= 1), or
 * with compare_sim the row "cycle 0" of a point without one. V: the first
 * sweep's value; k: the family's value (NAN without a family). */
typedef struct {
  double V, k;
  int cycle;
  double amplitude, omega;
  double sim_small_amplitude;     /* NAN without compare_sim */
  const char *sim_small_outcome;  /* "" without compare_sim */
} rep_dfrow;

rep_dfrow *rep_df_rows(const shm_df_result *d, size_t *n);
/* The first row at V and k (any k without a family); -1 if none. */
long rep_df_find(const rep_dfrow *rows, size_t n, double V, double k);

/* A row of a continuation result: one point of one branch. */
typedef struct {
  const char *kind; /* "equilibrium", "cycle", "hopf", "lp" */
  const char *type; /* "HB", ... or "" */
  double param, param2;
  double psi_amp, alpha_amp; /* the torsion and slip angle amplitudes (NAN: none) */
  double omega, max_mult, max_re, l1; /* l1 0 where unknown */
} rep_crow;

rep_crow *rep_cont_rows(const shm_continue_result *c, size_t *n);

/* The runs of the studies (studies.c): the options as command-line text,
 * the extra --set assignments (display units) where given; each writes
 * dir/STEM.csv (and with `plot` dir/STEM.svg) and records the run with the
 * command line that reproduces it. NULL if it failed (recorded with the
 * study's message). */
shm_eig_sweep_result *rep_eig(rep_ctx *r, const char *stem, const char *what, size_t n_sets,
                              const char *const *sets, size_t n_sweeps,
                              const char *const *sweeps, int plot);
/* The same with the modes (`eig --modes`): the modes' CSV and, of one sweep,
 * the V-g and V-f figure (plot_eig_modes). */
shm_eig_sweep_result *rep_eig_modes(rep_ctx *r, const char *stem, const char *what,
                                    size_t n_sweeps, const char *const *sweeps);
/* Crossings of `range` ("NAME=MIN:MAX"), or with `require` the values of
 * `solve` that keep the gear stable over `require` (a result without
 * intervals is an answer, not a failure). */
shm_critical_result *rep_critical(rep_ctx *r, const char *stem, const char *what, size_t n_sets,
                                  const char *const *sets, const char *range,
                                  const char *require, const char *solve);
/* closed_points 0: the numerical method; else the closed form at so many x. */
shm_boundary_study_result *rep_boundary(rep_ctx *r, const char *stem, const char *what,
                                        const char *x, const char *y, const char *family,
                                        size_t closed_points, int plot);
/* compare_settle_tol non-NULL: --compare-sim with that --settle-tol. */
shm_df_result *rep_df(rep_ctx *r, const char *stem, const char *what, const char *sweep,
                      const char *family, int poly, const char *compare_settle_tol, int plot);
shm_continue_result *rep_continue(rep_ctx *r, const char *stem, const char *what,
                                  const char *param, const char *param2, const char *uz,
                                  int cycles, int plot);

/* A simulation (`shimmy simulate`): init "STATE=VALUE,..." (SI), t_end and
 * dt as text (NULL: the command's defaults), plot_vars a --plot-vars list
 * (NULL: the standard figure). */
shm_history *rep_simulate(rep_ctx *r, const char *stem, const char *what, size_t n_sets,
                          const char *const *sets, const char *init, const char *t_end,
                          const char *dt, const char *plot_vars);
/* Limit cycles from simulation (`shimmy limit-cycle`): start "small",
 * "large" or "both"; sweep and family may be NULL. */
shm_cycles_result *rep_cycles(rep_ctx *r, const char *stem, const char *what, const char *sweep,
                              const char *start, int warm, const char *settle_tol,
                              const char *family, int plot);

/* Largest |x| of column col (1 + state index) of a history over t >= t_from;
 * NAN for a NULL history. */
double rep_history_max_abs(const shm_history *h, size_t col, double t_from);

/* a == b to 1e-9 relative (absolute for |b| < 1). */
int rep_eq(double a, double b);

#endif
