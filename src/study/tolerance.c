/* tolerance.c: the summary of a tolerance study (shimmy/study_batch.h):
 * probability of shimmy with its Wilson interval, and the parameters'
 * Spearman rank correlations with max Re lambda and the critical speed
 * (formulas in shimmy/sample.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/sample.h"
#include "shimmy/study_batch.h"

shm_status shm_tolerance_summarize(const shm_batch_result *r, const shm_batch_options *o,
                                   double z, shm_tolerance_summary *s, shm_error *err) {
  memset(s, 0, sizeof *s);
  if (o->n_columns > SHM_TOLERANCE_MAX_PARAMS)
    return shm_error_set(err, SHM_EINVAL, "tolerance: at most %d sampled parameters",
                         SHM_TOLERANCE_MAX_PARAMS);
  if (!(z > 0))
    return shm_error_set(err, SHM_EINVAL, "tolerance: z must be > 0");
  const size_t n = r->n_gears;
  double *x = malloc(3 * (n ? n : 1) * sizeof *x);
  if (!x)
    return shm_error_set(err, SHM_ENOMEM, "tolerance: out of memory");
  double *re = x + n, *vc = x + 2 * n;
  for (size_t i = 0; i < n; i++) {
    const shm_batch_gear *g = &r->gear[i];
    const int ok = g->computed && g->status == SHM_OK;
    if (g->computed && !ok)
      s->n_failed++;
    if (ok) {
      s->n++;
      s->n_unstable += g->unstable != 0;
    }
    re[i] = ok ? g->max_re : NAN;
    vc[i] = ok ? g->v_crit : NAN;
  }
  if (s->n == 0) {
    free(x);
    return shm_error_set(err, SHM_EINVAL, "tolerance: no gear was computed without failure");
  }
  s->z = z;
  s->p = (double)s->n_unstable / (double)s->n;
  shm_wilson_interval(s->n_unstable, s->n, z, &s->p_lo, &s->p_hi);
  s->n_params = o->n_columns;
  for (size_t j = 0; j < o->n_columns; j++) {
    s->param[j] = o->column[j];
    for (size_t i = 0; i < n; i++)
      x[i] = o->value[i * o->n_columns + j];
    s->rho_max_re[j] = shm_spearman(x, re, n);
    s->rho_v_crit[j] = shm_spearman(x, vc, n);
    s->order[j] = j;
  }
  /* insertion sort by |rho_max_re| descending (NAN last), stable */
  for (size_t a = 1; a < s->n_params; a++) {
    const size_t t = s->order[a];
    const double key = isnan(s->rho_max_re[t]) ? -1 : fabs(s->rho_max_re[t]);
    size_t b = a;
    while (b > 0) {
      const size_t u = s->order[b - 1];
      const double ku = isnan(s->rho_max_re[u]) ? -1 : fabs(s->rho_max_re[u]);
      if (ku >= key)
        break;
      s->order[b] = u;
      b--;
    }
    s->order[b] = t;
  }
  free(x);
  return SHM_OK;
}
