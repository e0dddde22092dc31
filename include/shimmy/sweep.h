/* sweep.h: parameter sweeps and families on the command line.
 *
 * A sweep is "NAME=START:STOP:N" (N points, both ends included; N = 1 gives
 * START) or "NAME=V1,V2,..." (values in display units). Each value is checked
 * against the parameter's range before any work is done. */
#ifndef SHIMMY_SWEEP_H
#define SHIMMY_SWEEP_H

#include <stddef.h>

#include "shimmy/model.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most points one sweep may have. */
#define SHM_SWEEP_MAX_POINTS 10000000

typedef struct {
  size_t param;   /* parameter index in the model */
  size_t n;       /* number of values */
  double *value;  /* [n] SI */
  char spec[128]; /* the text it was parsed from */
} shm_sweep;

/* Parse `spec` for `model`; `what` names the option in messages ("--sweep").
 * On success the caller frees with shm_sweep_free. */
shm_status shm_sweep_parse(const shm_model *model, const char *spec, const char *what,
                           shm_sweep *sw, shm_error *err);

/* The sweeps "NAME=START:STOP:N" and "NAME=V1,V2,..." of parameter `param`
 * built from numbers (display units), with the same values and checks as
 * their parsed text; spec gets the numbers with 17 digits (a caller that
 * shows the sweep may write its own text there). Freed with shm_sweep_free. */
shm_status shm_sweep_linear(const shm_model *model, size_t param, double start, double stop,
                            size_t n, shm_sweep *sw, shm_error *err);
shm_status shm_sweep_list(const shm_model *model, size_t param, size_t n, const double *values,
                          shm_sweep *sw, shm_error *err);

/* Parse "NAME=START:STOP" (a range without a count), as in --x V=0:180. */
shm_status shm_range_parse(const shm_model *model, const char *spec, const char *what,
                           size_t *param, double *lo_si, double *hi_si, shm_error *err);

void shm_sweep_free(shm_sweep *sw); /* frees sw->value; NULL-safe */

/* Point k (0 <= k < product of the n) of the grid spanned by n sweeps, the
 * first varying fastest: the swept parameters' indices and SI values. */
void shm_sweep_grid_point(const shm_sweep *sweeps, size_t n, size_t k, size_t *idx, double *si);

#ifdef __cplusplus
}
#endif
#endif
