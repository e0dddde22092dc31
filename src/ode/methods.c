/* methods.c: the registry of integration methods. Add a method here. */
#include <math.h>
#include <string.h>

#include "ode/method.h"

static const shm_ode_method *const methods[] = {
    &shm_ode_dopri5, /* first = default */
    &shm_ode_dop853,
    &shm_ode_taylor,
    &shm_ode_cvode_bdf,
    &shm_ode_cvode_adams,
};

size_t shm_ode_method_count(void) { return sizeof methods / sizeof methods[0]; }

const shm_ode_method *shm_ode_method_at(size_t i) {
  return i < shm_ode_method_count() ? methods[i] : NULL;
}

const shm_ode_method *shm_ode_method_find(const char *name) {
  for (size_t i = 0; name && i < shm_ode_method_count(); i++)
    if (strcmp(methods[i]->name, name) == 0)
      return methods[i];
  return NULL;
}

const shm_ode_method *shm_ode_method_default(void) { return methods[0]; }

const char *shm_ode_method_name(const shm_ode_method *m) { return m ? m->name : NULL; }

const char *shm_ode_method_description(const shm_ode_method *m) {
  return m ? m->description : NULL;
}

int shm_ode_method_needs_series(const shm_ode_method *m) { return m ? m->needs_series : 0; }

int shm_ode_all_finite(const double *x, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}
