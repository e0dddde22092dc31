/* df_csv.c: the CSV of the describing-function study (shimmy/study_df.h),
 * the bytes `shimmy df` writes: provenance, notes on the columns, then one
 * row per predicted cycle (with --compare-sim, a row "cycle 0" where none is
 * predicted: the equilibrium, with the simulated outcome). */
#include <stdio.h>
#include <string.h>

#include "shimmy/csv.h"
#include "shimmy/study_df.h"

/* The provenance's settings line. */
static void settings_text(const shm_df_options *o, const shm_df_result *r,
                          const shm_model *m, char *s, size_t len) {
  const int poly = o->approx == SHM_DF_APPROX_POLY;
  int n = snprintf(s, len, "harmonic balance: describing functions %s, amplitude scan %zu points",
                   poly ? "polynomial" : "exact", o->hb.n_scan);
  if (o->hb.a_max > 0.0 && n >= 0 && (size_t)n < len)
    n += snprintf(s + n, len - (size_t)n, " over %g:%g", o->hb.a_min, o->hb.a_max);
  if (poly && n >= 0 && (size_t)n < len) {
    char range[64] = "0:amp_fit of each law";
    if (o->fit_range_given)
      snprintf(range, sizeof range, "%g:%g", o->fit.a_lo, o->fit.a_hi);
    n += snprintf(s + n, len - (size_t)n,
                  "; even polynomial of degree %zu, N(0) pinned, %zu samples over %s",
                  o->fit.degree, o->fit.n_samples, range);
  }
  if (r->compare_sim && n >= 0 && (size_t)n < len) {
    const shm_ode_method *method =
        o->method ? o->method : shm_ode_method_find(m->taylor ? "taylor" : "dopri5");
    snprintf(s + n, len - (size_t)n,
             "; simulation method=%s rtol=%g atol=%g settle_tol=%g t_max=%g starts=%g,%g",
             shm_ode_method_name(method), o->ode.rtol, o->ode.atol, o->settle.settle_tol,
             o->settle.t_max, r->sim_start[0], r->sim_start[1]);
  }
}

shm_status shm_df_write_csv(const shm_df_result *r, const shm_params *ps,
                            const shm_df_options *o, const char *path, shm_error *err) {
  if (!r || !ps || !o)
    return shm_error_set(err, SHM_EINVAL, "shm_df_write_csv: r, ps and o must not be NULL");
  for (size_t k = 0; k < r->n_points; k++)
    if (r->point_error[k].status != SHM_OK)
      return shm_error_set(err, SHM_EINVAL, "df CSV: point %zu failed: %s", k + 1,
                           r->point_error[k].msg);
  const shm_model *m = ps->model;
  char settings[1024];
  settings_text(o, r, m, settings, sizeof settings);
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  shm_csv_provenance(csv, "df", ps, settings);
  if (r->note)
    shm_csv_comment(csv, "note: %s", r->note);
  shm_csv_comment(csv, "amplitude: of the input '%s' (%s) assumed sinusoidal; omega in rad/s; "
                       "<state>_amp from the quasi-linear eigenvector (state units)",
                  m->nonlin[0].input, m->nonlin[0].input_unit);
  shm_csv_comment(csv, "stable: 1 if a slightly larger amplitude makes the quasi-linear pair "
                       "decay; one row per predicted limit cycle%s",
                  r->compare_sim ? " (cycle 0: none predicted, the equilibrium)" : "");
  if (r->compare_sim)
    shm_csv_comment(csv, "sim_small/sim_large: simulated from %s = %g / %g above the "
                         "equilibrium until settled (as 'shimmy limit-cycle': relative "
                         "tolerance %g, at most %g s); amplitude of %s (half peak-to-peak "
                         "over the last cycle), omega (empty unless a cycle), outcome",
                    m->states[r->sim_section_state].name, r->sim_start[0], r->sim_start[1],
                    o->settle.settle_tol, o->settle.t_max, m->outputs[r->sim_amp_output].name);
  for (size_t s = 0; s < r->n_dims; s++) {
    const shm_sweep *sw = r->has_family && s + 1 == r->n_dims ? o->family : &o->sweeps[s];
    shm_csv_comment(csv, "%s: %s (%s)", r->has_family && s + 1 == r->n_dims ? "family" : "sweep",
                    sw->spec, m->params[r->dim_param[s]].unit);
  }
  for (size_t s = 0; s < r->n_dims; s++)
    shm_csv_str(csv, m->params[r->dim_param[s]].name);
  shm_csv_str(csv, "cycle");
  shm_csv_str(csv, "amplitude");
  shm_csv_str(csv, "omega");
  shm_csv_str(csv, "stable");
  for (size_t i = 0; i < m->n_states; i++) {
    char name[96];
    snprintf(name, sizeof name, "%s_amp", m->states[i].name);
    shm_csv_str(csv, name);
  }
  if (r->compare_sim) {
    const char *cols[] = {"sim_small_amplitude", "sim_small_omega", "sim_small_outcome",
                          "sim_large_amplitude", "sim_large_omega", "sim_large_outcome"};
    for (size_t i = 0; i < 6; i++)
      shm_csv_str(csv, cols[i]);
  }
  shm_csv_end_row(csv);
  for (size_t k = 0; k < r->n_points; k++) {
    const size_t nc = r->n_cycles[k];
    const size_t rows = nc ? nc : (r->compare_sim ? 1 : 0);
    for (size_t c = 0; c < rows; c++) {
      for (size_t s = 0; s < r->n_dims; s++)
        shm_csv_num(csv, shm_param_to_display(m, r->dim_param[s],
                                              r->point_value[k * r->n_dims + s]));
      if (nc) {
        const shm_hb_cycle *cy = &r->cycles[r->first_cycle[k] + c];
        shm_csv_int(csv, (long)(c + 1));
        shm_csv_num(csv, cy->amplitude);
        shm_csv_num(csv, cy->omega);
        shm_csv_int(csv, cy->stable);
        for (size_t i = 0; i < m->n_states; i++)
          shm_csv_num(csv, cy->state_amp[i]);
      } else {
        shm_csv_int(csv, 0);
        shm_csv_num(csv, 0.0);
        shm_csv_num(csv, 0.0);
        shm_csv_int(csv, 1);
        for (size_t i = 0; i < m->n_states; i++)
          shm_csv_num(csv, 0.0);
      }
      if (r->compare_sim)
        for (size_t s = 0; s < 2; s++) {
          const shm_settle_result *sr = &r->sim[2 * k + s];
          shm_csv_num(csv, sr->alpha_amp);
          if (sr->outcome == SHM_SETTLE_CYCLE)
            shm_csv_num(csv, sr->omega);
          else
            shm_csv_str(csv, "");
          shm_csv_str(csv, shm_settle_outcome_name(sr->outcome));
        }
      shm_csv_end_row(csv);
    }
  }
  return shm_csv_close(csv, err);
}
