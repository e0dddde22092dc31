/* cycles.c: a limit-cycle map of Somieski's nose gear over forward speed V
 * and torsional damping k (include/shimmy/study_cycles.h): at each point
 * the nonlinear gear is disturbed a little (psi = 0.01 rad) and followed
 * until it settles, on the straight run ('-': the disturbance decayed) or
 * on a limit cycle, whose torsion amplitude is printed (rad). Each point
 * starts from its neighbour's cycle along V and is refined by shooting
 * (warm, polish), as `shimmy limit-cycle --sweep V=10:100:10 --sweep
 * k=-40:-10:4 --start small --warm --polish --settle-tol 1e-3` does.
 *
 *   cc cycles.c $(pkg-config --cflags --libs shimmy) -o cycles && ./cycles */
#include <stdio.h>

#include <shimmy/shimmy.h>

int main(void) {
  shm_error err;
  shm_params *ps = shm_params_create(shm_model_find("somieski"), &err);
  shm_cycles_options o = shm_cycles_options_default();
  shm_cycles_result *r = NULL;
  int rc = 1;
  if (!ps || shm_params_finish(ps, &err) != SHM_OK ||
      shm_sweep_parse(ps->model, "V=10:100:10", "V sweep", &o.sweep[0], &err) != SHM_OK ||
      shm_sweep_parse(ps->model, "k=-40:-10:4", "k sweep", &o.sweep[1], &err) != SHM_OK)
    goto done;
  o.n_sweeps = 2;
  o.starts = SHM_CYCLES_START_SMALL;
  o.warm = 1;
  o.polish = 1;
  o.settle_tol = 1e-3;
  if (shm_cycles_run(ps, &o, &r, &err) != SHM_OK)
    goto done;

  /* Points run with the first sweep (V) fastest; one row per point. */
  const size_t nV = o.sweep[0].n, nk = o.sweep[1].n;
  printf("psi amplitude [rad] of the limit cycle, '-' where the disturbance decays\n");
  printf("%-16s", "k [N m s/rad]");
  for (size_t i = 0; i < nV; i++)
    printf(" V=%-6g", o.sweep[0].value[i]);
  printf("  (V in m/s)\n");
  for (size_t j = nk; j-- > 0;) {
    printf("%-16g", o.sweep[1].value[j]);
    for (size_t i = 0; i < nV; i++) {
      const size_t row = (j * nV + i) * r->n_starts;
      if (r->status[row] != SHM_OK)
        printf(" %-8s", "failed");
      else if (r->outcome[row] == SHM_SETTLE_CYCLE)
        printf(" %-8.6f", r->section_amp[row]);
      else
        printf(" %-8s", "-");
    }
    printf("\n");
  }
  const size_t at = (3 * nV + 4) * r->n_starts; /* k = -10, V = 50 */
  printf("at V = 50 m/s, k = -10 N m s/rad: psi amplitude %.9f rad, omega %.6f rad/s, "
         "period %.9f s, largest Floquet multiplier %.6f\n",
         r->section_amp[at], r->omega[at], r->period[at], r->max_mult[at]);
  rc = r->n_failed ? 1 : 0;

done:
  if (rc && !r)
    fprintf(stderr, "cycles: %s\n", err.msg);
  shm_cycles_free(r);
  shm_sweep_free(&o.sweep[0]);
  shm_sweep_free(&o.sweep[1]);
  shm_params_destroy(ps);
  return rc;
}
