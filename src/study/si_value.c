/* si_value.c: an SI option value against its parameter's range (si_value.h). */
#include "si_value.h"

#include <float.h>

#include "shimmy/params.h"

shm_status shm_study_check_si(const shm_model *m, size_t param, double si, shm_error *err) {
  const double d = shm_param_to_display(m, param, si);
  if (shm_param_check_value(m, param, d, NULL) == SHM_OK ||
      shm_param_check_value(m, param, d * (1.0 - 4.0 * DBL_EPSILON), NULL) == SHM_OK ||
      shm_param_check_value(m, param, d * (1.0 + 4.0 * DBL_EPSILON), NULL) == SHM_OK)
    return SHM_OK;
  return shm_param_check_value(m, param, d, err);
}
