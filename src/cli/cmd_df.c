/* cmd_df.c: `shimmy df`, describing-function limit cycles (harmonic balance)
 * at one point or over sweeps and a family, with exact or polynomial
 * describing functions, optionally compared with simulation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "plot_df.h"
#include "shimmy/df.h"
#include "shimmy/settle.h"

#define DF_MAX_CYCLES 8

/* One parameter point's results. */
typedef struct {
  shm_status status;
  shm_error err;
  size_t n;
  shm_hb_cycle cyc[DF_MAX_CYCLES];
  shm_settle_result sim[2]; /* --compare-sim: small and large start */
} df_point;

/* "A0:A1" into lo, hi; errors name the option. Empty or negative ranges are
 * rejected (exit 2). */
static int parse_amp_range(const char *opt, const char *v, double *lo, double *hi) {
  const char *colon = strchr(v, ':');
  char a[64];
  if (!colon || (size_t)(colon - v) >= sizeof a)
    return cli_error(CLI_USAGE, "--%s %s: expected A0:A1 (amplitudes of the input, e.g. rad)",
                     opt, v);
  memcpy(a, v, (size_t)(colon - v));
  a[colon - v] = '\0';
  if (shm_parse_double(a, lo) || shm_parse_double(colon + 1, hi))
    return cli_error(CLI_USAGE, "--%s %s: expected A0:A1 with two numbers", opt, v);
  if (*lo < 0 || *hi < 0)
    return cli_error(CLI_USAGE, "--%s %s: the amplitude range starts below 0 (amplitudes are >= 0)",
                     opt, v);
  if (!(*hi > *lo))
    return cli_error(CLI_USAGE, "--%s %s: the amplitude range is empty (need A0 < A1)", opt, v);
  return CLI_OK;
}

typedef struct {
  const shm_params *ps;
  const shm_model *m;
  shm_sweep dim[CLI_MAX_SWEEPS + 1]; /* sweeps, then the family */
  size_t n_dims, n_points;
  int has_family; /* the last dim is the family */
  int poly;
  shm_df_fit_options fit;
  int fit_range_given;
  shm_hb_options hb;
  int compare_sim;
  double starts[2];
  shm_settle_options sim;
  const shm_ode_method *sim_method;
  shm_ode_options sim_ode;
  df_point *pt;
} df_run;

static void point_values(const df_run *r, size_t k, size_t *idx, double *si) {
  shm_sweep_grid_point(r->dim, r->n_dims, k, idx, si);
}

/* Whether --approx poly replaces law j: not where its describing function is
 * infinite at A = 0 (a relay such as dry friction, no polynomial in A), which
 * keeps its exact describing function. */
static int poly_applies(const shm_model *m, const double *p, size_t j) {
  double N0;
  return shm_df_model_exact(m, j, p, 0.0, &N0, NULL) == SHM_OK;
}

/* Fit polynomial j at parameters p with the run's options. */
static shm_status fit_poly(const df_run *r, const double *p, size_t j, shm_df_poly *poly,
                           shm_error *err) {
  shm_df_fit_options o = r->fit;
  if (!r->fit_range_given) {
    o.a_lo = 0.0;
    o.a_hi = r->m->nonlin[j].amp_fit;
  }
  shm_status st = shm_df_model_poly_fit(r->m, j, p, &o, poly, err);
  if (st != SHM_OK) {
    char inner[sizeof err->msg];
    snprintf(inner, sizeof inner, "%s", err ? err->msg : "");
    shm_error_set(err, st, "--approx poly, %s: %s", r->m->nonlin[j].name, inner);
  }
  return st;
}

static void compute_point(const df_run *r, size_t k, df_point *pt) {
  const shm_model *m = r->m;
  double p[SHM_MAX_PARAMS];
  size_t idx[CLI_MAX_SWEEPS + 1];
  double si[CLI_MAX_SWEEPS + 1];
  point_values(r, k, idx, si);
  shm_params_eval(r->ps, r->n_dims, idx, si, p);
  shm_error_clear(&pt->err);
  pt->n = 0;
  shm_df_poly poly[64];
  shm_df_override ov[64];
  shm_hb_options hb = r->hb;
  if (r->poly) {
    for (size_t j = 0; j < m->n_nonlin && j < 64; j++) {
      if (!poly_applies(m, p, j)) {
        ov[j] = (shm_df_override){NULL, NULL};
        continue;
      }
      pt->status = fit_poly(r, p, j, &poly[j], &pt->err);
      if (pt->status != SHM_OK)
        return;
      ov[j] = (shm_df_override){shm_df_poly_override, &poly[j]};
    }
    hb.df = ov;
  }
  pt->status = shm_hb_solve(m, p, &hb, pt->cyc, DF_MAX_CYCLES, &pt->n, &pt->err);
  if (pt->status != SHM_OK || !r->compare_sim)
    return;
  for (int s = 0; s < 2; s++) {
    double x0[SHM_HB_MAX_STATES];
    shm_model_equilibrium(m, p, x0);
    x0[r->sim.section_state] += r->starts[s];
    pt->status = shm_settle(m, p, r->sim_method, &r->sim_ode, &r->sim, x0, &pt->sim[s], &pt->err);
    if (pt->status != SHM_OK)
      return;
  }
}

static void compute(const df_run *r) {
  const long np = (long)r->n_points;
#pragma omp parallel for schedule(dynamic)
  for (long k = 0; k < np; k++)
    compute_point(r, (size_t)k, &r->pt[k]);
}

static int write_csv(const cli_common *common, const df_run *r, const char *settings) {
  const shm_model *m = r->m;
  shm_error err;
  shm_csv *csv = shm_csv_open(common->out, &err);
  if (!csv)
    return cli_report(&err);
  shm_csv_provenance(csv, "df", r->ps, settings);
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
                    m->states[r->sim.section_state].name, r->starts[0], r->starts[1],
                    r->sim.settle_tol, r->sim.t_max, m->nonlin[0].input);
  for (size_t s = 0; s < r->n_dims; s++)
    shm_csv_comment(csv, "%s: %s (%s)",
                    r->has_family && s + 1 == r->n_dims ? "family" : "sweep", r->dim[s].spec,
                    m->params[r->dim[s].param].unit);
  for (size_t s = 0; s < r->n_dims; s++)
    shm_csv_str(csv, m->params[r->dim[s].param].name);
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
    const df_point *pt = &r->pt[k];
    size_t idx[CLI_MAX_SWEEPS + 1];
    double si[CLI_MAX_SWEEPS + 1];
    point_values(r, k, idx, si);
    const size_t rows = pt->n ? pt->n : (r->compare_sim ? 1 : 0);
    for (size_t c = 0; c < rows; c++) {
      for (size_t s = 0; s < r->n_dims; s++)
        shm_csv_num(csv, shm_param_to_display(m, idx[s], si[s]));
      if (pt->n) {
        const shm_hb_cycle *cy = &pt->cyc[c];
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
        for (int s = 0; s < 2; s++) {
          const shm_settle_result *sr = &pt->sim[s];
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
  return shm_csv_close(csv, &err) == SHM_OK ? CLI_OK : cli_report(&err);
}

/* Parse the options into r; CLI_OK or the exit code (printed). */
static int parse(const cli_args *args, df_run *r, char *settings, size_t settings_len) {
  const shm_model *m = r->m;
  shm_error err;
  int rc = CLI_OK;
  size_t n_sweeps = 0;
  r->n_points = 1;
  for (size_t i = 0; i < args->n && rc == CLI_OK; i++) {
    if (strcmp(args->name[i], "sweep") != 0)
      continue;
    if (n_sweeps == CLI_MAX_SWEEPS)
      return cli_error(CLI_USAGE, "df: at most %d --sweep options", CLI_MAX_SWEEPS);
    if (shm_sweep_parse(m, args->value[i], "--sweep", &r->dim[r->n_dims], &err) != SHM_OK)
      return cli_report(&err);
    r->n_points *= r->dim[r->n_dims].n;
    r->n_dims++;
    n_sweeps++;
  }
  const char *fam = cli_get(args, "family");
  if (fam) {
    if (shm_sweep_parse(m, fam, "--family", &r->dim[r->n_dims], &err) != SHM_OK)
      return cli_report(&err);
    r->n_points *= r->dim[r->n_dims].n;
    r->n_dims++;
    r->has_family = 1;
  }
  for (size_t a = 0; a < r->n_dims; a++)
    for (size_t b = a + 1; b < r->n_dims; b++)
      if (r->dim[a].param == r->dim[b].param)
        return cli_error(CLI_USAGE, "df: --sweep/--family name the same parameter '%s' twice",
                         m->params[r->dim[a].param].name);
  if (r->n_points > 200000)
    return cli_error(CLI_USAGE, "df: %zu points is too many (at most 200000)", r->n_points);

  const char *approx = cli_get(args, "approx");
  if (approx && strcmp(approx, "exact") && strcmp(approx, "poly"))
    return cli_error(CLI_USAGE, "--approx %s: expected exact or poly", approx);
  r->poly = approx && strcmp(approx, "poly") == 0;
  shm_df_fit_options_default(&r->fit);
  long order, samples;
  rc = cli_get_long(args, "poly-order", 2, 0, 1000, &order);
  if (rc == CLI_OK)
    rc = cli_get_long(args, "fit-samples", 200, 1, 100000, &samples);
  if (rc != CLI_OK)
    return rc;
  r->fit.degree = (size_t)order;
  r->fit.n_samples = (size_t)samples;
  if (!r->poly && (cli_get(args, "poly-order") || cli_get(args, "fit-range") ||
                   cli_get(args, "fit-samples")))
    return cli_error(CLI_USAGE, "df: --poly-order, --fit-range and --fit-samples need --approx poly");
  const char *fr = cli_get(args, "fit-range");
  if (fr) {
    rc = parse_amp_range("fit-range", fr, &r->fit.a_lo, &r->fit.a_hi);
    if (rc != CLI_OK)
      return rc;
    r->fit_range_given = 1;
  }
  shm_hb_options_default(&r->hb);
  const char *ar = cli_get(args, "amp-range");
  if (ar) {
    rc = parse_amp_range("amp-range", ar, &r->hb.a_min, &r->hb.a_max);
    if (rc != CLI_OK)
      return rc;
  }
  long scan;
  rc = cli_get_long(args, "scan", 1000, 2, 10000000, &scan);
  if (rc != CLI_OK)
    return rc;
  r->hb.n_scan = (size_t)scan;

  r->compare_sim = cli_get(args, "compare-sim") != NULL;
  shm_settle_options_default(r->m, &r->sim);
  r->starts[0] = 0.01;
  r->starts[1] = 1.0;
  char ode_settings[256] = "";
  if (r->compare_sim) {
    /* Simulation measures the amplitude of the first nonlinearity's input,
     * read from the model output of that name. */
    r->sim.amp_output = shm_model_output_index(r->m, r->m->nonlin[0].input);
    if (r->sim.amp_output < 0)
      return cli_error(CLI_USAGE, "df --compare-sim: model '%s' has no output '%s' to measure",
                       r->m->name, r->m->nonlin[0].input);
    const long ipsi = shm_model_state_index(r->m, "psi");
    r->sim.section_state = ipsi >= 0 ? (size_t)ipsi : 0;
    rc = cli_get_double(args, "sim-time", r->sim.t_max, 1e-6, 1e6, &r->sim.t_max);
    if (rc == CLI_OK)
      rc = cli_get_double(args, "settle-tol", r->sim.settle_tol, 1e-14, 0.5, &r->sim.settle_tol);
    if (rc != CLI_OK)
      return rc;
    const char *st = cli_get(args, "sim-starts");
    if (st) {
      char a[64];
      const char *comma = strchr(st, ',');
      if (!comma || (size_t)(comma - st) >= sizeof a)
        return cli_error(CLI_USAGE, "--sim-starts %s: expected SMALL,LARGE", st);
      memcpy(a, st, (size_t)(comma - st));
      a[comma - st] = '\0';
      if (shm_parse_double(a, &r->starts[0]) || shm_parse_double(comma + 1, &r->starts[1]))
        return cli_error(CLI_USAGE, "--sim-starts %s: expected two numbers SMALL,LARGE", st);
    }
    rc = cli_ode_settings(args, r->m, NULL, &r->sim_method, &r->sim_ode, ode_settings, sizeof ode_settings);
    if (rc != CLI_OK)
      return rc;
  } else if (cli_get(args, "sim-time") || cli_get(args, "settle-tol") ||
             cli_get(args, "sim-starts") || cli_get(args, "method") ||
             cli_get(args, "rtol") || cli_get(args, "atol")) {
    return cli_error(CLI_USAGE, "df: the simulation options need --compare-sim");
  }
  int len = snprintf(settings, settings_len,
                     "harmonic balance: describing functions %s, amplitude scan %zu points",
                     r->poly ? "polynomial" : "exact", r->hb.n_scan);
  if (ar)
    len += snprintf(settings + len, settings_len - (size_t)len, " over %s", ar);
  if (r->poly)
    len += snprintf(settings + len, settings_len - (size_t)len,
                    "; even polynomial of degree %zu, N(0) pinned, %zu samples over %s",
                    r->fit.degree, r->fit.n_samples, fr ? fr : "0:amp_fit of each law");
  if (r->compare_sim)
    snprintf(settings + len, settings_len - (size_t)len,
             "; simulation %s settle_tol=%g t_max=%g starts=%g,%g", ode_settings,
             r->sim.settle_tol, r->sim.t_max, r->starts[0], r->starts[1]);
  return CLI_OK;
}

static int run_df(const cli_common *common, const cli_args *args) {
  shm_params *ps;
  int rc = cli_load_params(common, &ps);
  if (rc != CLI_OK)
    return rc;
  df_run r;
  memset(&r, 0, sizeof r);
  r.ps = ps;
  r.m = ps->model;
  char settings[1024] = "";
  if (r.m->n_nonlin == 0) {
    rc = cli_error(CLI_USAGE, "df: model '%s' lists no static nonlinearities", r.m->name);
  } else {
    rc = parse(args, &r, settings, sizeof settings);
  }
  if (rc == CLI_OK) {
    /* Check the polynomial fit and the amplitude range once, before any work. */
    shm_error err;
    shm_error_clear(&err);
    if (r.poly)
      for (size_t j = 0; j < r.m->n_nonlin && rc == CLI_OK; j++) {
        shm_df_poly poly;
        if (poly_applies(r.m, ps->value, j) && fit_poly(&r, ps->value, j, &poly, &err) != SHM_OK)
          rc = cli_report(&err);
      }
  }
  if (rc == CLI_OK) {
    r.pt = calloc(r.n_points, sizeof *r.pt);
    if (!r.pt)
      rc = cli_error(CLI_FAIL, "df: out of memory for %zu points", r.n_points);
  }
  if (rc == CLI_OK) {
    compute(&r);
    for (size_t k = 0; k < r.n_points; k++)
      if (r.pt[k].status != SHM_OK) {
        if (r.n_points == 1)
          rc = cli_report(&r.pt[k].err);
        else
          rc = cli_error(r.pt[k].err.status == SHM_ERANGE ? CLI_USAGE : CLI_FAIL,
                         "df: point %zu: %s", k + 1, r.pt[k].err.msg);
        break;
      }
  }
  if (rc == CLI_OK && common->plot) {
    plot_df_data d = {ps, r.n_dims, r.dim, r.n_points, r.poly, &r.fit, r.fit_range_given,
                      r.compare_sim, NULL, NULL, NULL, NULL, NULL};
    d.n_cycles = malloc(r.n_points * sizeof *d.n_cycles);
    d.amp = malloc(r.n_points * sizeof *d.amp);
    d.omega = malloc(r.n_points * sizeof *d.omega);
    d.sim_amp = malloc(r.n_points * sizeof *d.sim_amp);
    d.sim_omega = malloc(r.n_points * sizeof *d.sim_omega);
    if (!d.n_cycles || !d.amp || !d.omega || !d.sim_amp || !d.sim_omega) {
      rc = cli_error(CLI_FAIL, "df: out of memory for the figure");
    } else {
      for (size_t k = 0; k < r.n_points; k++) {
        /* The largest predicted cycle at each point (the outer one). */
        d.n_cycles[k] = r.pt[k].n;
        d.amp[k] = r.pt[k].n ? r.pt[k].cyc[r.pt[k].n - 1].amplitude : NAN;
        d.omega[k] = r.pt[k].n ? r.pt[k].cyc[r.pt[k].n - 1].omega : NAN;
        const shm_settle_result *sr = &r.pt[k].sim[0];
        const int cyc = sr->outcome == SHM_SETTLE_CYCLE;
        d.sim_amp[k] = r.compare_sim && sr->outcome != SHM_SETTLE_NOT_SETTLED ? sr->alpha_amp : NAN;
        d.sim_omega[k] = r.compare_sim && cyc ? sr->omega : NAN;
      }
      rc = plot_df(common->plot, &d);
    }
    free(d.n_cycles);
    free(d.amp);
    free(d.omega);
    free(d.sim_amp);
    free(d.sim_omega);
  }
  if (rc == CLI_OK)
    rc = write_csv(common, &r, settings);
  for (size_t s = 0; s < r.n_dims; s++)
    shm_sweep_free(&r.dim[s]);
  free(r.pt);
  shm_params_destroy(ps);
  return rc;
}

static const cli_option df_options[] = {
    {"sweep", 1, "NAME=START:STOP:N", "sweep a parameter (N points) or NAME=V1,V2,...; at most 2",
     1},
    {"family", 1, "NAME=V1,V2,...", "one curve per value (e.g. k=0,-10,-20,-30,-40)", 0},
    {"approx", 1, "exact|poly", "describing functions: exact (default) or polynomial fits", 0},
    {"poly-order", 1, "N", "even degree in A of the polynomial fits (default 2)", 0},
    {"fit-range", 1, "A0:A1", "amplitude range of the fits (default 0:amp_fit, 0:0.2 rad)", 0},
    {"fit-samples", 1, "N", "equally spaced fit samples (default 200)", 0},
    {"amp-range", 1, "A0:A1", "amplitudes searched for cycles (default 0:1.5 rad for alpha)", 0},
    {"scan", 1, "N", "scan points over the amplitude range (default 1000)", 0},
    {"compare-sim", 0, NULL, "also simulate each point and measure the cycle reached", 0},
    {"sim-time", 1, "T", "give up the simulation after T seconds (default 20)", 0},
    {"settle-tol", 1, "TOL", "settled when the cycle is within TOL of its limit (default 1e-7)", 0},
    {"sim-starts", 1, "SMALL,LARGE", "initial offsets of the first state (default 0.01,1)", 0},
    CLI_ODE_OPTIONS,
    {NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_df = {
    .name = "df",
    .summary = "describing-function limit cycles (harmonic balance) at a point or over sweeps",
    .usage = "[--sweep NAME=START:STOP:N] [--family NAME=V1,...] [--approx exact|poly] "
             "[--compare-sim] [--set ...] [--out FILE] [--plot FILE]",
    .details =
        "Replaces each static nonlinearity of the model by its describing function at the\n"
        "amplitude A of its input (for somieski: the slip angle alpha, with Mz and Fy) and\n"
        "finds every A at which the quasi-linear system has a pair lambda = +-i omega: the\n"
        "predicted limit cycles (scan of A for sign changes of the pair's real part, refined\n"
        "by bisection). The input (alpha: the model's output of that name, e.g. for\n"
        "somieski atan(y1/sigma), for gear5d atan(lambda/sigma); 'shimmy models' describes\n"
        "them) is the signal assumed sinusoidal; the quasi-linear system is linearised at\n"
        "the equilibrium (alpha ~ its linear part), as in Somieski's block diagram.\n"
        "CSV columns: the swept parameters, cycle (1, 2, ... by amplitude), amplitude (of\n"
        "the input, rad), omega [rad/s], stable (1: a slightly larger A decays), and each\n"
        "state's amplitude from the quasi-linear eigenvector (psi_amp ...). With\n"
        "--compare-sim: the amplitude and frequency of the cycle reached by simulation\n"
        "from a small and a large start, and the outcome (cycle, decayed, not-settled),\n"
        "measured as 'shimmy limit-cycle' does (settled to --settle-tol).\n"
        "--plot draws the describing functions against their polynomial fits (Fig. 14),\n"
        "omega (Fig. 15) and the amplitude (Fig. 16) against the first swept parameter,\n"
        "one curve per family value. Example (Figs. 15-16):\n"
        "  shimmy df --sweep V=5:100:96 --family k=0,-10,-20,-30,-40 --plot fig16.svg",
    .options = df_options,
    .run = run_df,
    .uses_plot = 1,
};
