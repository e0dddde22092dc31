/* jacobian.c: Jacobian of a model, analytic or by central differences. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "shimmy/linear.h"

#define MAX_STATES 64

shm_status shm_jacobian_fd(const shm_model *model, const double *p, double t, const double *x,
                           unsigned mode, double *J, shm_error *err) {
  const size_t n = model->n_states;
  if (n > MAX_STATES)
    return shm_error_set(err, SHM_EINVAL, "model '%s' has more than %d states", model->name,
                         MAX_STATES);
  double xp[MAX_STATES], fp[MAX_STATES], fm[MAX_STATES];
  const double scale = cbrt(DBL_EPSILON);
  for (size_t j = 0; j < n; j++) {
    for (size_t i = 0; i < n; i++)
      xp[i] = x[i];
    const double h = scale * fmax(1.0, fabs(x[j]));
    xp[j] = x[j] + h;
    const int s1 = model->rhs(t, xp, fp, p, mode, model->user);
    xp[j] = x[j] - h;
    const int s2 = model->rhs(t, xp, fm, p, mode, model->user);
    if (s1 || s2)
      return shm_error_set(err, SHM_ERHS, "model '%s': right-hand side failed at t = %g",
                           model->name, t);
    const double dx = (x[j] + h) - (x[j] - h);
    for (size_t i = 0; i < n; i++)
      J[i * n + j] = (fp[i] - fm[i]) / dx;
  }
  return SHM_OK;
}

shm_status shm_jacobian(const shm_model *model, const double *p, double t, const double *x,
                        unsigned mode, double *J, shm_error *err) {
  if (!model->jacobian)
    return shm_jacobian_fd(model, p, t, x, mode, J, err);
  if (model->jacobian(t, x, J, p, mode, model->user) != 0)
    return shm_error_set(err, SHM_ERHS, "model '%s': Jacobian failed at t = %g", model->name, t);
  return SHM_OK;
}
