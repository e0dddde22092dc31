/* model_ext.h: the optional extension table of a model descriptor.
 *
 * Some models know more about themselves than the general analyses can
 * compute: closed forms of their stability boundaries, for instance, which
 * are an independent check of the numerical route. A model offers them
 * through shm_model.ext (model.h), a pointer to a constant table of this
 * type, or NULL when it has none. Analyses ask the table instead of testing
 * the model's name, so that a model added later with the same knowledge is
 * used the same way.
 *
 * Every member is optional: NULL (or a count of 0) means the model does not
 * give it, and every user of the table must treat it so.
 *
 * Thread safety: the table is constant and its functions are pure (no
 * state, no allocation); call them from any thread. */
#ifndef SHIMMY_MODEL_EXT_H
#define SHIMMY_MODEL_EXT_H

#include <stddef.h>

#include "shimmy/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* --- Closed-form stability boundaries ------------------------------------ *
 * A boundary in the plane of two parameters (x, y) is where the linearised
 * model has an eigenvalue lambda = i omega (a complex pair crosses the
 * imaginary axis) or lambda = 0 (a real root crosses), as in boundary.h. A
 * closed form gives, at one value of x (and every other parameter), the
 * values of y on the boundary. */

/* One point of a closed-form boundary at the x of the parameter array. */
typedef struct {
  double y;         /* the y parameter on the boundary, SI */
  double omega;     /* crossing frequency [rad/s]; 0 on a real-root curve
                       and where valid = 0 */
  int real_root;    /* 1: a lambda = 0 curve; 0: a lambda = i omega curve */
  int branch;       /* which curve of the plane (1, 2, ...): the same curve
                       has the same number at every x */
  int valid;        /* 1: a boundary point; 0: a root of the closed form
                       that is no boundary point (note says why) */
  const char *note; /* what the point is, a static sentence */
} shm_closed_boundary_point;

/* The closed form in one plane. */
typedef struct {
  shm_role x, y;           /* the plane's parameters, by role (model.h) */
  const char *formula;     /* the equations solved, for the output's
                              provenance, e.g. "closed form: b1 k^2 + b2 k +
                              b3 = 0" */
  size_t max_points;       /* the most points `points` gives at one x */
  /* The boundary points at the parameters p (SI, every parameter set, x
   * among them), in increasing branch order, into out[max_points]; returns
   * how many (0: the boundary does not cross this x). */
  size_t (*points)(const double *p, shm_closed_boundary_point *out);
} shm_closed_boundary_plane;

/* The extension table. Members are added here as analyses come to need
 * more model-specific knowledge (e.g. the model's block-diagram text for
 * the report, the published statements its validation table compares
 * against); descriptors written with designated initialisers leave the
 * members they do not name NULL or 0, i.e. absent. */
struct shm_model_ext {
  /* Closed-form stability boundaries, one entry per plane; 0 and NULL:
   * none. */
  size_t n_closed_boundaries;
  const shm_closed_boundary_plane *closed_boundaries;

  /* The report's text of the model's describing-function loop (its block
   * diagram in words), an HTML paragraph; NULL: none. */
  const char *df_block_diagram_html;

  /* The report's run of the model's scenario (models with an `initial`
   * start): the variables drawn (a --plot-vars list), what they are (for the
   * caption), and the published case as NAME=VALUE assignments separated by
   * spaces (display units); NULL: the report's defaults. */
  const char *scenario_plot_vars;
  const char *scenario_vars_text;
  const char *scenario_paper_case;

  /* The publication whose statements the report's validation checks for
   * the model at its defaults (its nominal gear), as a citation; NULL: none
   * (the validation then compares the methods only). */
  const char *paper_reference;
};

/* The model's closed form in the plane of parameters (x, y) (indices), or
 * NULL if it has none there (or no extension table). */
const shm_closed_boundary_plane *shm_model_closed_boundary(const shm_model *m, size_t x,
                                                           size_t y);

#ifdef __cplusplus
}
#endif
#endif
