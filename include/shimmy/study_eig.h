/* study_eig.h: the eigenvalues of the linearised gear at one point or over
 * one or two parameter sweeps (the study behind `shimmy eig`).
 *
 * The question: how stable is the straight run, and where does it lose its
 * stability? At every point of the grid the model is linearised at its
 * equilibrium (shm_linear_eig: the analytic Jacobian where the model has
 * one, else central differences; LAPACK dgeev) and the eigenvalues are
 * sorted by descending real part, of a complex pair the one with positive
 * imaginary part first. A positive real part is a disturbance that grows.
 * Hybrid models are linearised in their reference mode (model.h): with dry
 * friction the eigenvalues are those WITHOUT friction.
 *
 *   shm_eig_sweep_options o = shm_eig_sweep_options_default();
 *   shm_sweep_parse(ps->model, "V=5:85:81", "--sweep", &o.sweep[0], &err);
 *   o.n_sweeps = 1;
 *   shm_eig_sweep_result *r = NULL;
 *   if (shm_eig_sweep_run(ps, &o, &r, &err) == SHM_OK) {
 *     for (size_t k = 0; k < r->n_points; k++)
 *       ... r->value[k * r->n_sweeps], r->max_re[k], r->re[k * r->n_states + i] ...
 *     shm_eig_sweep_write_csv(r, ps, "eig.csv", &err);
 *   }
 *   shm_eig_sweep_free(r);
 *   shm_sweep_free(&o.sweep[0]);
 *
 * Options (shm_eig_sweep_options_default gives the first):
 *   n_sweeps  0 (default): the single point of ps; 1: a line; 2: a plane,
 *             the first sweep varying fastest. The two sweeps must name
 *             different parameters; at most SHM_EIG_SWEEP_MAX_POINTS points
 *             in all.
 *   sweep[s]  the values of sweep s (shimmy/sweep.h: parameter index, n
 *             values in SI, the text it came from). Read during the run
 *             only: the result keeps copies. Every value must lie in the
 *             parameter's valid range. Other parameters come from ps;
 *             derived ones follow the swept ones unless the user set them
 *             (shm_params_eval).
 *   control   threads and progress (shimmy/study.h); the points are
 *             independent, so the numbers do not depend on the thread count.
 *             Progress counts points.
 *   modes     0 (default): the eigenvalues only; 1: also the modes (below):
 *             mode shapes, participation factors and the tracking of each
 *             mode across the sweep. At most SHM_EIG_MODES_MAX_ENTRIES
 *             values n_points * n_states^2 then.
 *
 * Result (all arrays owned by the result; shm_eig_sweep_free frees them):
 *   n_sweeps, sweep[]   copies of the options' sweeps (values owned).
 *   n_points            product of the sweeps' sizes (1 without sweeps).
 *   n_states            the model's number of states (eigenvalues per point).
 *   value[k*n_sweeps+s] the SI value of sweep s's parameter at point k.
 *   re, im              [n_points * n_states], 1/s: eigenvalue i of point
 *                       k at [k * n_states + i], in the order above.
 *   max_re[k]           re of the first eigenvalue (the largest), 1/s.
 *   stable[k]           1 if max_re < 0, else 0.
 *   n_unstable[k]       the number of eigenvalues with re > 0.
 *   zeta, freq          [n_points * n_states], as re and im: the damping
 *                       ratio zeta = -re / |lambda| (1 for a decaying real
 *                       root, negative for a growing one, NAN for lambda =
 *                       0) and the frequency f = im / (2 pi) in Hz (of a
 *                       complex pair the second member's is negative).
 * With o->modes (else these are NULL and has_modes is 0):
 *   part, shape_re, shape_im  [(k * n_states + i) * n_states + s]: of
 *                       eigenvalue i at point k, the participation factor
 *                       of state s and the mode shape (the right
 *                       eigenvector, its component in the state of largest
 *                       participation 1), as shm_eigen_modes (linear.h).
 *                       The eigenvalues then come from the same LAPACK call
 *                       and may differ from those without modes in the
 *                       last bits.
 *   track[k*n_states+j] the eigenvalue index i at point k of tracked mode
 *                       j. The modes are numbered at the first point in the
 *                       eigenvalues' order (track is the identity there)
 *                       and followed from point to point by the continuity
 *                       of their shapes: each mode goes to the eigenvalue
 *                       whose shape has the largest modal assurance
 *                       criterion with its shape at the point before,
 *                         MAC(a, b) = |a^H b|^2 / ((a^H a)(b^H b))
 *                       (Allemang & Brown 1982), the largest of all pairs
 *                       first (greedy), a mode with Im > 0 never to one
 *                       with Im < 0 nor back; the point before is k - 1
 *                       along the first sweep, and the first point of the
 *                       line before at the start of a line of a plane.
 *                       So a mode keeps its identity where two modes cross
 *                       in real part or frequency, where the eigenvalues'
 *                       order swaps them.
 *   mac[k*n_states+j]   that MAC, in [0, 1] (1: the same shape; NAN at the
 *                       first point). A low value (below ~0.8) is a step
 *                       too coarse to follow the modes.
 * Modes are named (shm_eig_mode_name) by the motions their states belong
 * to (shm_model_ext.state_motion, else the states' names).
 *   status[k]           SHM_OK, or why point k failed (its equilibrium or
 *                       Jacobian could not be computed, LAPACK failed); then
 *                       message[k] says so (else NULL), re/im/max_re are NAN,
 *                       stable and n_unstable 0.
 *   n_failed            the number of failed points.
 * A failed point does not stop the study: shm_eig_sweep_run returns SHM_OK
 * and the caller decides (the command line refuses the whole run).
 *
 * Errors of the run: SHM_EINVAL for a bad option (more than two sweeps, an
 * empty sweep or one without values, a parameter index out of range, the
 * same parameter twice), SHM_ERANGE for a value outside its parameter's
 * range or too many points, SHM_ENOMEM, SHM_ECANCELED; the message names the
 * option (e.g. "eig: sweep[1]: ...").
 *
 * Across machines: under MPI (shimmy/distribute.h) every rank calls
 * shm_eig_sweep_run alike; the points are spread over the ranks and only
 * rank 0's result is complete (the other ranks' hold their own points, the
 * rest zero).
 *
 * Thread safety: as every study (shimmy/study.h). */
#ifndef SHIMMY_STUDY_EIG_H
#define SHIMMY_STUDY_EIG_H

#include <stddef.h>

#include "shimmy/params.h"
#include "shimmy/status.h"
#include "shimmy/study.h"
#include "shimmy/sweep.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SHM_EIG_MAX_SWEEPS 2
#define SHM_EIG_SWEEP_MAX_POINTS 4000000
#define SHM_EIG_MODES_MAX_ENTRIES 10000000

typedef struct {
  size_t n_sweeps;                     /* 0, 1 or 2; default 0 */
  shm_sweep sweep[SHM_EIG_MAX_SWEEPS]; /* the first n_sweeps are used */
  shm_study_control control;
  int modes; /* 1: mode shapes, participations, tracking; default 0 */
} shm_eig_sweep_options;

typedef struct {
  size_t n_sweeps;
  shm_sweep sweep[SHM_EIG_MAX_SWEEPS]; /* copies, values owned */
  size_t n_points, n_states;
  double *value;      /* [n_points * n_sweeps] SI */
  double *re, *im;    /* [n_points * n_states] 1/s */
  double *max_re;     /* [n_points] 1/s */
  int *stable;        /* [n_points] */
  int *n_unstable;    /* [n_points] */
  shm_status *status; /* [n_points] */
  char **message;     /* [n_points], NULL where status is SHM_OK */
  size_t n_failed;
  double *zeta;       /* [n_points * n_states] damping ratio, 1 */
  double *freq;       /* [n_points * n_states] Hz */
  int has_modes;
  double *part;       /* [n_points * n_states * n_states] or NULL */
  double *shape_re, *shape_im; /* the same */
  size_t *track;      /* [n_points * n_states] or NULL */
  double *mac;        /* [n_points * n_states] or NULL */
} shm_eig_sweep_result;

/* No sweep (the single point), default control. */
shm_eig_sweep_options shm_eig_sweep_options_default(void);

/* Run the study on the finished parameter set ps; *out is NULL on error. */
shm_status shm_eig_sweep_run(const shm_params *ps, const shm_eig_sweep_options *o,
                             shm_eig_sweep_result **out, shm_error *err);

void shm_eig_sweep_free(shm_eig_sweep_result *r); /* NULL-safe */

/* The name of a mode from its participation factors part[n_states] (a row
 * of shm_eig_sweep_result.part) into buf[len]: the motions of m
 * (shm_model_ext.state_motion; a state without one is named by its own
 * name) in descending order of their summed participation, those with at
 * least half the largest, at most three, joined by " + " (e.g. "torsion",
 * "torsion + tyre lag"). Returns the index of a state of the leading motion
 * (the first state with its label). */
size_t shm_eig_mode_name(const shm_model *m, const double *part, char *buf, size_t len);

/* The CSV of `shimmy eig` (path NULL or "-": standard output; written
 * atomically, shimmy/csv.h): provenance, one "sweep:" comment per sweep, the
 * columns [swept parameters in display units] re_1, im_1, ..., re_n, im_n,
 * max_re, stable, n_unstable, zeta_1, f_1, ..., zeta_n, f_n (damping
 * ratio, Hz), a row per point in grid order. A failed point is a comment
 * "point K failed: MESSAGE" instead of a row. */
shm_status shm_eig_sweep_write_csv(const shm_eig_sweep_result *r, const shm_params *ps,
                                   const char *path, shm_error *err);

/* The CSV of `shimmy eig --modes` (r from a run with o->modes): a row per
 * point and tracked mode whose eigenvalue has Im >= 0 (of a complex pair
 * the member of positive frequency), points in grid order, modes in their
 * numbering: [swept parameters] mode (its number), name, re, im (1/s),
 * zeta, f (Hz), mac (empty at the first point), p_STATE for every state
 * (participation factors), and with shapes also STATE_re, STATE_im for
 * every state (the mode shape). A failed point is a comment as above. */
shm_status shm_eig_modes_write_csv(const shm_eig_sweep_result *r, const shm_params *ps,
                                   int shapes, const char *path, shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
