/* simulate.c: the nose gear's shimmy from a small disturbance, 4 s of the
 * nonlinear model (the README's `shimmy simulate --set k=-10 --init psi=0.01`):
 * Somieski's gear at V = 50 m/s with torsional damping k = -10 N m s/rad is
 * unstable and the motion grows into a limit cycle. Prints the state at
 * t = 4 s and the largest torsion angle seen.
 *
 *   cc simulate.c $(pkg-config --cflags --libs shimmy) -o simulate && ./simulate */
#include <math.h> /* fabs */
#include <stdio.h>

#include <shimmy/shimmy.h>

/* What the sample function keeps: the last sample and the largest |psi|. */
typedef struct {
  double t, x[3], peak;
} watch;

/* Called at every output sample (t = 0, dt, 2 dt, ..., 4 s). */
static int on_sample(double t, const double *x, const double *y, void *user) {
  (void)y;
  watch *w = user;
  w->t = t;
  for (int j = 0; j < 3; j++)
    w->x[j] = x[j];
  if (fabs(x[0]) > w->peak)
    w->peak = fabs(x[0]);
  return 0; /* go on */
}

int main(void) {
  shm_error err;
  const shm_model *m = shm_model_find("somieski");
  shm_params *ps = shm_params_create(m, &err);
  if (!ps || shm_params_assign(ps, "k=-10", "example", &err) != SHM_OK ||
      shm_params_finish(ps, &err) != SHM_OK) {
    fprintf(stderr, "simulate: %s\n", err.msg);
    shm_params_destroy(ps);
    return 1;
  }

  /* From the straight run (the model's initial state) with psi = 0.01 rad. */
  double x0[3];
  shm_model_initial_state(m, ps->value, x0);
  x0[shm_model_state_index(m, "psi")] = 0.01;

  /* The Taylor-series integrator (the model gives its coefficients), with
   * the default tolerances, sampled every millisecond. */
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  const shm_ode_method *method = shm_ode_method_find("taylor");
  watch w = {0};
  shm_ode_stats stats;
  if (shm_simulate(m, ps->value, method, &opt, x0, 4.0, 1e-3, on_sample, &w, &stats, &err) !=
      SHM_OK) {
    fprintf(stderr, "simulate: %s\n", err.msg);
    shm_params_destroy(ps);
    return 1;
  }

  printf("somieski, V = %g m/s, k = %g N m s/rad, psi(0) = 0.01 rad, %s integrator\n",
         ps->value[SHM_SOM_V], ps->value[SHM_SOM_K], shm_ode_method_name(method));
  printf("t = %.17g s\n", w.t);
  for (size_t j = 0; j < m->n_states; j++)
    printf("%s = %.17g %s\n", m->states[j].name, w.x[j], m->states[j].unit);
  const double deg_per_rad = 57.295779513082321;
  printf("max |psi| = %.9f rad (%.3f deg) in %ld steps\n", w.peak, w.peak * deg_per_rad,
         stats.steps);
  shm_params_destroy(ps);
  return 0;
}
