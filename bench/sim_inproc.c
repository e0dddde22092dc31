/* sim_inproc.c: the simulation benchmark of docs/benchmarks.md as a function,
 * for timing the library inside a Python process next to scipy (sim_inproc.py
 * loads this module with ctypes, so neither side pays a process start).
 *
 * The same run as bench_sim.c: the Somieski model at its defaults (V = 50 m/s,
 * k = -10 N m s/rad), x0 = (psi = 0.01 rad, 0, 0), 4 s sampled every 1e-3 s
 * (4001 samples kept in memory), rtol 1e-8, atol 1e-10, the default method
 * of the model (the Taylor series) unless another is named.
 *
 *   double shm_bench_simulate(const char *method, long repeat, double *final3)
 *
 * returns the mean seconds per run (negative on failure) and the final state. */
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

double shm_bench_simulate(const char *method_name, long repeat, double *final3);

double shm_bench_simulate(const char *method_name, long repeat, double *final3) {
  const shm_ode_method *method = shm_ode_method_find(method_name ? method_name : "taylor");
  const shm_model *m = &shm_model_somieski;
  const double t_end = 4.0, dt = 1e-3, x0[SHM_SOM_NSTATES] = {0.01, 0.0, 0.0};
  double p[SHM_SOM_NPARAMS];
  unsigned char given[SHM_SOM_NPARAMS] = {0};
  if (!method || repeat < 1)
    return -1;
  for (size_t i = 0; i < m->n_params; i++)
    p[i] = m->params[i].def * m->params[i].to_si;
  m->derive(p, given, m->user);
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  store s = {malloc(SHM_SOM_NSTATES * 4001 * sizeof(double)), 0, 4001};
  if (!s.x)
    return -1;
  shm_ode_stats st = {0};
  shm_error err;
  shm_status rc = SHM_OK;
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (long r = 0; r < repeat && rc == SHM_OK; r++) {
    s.n = 0;
    rc = shm_simulate(m, p, method, &opt, x0, t_end, dt, keep, &s, &st, &err);
  }
  clock_gettime(CLOCK_MONOTONIC, &b);
  if (rc == SHM_OK && s.n == 4001 && final3)
    for (int i = 0; i < SHM_SOM_NSTATES; i++)
      final3[i] = s.x[SHM_SOM_NSTATES * (s.n - 1) + (size_t)i];
  free(s.x);
  if (rc != SHM_OK || s.n != 4001)
    return -1;
  return ((double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec)) /
         (double)repeat;
}
