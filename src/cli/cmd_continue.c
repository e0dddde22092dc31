/* cmd_continue.c: `shimmy continue`, pseudo-arclength continuation of the
 * equilibria in one parameter (Hopf points, with their criticality), of the
 * periodic orbits born at each Hopf point or at the describing function's
 * cycles (--start-df), and with --param2 of the Hopf points (the stability
 * boundary) and the folds of cycles (--curves lp) in two parameters. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "shimmy/continuation.h"
#include "shimmy/df.h"
#include "shimmy/plot.h"

#define MAX_BRANCHES 32
#define MAX_UZ 256

/* The amplitude columns: "<name>_amp" of the section state (the state
 * named psi if the model has one, else its first state) and of the slip
 * angle output (the output named alpha, if any); for somieski and gear5d
 * psi_amp and alpha_amp, as `limit-cycle` names them. */
typedef struct {
  size_t n;
  size_t var[2];
  char name[2][80];
  const shm_var_info *info[2];
} amp_cols;

static void find_amp_cols(const shm_model *m, amp_cols *a) {
  a->n = 0;
  const long psi = shm_model_state_index(m, "psi");
  const long alpha = shm_model_output_index(m, "alpha");
  const size_t is = psi >= 0 ? (size_t)psi : 0;
  a->var[a->n] = is;
  a->info[a->n] = &m->states[is];
  snprintf(a->name[a->n++], sizeof a->name[0], "%s_amp", m->states[is].name);
  if (alpha >= 0) {
    a->var[a->n] = m->n_states + (size_t)alpha;
    a->info[a->n] = &m->outputs[alpha];
    snprintf(a->name[a->n++], sizeof a->name[0], "%s_amp", m->outputs[alpha].name);
  }
}

static const char *kind_name(shm_branch_kind k) {
  return k == SHM_BRANCH_EQUILIBRIA ? "equilibrium"
         : k == SHM_BRANCH_CYCLES   ? "cycle"
         : k == SHM_BRANCH_LP_CURVE ? "lp"
                                    : "hopf";
}

static int is_curve(shm_branch_kind k) {
  return k == SHM_BRANCH_HOPF_CURVE || k == SHM_BRANCH_LP_CURVE;
}

typedef struct {
  shm_branch br[MAX_BRANCHES];
  size_t n;
  char failed[MAX_BRANCHES][400]; /* branches that could not be computed */
  size_t n_failed;
} run_t;

/* Note a failed branch: a warning now, a CSV comment later. */
static void note_failure(run_t *r, const char *fmt, ...) {
  if (r->n_failed == MAX_BRANCHES)
    return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->failed[r->n_failed], sizeof r->failed[0], fmt, ap);
  va_end(ap);
  fprintf(stderr, "shimmy: warning: continue: %s\n", r->failed[r->n_failed]);
  r->n_failed++;
}

static void run_free(run_t *r) {
  for (size_t i = 0; i < r->n; i++)
    shm_branch_free(&r->br[i]);
}

static int write_csv(const cli_common *common, const shm_params *ps, const char *settings,
                     const run_t *r, size_t ip, int two, size_t ip2, double fixed2) {
  const shm_model *m = ps->model;
  amp_cols ac;
  find_amp_cols(m, &ac);
  shm_error err;
  shm_csv *csv = shm_csv_open(common->out, &err);
  if (!csv)
    return cli_report(&err);
  shm_csv_provenance(csv, "continue", ps, settings);
  shm_csv_comment(csv, "amplitudes: half the peak-to-peak over one period (extrema located as "
                       "events on the rates)");
  for (size_t i = 0; i < ac.n; i++)
    shm_csv_comment(csv, "%s [%s]: %s, %s", ac.name[i], ac.info[i]->unit, ac.info[i]->name,
                    ac.info[i]->description);
  shm_csv_comment(csv, "stable: equilibria max Re(lambda) < 0, cycles every non-trivial Floquet "
                       "multiplier inside the unit circle");
  shm_csv_comment(csv, "max_mult: cycles the largest non-trivial |Floquet multiplier|, "
                       "equilibria exp(max_re period); max_re [1/s]: equilibria max Re(lambda), "
                       "cycles ln(max_mult)/period");
  for (size_t f = 0; f < r->n_failed; f++)
    shm_csv_comment(csv, "FAILED: %s", r->failed[f]);
  for (size_t b = 0; b < r->n; b++) {
    const shm_branch *br = &r->br[b];
    shm_csv_comment(csv, "branch %zu: %s, %zu points, ended: %s", b + 1, kind_name(br->kind),
                    br->n, br->stop_reason);
    for (size_t k = 0; k < br->n; k++) {
      const shm_cont_point *pt = &br->pt[k];
      if (pt->type == SHM_PT_HB && br->kind == SHM_BRANCH_EQUILIBRIA)
        shm_csv_comment(csv, "HB on branch %zu: %s = %.12g %s, omega = %.10g rad/s, l1 = %.6g: %s",
                        b + 1, m->params[ip].name, shm_param_to_display(m, ip, pt->param),
                        m->params[ip].unit, pt->omega, pt->l1,
                        isnan(pt->l1) ? "criticality unknown"
                        : pt->l1 < 0  ? "supercritical (stable cycles born on the unstable side)"
                                      : "subcritical (unstable cycles born on the stable side)");
    }
  }
  const char *names[16];
  size_t nh = 0;
  names[nh++] = "branch";
  names[nh++] = "kind";
  names[nh++] = m->params[ip].name;
  if (two)
    names[nh++] = m->params[ip2].name;
  names[nh++] = "type";
  names[nh++] = "stable";
  for (size_t i = 0; i < ac.n; i++)
    names[nh++] = ac.name[i];
  names[nh++] = "omega";
  names[nh++] = "period";
  names[nh++] = "max_mult";
  names[nh++] = "max_re";
  names[nh++] = "trivial_dev";
  names[nh++] = "l1";
  shm_csv_header(csv, nh, names);
  for (size_t b = 0; b < r->n; b++) {
    const shm_branch *br = &r->br[b];
    for (size_t k = 0; k < br->n; k++) {
      const shm_cont_point *pt = &br->pt[k];
      shm_csv_int(csv, (long)b + 1);
      shm_csv_str(csv, kind_name(br->kind));
      shm_csv_num(csv, shm_param_to_display(m, ip, pt->param));
      if (two)
        shm_csv_num(csv, shm_param_to_display(m, ip2, is_curve(br->kind) ? pt->param2 : fixed2));
      shm_csv_str(csv, shm_point_type_label(pt->type));
      shm_csv_int(csv, pt->stable);
      for (size_t i = 0; i < ac.n; i++)
        shm_csv_num(csv, br->kind == SHM_BRANCH_CYCLES || br->kind == SHM_BRANCH_LP_CURVE
                             ? shm_branch_amplitude(br, k, ac.var[i])
                             : 0.0);
      shm_csv_num(csv, pt->omega);
      shm_csv_num(csv, pt->period);
      shm_csv_num(csv, pt->max_mult);
      shm_csv_num(csv, pt->max_re);
      shm_csv_num(csv, pt->trivial_dev);
      shm_csv_num(csv, isnan(pt->l1) ? 0.0 : pt->l1);
      shm_csv_end_row(csv);
    }
  }
  return shm_csv_close(csv, &err) == SHM_OK ? CLI_OK : cli_report(&err);
}

/* Bifurcation diagram: amplitude against the parameter (stable solid,
 * unstable dashed, special points labelled), or the Hopf curve. */
static int plot_diagram(const char *path, const shm_params *ps, const run_t *r, size_t ip,
                        int two, size_t ip2) {
  const shm_model *m = ps->model;
  amp_cols ac;
  find_amp_cols(m, &ac);
  shm_error err;
  shm_plot *pl = shm_plot_create(path, 1, 1, &err);
  if (!pl)
    return cli_report(&err);
  char xl[128], yl[128], title[160];
  snprintf(xl, sizeof xl, "%s [%s]", m->params[ip].name, m->params[ip].unit);
  if (two)
    snprintf(yl, sizeof yl, "%s [%s]", m->params[ip2].name, m->params[ip2].unit);
  else
    snprintf(yl, sizeof yl, "%s (half peak-to-peak)", ac.name[0]);
  snprintf(title, sizeof title, two ? "Hopf (HB) and fold-of-cycles (LP) curves, model %s"
                                    : "Bifurcation diagram, model %s", m->name);
  shm_plot_axes ax = SHM_PLOT_AXES_AUTO;
  ax.title = title;
  ax.xlabel = xl;
  ax.ylabel = yl;
  shm_plot_panel(pl, &ax);
  int legend_s = 0, legend_u = 0;
  for (size_t b = 0; b < r->n; b++) {
    const shm_branch *br = &r->br[b];
    if (two != is_curve(br->kind))
      continue;
    double *x = malloc(br->n * sizeof *x), *y = malloc(br->n * sizeof *y);
    if (!x || !y) {
      free(x);
      free(y);
      shm_plot_destroy(pl);
      return cli_error(CLI_FAIL, "continue: out of memory for the figure");
    }
    for (size_t k = 0; k < br->n; k++) {
      x[k] = shm_param_to_display(m, ip, br->pt[k].param);
      y[k] = two ? shm_param_to_display(m, ip2, br->pt[k].param2)
                 : br->kind == SHM_BRANCH_CYCLES ? shm_branch_amplitude(br, k, ac.var[0]) : 0.0;
    }
    if (br->n == 1) { /* a lone point (a curve that could not leave its start) */
      shm_plot_style st = SHM_PLOT_STYLE_AUTO;
      st.marker = SHM_PLOT_MARKER_CIRCLE;
      shm_plot_points(pl, 1, x, y, &st, NULL);
    }
    /* Runs of equal stability, sharing their end points. */
    for (size_t a = 0; a + 1 < br->n;) {
      size_t e = a + 1;
      const int s = two ? 1 : br->pt[a + 1].stable;
      while (e + 1 < br->n && (two ? 1 : br->pt[e + 1].stable) == s)
        e++;
      shm_plot_style st = SHM_PLOT_STYLE_AUTO;
      st.colour = br->kind == SHM_BRANCH_CYCLES       ? 0
                  : br->kind == SHM_BRANCH_HOPF_CURVE ? 3
                  : br->kind == SHM_BRANCH_LP_CURVE   ? 1
                                                      : 7;
      st.dash = s ? SHM_PLOT_SOLID : SHM_PLOT_DASHED;
      const char *label = NULL;
      if (two && br->kind == SHM_BRANCH_HOPF_CURVE && !legend_s++)
        label = "Hopf (HB)";
      if (two && br->kind == SHM_BRANCH_LP_CURVE && !legend_u++)
        label = "fold of cycles (LP)";
      if (!two && s && !legend_s++)
        label = "stable";
      if (!two && !s && !legend_u++)
        label = "unstable";
      shm_plot_line(pl, e - a + 1, x + a, y + a, &st, label);
      a = e;
    }
    for (size_t k = 0; k < br->n; k++) {
      const shm_point_type t = br->pt[k].type;
      if (t == SHM_PT_REGULAR || t == SHM_PT_UZ)
        continue;
      shm_plot_style st = SHM_PLOT_STYLE_AUTO;
      st.colour = SHM_PLOT_BLACK;
      st.marker = SHM_PLOT_MARKER_CIRCLE;
      shm_plot_points(pl, 1, x + k, y + k, &st, NULL);
      shm_plot_text(pl, x[k], y[k], shm_point_type_label(t));
    }
    free(x);
    free(y);
  }
  const shm_status st = shm_plot_finish(pl, &err);
  shm_plot_destroy(pl);
  return st == SHM_OK ? CLI_OK : cli_report(&err);
}

/* Whether branch br passes through the orbit of amplitude amp (variable var)
 * at parameter mu: a point bracketing mu with the amplitude interpolated
 * within 1e-3 relative. */
static int on_branch(const shm_branch *br, size_t var, double mu, double amp) {
  for (size_t k = 0; k + 1 < br->n; k++) {
    const double a = br->pt[k].param, b = br->pt[k + 1].param;
    if (!((a - mu) * (b - mu) <= 0.0) || a == b)
      continue;
    const double s = (mu - a) / (b - a);
    const double am = (1 - s) * shm_branch_amplitude(br, k, var) +
                      s * shm_branch_amplitude(br, k + 1, var);
    if (fabs(am - amp) <= 1e-3 * fabs(amp))
      return 1;
  }
  return 0;
}

/* --uz V1,V2,... (display units) into SI values. */
static int parse_uz(const shm_model *m, size_t ip, const char *spec, double *uz, size_t *n) {
  *n = 0;
  if (!spec)
    return CLI_OK;
  char buf[4096];
  snprintf(buf, sizeof buf, "%s", spec);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    double v;
    if (shm_parse_double(tok, &v) != 0)
      return cli_error(CLI_USAGE, "--uz %s: '%s' is not a number (%s in %s)", spec, tok,
                       m->params[ip].name, m->params[ip].unit);
    if (*n == MAX_UZ)
      return cli_error(CLI_USAGE, "--uz %s: at most %d values", spec, MAX_UZ);
    uz[(*n)++] = shm_param_to_si(m, ip, v);
  }
  if (*n == 0)
    return cli_error(CLI_USAGE, "--uz %s: expected V1,V2,...", spec);
  return CLI_OK;
}

static int parse_range(const shm_model *m, const char *opt, const char *spec, size_t *ip,
                       double *lo, double *hi) {
  shm_error err;
  if (shm_range_parse(m, spec, opt, ip, lo, hi, &err) != SHM_OK)
    return cli_report(&err);
  const double ends[2] = {*lo, *hi};
  for (int i = 0; i < 2; i++)
    if (shm_param_check_value(m, *ip, shm_param_to_display(m, *ip, ends[i]), &err) != SHM_OK)
      return cli_error(CLI_USAGE, "%s %s: %s", opt, spec, err.msg);
  return CLI_OK;
}

enum { CURVE_HOPF = 1u, CURVE_LP = 2u };

static void warn_mx(const shm_branch *br, size_t num, const shm_model *m, size_t ip) {
  if (br->n && br->pt[br->n - 1].type == SHM_PT_MX)
    fprintf(stderr,
            "shimmy: warning: continue: branch %zu stopped at %s = %.10g (labelled MX): %s\n",
            num, m->params[ip].name, shm_param_to_display(m, ip, br->pt[br->n - 1].param),
            br->stop_reason);
}

/* The next branch slot, initialised; NULL when the run holds MAX_BRANCHES
 * already, with "<what> skipped" noted (what: printf-style). */
static shm_branch *claim_branch(run_t *r, const char *what, ...) {
  if (r->n == MAX_BRANCHES) {
    char buf[256];
    va_list ap;
    va_start(ap, what);
    vsnprintf(buf, sizeof buf, what, ap);
    va_end(ap);
    note_failure(r, "more than %d branches: %s skipped", MAX_BRANCHES, buf);
    return NULL;
  }
  shm_branch *br = &r->br[r->n];
  shm_branch_init(br);
  return br;
}

/* Keep the branch computed in the claimed slot (warning if it stopped at MX). */
static void keep_branch(run_t *r, const shm_model *m, size_t ip) {
  r->n++;
  warn_mx(&r->br[r->n - 1], r->n, m, ip);
}

/* 1 if (mu, mu2) lies on a curve of `kind` computed already (a segment
 * crossing mu2 within 1e-3 of the range of mu): two Hopf points, or two
 * folds, of one closed curve give it once. */
static int on_curve(const run_t *r, shm_branch_kind kind, double mu, double mu2, double lo,
                    double hi) {
  const double tol = 1e-3 * (hi - lo);
  for (size_t b = 0; b < r->n; b++) {
    const shm_branch *br = &r->br[b];
    for (size_t k = 0; br->kind == kind && k < br->n; k++) {
      const shm_cont_point *a = &br->pt[k];
      if (a->param2 == mu2 && fabs(a->param - mu) <= tol)
        return 1;
      if (k + 1 == br->n)
        continue;
      const shm_cont_point *c = &br->pt[k + 1];
      if ((a->param2 - mu2) * (c->param2 - mu2) < 0) {
        const double f = (mu2 - a->param2) / (c->param2 - a->param2);
        if (fabs(a->param + f * (c->param - a->param) - mu) <= tol)
          return 1;
      }
    }
  }
  return 0;
}

/* The branches of `kind` (cycles or Hopf curves) from every Hopf point of
 * the equilibrium branch r->br[0]; failures noted. Returns how many were
 * computed. */
static size_t run_branches(run_t *r, const shm_params *ps, size_t ip, double lo, double hi,
                           size_t ip2, double lo2, double hi2, const shm_cont_options *opt,
                           shm_branch_kind kind) {
  const shm_model *m = ps->model;
  const shm_branch *eq = &r->br[0];
  size_t done = 0;
  for (size_t k = 0; k < eq->n; k++) {
    if (eq->pt[k].type != SHM_PT_HB)
      continue;
    const double mu = eq->pt[k].param;
    const char *what = kind == SHM_BRANCH_CYCLES ? "cycle branch" : "Hopf curve";
    if (kind == SHM_BRANCH_HOPF_CURVE && on_curve(r, kind, mu, ps->value[ip2], lo, hi))
      continue; /* on the curve from an earlier Hopf point */
    shm_branch *br = claim_branch(r, "the %s from the Hopf point at %s = %.10g", what,
                                  m->params[ip].name, shm_param_to_display(m, ip, mu));
    if (!br)
      continue;
    const double *xh = eq->x + k * eq->n_states;
    shm_error err;
    const shm_status st =
        kind == SHM_BRANCH_CYCLES
            ? shm_cont_cycles_from_hopf(ps, ip, lo, hi, xh, mu, opt, br, &err)
            : shm_cont_hopf_curve(ps, ip, lo, hi, ip2, lo2, hi2, xh, mu, opt, br, &err);
    if (st != SHM_OK) {
      note_failure(r, "%s from the Hopf point at %s = %.10g: %s", what, m->params[ip].name,
                   shm_param_to_display(m, ip, mu), err.msg);
      shm_branch_free(br);
      continue;
    }
    keep_branch(r, m, ip);
    done++;
  }
  return done;
}

/* --start-df: the cycles the harmonic balance predicts at the current
 * parameter values, each converged by shooting from the predicted motion
 * (phase: the first state at cos(pi/4) of its amplitude, away from its
 * turning points) and continued both ways; cycles already on a branch are
 * skipped. A prediction that cannot be shot or continued is a failure noted
 * like any other branch's. Returns how many branches were computed. */
static size_t cycles_from_df(run_t *r, const shm_params *ps, size_t ip, double lo, double hi,
                             const shm_cont_options *opt) {
  const shm_model *m = ps->model;
  const double mu0 = ps->value[ip];
  const char *pn = m->params[ip].name, *pu = m->params[ip].unit;
  const double mud = shm_param_to_display(m, ip, mu0);
  shm_hb_cycle cyc[8];
  size_t nc = 0, done = 0;
  shm_error err;
  if (shm_hb_solve(m, ps->value, NULL, cyc, 8, &nc, &err) != SHM_OK) {
    note_failure(r, "cycle branches from the describing function at %s = %g %s: %s", pn, mud, pu,
                 err.msg);
    return 0;
  }
  if (nc == 0) {
    note_failure(r, "cycle branches from the describing function: it predicts no limit cycle at "
                    "%s = %g %s", pn, mud, pu);
    return 0;
  }
  for (size_t c = 0; c < nc; c++) {
    double x[SHM_ORBIT_MAX_STATES];
    shm_hb_cycle_state(&cyc[c], M_PI / 4 - cyc[c].state_phase[0], x);
    static shm_orbit orb;
    if (shm_orbit_shoot(m, ps->value, x, 2 * M_PI / cyc[c].omega, &opt->orbit, &orb, &err) !=
        SHM_OK) {
      note_failure(r, "cycle branch from the describing function's cycle %zu at %s = %g %s "
                      "(%s amplitude %g %s): shooting from it failed: %s", c + 1, pn, mud, pu,
                   m->nonlin[0].input, cyc[c].amplitude, m->nonlin[0].input_unit, err.msg);
      continue;
    }
    int known = 0;
    for (size_t b = 0; b < r->n; b++)
      known |= r->br[b].kind == SHM_BRANCH_CYCLES &&
               on_branch(&r->br[b], 0, mu0, shm_orbit_amplitude(&orb, 0));
    if (known)
      continue;
    shm_branch *br = claim_branch(r, "the cycle branch from the describing function's cycle %zu "
                                     "at %s = %g %s", c + 1, pn, mud, pu);
    if (!br)
      continue;
    if (shm_cont_cycles_from_orbit(ps, ip, lo, hi, orb.x0, orb.T, mu0, opt, br, &err) != SHM_OK) {
      note_failure(r, "cycle branch from the describing function's cycle %zu at %s = %g %s "
                      "(shot: period %g s): %s", c + 1, pn, mud, pu, orb.T, err.msg);
      shm_branch_free(br);
      continue;
    }
    keep_branch(r, m, ip);
    done++;
  }
  return done;
}

/* --curves lp: the LP curve from every fold of cycles (LP) on the cycle
 * branches computed so far, but for folds on a curve already; failures
 * noted, and a note if there is no fold at all. Returns how many curves
 * were computed. */
static size_t lp_curves(run_t *r, const shm_params *ps, size_t ip, double lo, double hi,
                        size_t ip2, double lo2, double hi2, const shm_cont_options *opt) {
  const shm_model *m = ps->model;
  const char *pn = m->params[ip].name;
  size_t n_lp = 0, done = 0;
  const size_t n_before = r->n;
  for (size_t b = 0; b < n_before; b++) {
    const shm_branch *cy = &r->br[b];
    for (size_t k = 0; cy->kind == SHM_BRANCH_CYCLES && k < cy->n; k++) {
      if (cy->pt[k].type != SHM_PT_LP)
        continue;
      n_lp++;
      const double mu = cy->pt[k].param;
      if (on_curve(r, SHM_BRANCH_LP_CURVE, mu, ps->value[ip2], lo, hi))
        continue; /* a fold already on a computed curve */
      shm_branch *br =
          claim_branch(r, "the fold of cycles at %s = %.10g", pn, shm_param_to_display(m, ip, mu));
      if (!br)
        continue;
      shm_error e;
      const shm_status s2 = shm_cont_lp_curve(ps, ip, lo, hi, ip2, lo2, hi2,
                                              cy->x + k * cy->n_states, cy->pt[k].period, mu,
                                              opt, br, &e);
      if (s2 != SHM_OK || br->n == 0) {
        note_failure(r, "LP curve from the fold of cycles at %s = %.10g (branch %zu): %s", pn,
                     shm_param_to_display(m, ip, mu), b + 1, s2 != SHM_OK ? e.msg : "no point");
        shm_branch_free(br);
        continue;
      }
      keep_branch(r, m, ip);
      done++;
    }
  }
  if (n_lp == 0)
    note_failure(r,
                 "no fold of cycles (LP) on the cycle branches at %s = %g %s: no LP curve to "
                 "continue",
                 m->params[ip2].name, shm_param_to_display(m, ip2, ps->value[ip2]),
                 m->params[ip2].unit);
  return done;
}

static int run_continue(const cli_common *common, const cli_args *args) {
  shm_params *ps;
  int rc = cli_load_params(common, &ps);
  if (rc != CLI_OK)
    return rc;
  const shm_model *m = ps->model;
  run_t r;
  memset(&r, 0, sizeof r);
  size_t ip = 0, ip2 = 0;
  double lo = 0, hi = 0, lo2 = 0, hi2 = 0, uz[MAX_UZ];
  const char *spec = cli_get(args, "param"), *spec2 = cli_get(args, "param2");
  const int two = spec2 != NULL;
  const int no_cycles = cli_get(args, "no-cycles") != NULL;
  shm_cont_options opt;
  shm_cont_options_default(&opt);
  opt.ds = 1.0;
  opt.ds_max = 5.0;
  long max_points = 0, max_iter = 0;
  char ode_settings[256];
  if (!spec)
    rc = cli_error(CLI_USAGE, "continue: --param NAME=MIN:MAX is required (e.g. --param V=5:150)");
  if (rc == CLI_OK)
    rc = parse_range(m, "--param", spec, &ip, &lo, &hi);
  if (rc == CLI_OK && two)
    rc = parse_range(m, "--param2", spec2, &ip2, &lo2, &hi2);
  if (rc == CLI_OK && two && ip == ip2)
    rc = cli_error(CLI_USAGE, "continue: --param and --param2 name the same parameter '%s'",
                   m->params[ip].name);
  if (rc == CLI_OK && two && !(ps->value[ip2] >= lo2 && ps->value[ip2] <= hi2))
    rc = cli_error(CLI_USAGE,
                   "continue: --param2 %s: the current value %s = %g %s (from --set or the "
                   "defaults) must lie in the range; the Hopf curve starts there",
                   spec2, m->params[ip2].name, shm_param_to_display(m, ip2, ps->value[ip2]),
                   m->params[ip2].unit);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "ds", opt.ds, 1e-12, 1e6, &opt.ds);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "ds-min", opt.ds_min, 1e-15, 1e6, &opt.ds_min);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "ds-max", opt.ds_max, 1e-12, 1e6, &opt.ds_max);
  if (rc == CLI_OK)
    rc = cli_get_long(args, "max-points", 500, 2, 1000000, &max_points);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "tol", opt.tol, 1e-15, 1e-2, &opt.tol);
  if (rc == CLI_OK)
    rc = cli_get_long(args, "max-iter", opt.max_iter, 1, 100, &max_iter);
  if (rc == CLI_OK && !(opt.ds_min <= opt.ds && opt.ds <= opt.ds_max))
    rc = cli_error(CLI_USAGE, "continue: need --ds-min <= --ds <= --ds-max (got %g, %g, %g)",
                   opt.ds_min, opt.ds, opt.ds_max);
  unsigned curves = two ? CURVE_HOPF : 0u;
  const char *cspec = cli_get(args, "curves");
  if (rc == CLI_OK && cspec && !two)
    rc = cli_error(CLI_USAGE, "continue: --curves %s needs --param2 (the second parameter)",
                   cspec);
  if (rc == CLI_OK && cspec) {
    curves = 0u;
    char buf[64];
    snprintf(buf, sizeof buf, "%s", cspec);
    for (char *tok = strtok(buf, ","); tok && rc == CLI_OK; tok = strtok(NULL, ","))
      if (strcmp(tok, "hopf") == 0)
        curves |= CURVE_HOPF;
      else if (strcmp(tok, "lp") == 0)
        curves |= CURVE_LP;
      else
        rc = cli_error(CLI_USAGE, "--curves %s: '%s' is not hopf or lp", cspec, tok);
    if (rc == CLI_OK && curves == 0u)
      rc = cli_error(CLI_USAGE, "--curves %s: expected hopf, lp or hopf,lp", cspec);
  }
  if (rc == CLI_OK && two && no_cycles && (curves & CURVE_LP))
    rc = cli_error(CLI_USAGE, "continue: --no-cycles with --curves lp: the folds of cycles are "
                              "found on the cycle branches");
  double pscale = 0.0, pscale2 = 0.0;
  if (rc == CLI_OK)
    rc = cli_get_double(args, "param-scale", 0.0, 0.0, HUGE_VAL, &pscale);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "param2-scale", 0.0, 0.0, HUGE_VAL, &pscale2);
  if (rc == CLI_OK) {
    opt.param_scale = shm_param_to_si(m, ip, pscale);
    opt.param2_scale = two ? shm_param_to_si(m, ip2, pscale2) : 0.0;
  }
  if (rc == CLI_OK)
    rc = parse_uz(m, ip, cli_get(args, "uz"), uz, &opt.n_uz);
  if (rc == CLI_OK)
    rc = cli_ode_settings(args, m, "the variational equations of cycle continuation",
                          &opt.orbit.method, &opt.orbit.ode, ode_settings, sizeof ode_settings);
  if (rc != CLI_OK) {
    shm_params_destroy(ps);
    return rc;
  }
  if (!cli_get(args, "rtol"))
    opt.orbit.ode.rtol = 1e-10;
  if (!cli_get(args, "atol"))
    opt.orbit.ode.atol = 1e-12;
  opt.max_points = (size_t)max_points;
  opt.max_iter = (int)max_iter;
  opt.uz = opt.n_uz ? uz : NULL;
  const int want_cycles = two ? (curves & CURVE_LP) != 0 : !no_cycles;
  const int start_df = cli_get(args, "start-df") != NULL;
  if (start_df && (no_cycles || (two && !(curves & CURVE_LP)))) {
    shm_params_destroy(ps);
    return cli_error(CLI_USAGE, "continue: --start-df continues cycles in one parameter (not with "
                                "--no-cycles; with --param2 only for the folds of --curves lp)");
  }
  if (start_df && !(ps->value[ip] >= lo && ps->value[ip] <= hi)) {
    const double v = shm_param_to_display(m, ip, ps->value[ip]);
    rc = cli_error(CLI_USAGE,
                   "continue --start-df: the current value %s = %g %s (from --set or the "
                   "defaults) must lie in the --param range; the cycles start there",
                   m->params[ip].name, v, m->params[ip].unit);
    shm_params_destroy(ps);
    return rc;
  }
  char settings[512];
  snprintf(settings, sizeof settings,
           "pseudo-arclength ds=%g ds_min=%g ds_max=%g (scaled: param_scale=%g param2_scale=%g, "
           "0 = 1%% of the range) max_points=%zu tol=%g max_iter=%d; "
           "cycles by single shooting, %s rtol=%g atol=%g",
           opt.ds, opt.ds_min, opt.ds_max, pscale, pscale2, opt.max_points, opt.tol, opt.max_iter,
           shm_ode_method_name(opt.orbit.method ? opt.orbit.method : shm_ode_method_default()),
           opt.orbit.ode.rtol, opt.orbit.ode.atol);
  shm_error err;
  shm_branch_init(&r.br[0]);
  r.n = 1;
  shm_status st = shm_cont_equilibria(ps, ip, lo, hi, NULL, &opt, &r.br[0], &err);
  if (st != SHM_OK)
    rc = cli_report(&err);
  const shm_branch *eq = &r.br[0];
  size_t n_hopf = 0;
  for (size_t k = 0; rc == CLI_OK && k < eq->n; k++)
    n_hopf += eq->pt[k].type == SHM_PT_HB;
  if (rc == CLI_OK && n_hopf == 0 && (two || !no_cycles) && !start_df) {
    double rmin = HUGE_VAL, rmax = -HUGE_VAL;
    for (size_t k = 0; k < eq->n; k++) {
      rmin = fmin(rmin, eq->pt[k].max_re);
      rmax = fmax(rmax, eq->pt[k].max_re);
    }
    rc = cli_error(CLI_FAIL,
                   "continue: no Hopf point for %s in [%g, %g] %s (max Re(lambda) of the "
                   "equilibrium from %.6g to %.6g 1/s, %s): no periodic orbit%s to continue; "
                   "widen --param, or use --no-cycles for the equilibria alone",
                   m->params[ip].name, shm_param_to_display(m, ip, lo),
                   shm_param_to_display(m, ip, hi), m->params[ip].unit, rmin, rmax,
                   rmax < 0 ? "stable throughout" : rmin > 0 ? "unstable throughout"
                                                             : "no complex pair crossing",
                   two ? " or Hopf curve" : "");
  }
  /* Every branch that fails is reported (stderr now, a CSV comment later)
   * and the others kept; the command fails only when no branch of the kinds
   * asked for could be computed. */
  size_t n_done = 0;
  if (rc == CLI_OK && (curves & CURVE_HOPF))
    n_done += run_branches(&r, ps, ip, lo, hi, ip2, lo2, hi2, &opt, SHM_BRANCH_HOPF_CURVE);
  if (rc == CLI_OK && want_cycles) { /* with --param2 the cycles only feed the LP curves */
    const size_t k = start_df ? cycles_from_df(&r, ps, ip, lo, hi, &opt)
                              : run_branches(&r, ps, ip, lo, hi, ip2, lo2, hi2, &opt,
                                             SHM_BRANCH_CYCLES);
    if (!two)
      n_done += k;
  }
  if (rc == CLI_OK && (curves & CURVE_LP))
    n_done += lp_curves(&r, ps, ip, lo, hi, ip2, lo2, hi2, &opt);
  if (rc == CLI_OK && (two || !no_cycles) && n_done == 0)
    rc = cli_error(CLI_FAIL,
                   "continue: no %s could be computed (the reasons are in the warnings above)",
                   two ? "Hopf or LP curve" : "cycle branch");
  if (rc == CLI_OK && common->plot)
    rc = plot_diagram(common->plot, ps, &r, ip, two, ip2);
  if (rc == CLI_OK)
    rc = write_csv(common, ps, settings, &r, ip, two, ip2, two ? ps->value[ip2] : 0.0);
  run_free(&r);
  shm_params_destroy(ps);
  return rc;
}

static const cli_option continue_options[] = {
    {"param", 1, "NAME=MIN:MAX", "the continued parameter and its range (required)", 0},
    {"param2", 1, "NAME=MIN:MAX",
     "second parameter: continue Hopf points (and with --curves lp folds of cycles) in the "
     "plane; its current value must be in range",
     0},
    {"curves", 1, "hopf|lp|hopf,lp",
     "with --param2: which curves, Hopf points (default) and/or folds of cycles (LP)", 0},
    {"ds", 1, "DS", "first arclength step, scaled (default 1: see below)", 0},
    {"ds-min", 1, "DS", "smallest step before the branch stops, MX (default 1e-6)", 0},
    {"ds-max", 1, "DS", "largest step (default 5)", 0},
    {"param-scale", 1, "S",
     "arclength unit of --param, display units (default: 1 % of its range)", 0},
    {"param2-scale", 1, "S", "the same for --param2", 0},
    {"max-points", 1, "N", "points per branch (default 500)", 0},
    {"tol", 1, "TOL", "Newton tolerance, relative step per block (default 1e-9)", 0},
    {"max-iter", 1, "N", "Newton iterations per corrector (default 8)", 0},
    {"uz", 1, "V1,V2,...", "also compute the branches exactly at these parameter values (UZ)", 0},
    {"no-cycles", 0, NULL, "equilibria only (one-parameter runs)", 0},
    {"start-df", 0, NULL,
     "start the cycle branches from the describing-function predictions at the current "
     "parameter values (shot, then continued both ways) instead of the Hopf points: cycles "
     "not born at a Hopf point, e.g. dry friction's unstable inner cycle", 0},
    {"method", 1, "NAME", "integrator for the cycles: dopri5 (default), dop853, cvode, cvode-adams", 0},
    {"rtol", 1, "TOL", "relative tolerance of the cycle integration (default 1e-10)", 0},
    {"atol", 1, "TOL", "absolute tolerance of the cycle integration (default 1e-12)", 0},
    {NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_continue = {
    .name = "continue",
    .summary = "continuation of equilibria, Hopf points, limit cycles and folds of cycles",
    .usage = "--param NAME=MIN:MAX [--param2 NAME=MIN:MAX [--curves hopf,lp]] [--start-df] "
             "[--uz V1,...] "
             "[--set ...] [--out FILE] [--plot FILE]",
    .details =
        "Pseudo-arclength continuation (Keller) of the equilibrium in --param from MIN to MAX,\n"
        "with Hopf points (HB) located and classified by the first Lyapunov coefficient l1\n"
        "(negative: supercritical). Then the periodic orbits born at each Hopf point, by\n"
        "single shooting with Floquet multipliers, with folds (LP), period doublings (PD),\n"
        "torus bifurcations (NS) and branch points (BP) detected and located; EP marks the\n"
        "ends, MX a branch that stopped without convergence. With --param2, curves in the\n"
        "(--param, --param2) plane from the --param2 value set: --curves hopf (default) the\n"
        "Hopf points (the stability boundary); --curves lp the folds of cycles found on the\n"
        "cycle branches (the edge of a bistable region: between a subcritical Hopf curve\n"
        "and its LP curve a stable equilibrium and a stable cycle coexist); the cycle\n"
        "branches are then in the output too. docs/continuation.md has the method.\n"
        "With --start-df the cycle branches start instead from the cycles the describing\n"
        "function (as in df) predicts at the current value of --param (--set), each\n"
        "converged by shooting and continued both ways: cycles not born at a Hopf point.\n"
        "With dry friction the equilibrium is a stick set: its branch and HB are those of\n"
        "the linearisation without the friction (the reference mode 0, where the Coulomb\n"
        "moment has no derivative), and no cycle grows from that HB: use --start-df (with\n"
        "--param2 and --curves lp, for the folds of these branches). docs/friction.md.\n"
        "Steps: the arclength is measured with each parameter in units of --param-scale\n"
        "(default 1 % of its range), the period relative to the first one, the states of\n"
        "cycles scaled by the Hopf eigenvector (largest component 1, SI units), or by the\n"
        "start orbit's half-ranges (--start-df, LP curves): --ds 1 is about 1 % of the\n"
        "range, or a first cycle of amplitude 1 in the largest state.\n"
        "CSV columns: branch, kind (equilibrium, cycle, hopf, lp), the parameter(s), type,\n"
        "stable, the amplitudes (half the peak-to-peak over the cycle, 0 for equilibria and\n"
        "Hopf curves) of the section state and of the slip angle, named after them:\n"
        "psi_amp and alpha_amp (the state psi and the output alpha) where the model has\n"
        "them, else <first state>_amp (the CSV comments give each one's description),\n"
        "omega [rad/s], period [s], max_mult (largest non-trivial |Floquet multiplier|),\n"
        "max_re, trivial_dev (|trivial multiplier - 1|), l1. --plot draws the bifurcation\n"
        "diagram (stable solid, unstable dashed, special points labelled) or the curves.\n"
        "Failures: a branch that cannot be computed is reported on standard error and in a\n"
        "CSV comment (FAILED: ... with the reason and the point it started from) and the\n"
        "others are kept; the exit status is 1 (and no CSV is written) only when no branch\n"
        "of the kind asked for (cycles; with --param2 curves) could be computed. Examples:\n"
        "  shimmy continue --param V=5:150 --set k=-10 --plot bif.svg\n"
        "  shimmy continue --param V=5:150 --param2 k=-60:0 --plot hopf.svg\n"
        "  shimmy continue --model gear5d --param V=5:120 --param2 Fz=150000:190000 \\\n"
        "      --set Fz=180000 --curves hopf,lp --plot lp.svg",
    .options = continue_options,
    .run = run_continue,
    .uses_plot = 1,
};
