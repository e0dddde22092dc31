/* hold_speed.c: the parameter that makes the speed change with time, held
 * at 0 for the limit-cycle studies (hold_speed.h). */
#include "study/hold_speed.h"

#include <stdio.h>
#include <stdlib.h>

#include "shimmy/csv.h"

long shm_hold_speed(const shm_params *ps, const shm_sweep *sweeps, size_t n_sweeps, char **note) {
  *note = NULL;
  const shm_model *m = ps->model;
  const long held = shm_model_role(m, SHM_ROLE_SPEED_RATE);
  if (held < 0 || ps->value[held] == 0.0)
    return -1;
  for (size_t s = 0; s < n_sweeps; s++)
    if (sweeps[s].param == (size_t)held)
      return -1;
  const size_t ih = (size_t)held;
  char v[40];
  shm_format_double(v, sizeof v, shm_param_to_display(m, ih, ps->value[ih]));
  static const char fmt[] =
      "%s = %s %s (the %s) is held at 0 for these limit cycles: with the speed changing "
      "with time the model is not autonomous and has no limit cycle (--set %s=0 says so "
      "and drops this note)";
  const char *name = m->params[ih].name, *role = shm_role_label(SHM_ROLE_SPEED_RATE);
  const int len = snprintf(NULL, 0, fmt, name, v, m->params[ih].unit, role, name);
  *note = len > 0 ? malloc((size_t)len + 1) : NULL;
  if (*note)
    snprintf(*note, (size_t)len + 1, fmt, name, v, m->params[ih].unit, role, name);
  return held;
}
