/* studies.c: the report's runs of the library studies. Each runner takes the
 * options as the text the command line would take (so the same words make
 * the command line shown under the figure, and parse into the same
 * numbers), runs the study on the gear (with extra --set assignments where
 * asked), draws its figure with the command's plot function, writes its CSV
 * with the study's writer (the bytes `shimmy CMD` writes) and records the
 * run. A failure is recorded with the study's message and gives NULL. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../boundary_cli.h"
#include "../plot_continue.h"
#include "../plot_df.h"
#include "../plots.h"
#include "results.h"

/* The gear, or the gear with `sets` (*own set: free it). */
static const shm_params *gear(rep_ctx *r, size_t n_sets, const char *const *sets,
                              shm_params **own, shm_error *err) {
  *own = NULL;
  if (n_sets == 0)
    return r->ps;
  return rep_params_with(r, n_sets, sets, own, err) == SHM_OK ? *own : NULL;
}

static void cmd_sets(rep_cmdline *c, size_t n_sets, const char *const *sets) {
  for (size_t i = 0; i < n_sets; i++)
    rep_cmd_opt(c, "--set", sets[i]);
}

/* A figure that could not be drawn: the plot function printed why. */
static void plot_failed(shm_error *err, const char *stem) {
  shm_error_set(err, SHM_EIO, "the figure %s.svg could not be drawn (see the standard error)",
                stem);
}

/* rep_eig, with the modes (`eig --modes`) or without. */
static shm_eig_sweep_result *eig_run(rep_ctx *r, const char *stem, const char *what,
                                     size_t n_sets, const char *const *sets, size_t n_sweeps,
                                     const char *const *sweeps, int plot, int modes) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "eig");
  cmd_sets(&cmd, n_sets, sets);
  for (size_t s = 0; s < n_sweeps; s++)
    rep_cmd_opt(&cmd, "--sweep", sweeps[s]);
  if (modes)
    rep_cmd_opt(&cmd, "--modes", NULL);
  rep_cmd_finish(&cmd, stem, plot);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_params *own;
  const shm_params *ps = gear(r, n_sets, sets, &own, &err);
  shm_eig_sweep_options o = shm_eig_sweep_options_default();
  o.control.threads = r->common->threads;
  o.modes = modes;
  shm_eig_sweep_result *res = NULL;
  int ok = ps != NULL;
  for (size_t s = 0; ok && s < n_sweeps; s++) {
    ok = shm_sweep_parse(r->m, sweeps[s], "--sweep", &o.sweep[s], &err) == SHM_OK;
    o.n_sweeps += ok;
  }
  ok = ok && shm_eig_sweep_run(ps, &o, &res, &err) == SHM_OK;
  for (size_t k = 0; ok && k < res->n_points; k++)
    if (res->status[k] != SHM_OK) {
      shm_error_set(&err, res->status[k], "eig: point %zu: %s", k + 1,
                    res->message[k] ? res->message[k] : shm_strerror(res->status[k]));
      ok = 0;
    }
  char path[1400];
  if (ok && plot) {
    const char *svg = rep_path(r, stem, "svg", path, sizeof path);
    if ((modes ? plot_eig_modes(svg, r->m, res)
               : plot_eig(svg, r->m, res->n_sweeps, res->sweep, res->n_states, res->re,
                          res->im)) != CLI_OK) {
      plot_failed(&err, stem);
      ok = 0;
    }
  }
  const char *csv = rep_path(r, stem, "csv", path, sizeof path);
  ok = ok && (modes ? shm_eig_modes_write_csv(res, ps, 0, csv, &err)
                    : shm_eig_sweep_write_csv(res, ps, csv, &err)) == SHM_OK;
  for (size_t s = 0; s < o.n_sweeps; s++)
    shm_sweep_free(&o.sweep[s]);
  shm_params_destroy(own);
  rep_done(r, REP_M_EIG, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_eig_sweep_free(res);
    return NULL;
  }
  return res;
}

shm_eig_sweep_result *rep_eig(rep_ctx *r, const char *stem, const char *what, size_t n_sets,
                              const char *const *sets, size_t n_sweeps,
                              const char *const *sweeps, int plot) {
  return eig_run(r, stem, what, n_sets, sets, n_sweeps, sweeps, plot, 0);
}

shm_eig_sweep_result *rep_eig_modes(rep_ctx *r, const char *stem, const char *what,
                                    size_t n_sweeps, const char *const *sweeps) {
  return eig_run(r, stem, what, 0, NULL, n_sweeps, sweeps, 1, 1);
}

/* An axis "NAME=MIN:MAX" as `shimmy critical` reads it (the study's error
 * message on failure, the clipping note into note). */
static int critical_axis(const shm_model *m, const char *spec, const char *what, size_t *param,
                         double *lo, double *hi, char *note, size_t len, shm_error *err) {
  if (cli_box_axis(m, spec, what, param, lo, hi, note, len) == CLI_OK)
    return 1;
  shm_error_set(err, SHM_ERANGE, "%s %s: not a valid range (see the standard error)", what, spec);
  return 0;
}

shm_critical_result *rep_critical(rep_ctx *r, const char *stem, const char *what, size_t n_sets,
                                  const char *const *sets, const char *range,
                                  const char *require, const char *solve) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "critical");
  cmd_sets(&cmd, n_sets, sets);
  if (require) {
    rep_cmd_opt(&cmd, "--require-stable", require);
    rep_cmd_opt(&cmd, "--solve", solve);
  } else {
    rep_cmd_opt(&cmd, "--range", range);
  }
  rep_cmd_finish(&cmd, stem, 0);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_params *own;
  const shm_params *ps = gear(r, n_sets, sets, &own, &err);
  shm_critical_options o = shm_critical_options_default();
  o.control.threads = r->common->threads;
  char note[2][400] = {"", ""}; /* the required range's, the solved parameter's */
  int ok = ps != NULL;
  if (ok && require) {
    o.question = SHM_CRITICAL_REQUIRE_STABLE;
    o.grid_nodes = 41;
    ok = critical_axis(r->m, solve, "--solve", &o.param, &o.lo, &o.hi, note[1], sizeof note[1],
                       &err) &&
         critical_axis(r->m, require, "--require-stable", &o.require_param, &o.require_lo,
                       &o.require_hi, note[0], sizeof note[0], &err);
  } else if (ok) {
    o.n_scan = 401;
    ok = critical_axis(r->m, range, "--range", &o.param, &o.lo, &o.hi, note[1], sizeof note[1],
                       &err);
  }
  shm_critical_result *res = NULL;
  ok = ok && shm_critical_run(ps, &o, &res, &err) == SHM_OK;
  for (size_t i = 0; ok && i < res->n_values; i++)
    if (res->status[i] != SHM_OK) {
      shm_error_set(&err, res->status[i], "%s", res->message[i] ? res->message[i] : "");
      ok = 0;
    }
  const char *notes[2];
  size_t nn = 0;
  for (int i = 0; i < 2; i++)
    if (note[i][0])
      notes[nn++] = note[i];
  char path[1400];
  ok = ok && shm_critical_write_csv(res, ps, notes, nn, rep_path(r, stem, "csv", path, sizeof path),
                                    &err) == SHM_OK;
  shm_params_destroy(own);
  rep_done(r, REP_M_EIG, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_critical_free(res);
    return NULL;
  }
  return res;
}

shm_boundary_study_result *rep_boundary(rep_ctx *r, const char *stem, const char *what,
                                        const char *x, const char *y, const char *family,
                                        size_t closed_points, int plot) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "boundary");
  rep_cmd_opt(&cmd, "--x", x);
  rep_cmd_opt(&cmd, "--y", y);
  if (family)
    rep_cmd_opt(&cmd, "--family", family);
  char points[32];
  if (closed_points) {
    snprintf(points, sizeof points, "%zu", closed_points);
    rep_cmd_word(&cmd, "--closed-form");
    rep_cmd_opt(&cmd, "--points", points);
  }
  rep_cmd_finish(&cmd, stem, plot);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_boundary_study_options o = shm_boundary_study_options_default();
  o.control.threads = r->common->threads;
  shm_sweep fam;
  memset(&fam, 0, sizeof fam);
  int ok = shm_range_parse(r->m, x, "--x", &o.x, &o.x_lo, &o.x_hi, &err) == SHM_OK &&
           shm_range_parse(r->m, y, "--y", &o.y, &o.y_lo, &o.y_hi, &err) == SHM_OK;
  if (ok && family) {
    ok = shm_sweep_parse(r->m, family, "--family", &fam, &err) == SHM_OK;
    o.family_param = fam.param;
    o.n_family = fam.n;
    o.family = fam.value;
  }
  o.trace.scan_nx = o.trace.scan_ny = 41;
  o.trace.step_max = 0.005;
  o.trace.step_init = o.trace.step_init < o.trace.step_max ? o.trace.step_init : o.trace.step_max;
  if (closed_points) {
    o.closed_form = 1;
    o.closed_points = closed_points;
  }
  shm_boundary_study_result *res = NULL;
  ok = ok && shm_boundary_study_run(r->ps, &o, &res, &err) == SHM_OK;
  char path[1400];
  if (ok && plot &&
      cli_plot_boundary_study(rep_path(r, stem, "svg", path, sizeof path), r->m, res) != CLI_OK) {
    plot_failed(&err, stem);
    ok = 0;
  }
  ok = ok && shm_boundary_study_write_csv(res, r->ps, &o,
                                          rep_path(r, stem, "csv", path, sizeof path),
                                          &err) == SHM_OK;
  shm_sweep_free(&fam);
  rep_done(r, REP_M_BOUNDARY, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_boundary_study_free(res);
    return NULL;
  }
  return res;
}

shm_df_result *rep_df(rep_ctx *r, const char *stem, const char *what, const char *sweep,
                      const char *family, int poly, const char *compare_settle_tol, int plot) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "df");
  if (sweep)
    rep_cmd_opt(&cmd, "--sweep", sweep);
  if (poly)
    rep_cmd_opt(&cmd, "--approx", "poly");
  if (compare_settle_tol) {
    rep_cmd_word(&cmd, "--compare-sim");
    rep_cmd_opt(&cmd, "--settle-tol", compare_settle_tol);
  }
  if (family)
    rep_cmd_opt(&cmd, "--family", family);
  rep_cmd_finish(&cmd, stem, plot);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_df_options o = shm_df_options_default();
  o.control.threads = r->common->threads;
  shm_sweep dim[2];
  memset(dim, 0, sizeof dim);
  int ok = 1;
  if (sweep) {
    ok = shm_sweep_parse(r->m, sweep, "--sweep", &dim[0], &err) == SHM_OK;
    o.n_sweeps = 1;
    o.sweeps = dim;
  }
  if (ok && family) {
    ok = shm_sweep_parse(r->m, family, "--family", &dim[1], &err) == SHM_OK;
    o.family = &dim[1];
  }
  o.approx = poly ? SHM_DF_APPROX_POLY : SHM_DF_APPROX_EXACT;
  o.fit.degree = 2;
  o.fit.n_samples = 200;
  o.hb.n_scan = 1000;
  if (ok && compare_settle_tol) {
    o.compare_sim = 1;
    ok = shm_parse_double(compare_settle_tol, &o.settle.settle_tol) == 0;
    if (!ok)
      shm_error_set(&err, SHM_EPARSE, "--settle-tol %s: not a number", compare_settle_tol);
    cli_args none;
    memset(&none, 0, sizeof none);
    char settings[256];
    if (ok && cli_ode_settings(&none, r->m, NULL, &o.method, &o.ode, settings,
                               sizeof settings) != CLI_OK) {
      shm_error_set(&err, SHM_EINVAL, "df: no integrator for model %s", r->m->name);
      ok = 0;
    }
  }
  shm_df_result *res = NULL;
  ok = ok && shm_df_run(r->ps, &o, &res, &err) == SHM_OK;
  for (size_t k = 0; ok && k < res->n_points; k++)
    if (res->point_error[k].status != SHM_OK) {
      if (res->n_points == 1)
        err = res->point_error[k];
      else
        shm_error_set(&err, res->point_error[k].status, "df: point %zu: %s", k + 1,
                      res->point_error[k].msg);
      ok = 0;
    }
  char path[1400];
  if (ok && plot && plot_df(rep_path(r, stem, "svg", path, sizeof path), r->ps, res) != CLI_OK) {
    plot_failed(&err, stem);
    ok = 0;
  }
  ok = ok && shm_df_write_csv(res, r->ps, &o, rep_path(r, stem, "csv", path, sizeof path),
                              &err) == SHM_OK;
  shm_sweep_free(&dim[0]);
  shm_sweep_free(&dim[1]);
  rep_done(r, REP_M_DF, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_df_free(res);
    return NULL;
  }
  return res;
}

/* A range "NAME=MIN:MAX" as `shimmy continue` reads it. */
static int cont_range(const shm_model *m, const char *opt, const char *spec, size_t *ip,
                      double *lo, double *hi, shm_error *err) {
  if (shm_range_parse(m, spec, opt, ip, lo, hi, err) != SHM_OK)
    return 0;
  const double ends[2] = {*lo, *hi};
  for (int i = 0; i < 2; i++)
    if (shm_param_check_value(m, *ip, shm_param_to_display(m, *ip, ends[i]), err) != SHM_OK)
      return 0;
  return 1;
}

shm_continue_result *rep_continue(rep_ctx *r, const char *stem, const char *what,
                                  const char *param, const char *param2, const char *uz,
                                  int cycles, int plot) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "continue");
  rep_cmd_opt(&cmd, "--param", param);
  if (param2)
    rep_cmd_opt(&cmd, "--param2", param2);
  if (!cycles)
    rep_cmd_word(&cmd, "--no-cycles");
  if (uz)
    rep_cmd_opt(&cmd, "--uz", uz);
  rep_cmd_finish(&cmd, stem, plot);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_continue_options o = shm_continue_options_default();
  o.control.threads = r->common->threads;
  o.cycles = cycles;
  o.has_param2 = param2 != NULL;
  int ok = cont_range(r->m, "--param", param, &o.param, &o.lo, &o.hi, &err);
  if (ok && param2)
    ok = cont_range(r->m, "--param2", param2, &o.param2, &o.lo2, &o.hi2, &err);
  double uzv[16];
  shm_cont_options *k = &o.cont;
  k->n_uz = 0;
  if (ok && uz) {
    char buf[256];
    snprintf(buf, sizeof buf, "%s", uz);
    for (char *tok = strtok(buf, ","); tok && k->n_uz < 16; tok = strtok(NULL, ",")) {
      double v;
      if (shm_parse_double(tok, &v)) {
        shm_error_set(&err, SHM_EPARSE, "--uz %s: '%s' is not a number", uz, tok);
        ok = 0;
        break;
      }
      uzv[k->n_uz++] = shm_param_to_si(r->m, o.param, v);
    }
  }
  cli_args none;
  memset(&none, 0, sizeof none);
  char settings[256];
  if (ok && cli_ode_settings(&none, r->m, "the variational equations of cycle continuation",
                             &k->orbit.method, &k->orbit.ode, settings,
                             sizeof settings) != CLI_OK) {
    shm_error_set(&err, SHM_EINVAL, "continue: no integrator for model %s", r->m->name);
    ok = 0;
  }
  k->param_scale = shm_param_to_si(r->m, o.param, 0.0);
  k->param2_scale = param2 ? shm_param_to_si(r->m, o.param2, 0.0) : 0.0;
  k->orbit.ode.rtol = 1e-10;
  k->orbit.ode.atol = 1e-12;
  k->uz = k->n_uz ? uzv : NULL;
  shm_continue_result *res = NULL;
  if (ok && shm_continue_run(r->ps, &o, &res, &err) != SHM_OK) {
    shm_error e = err;
    shm_error_set(&err, e.status, "continue: %s", e.msg);
    ok = 0;
  }
  char path[1400];
  if (ok && plot &&
      plot_continue(rep_path(r, stem, "svg", path, sizeof path), r->ps, res) != CLI_OK) {
    plot_failed(&err, stem);
    ok = 0;
  }
  ok = ok && shm_continue_write_csv(res, r->ps, &o, rep_path(r, stem, "csv", path, sizeof path),
                                    &err) == SHM_OK;
  rep_done(r, REP_M_CONTINUE, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_continue_free(res);
    return NULL;
  }
  return res;
}

/* "STATE=VALUE[,STATE=VALUE...]" (SI) into x. */
static int parse_states(const shm_model *m, const char *opt, const char *text, double *x,
                        shm_error *err) {
  char buf[512];
  snprintf(buf, sizeof buf, "%s", text);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    char *eq = strchr(tok, '=');
    if (!eq) {
      shm_error_set(err, SHM_EPARSE, "%s %s: expected STATE=VALUE", opt, text);
      return 0;
    }
    *eq = '\0';
    const long k = shm_model_state_index(m, tok);
    if (k < 0 || shm_parse_double(eq + 1, &x[k]) != 0) {
      shm_error_set(err, SHM_EPARSE, "%s %s: no state '%s' or not a number", opt, text, tok);
      return 0;
    }
  }
  return 1;
}

shm_history *rep_simulate(rep_ctx *r, const char *stem, const char *what, size_t n_sets,
                          const char *const *sets, const char *init, const char *t_end,
                          const char *dt, const char *plot_vars) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "simulate");
  cmd_sets(&cmd, n_sets, sets);
  if (init)
    rep_cmd_opt(&cmd, "--init", init);
  if (t_end)
    rep_cmd_opt(&cmd, "--t-end", t_end);
  if (dt)
    rep_cmd_opt(&cmd, "--dt", dt);
  if (plot_vars)
    rep_cmd_opt(&cmd, "--plot-vars", plot_vars);
  rep_cmd_finish(&cmd, stem, 1);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_params *own;
  const shm_params *ps = gear(r, n_sets, sets, &own, &err);
  const shm_model *m = r->m;
  double x0[SHM_SETTLE_MAX_STATES] = {0}, te = 4.0, h_dt = 1e-3;
  const shm_ode_method *method = NULL;
  shm_ode_options opt;
  cli_args none;
  memset(&none, 0, sizeof none);
  char ode_text[256], settings[2048];
  int ok = ps != NULL;
  if (ok && (m->n_states > SHM_SETTLE_MAX_STATES || shm_model_initial_state(m, ps->value, x0))) {
    shm_error_set(&err, SHM_EINVAL, "simulate: model %s found no initial state", m->name);
    ok = 0;
  }
  ok = ok && (!init || parse_states(m, "--init", init, x0, &err));
  if (ok && ((t_end && shm_parse_double(t_end, &te)) || (dt && shm_parse_double(dt, &h_dt)))) {
    shm_error_set(&err, SHM_EPARSE, "simulate: --t-end or --dt is not a number");
    ok = 0;
  }
  if (ok && cli_ode_settings(&none, m, NULL, &method, &opt, ode_text, sizeof ode_text) != CLI_OK) {
    shm_error_set(&err, SHM_EINVAL, "simulate: no integrator for model %s", m->name);
    ok = 0;
  }
  size_t col[16], n_col = 0;
  if (ok && plot_vars) {
    char buf[256];
    snprintf(buf, sizeof buf, "%s", plot_vars);
    for (char *tok = strtok(buf, ","); tok && n_col < 16; tok = strtok(NULL, ",")) {
      const long ks = shm_model_state_index(m, tok), ko = shm_model_output_index(m, tok);
      if (ks < 0 && ko < 0) {
        shm_error_set(&err, SHM_EINVAL, "--plot-vars %s: no state or output '%s'", plot_vars,
                      tok);
        ok = 0;
        break;
      }
      col[n_col++] = ks >= 0 ? 1 + (size_t)ks : 1 + m->n_states + (size_t)ko;
    }
  }
  shm_history *h = NULL;
  if (ok) {
    shm_simulation_settings(settings, sizeof settings, m, method, &opt, x0, te, h_dt);
    ok = shm_simulate_history(m, ps->value, method, &opt, x0, te, h_dt, &h, &err) == SHM_OK;
  }
  char path[1400];
  rep_path(r, stem, "svg", path, sizeof path);
  if (ok && (n_col ? plot_simulation_vars(path, m, h->n, h->rows, n_col, col)
                   : plot_simulation(path, m, h->n, h->rows)) != CLI_OK) {
    plot_failed(&err, stem);
    ok = 0;
  }
  ok = ok && shm_simulation_write_csv(h, ps, settings, rep_path(r, stem, "csv", path, sizeof path),
                                      &err) == SHM_OK;
  shm_params_destroy(own);
  rep_done(r, REP_M_SIM, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_history_free(h);
    return NULL;
  }
  return h;
}

shm_cycles_result *rep_cycles(rep_ctx *r, const char *stem, const char *what, const char *sweep,
                              const char *start, int warm, const char *settle_tol,
                              const char *family, int plot) {
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "limit-cycle");
  if (sweep)
    rep_cmd_opt(&cmd, "--sweep", sweep);
  rep_cmd_opt(&cmd, "--start", start);
  if (warm)
    rep_cmd_word(&cmd, "--warm");
  if (settle_tol)
    rep_cmd_opt(&cmd, "--settle-tol", settle_tol);
  if (family)
    rep_cmd_opt(&cmd, "--family", family);
  rep_cmd_finish(&cmd, stem, plot);
  const double t0 = rep_now();
  shm_error err;
  shm_error_clear(&err);
  shm_cycles_options o = shm_cycles_options_default();
  o.control.threads = r->common->threads;
  int ok = 1;
  if (sweep)
    ok = shm_sweep_parse(r->m, sweep, "--sweep", &o.sweep[o.n_sweeps++], &err) == SHM_OK;
  if (ok && family)
    ok = shm_sweep_parse(r->m, family, "--family", &o.sweep[o.n_sweeps++], &err) == SHM_OK;
  o.starts = !strcmp(start, "small")   ? SHM_CYCLES_START_SMALL
             : !strcmp(start, "large") ? SHM_CYCLES_START_LARGE
                                       : SHM_CYCLES_START_BOTH;
  o.warm = warm;
  if (ok && settle_tol && shm_parse_double(settle_tol, &o.settle_tol)) {
    shm_error_set(&err, SHM_EPARSE, "--settle-tol %s: not a number", settle_tol);
    ok = 0;
  }
  cli_args none;
  memset(&none, 0, sizeof none);
  char ode_text[256];
  if (ok && cli_ode_settings(&none, r->m, NULL, &o.method, &o.ode, ode_text, sizeof ode_text) !=
                CLI_OK) {
    shm_error_set(&err, SHM_EINVAL, "limit-cycle: no integrator for model %s", r->m->name);
    ok = 0;
  }
  shm_cycles_result *res = NULL;
  ok = ok && shm_cycles_run(r->ps, &o, &res, &err) == SHM_OK;
  for (size_t i = 0; ok && i < res->n_rows; i++)
    if (res->status[i] != SHM_OK) {
      shm_error_set(&err, res->status[i], "limit-cycle: point %zu (%s start): %s",
                    i / res->n_starts + 1, shm_cycles_start_name(res->start[i]),
                    res->message[i] ? res->message[i] : shm_strerror(res->status[i]));
      ok = 0;
    }
  char path[1400];
  if (ok && plot &&
      plot_cycles(rep_path(r, stem, "svg", path, sizeof path), r->ps, &o, family != NULL, res) !=
          CLI_OK) {
    plot_failed(&err, stem);
    ok = 0;
  }
  ok = ok && shm_cycles_write_csv(res, r->ps, &o, rep_path(r, stem, "csv", path, sizeof path),
                                  &err) == SHM_OK;
  for (size_t i = 0; i < o.n_sweeps; i++)
    shm_sweep_free(&o.sweep[i]);
  rep_done(r, REP_M_LIMIT_CYCLE, stem, what, &cmd, ok ? NULL : &err, t0);
  if (!ok) {
    shm_cycles_free(res);
    return NULL;
  }
  return res;
}
