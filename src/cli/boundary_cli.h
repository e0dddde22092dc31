/* boundary_cli.h: what `shimmy boundary` and `shimmy critical` share (CLI only). */
#ifndef SHIMMY_CLI_BOUNDARY_H
#define SHIMMY_CLI_BOUNDARY_H

#include <stddef.h>

#include "cli.h"
#include "shimmy/boundary.h"
#include "shimmy/study_boundary.h"

/* Parse "NAME=MIN:MAX" for a box axis (SI into lo, hi). An end that sits
 * exactly on an open bound of the parameter's range (V=0 with V > 0) is moved
 * inside by 1e-3 of the range, and a note is written into `note` (else ""). Any
 * other end outside the valid range is an error. Returns CLI_OK or CLI_USAGE
 * (printed). */
int cli_box_axis(const shm_model *m, const char *spec, const char *what, size_t *param,
                 double *lo, double *hi, char *note, size_t note_len);

/* One family's boundary curves for the figure. */
typedef struct {
  const char *label; /* legend entry, e.g. "c = -50000" */
  const shm_boundary_result *res;
} cli_boundary_family;

/* The boundary figure: every family's curves in one panel (real-root curves
 * dashed), short ticks toward the more unstable side, and for a single family
 * the regions' numbers of unstable eigenvalues. Returns CLI_OK or prints. */
int cli_plot_boundary(const char *path, const shm_model *m, size_t xp, size_t yp,
                      const double *box, size_t n_fam, const cli_boundary_family *fam,
                      const char *title);

/* The figure of a numerical boundary study's result (every family, labelled
 * by its value), as `shimmy boundary --plot` draws it. */
int cli_plot_boundary_study(const char *path, const shm_model *m,
                            const shm_boundary_study_result *r);

/* Closed-form curves of the figure: n_curves polylines (NaN breaks). */
typedef struct {
  const char *label;
  size_t n;
  const double *x, *y; /* display units */
} cli_curve;
int cli_plot_curves(const char *path, const shm_model *m, size_t xp, size_t yp, const double *box,
                    size_t n, const cli_curve *curves, const char *title);

#endif
