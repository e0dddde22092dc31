/* study_boundary.h: the stability boundaries of a gear in a parameter plane,
 * for one value of a third parameter or for a family of its values
 * (`shimmy boundary`; Somieski 1997, Figs. 4-6).
 *
 * The question: where in the plane of two parameters (x, y) does the
 * equilibrium lose stability, and how do these curves move with a third
 * parameter (the family)? Two methods:
 *
 *  - numerical (any model): the parameter-space method of boundary.h. For
 *    every family value, every curve in the box where the linearised gear
 *    has an eigenvalue lambda = i omega (kind complex: a pair crosses the
 *    imaginary axis) or lambda = 0 (kind real), seeded from a scan of the box
 *    and followed by pseudo-arclength continuation, with the side of more
 *    unstable eigenvalues at each point, the regions of the scan grid with
 *    their number of unstable eigenvalues, and the places where a curve
 *    could not be followed;
 *  - closed form (models whose extension table gives one in this plane,
 *    model_ext.h, e.g. somieski's (V, k) and (V, e) planes of docs/model.md s. 3):
 *    the boundary's y values at `closed_points` evenly spaced x values,
 *    including the closed form's roots that are no boundary points (flagged
 *    valid = 0). It is the independent check of the numerical method.
 *
 *   shm_boundary_study_options o = shm_boundary_study_options_default();
 *   o.x = shm_model_role(m, SHM_ROLE_SPEED); o.x_lo = 1; o.x_hi = 90;
 *   o.y = shm_model_role(m, SHM_ROLE_TORSION_DAMPING); o.y_lo = -60; o.y_hi = 10;
 *   o.family_param = ...; o.family = values; o.n_family = 5;
 *   shm_boundary_study_result *r = NULL;
 *   if (shm_boundary_study_run(ps, &o, &r, &err) == SHM_OK) {
 *     ... r->family[f].trace.branch[b].pt[i] ...
 *     shm_boundary_study_write_csv(r, ps, &o, "boundary.csv", &err);
 *   }
 *   shm_boundary_study_free(r);
 *
 * Units: every parameter value in the options and the result is SI (the
 * model's p[] units: angles in rad); omega in rad/s. The CSV writes display
 * units (shm_param_to_display), as the command line does.
 *
 * Ownership: the result belongs to the caller (shm_boundary_study_free); it
 * does not point into the options or the parameter set, except for the
 * static texts of the model's closed form (closed_formula, points' note).
 * Across machines: under MPI (shimmy/distribute.h) every rank calls
 * shm_boundary_study_run alike; the numerical method's family values are
 * spread over the ranks and only rank 0's result is complete (the closed
 * form, milliseconds of work, is computed on every rank).
 *
 * Thread safety: as every study (study.h): the families run in parallel on
 * control.threads threads, each family's computation is sequential, so the
 * numbers are the same whatever the thread count; the study does not modify
 * ps and may run concurrently with other studies. */
#ifndef SHIMMY_STUDY_BOUNDARY_H
#define SHIMMY_STUDY_BOUNDARY_H

#include <stddef.h>

#include "shimmy/boundary.h"
#include "shimmy/model.h"
#include "shimmy/params.h"
#include "shimmy/status.h"
#include "shimmy/study.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A parameter index left unset (see x, y and family_param). */
#define SHM_BOUNDARY_STUDY_UNSET ((size_t)-1)

/* The most family values. */
#define SHM_BOUNDARY_STUDY_MAX_FAMILY 1000

typedef struct {
  /* The plane: parameter indices, distinct. Default UNSET: x the model's
   * forward speed (SHM_ROLE_SPEED), y its torsional damping
   * (SHM_ROLE_TORSION_DAMPING); a model without the role is refused. */
  size_t x, y;
  /* The box, SI, lo < hi inside the parameters' valid ranges. Default NAN:
   * the gear's value v -+ |v| (the value +- 100 %; -1 and 1 where v = 0). */
  double x_lo, x_hi, y_lo, y_hi;
  /* 1 (default): a box end exactly on an open bound of its parameter's range
   * (V = 0 where V > 0) moves inside by 1e-3 of the range, with a note in
   * the result; 0: such an end is an error. */
  int clip_open_ends;
  /* The family: parameter index (not x or y) and its n_family values (SI,
   * at most SHM_BOUNDARY_STUDY_MAX_FAMILY, each in the valid range); one
   * curve set per value. Default UNSET, NULL, 0: no family, one curve set
   * at the gear's own value. Derived parameters follow the family, x and y
   * (kappa follows Fz unless it was set; params.h). */
  size_t family_param;
  size_t n_family;
  const double *family;
  /* 0 (default): the numerical method; 1: the model's closed form in the
   * plane (SHM_EINVAL if it has none there). */
  int closed_form;
  /* Closed form: the x values sampled, evenly over [x_lo, x_hi] with both
   * ends, >= 2. Default 401. */
  size_t closed_points;
  /* Numerical method: the tracing settings of boundary.h (scan grid, steps,
   * Newton tolerance, which kinds). Default shm_boundary_options_default
   * (scan 41 x 41, step_max 0.005 box-scaled, both kinds). */
  shm_boundary_options trace;
  shm_study_control control; /* threads over families, progress (study.h) */
} shm_boundary_study_options;

shm_boundary_study_options shm_boundary_study_options_default(void);

/* A point of the closed form at one sampled x. */
typedef struct {
  double x, y;           /* SI */
  double omega;          /* rad/s; 0 on real-root curves and where valid = 0 */
  shm_boundary_kind kind;
  int branch;            /* the curve (1, 2, ...), the model's numbering */
  int valid;             /* 1: a boundary point; 0: a root that is none */
  int in_box;            /* 1: y_lo <= y <= y_hi */
  const char *note;      /* the model's static sentence for the point */
} shm_boundary_closed_point;

/* The curves of one family value. */
typedef struct {
  double value; /* the family parameter's value, SI; NAN without a family */
  /* Numerical method: every branch with its points (x, y SI, omega, normal
   * toward the more unstable side, unstable counts on both sides), the
   * regions, the failures (where a curve could not be followed; the study
   * still succeeds), the scan grid and the statistics: boundary.h's
   * shm_boundary_result. All zero for the closed form. */
  shm_boundary_result trace;
  /* Closed form: the points at every sampled x in increasing x, the model's
   * points at one x in branch order. 0, NULL for the numerical method. */
  size_t n_closed;
  shm_boundary_closed_point *closed;
} shm_boundary_study_family;

typedef struct {
  int closed_form;  /* the method used (options.closed_form) */
  size_t x, y;      /* the plane's parameter indices (defaults resolved) */
  double x_lo, x_hi, y_lo, y_hi; /* the box used, SI (after clipping) */
  /* The clipping notes of x and y ("" if no end moved), e.g. "V must be
   * > 0 (m/s); the box is clipped to V = 0.09:90" (display units). */
  char note[2][400];
  size_t family_param; /* UNSET: no family */
  size_t n_family;     /* family values, >= 1 (1 without a family) */
  shm_boundary_study_family *family; /* [n_family], in the options' order */
  const char *closed_formula; /* closed form: the equations (static), else NULL */
} shm_boundary_study_result;

/* Run the study. SHM_OK with *out set; else *out stays NULL and err names
 * the input: SHM_EINVAL (bad indices, family on the x or y axis, too many
 * family values, no closed form in the plane, a model without a default
 * role), SHM_ERANGE (box or family value outside the valid range, inverted
 * or empty box, closed_points < 2), the first failing family's error
 * ("at NAME = VALUE: ..."), SHM_ENOMEM, SHM_ECANCELED. */
shm_status shm_boundary_study_run(const shm_params *ps, const shm_boundary_study_options *o,
                                  shm_boundary_study_result **out, shm_error *err);

void shm_boundary_study_free(shm_boundary_study_result *r); /* NULL-safe */

/* The CSV `shimmy boundary` writes (path NULL: standard output; written
 * atomically, with provenance), from the result and the options and
 * parameter set it was run with. Columns: family (display value, empty
 * without a family), kind, branch, point, the x and y parameters (display
 * units), omega; then normal_x, normal_y, n_unstable_lo, n_unstable_hi
 * (numerical) or valid, in_box, note (closed form). Comment lines: the box,
 * the notes, the family, each branch's ends, the regions, the failures and
 * the statistics. */
shm_status shm_boundary_study_write_csv(const shm_boundary_study_result *r, const shm_params *ps,
                                        const shm_boundary_study_options *o, const char *path,
                                        shm_error *err);

/* An end of [*lo, *hi] (SI) of parameter `param` of m that sits exactly on
 * an open bound of the parameter's range moves inside by 1e-3 of the range
 * (clip_open_ends above). Returns which moved: 1 the lower end, 2 the
 * upper, 3 both, 0 neither. */
int shm_boundary_clip_axis(const shm_model *m, size_t param, double *lo, double *hi);

#ifdef __cplusplus
}
#endif
#endif
