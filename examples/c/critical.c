/* critical.c: two design answers for Somieski's nose gear from its
 * linearisation (include/shimmy/study_critical.h):
 *   1. the critical speed: the forward speed V at which the straight run
 *      loses stability (an eigenvalue pair crosses the imaginary axis), at
 *      the nominal damping k = -10 N m s/rad;
 *   2. the damping needed: the values of k for which the gear is stable at
 *      every speed from 5 to 100 m/s.
 *
 *   cc critical.c $(pkg-config --cflags --libs shimmy) -o critical && ./critical */
#include <stdio.h>

#include <shimmy/shimmy.h>

int main(void) {
  shm_error err;
  shm_params *ps = shm_params_create(shm_model_find("somieski"), &err);
  if (!ps || shm_params_finish(ps, &err) != SHM_OK) {
    fprintf(stderr, "critical: %s\n", err.msg);
    shm_params_destroy(ps);
    return 1;
  }
  const size_t V = (size_t)shm_model_role(ps->model, SHM_ROLE_SPEED);
  const size_t k = (size_t)shm_model_role(ps->model, SHM_ROLE_TORSION_DAMPING);
  int rc = 0;

  /* 1. Every speed in (0, 180] m/s where stability changes. */
  shm_critical_options o = shm_critical_options_default();
  o.question = SHM_CRITICAL_CROSSINGS;
  o.param = V;
  o.lo = 0.1;
  o.hi = 180;
  shm_critical_result *r = NULL;
  if (shm_critical_run(ps, &o, &r, &err) == SHM_OK) {
    printf("at k = %g N m s/rad:\n", ps->value[k]);
    for (size_t j = 0; j < r->n_crossings; j++)
      printf("  critical speed V = %.12f m/s, shimmy at omega = %.9f rad/s (%s)\n",
             r->crossing[j].value, r->crossing[j].omega, shm_crossing_change(&r->crossing[j]));
  } else {
    fprintf(stderr, "critical: %s\n", err.msg);
    rc = 1;
  }
  shm_critical_free(r);

  /* 2. The k in [-200, 50] N m s/rad stable at every V in [5, 100] m/s. */
  o = shm_critical_options_default();
  o.question = SHM_CRITICAL_REQUIRE_STABLE;
  o.param = k;
  o.lo = -200;
  o.hi = 50;
  o.require_param = V;
  o.require_lo = 5;
  o.require_hi = 100;
  r = NULL;
  if (shm_critical_run(ps, &o, &r, &err) == SHM_OK) {
    printf("stable for every V in [5, 100] m/s:\n");
    for (size_t j = 0; j < r->n_intervals; j++) {
      const shm_stable_interval *iv = &r->interval[j];
      printf("  k from %.8f to %.8f N m s/rad", iv->lo.q, iv->hi.q);
      if (iv->hi.critical)
        printf(" (at k = %.8f N m s/rad the gear is critical at V = %.6f m/s)", iv->hi.q,
               iv->hi.p);
      printf("\n");
    }
    if (r->n_intervals == 0)
      printf("  no damping in [-200, 50] N m s/rad\n");
  } else {
    fprintf(stderr, "critical: %s\n", err.msg);
    rc = 1;
  }
  shm_critical_free(r);
  shm_params_destroy(ps);
  return rc;
}
