/* cmd_limit_cycle.c: `shimmy limit-cycle`, limit cycles from simulation at a
 * point or over a map of one or two parameters (OpenMP over points, rows
 * streamed in order, the same numbers whatever the thread count). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "plots.h"
#include "shimmy/orbit.h"
#include "shimmy/settle.h"

enum { START_SMALL = 1, START_LARGE = 2 };

typedef struct {
  shm_sweep sweep[CLI_MAX_SWEEPS];
  size_t n_sweeps;
  int second_is_family; /* the second sweep came from --family */
  size_t n_points;
  int starts; /* START_SMALL | START_LARGE */
  int warm;   /* each point starts from the previous point's final state */
  int polish; /* refine each settled cycle by shooting (Newton on x0, T) */
  shm_orbit_options oo_shoot;
  double x_small[SHM_SETTLE_MAX_STATES], x_large[SHM_SETTLE_MAX_STATES];
  shm_settle_options so;
  const shm_ode_method *method;
  shm_ode_options oo;
} lc_job;

/* One point's result for each start. */
typedef struct {
  shm_settle_result r[2];
  shm_status st[2];
  shm_error err[2];
  int refined[2]; /* 1: the cycle was refined by shooting */
  double max_mult[2]; /* largest non-trivial Floquet multiplier (refined cycles) */
  int bistable;
} lc_point;

static void point_values(const lc_job *job, size_t k, size_t *idx, double *si) {
  shm_sweep_grid_point(job->sweep, job->n_sweeps, k, idx, si);
}

static int differ(const shm_settle_result *a, const shm_settle_result *b) {
  if (a->outcome != b->outcome)
    return a->outcome != SHM_SETTLE_NOT_SETTLED && b->outcome != SHM_SETTLE_NOT_SETTLED;
  if (a->outcome != SHM_SETTLE_CYCLE)
    return 0;
  return fabs(a->psi_amp - b->psi_amp) > 1e-3 * fmax(a->psi_amp, b->psi_amp);
}

/* Refine a settled (or nearly settled) cycle by shooting from its section
 * point; on success the result takes the orbit's period, amplitudes and
 * state (the cycle is kept only if its multipliers say it is stable, as a
 * cycle reached by simulation must be). */
static void polish(const shm_model *m, const double *p, const lc_job *job, shm_settle_result *r,
                   int *refined, double *max_mult) {
  *refined = 0;
  if (r->outcome == SHM_SETTLE_DECAYED || r->period <= 0)
    return;
  shm_orbit orb;
  if (shm_orbit_shoot(m, p, r->x_final, r->period, &job->oo_shoot, &orb, NULL) != SHM_OK ||
      !orb.floquet.stable)
    return;
  r->outcome = SHM_SETTLE_CYCLE;
  r->period = orb.T;
  r->omega = 2 * M_PI / orb.T;
  r->psi_amp = shm_orbit_amplitude(&orb, job->so.section_state);
  if (job->so.amp_output >= 0)
    r->alpha_amp = shm_orbit_amplitude(&orb, m->n_states + (size_t)job->so.amp_output);
  r->rel_change = job->oo_shoot.tol;
  memcpy(r->x_final, orb.x0, m->n_states * sizeof *r->x_final);
  *refined = 1;
  *max_mult = orb.floquet.max_abs;
}

/* Settle point k from each requested start; warm: from prev's final states. */
static void run_point(const shm_params *ps, const lc_job *job, size_t k, const lc_point *prev,
                      lc_point *out) {
  const shm_model *m = ps->model;
  double p[SHM_MAX_PARAMS];
  size_t idx[CLI_MAX_SWEEPS];
  double si[CLI_MAX_SWEEPS];
  point_values(job, k, idx, si);
  shm_params_eval(ps, job->n_sweeps, idx, si, p);
  memset(out, 0, sizeof *out);
  for (int s = 0; s < 2; s++) {
    if (!(job->starts & (s == 0 ? START_SMALL : START_LARGE)))
      continue;
    /* The disturbance is an offset from this point's equilibrium. */
    double xs[SHM_SETTLE_MAX_STATES];
    const double *dx = s == 0 ? job->x_small : job->x_large, *x0 = xs;
    if (shm_model_equilibrium(m, p, xs) != 0)
      for (size_t i = 0; i < m->n_states; i++)
        xs[i] = 0.0; /* shm_settle reports the missing equilibrium */
    for (size_t i = 0; i < m->n_states; i++)
      xs[i] += dx[i];
    const int warm = prev && prev->st[s] == SHM_OK && prev->r[s].outcome == SHM_SETTLE_CYCLE;
    if (warm)
      x0 = prev->r[s].x_final;
    /* --warm --polish: Newton from the neighbour's cycle first; simulate
     * only where that does not give a stable cycle. */
    if (warm && job->polish && prev->refined[s]) {
      out->r[s] = prev->r[s];
      out->r[s].t_end = 0.0;
      out->r[s].cycles = 0;
      out->r[s].growth_rate = 0.0;
      polish(m, p, job, &out->r[s], &out->refined[s], &out->max_mult[s]);
      if (out->refined[s]) {
        out->st[s] = SHM_OK;
        continue;
      }
    }
    out->st[s] = shm_settle(m, p, job->method, &job->oo, &job->so, x0, &out->r[s], &out->err[s]);
    if (job->polish && out->st[s] == SHM_OK)
      polish(m, p, job, &out->r[s], &out->refined[s], &out->max_mult[s]);
  }
  out->bistable = job->starts == (START_SMALL | START_LARGE) && out->st[0] == SHM_OK &&
                  out->st[1] == SHM_OK && differ(&out->r[0], &out->r[1]);
}

static void write_header(shm_csv *csv, const shm_model *m, const lc_job *job) {
  for (size_t s = 0; s < job->n_sweeps; s++)
    shm_csv_str(csv, m->params[job->sweep[s].param].name);
  /* Amplitude columns named after the section state and the measured output
   * (psi_amp, alpha_amp for the gear models). */
  char sec_name[96], out_name[96];
  snprintf(sec_name, sizeof sec_name, "%s_amp", m->states[job->so.section_state].name);
  snprintf(out_name, sizeof out_name, "%s_amp",
           job->so.amp_output >= 0 ? m->outputs[job->so.amp_output].name : "alpha");
  const char *cols[] = {"start", "outcome", sec_name, out_name, "omega", "period",
                        "stable", "bistable", "t_end", "cycles", "rel_change", "growth_rate",
                        "refined", "max_mult"};
  for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
    shm_csv_str(csv, cols[i]);
  for (size_t i = 0; i < m->n_states; i++) {
    char name[80];
    snprintf(name, sizeof name, "%s_end", m->states[i].name);
    shm_csv_str(csv, name);
  }
  shm_csv_end_row(csv);
}

static void write_point(shm_csv *csv, const shm_model *m, const lc_job *job, size_t k,
                        const lc_point *pt) {
  size_t idx[CLI_MAX_SWEEPS];
  double si[CLI_MAX_SWEEPS];
  point_values(job, k, idx, si);
  for (int s = 0; s < 2; s++) {
    if (!(job->starts & (s == 0 ? START_SMALL : START_LARGE)))
      continue;
    const shm_settle_result *r = &pt->r[s];
    for (size_t j = 0; j < job->n_sweeps; j++)
      shm_csv_num(csv, shm_param_to_display(m, idx[j], si[j]));
    shm_csv_str(csv, s == 0 ? "small" : "large");
    shm_csv_str(csv, shm_settle_outcome_name(r->outcome));
    shm_csv_num(csv, r->psi_amp);
    shm_csv_num(csv, r->alpha_amp);
    if (r->period > 0) {
      shm_csv_num(csv, r->omega);
      shm_csv_num(csv, r->period);
    } else {
      shm_csv_str(csv, "");
      shm_csv_str(csv, "");
    }
    if (r->outcome == SHM_SETTLE_CYCLE)
      shm_csv_int(csv, 1);
    else
      shm_csv_str(csv, "");
    shm_csv_int(csv, pt->bistable);
    shm_csv_num(csv, r->t_end);
    shm_csv_int(csv, (long)r->cycles);
    shm_csv_num(csv, r->rel_change);
    shm_csv_num(csv, r->growth_rate);
    shm_csv_int(csv, pt->refined[s]);
    if (pt->refined[s])
      shm_csv_num(csv, pt->max_mult[s]);
    else
      shm_csv_str(csv, "");
    for (size_t i = 0; i < m->n_states; i++)
      shm_csv_num(csv, r->x_final[i]);
    shm_csv_end_row(csv);
  }
}

static void progress(size_t done, size_t total) {
  const int width = 40;
  const int fill = (int)((double)width * (double)done / (double)total);
  fprintf(stderr, "\rlimit-cycle [%.*s%*s] %zu/%zu points", fill,
          "########################################", width - fill, "", done, total);
  if (done == total)
    fputc('\n', stderr);
  fflush(stderr);
}

/* Largest real part of the eigenvalues at point k (-inf if they fail). */
static double chain_max_re(const shm_params *ps, const lc_job *job, size_t k) {
  double p[SHM_MAX_PARAMS], re[SHM_SETTLE_MAX_STATES], im[SHM_SETTLE_MAX_STATES];
  size_t idx[CLI_MAX_SWEEPS];
  double si[CLI_MAX_SWEEPS];
  point_values(job, k, idx, si);
  shm_params_eval(ps, job->n_sweeps, idx, si, p);
  return shm_linear_eig(ps->model, p, re, im, NULL) == SHM_OK ? re[0] : -HUGE_VAL;
}

/* Run all points: chains of points (a row of the first sweep when warm, else
 * single points) in parallel, each chain in order, written in order. */
static int run_all(const shm_params *ps, const lc_job *job, shm_csv *csv, lc_point *all) {
  const shm_model *m = ps->model;
  const size_t chain_len = job->warm && job->n_sweeps > 0 ? job->sweep[0].n : 1;
  const long n_chains = (long)(job->n_points / chain_len);
  const int show = isatty(STDERR_FILENO) && job->n_points > 1;
  int failed = 0;
  size_t done = 0;
#pragma omp parallel for ordered schedule(dynamic, 1)
  for (long c = 0; c < n_chains; c++) {
    lc_point *row = all + (size_t)c * chain_len;
    /* A warm chain starts at the end where the equilibrium is the more
     * unstable: there the cycle grows fastest from a small disturbance. */
    const int down = chain_len > 1 && chain_max_re(ps, job, (size_t)c * chain_len + chain_len - 1) >
                                          chain_max_re(ps, job, (size_t)c * chain_len);
    for (size_t j = 0; j < chain_len; j++) {
      const size_t i = down ? chain_len - 1 - j : j;
      const size_t k = (size_t)c * chain_len + i;
      const lc_point *prev = !job->warm || j == 0 ? NULL : &row[down ? i + 1 : i - 1];
      run_point(ps, job, k, prev, &row[i]);
    }
#pragma omp ordered
    {
      for (size_t i = 0; i < chain_len && !failed; i++) {
        for (int s = 0; s < 2; s++)
          if (row[i].st[s] != SHM_OK && !failed) {
            failed = 1;
            if (show)
              fputc('\n', stderr);
            cli_error(CLI_FAIL, "limit-cycle: point %zu (%s start): %s",
                      (size_t)c * chain_len + i + 1, s == 0 ? "small" : "large",
                      row[i].err[s].msg);
          }
        if (!failed)
          write_point(csv, m, job, (size_t)c * chain_len + i, &row[i]);
      }
      shm_csv_flush(csv);
      done += chain_len;
      if (show && !failed)
        progress(done, job->n_points);
    }
  }
  return failed ? CLI_FAIL : CLI_OK;
}

static int parse_state(const shm_model *m, const char *opt, const char *text, double *x) {
  for (size_t i = 0; i < m->n_states; i++)
    x[i] = 0.0;
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", text);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    char *eq = strchr(tok, '=');
    if (!eq)
      return cli_error(CLI_USAGE, "--%s %s: expected STATE=VALUE[,STATE=VALUE...]", opt, text);
    *eq = '\0';
    const long k = shm_model_state_index(m, tok);
    if (k < 0)
      return cli_error(CLI_USAGE, "--%s %s: model '%s' has no state '%s'", opt, text, m->name,
                       tok);
    if (shm_parse_double(eq + 1, &x[k]) != 0)
      return cli_error(CLI_USAGE, "--%s %s: '%s' is not a number", opt, text, eq + 1);
  }
  return CLI_OK;
}

static int parse_job(const shm_params *ps, const cli_args *args, lc_job *job, char *settings,
                     size_t len) {
  const shm_model *m = ps->model;
  shm_error err;
  int rc = CLI_OK;
  job->n_points = 1;
  for (size_t i = 0; i < args->n && rc == CLI_OK; i++) {
    const int fam = strcmp(args->name[i], "family") == 0;
    if (!fam && strcmp(args->name[i], "sweep") != 0)
      continue;
    if (job->n_sweeps == CLI_MAX_SWEEPS)
      return cli_error(CLI_USAGE, "limit-cycle: at most two of --sweep and --family together");
    if (fam && job->n_sweeps == 0 && !cli_get(args, "sweep"))
      return cli_error(CLI_USAGE, "limit-cycle: --family needs a --sweep to draw curves over");
    if (shm_sweep_parse(m, args->value[i], fam ? "--family" : "--sweep",
                        &job->sweep[job->n_sweeps], &err) != SHM_OK)
      return cli_report(&err);
    job->second_is_family |= fam;
    job->n_points *= job->sweep[job->n_sweeps].n;
    job->n_sweeps++;
  }
  if (job->second_is_family && job->n_sweeps == 2 && strcmp(args->name[0], "family") == 0) {
    /* keep the --sweep first: it is the x axis */
    shm_sweep t = job->sweep[0];
    job->sweep[0] = job->sweep[1];
    job->sweep[1] = t;
  }
  if (job->n_sweeps == 2 && job->sweep[0].param == job->sweep[1].param)
    return cli_error(CLI_USAGE, "limit-cycle: --sweep and --family name the same parameter '%s'",
                     m->params[job->sweep[0].param].name);
  if (job->n_points > 1000000)
    return cli_error(CLI_USAGE, "limit-cycle: %zu points is too many (at most 1000000)",
                     job->n_points);
  const char *start = cli_get(args, "start");
  if (!start || strcmp(start, "both") == 0)
    job->starts = START_SMALL | START_LARGE;
  else if (strcmp(start, "small") == 0)
    job->starts = START_SMALL;
  else if (strcmp(start, "large") == 0)
    job->starts = START_LARGE;
  else
    return cli_error(CLI_USAGE, "--start %s: expected small, large or both", start);
  job->warm = cli_get(args, "warm") != NULL;
  job->polish = cli_get(args, "polish") != NULL;
  const long ipsi = shm_model_state_index(m, "psi");
  const char *dsmall = ipsi >= 0 ? "psi=0.01" : NULL, *dlarge = ipsi >= 0 ? "psi=1" : NULL;
  char def_small[96], def_large[96];
  if (!dsmall) {
    snprintf(def_small, sizeof def_small, "%s=0.01", m->states[0].name);
    snprintf(def_large, sizeof def_large, "%s=1", m->states[0].name);
    dsmall = def_small;
    dlarge = def_large;
  }
  const char *small = cli_get(args, "small") ? cli_get(args, "small") : dsmall;
  const char *large = cli_get(args, "large") ? cli_get(args, "large") : dlarge;
  rc = parse_state(m, "small", small, job->x_small);
  if (rc == CLI_OK)
    rc = parse_state(m, "large", large, job->x_large);
  shm_settle_options_default(m, &job->so);
  if (ipsi >= 0)
    job->so.section_state = (size_t)ipsi;
  long n_agree;
  if (rc == CLI_OK)
    rc = cli_get_double(args, "t-max", job->so.t_max, 1e-6, 1e7, &job->so.t_max);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "settle-tol", job->so.settle_tol, 1e-14, 0.5, &job->so.settle_tol);
  if (rc == CLI_OK)
    rc = cli_get_long(args, "agree", (long)job->so.n_agree, 1, 1000, &n_agree);
  if (rc == CLI_OK)
    job->so.n_agree = (size_t)n_agree;
  if (rc == CLI_OK)
    rc = cli_ode_settings(args, m, NULL, &job->method, &job->oo, settings, len);
  shm_orbit_options_default(&job->oo_shoot);
  /* Shooting integrates the variational equations too, which have no Taylor
   * series: with taylor (the default on somieski) the cycles settle by it and
   * are polished by dopri5. */
  job->oo_shoot.method =
      shm_ode_method_needs_series(job->method) ? shm_ode_method_find("dopri5") : job->method;
  job->oo_shoot.ode = job->oo;
  job->oo_shoot.phase = SHM_PHASE_SECTION;
  job->oo_shoot.phase_state = job->so.section_state;
  if (rc == CLI_OK)
    rc = cli_get_double(args, "shoot-tol", job->oo_shoot.tol, 1e-14, 1e-2, &job->oo_shoot.tol);
  if (rc == CLI_OK)
    snprintf(settings + strlen(settings), len - strlen(settings),
             " small=%s large=%s t_max=%g settle_tol=%g agree=%zu decay_tol=%g warm=%d polish=%d"
             " shoot_tol=%g shoot_method=%s",
             small, large, job->so.t_max, job->so.settle_tol, job->so.n_agree, job->so.decay_tol,
             job->warm, job->polish, job->oo_shoot.tol, shm_ode_method_name(job->oo_shoot.method));
  return rc;
}

/* The figure from the large start's results (else the small one's). */
static int plot_job(const char *path, const shm_params *ps, const lc_job *job,
                    const lc_point *all) {
  const int s = job->starts & START_LARGE ? 1 : 0;
  double *amp = malloc(3 * job->n_points * sizeof *amp);
  if (!amp)
    return cli_error(CLI_FAIL, "--plot: out of memory");
  for (size_t k = 0; k < job->n_points; k++) {
    const shm_settle_result *r = &all[k].r[s];
    const int cyc = r->outcome == SHM_SETTLE_CYCLE;
    amp[k] = cyc ? r->psi_amp : (r->outcome == SHM_SETTLE_DECAYED ? 0.0 : NAN);
    amp[job->n_points + k] = cyc ? r->alpha_amp : (r->outcome == SHM_SETTLE_DECAYED ? 0.0 : NAN);
    amp[2 * job->n_points + k] = cyc ? r->omega : NAN;
  }
  const int rc = plot_limit_cycles(path, ps, job->n_sweeps, job->sweep, job->second_is_family,
                                   amp, amp + job->n_points, amp + 2 * job->n_points);
  free(amp);
  return rc;
}

static int run_limit_cycle(const cli_common *common, const cli_args *args) {
  shm_params *ps;
  int rc = cli_load_params(common, &ps);
  if (rc != CLI_OK)
    return rc;
  const shm_model *m = ps->model;
  lc_job job;
  memset(&job, 0, sizeof job);
  char settings[1024];
  rc = parse_job(ps, args, &job, settings, sizeof settings);
  lc_point *all = NULL;
  shm_csv *csv = NULL;
  shm_error err;
  if (rc == CLI_OK) {
    all = calloc(job.n_points, sizeof *all);
    if (!all)
      rc = cli_error(CLI_FAIL, "limit-cycle: out of memory for %zu points", job.n_points);
  }
  if (rc == CLI_OK && !(csv = shm_csv_open(common->out, &err)))
    rc = cli_report(&err);
  if (rc == CLI_OK) {
    shm_csv_provenance(csv, "limit-cycle", ps, settings);
    shm_csv_comment(csv, "units: omega rad/s, period s, t_end s; amplitudes are half the "
                         "peak-to-peak over the last cycle");
    const shm_var_info *sec = &m->states[job.so.section_state];
    shm_csv_comment(csv, "%s_amp [%s]: %s, %s (the Poincare section state)", sec->name, sec->unit,
                    sec->name, sec->description);
    if (job.so.amp_output >= 0) {
      const shm_var_info *o = &m->outputs[job.so.amp_output];
      shm_csv_comment(csv, "%s_amp [%s]: %s, %s", o->name, o->unit, o->name, o->description);
    } else {
      shm_csv_comment(csv, "alpha_amp: 0 (model '%s' has no output alpha)", m->name);
    }
    for (size_t s = 0; s < job.n_sweeps; s++)
      shm_csv_comment(csv, "sweep: %s (%s)", job.sweep[s].spec,
                      m->params[job.sweep[s].param].unit);
    write_header(csv, m, &job);
    rc = run_all(ps, &job, csv, all);
  }
  if (rc == CLI_OK && common->plot)
    rc = plot_job(common->plot, ps, &job, all);
  if (csv) {
    if (rc == CLI_OK) {
      if (shm_csv_close(csv, &err) != SHM_OK)
        rc = cli_report(&err);
    } else {
      shm_csv_abort(csv);
    }
  }
  free(all);
  for (size_t s = 0; s < job.n_sweeps; s++)
    shm_sweep_free(&job.sweep[s]);
  shm_params_destroy(ps);
  return rc;
}

static const cli_option lc_options[] = {
    {"sweep", 1, "NAME=START:STOP:N", "sweep a parameter (give two for a map)", 1},
    {"family", 1, "NAME=V1,V2,...", "one curve per value (with one --sweep)", 0},
    {"start", 1, "small|large|both", "which disturbances to start from (default both)", 0},
    {"small", 1, "STATE=VALUE,...",
     "the small disturbance, an offset from the equilibrium (default psi=0.01)", 0},
    {"large", 1, "STATE=VALUE,...",
     "the large disturbance, an offset from the equilibrium (default psi=1)", 0},
    {"warm", 0, NULL, "start each point of the first sweep from its neighbour's cycle, "
                      "walking from the more unstable end (much faster maps; follows a "
                      "branch)", 0},
    {"polish", 0, NULL, "refine each cycle by shooting (Newton on the initial state and the "
                        "period, from the settled cycle; with --method taylor it shoots with dopri5, the "
                        "variational equations having no Taylor series): use with a loose "
                        "--settle-tol", 0},
    {"shoot-tol", 1, "TOL", "Newton tolerance of --polish (default 1e-9, relative)", 0},
    {"t-max", 1, "T", "give up after T seconds of simulated time (default 20)", 0},
    {"settle-tol", 1, "TOL", "relative agreement of successive cycles (default 1e-7)", 0},
    {"agree", 1, "N", "successive agreeing cycles required (default 3)", 0},
    CLI_ODE_OPTIONS,
    {NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_limit_cycle = {
    .name = "limit-cycle",
    .summary = "limit cycles from simulation, at a point or as amplitude maps",
    .usage = "[--sweep NAME=START:STOP:N [--sweep ...|--family ...]] [--start both] [--warm] "
             "[--set ...] [--out FILE] [--plot FILE]",
    .details =
        "Integrates the nonlinear model until the motion settles: at the Poincare section\n"
        "(maxima of psi) successive cycles must agree in period and amplitudes to --settle-tol\n"
        "for --agree cycles; 'decayed' once every state is within 1e-4 of its peak\n"
        "excursion, or the motion has come to rest elsewhere (dry friction: stuck, the\n"
        "final state is where); 'not-settled' if --t-max comes first. Runs from a small\n"
        "and a large disturbance and flags bistability when they end differently.\n"
        "CSV columns: the swept parameters, start (small/large), outcome (cycle, decayed,\n"
        "not-settled), psi_amp and alpha_amp (half peak-to-peak over the last cycle of the\n"
        "section state psi and of the model's output alpha; for a model without them the\n"
        "columns are named <first state>_amp, alpha_amp = 0; units and meanings in the CSV\n"
        "comments), omega [rad/s] and period [s] (empty if no full cycle), stable (1 for a\n"
        "cycle reached by simulation, i.e. an attracting one; empty otherwise), bistable,\n"
        "t_end [s], cycles, rel_change (estimated relative distance of the last cycle to\n"
        "the limit), growth_rate [1/s] (ln of the amplitude ratio of the last two cycles\n"
        "over the period: Re lambda for a decaying motion, ~0 on a cycle), refined (1 if\n"
        "--polish refined the cycle by shooting), max_mult (its largest non-trivial\n"
        "Floquet multiplier), the final state. Fast maps: --warm --polish --settle-tol 1e-3:\n"
        "each point first tries Newton from its neighbour's cycle (t_end = 0, cycles = 0\n"
        "in the CSV); where that gives no stable cycle it is settled by simulation from\n"
        "the start given, then refined. Points run in parallel (--threads); rows are written in order as they\n"
        "finish, with a progress bar when standard error is a terminal. --plot draws\n"
        "amplitude and frequency against the first sweep per family, or a coloured map\n"
        "with the Hopf curve (max Re lambda = 0) over it. Example (Figs. 10-11):\n"
        "  shimmy limit-cycle --sweep V=10:100:91 --family k=-10,-20,-30 --plot f10.svg",
    .options = lc_options,
    .run = run_limit_cycle,
    .uses_plot = 1,
};
