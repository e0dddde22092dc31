/* bench_sim.c: the simulation benchmark of docs/benchmarks.md.
 *
 * Somieski model at its defaults (V = 50 m/s, k = -10 N m s/rad), x0 =
 * (psi = 0.01 rad, 0, 0), 4 s, every state sampled each 1e-3 s from dense
 * output into memory (as scipy's t_eval does), rtol = 1e-8, atol = 1e-10.
 *
 *   bench_sim [METHOD [REPEAT]]    METHOD: dopri5 (default), dop853, cvode, cvode-adams
 *
 * Prints the final state, the largest |x_i| over the samples (to scale the
 * comparison with scipy) and the integrator's counters. REPEAT > 1 runs the
 * simulation that many times and prints the mean time per run (in-process). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "shimmy/simulate.h"
#include "shimmy/somieski.h"

typedef struct {
  double *x;
  size_t n, cap;
} store;

static int keep(double t, const double *x, const double *y, void *user) {
  store *s = user;
  (void)t;
  (void)y;
  if (s->n < s->cap) {
    for (int i = 0; i < SHM_SOM_NSTATES; i++)
      s->x[SHM_SOM_NSTATES * s->n + (size_t)i] = x[i];
    s->n++;
  }
  return 0;
}

int main(int argc, char **argv) {
  const char *name = argc > 1 ? argv[1] : "dopri5";
  const long repeat = argc > 2 ? atol(argv[2]) : 1;
  const shm_ode_method *method = shm_ode_method_find(name);
  const shm_model *m = &shm_model_somieski;
  const double t_end = 4.0, dt = 1e-3, x0[SHM_SOM_NSTATES] = {0.01, 0.0, 0.0};
  double p[SHM_SOM_NPARAMS];
  unsigned char given[SHM_SOM_NPARAMS] = {0};
  if (!method || repeat < 1) {
    fprintf(stderr, "bench_sim: unknown method '%s' or bad repeat count\n", name);
    return 2;
  }
  for (size_t i = 0; i < m->n_params; i++)
    p[i] = m->params[i].def * m->params[i].to_si;
  m->derive(p, given, m->user);
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  store s = {malloc(SHM_SOM_NSTATES * 4001 * sizeof(double)), 0, 4001};
  shm_ode_stats st = {0};
  shm_error err;
  shm_status rc = SHM_OK;
  struct timespec a, b;
  if (!s.x)
    return 1;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (long r = 0; r < repeat && rc == SHM_OK; r++) {
    s.n = 0;
    rc = shm_simulate(m, p, method, &opt, x0, t_end, dt, keep, &s, &st, &err);
  }
  clock_gettime(CLOCK_MONOTONIC, &b);
  if (rc != SHM_OK) {
    fprintf(stderr, "bench_sim: %s\n", err.msg);
    return 1;
  }
  const double *xf = s.x + SHM_SOM_NSTATES * (s.n - 1);
  printf("method %s samples %zu\n", name, s.n);
  double amp[SHM_SOM_NSTATES] = {0};
  for (size_t j = 0; j < s.n; j++)
    for (int i = 0; i < SHM_SOM_NSTATES; i++)
      amp[i] = fmax(amp[i], fabs(s.x[SHM_SOM_NSTATES * j + (size_t)i]));
  printf("final %.12e %.12e %.12e\n", xf[0], xf[1], xf[2]);
  printf("amplitude %.12e %.12e %.12e\n", amp[0], amp[1], amp[2]);
  printf("steps %ld rejected %ld rhs %ld switches %ld\n", st.steps, st.rejected, st.rhs_evals,
         st.switches);
  if (repeat > 1)
    printf("time_per_run_s %.6e\n",
           ((double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec)) /
               (double)repeat);
  free(s.x);
  return 0;
}
