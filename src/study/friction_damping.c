/* friction_damping.c: the friction-aware damping needed up to a speed
 * (shimmy/study_critical.h, friction_q).
 *
 * With dry friction Md the rest state is a stick set that holds every
 * disturbance inside the unstable inner cycle, and the cycles of the
 * friction-induced family exist from their fold speed V_fold(k) up
 * (docs/friction.md: the inner and the outer cycle meet at the fold, above
 * the frictionless Hopf speed). The damping needed for no cycle up to V_max
 * is the k with V_fold(k) = V_max, i.e. the damping at which a cycle first
 * exists at V_max: bisection on "a cycle settles from the large
 * disturbance at V_max" between the linear answer (the Hopf point at V_max,
 * where the friction cycle does not exist yet) and a weaker damping where it
 * does. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "friction_damping.h"
#include "shimmy/study_cycles.h"

/* 1 if a cycle settles from the large disturbance at speed v and damping q
 * (SI), 0 if not, -1 on a failure (message in err); its frequency into
 * *omega. */
static int cycle_at(const shm_params *ps, size_t speed, double v, size_t damping, double q,
                    double *omega, shm_error *err) {
  shm_params *c = shm_params_clone(ps, err);
  if (!c)
    return -1;
  const shm_model *m = ps->model;
  int res = -1;
  if (shm_params_set(c, m->params[speed].name, shm_param_to_display(m, speed, v), "friction",
                     err) == SHM_OK &&
      shm_params_set(c, m->params[damping].name, shm_param_to_display(m, damping, q),
                     "friction", err) == SHM_OK &&
      shm_params_finish(c, err) == SHM_OK) {
    shm_cycles_options o = shm_cycles_options_default();
    o.starts = SHM_CYCLES_START_LARGE;
    o.control.threads = 1;
    shm_cycles_result *r = NULL;
    if (shm_cycles_run(c, &o, &r, err) == SHM_OK) {
      if (r->status[0] == SHM_OK) {
        res = r->outcome[0] == SHM_SETTLE_CYCLE;
        *omega = r->omega[0];
      } else {
        shm_error_set(err, r->status[0], "%s", r->message[0] ? r->message[0] : "failed");
      }
    }
    shm_cycles_free(r);
  }
  shm_params_destroy(c);
  return res;
}

void critical_friction_damping(const shm_params *ps, shm_critical_result *r) {
  const shm_model *m = ps->model;
  const long f = shm_model_role(m, SHM_ROLE_FRICTION_MOMENT);
  const shm_role_binding *b = shm_model_role_binding(m, SHM_ROLE_TORSION_DAMPING);
  r->friction_q = r->friction_omega = NAN;
  if (f < 0 || !(ps->value[f] > 0.0) || !b || shm_model_role(m, SHM_ROLE_TORSION_DAMPING) !=
                                                   (long)r->param)
    return;
  r->friction_applies = 1;
  if (r->n_intervals == 0) {
    snprintf(r->friction_note, sizeof r->friction_note,
             "no linear answer to start the friction-aware one from");
    return;
  }
  /* The linear answer's end on the side of less damping (sign -1: larger
   * values damp less) and the direction of less damping. */
  const int up = b->sign < 0;
  const shm_stable_end *e = up ? &r->interval[r->n_intervals - 1].hi : &r->interval[0].lo;
  if (!e->critical) {
    snprintf(r->friction_note, sizeof r->friction_note,
             "the linear answer ends at the search range, not at a boundary");
    return;
  }
  const double limit = up ? r->hi : r->lo, dir = up ? 1.0 : -1.0;
  const double scale = fmax(fabs(e->q), 1.0), tol = 1e-4 * scale;
  double lo = e->q, hi = NAN, omega = NAN, w;
  shm_error err;
  /* Bracket (steps doubling from the linear answer until a cycle appears),
   * then bisect; lo has no cycle, hi has one. */
  for (double step = 0.02 * scale; isnan(hi) || fabs(hi - lo) > tol; step *= 2.0) {
    const int bracketing = isnan(hi);
    double q = bracketing ? e->q + dir * step : 0.5 * (lo + hi);
    if (bracketing && (q - limit) * dir > 0)
      q = limit;
    const int c = cycle_at(ps, r->require_param, r->require_hi, r->param, q, &w, &err);
    if (c < 0) {
      snprintf(r->friction_note, sizeof r->friction_note, "failed: %s", err.msg);
      return;
    }
    if (c) {
      hi = q;
      omega = w;
    } else if (bracketing && q == limit) {
      snprintf(r->friction_note, sizeof r->friction_note,
               "no friction-induced cycle at %s = %.10g up to the end of the search range",
               m->params[r->require_param].name,
               shm_param_to_display(m, r->require_param, r->require_hi));
      return;
    } else {
      lo = q;
    }
  }
  r->friction_q = lo;
  r->friction_omega = omega;
  snprintf(r->friction_note, sizeof r->friction_note,
           "the fold of the friction-induced cycles reaches %s = %.10g at %s = %.10g (a cycle "
           "from the large disturbance for less damping)",
           m->params[r->require_param].name,
           shm_param_to_display(m, r->require_param, r->require_hi), m->params[r->param].name,
           shm_param_to_display(m, r->param, lo));
}
