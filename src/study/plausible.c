/* plausible.c: the findings of shimmy/plausible.h.
 *
 * Signs: a role binding's sign relates the model's value to the physical
 * quantity (model.h): physical = sign * value, with a restoring stiffness, a
 * damping and a tread-width damping positive. Static divergence: the
 * linearised gear x' = J x at the equilibrium (linear.h, shm_linear_eig) has
 * a real eigenvalue lambda > 0, so a disturbance grows as exp(lambda t)
 * without oscillating (the real-root boundary of docs/model.md s. 3). */
#include "shimmy/plausible.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "shimmy/linear.h"

#define DEG (M_PI / 180.0)

static void add(shm_plausibility *out, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void add(shm_plausibility *out, const char *fmt, ...) {
  if (out->n == SHM_PLAUSIBLE_MAX)
    return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(out->text[out->n++], SHM_PLAUSIBLE_TEXT, fmt, ap);
  va_end(ap);
}

/* The display value of parameter i, to 10 digits (no float noise). */
static void value_text(const shm_params *ps, size_t i, char num[32]) {
  snprintf(num, 32, "%.10g", shm_param_to_display(ps->model, i, ps->value[i]));
}

/* A role whose physical value must not be negative. */
static void check_sign(const shm_params *ps, shm_role role, const char *what,
                       shm_plausibility *out) {
  const shm_model *m = ps->model;
  const shm_role_binding *b = shm_model_role_binding(m, role);
  const long i = shm_model_role(m, role);
  if (!b || i < 0 || !(b->sign * ps->value[i] < 0.0))
    return;
  const shm_param_info *pi = &m->params[i];
  char num[32], opp[32];
  value_text(ps, (size_t)i, num);
  snprintf(opp, sizeof opp, "%.10g", -shm_param_to_display(m, (size_t)i, ps->value[i]));
  add(out,
      "%s = %s %s: %s; model %s writes the %s %s (%s), so %s = %s is probably meant",
      pi->name, num, pi->unit, what, m->name, shm_role_label(role),
      b->sign < 0 ? "negative when it restores or damps" : "positive when it restores or damps",
      b->sign < 0 ? "the sign of Somieski 1997; 'shimmy params' states the convention"
                  : "'shimmy params' states the convention",
      pi->name, opp);
}

static void check_divergence(const shm_params *ps, shm_plausibility *out) {
  const shm_model *m = ps->model;
  const size_t n = m->n_states;
  double *re = malloc(2 * n * sizeof *re);
  if (!re)
    return;
  double *im = re + n;
  shm_error err;
  if (shm_linear_eig(m, ps->value, re, im, &err) == SHM_OK) {
    double scale = 0.0, worst = 0.0;
    for (size_t j = 0; j < n; j++)
      scale = fmax(scale, hypot(re[j], im[j]));
    for (size_t j = 0; j < n; j++)
      if (im[j] == 0.0 && re[j] > 1e-9 * scale)
        worst = fmax(worst, re[j]);
    if (worst > 0.0) {
      char at[160] = "";
      const long v = shm_model_role(m, SHM_ROLE_SPEED);
      if (v >= 0) {
        char num[32];
        value_text(ps, (size_t)v, num);
        snprintf(at, sizeof at, " at %s = %s %s", m->params[v].name, num, m->params[v].unit);
      }
      char lam[32];
      snprintf(lam, sizeof lam, "%.4g", worst);
      add(out,
          "the gear is statically divergent%s: the linearised gear has a real eigenvalue "
          "%s 1/s > 0 (a disturbance grows without oscillating); check the signs of the "
          "stiffnesses ('shimmy params --model %s' states the model's convention)",
          at, lam, m->name);
    }
  }
  free(re);
}

void shm_params_plausibility(const shm_params *ps, shm_plausibility *out) {
  out->n = 0;
  if (!ps || !ps->model)
    return;
  const shm_model *m = ps->model;
  check_sign(ps, SHM_ROLE_TORSION_STIFFNESS,
             "a destabilising torsional stiffness (it turns the wheel away from centre)", out);
  check_sign(ps, SHM_ROLE_TORSION_DAMPING, "a negative torsional damping (it feeds energy in)",
             out);
  check_sign(ps, SHM_ROLE_TREAD_DAMPING,
             "a negative tread-width damping of the tyre (it feeds energy in)", out);
  const long d = shm_model_role(m, SHM_ROLE_SATURATION_SLIP);
  if (d >= 0 && ps->value[d] < 1.0 * DEG) {
    char num[32];
    value_text(ps, (size_t)d, num);
    add(out,
        "%s = %s %s: a %s below 1 deg is not a tyre's (they saturate at about 5 to 15 deg); "
        "is it typed in rad? (the tyre-law angles are in degrees)",
        m->params[d].name, num, m->params[d].unit, shm_role_label(SHM_ROLE_SATURATION_SLIP));
  }
  check_divergence(ps, out);
}
