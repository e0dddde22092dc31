/* model_df.c: describing functions of a model's listed nonlinearities
 * (model.h, shm_nonlinearity): the closed form where the model gives one,
 * else the numerical projection of its static law split at its kinks. */
#include <math.h>

#include "shimmy/df.h"

typedef struct {
  const shm_nonlinearity *nl;
  const double *p;
  void *user; /* the model's */
} law_ctx;

static double law_at(double u, const void *user) {
  const law_ctx *c = user;
  return c->nl->law(u, c->p, c->user);
}

static shm_status check_index(const shm_model *model, size_t j, double A, shm_error *err) {
  if (j >= model->n_nonlin)
    return shm_error_set(err, SHM_EINVAL, "model '%s' has %zu nonlinearities, not %zu",
                         model->name, model->n_nonlin, j + 1);
  if (!(A >= 0.0) || !isfinite(A))
    return shm_error_set(err, SHM_ERANGE,
                         "describing function of %s: amplitude %g must be >= 0 and finite",
                         model->nonlin[j].name, A);
  return SHM_OK;
}

/* The slope at 0 by a symmetric difference quotient, for A = 0. */
static double slope_at_zero(const shm_nonlinearity *nl, const double *p, void *user) {
  const double h = 1e-7 * (nl->amp_max > 0 ? nl->amp_max : 1.0);
  return (nl->law(h, p, user) - nl->law(-h, p, user)) / (2.0 * h);
}

shm_status shm_df_model_project(const shm_model *model, size_t j, const double *p, double A,
                                double *N, shm_error *err) {
  shm_status st = check_index(model, j, A, err);
  if (st != SHM_OK)
    return st;
  const shm_nonlinearity *nl = &model->nonlin[j];
  if (A == 0.0) {
    *N = slope_at_zero(nl, p, model->user);
    return SHM_OK;
  }
  double kinks[SHM_NL_MAX_KINKS];
  const size_t nk = nl->kinks ? nl->kinks(p, kinks, model->user) : 0;
  law_ctx c = {nl, p, model->user};
  return shm_df_project(law_at, &c, A, nk, kinks, N, err);
}

shm_status shm_df_model_exact(const shm_model *model, size_t j, const double *p, double A,
                              double *N, shm_error *err) {
  shm_status st = check_index(model, j, A, err);
  if (st != SHM_OK)
    return st;
  if (!model->nonlin[j].describing)
    return shm_df_model_project(model, j, p, A, N, err);
  *N = model->nonlin[j].describing(A, p, model->user);
  if (!isfinite(*N))
    return shm_error_set(err, SHM_ERANGE, "describing function of %s is not finite at A = %g",
                         model->nonlin[j].name, A);
  return SHM_OK;
}

int shm_df_model_finite_at_zero(const shm_model *model, size_t j, const double *p) {
  double N0;
  return shm_df_model_exact(model, j, p, 0.0, &N0, NULL) == SHM_OK;
}

typedef struct {
  const shm_model *model;
  const double *p;
  size_t j;
} exact_ctx;

/* N_j(A), NaN where it fails (the fit then reports the non-finite sample). */
static double exact_at(double A, const void *user) {
  const exact_ctx *c = user;
  double N = NAN;
  shm_df_model_exact(c->model, c->j, c->p, A, &N, NULL);
  return N;
}

shm_status shm_df_model_poly_fit(const shm_model *model, size_t j, const double *p,
                                 const shm_df_fit_options *opt, shm_df_poly *poly,
                                 shm_error *err) {
  const exact_ctx c = {model, p, j};
  return shm_df_poly_fit(exact_at, &c, opt, poly, err);
}
