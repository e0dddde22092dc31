/* sections.c: the analyses of the report, one function per section. Each
 * runs the studies that make its figures and tables (studies.c), keeps their
 * results (results.h) and writes its HTML into r->body. A gear without an
 * instability in the speed range gets plain statements instead of empty
 * figures. Parameters are found by role. */
#include <math.h>
#include <omp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report.h"
#include "results.h"
#include "shimmy/linear.h"

/* printf into buf, returning buf (for building option lists). */
static const char *fmt(char *buf, size_t len, const char *f, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static const char *fmt(char *buf, size_t len, const char *f, ...) {
  va_list ap;
  va_start(ap, f);
  vsnprintf(buf, len, f, ap);
  va_end(ap);
  return buf;
}

/* The gear's value of parameter i (display units); NAN for i < 0. */
static double pval(const rep_ctx *r, long i) {
  return i < 0 ? NAN : shm_param_to_display(r->m, (size_t)i, r->ps->value[i]);
}

static const char *punit(const rep_ctx *r, long i) { return i < 0 ? "" : r->m->params[i].unit; }

static const char *pname(const rep_ctx *r, long i) { return i < 0 ? "?" : r->m->params[i].name; }

/* A number as the command line takes it: the shortest text that reads back
 * as the same double. */
static const char *num(char *buf, size_t len, double v) {
  shm_format_double(buf, len, v);
  return buf;
}

void rep_section(rep_ctx *r, const char *id, const char *title) {
  fprintf(r->body, "<h2 id=\"%s\">", id);
  html_text(r->body, title);
  fputs("</h2>\n", r->body);
}

void rep_failed(rep_ctx *r, const char *stem) {
  const rep_run_rec *rec = rep_find_run(r, stem);
  const char *reason = rec ? rec->reason : "";
  char msg[1024];
  if (reason[0])
    snprintf(msg, sizeof msg,
             "The run behind this part (%s) failed, so this part is missing (and any check "
             "that needs it). Reason: %s",
             stem, reason);
  else
    snprintf(msg, sizeof msg,
             "The run behind this part (%s) failed, so this part is missing; its message is on "
             "the standard error of 'shimmy report'.",
             stem);
  html_note(r->body, "bad", msg);
}

/* The number of points of a sweep over [lo, hi] with about `step` spacing. */
static int npoints(double lo, double hi, double step, int max) {
  const int n = (int)floor((hi - lo) / step + 0.5) + 1;
  return n < 2 ? 2 : n > max ? max : n;
}

/* max Re(lambda) at the gear's parameters with parameter i replaced. */
static double max_re_at(const rep_ctx *r, long i, double display) {
  double p[SHM_MAX_PARAMS];
  if (i >= 0) {
    const size_t idx = (size_t)i;
    const double si = shm_param_to_si(r->m, idx, display);
    shm_params_eval(r->ps, 1, &idx, &si, p);
  } else {
    memcpy(p, r->ps->value, r->m->n_params * sizeof *p);
  }
  double re[64], im[64];
  shm_error err;
  if (r->m->n_states > 64 || shm_linear_eig(r->m, p, re, im, &err) != SHM_OK)
    return NAN;
  return re[0];
}

/* ---- parameters --------------------------------------------------------- */

void sec_parameters(rep_ctx *r) {
  rep_section(r, "parameters", "1. The gear");
  FILE *f = r->body;
  rep_cmdline cmd;
  rep_cmd_start(r, &cmd, "params");
  rep_cmd_finish(&cmd, "parameters", 0);
  const double t0 = rep_now();
  char path[1400];
  shm_error err;
  const int failed =
      rep_done(r, REP_M_PARAMS, "parameters", "the parameter table", &cmd,
               shm_params_write_csv(r->ps, rep_path(r, "parameters", "csv", path, sizeof path),
                                    &err) == SHM_OK
                   ? NULL
                   : &err,
               t0);
  fprintf(f, "<p>Model <code>");
  html_text(f, r->m->name);
  fprintf(f, "</code>: ");
  html_text(f, r->m->description);
  fprintf(f, ". States:");
  for (size_t i = 0; i < r->m->n_states; i++)
    html_textf(f, "%s %s [%s]", i ? "," : "", r->m->states[i].name, r->m->states[i].unit);
  fputs(". Values in the units the command line takes (the tyre-law angles in degrees, "
        "everything else SI). <em>Source</em>: <code>default</code> the model's default, "
        "<code>derived</code> computed from "
        "the others (formula in the description), <code>FILE:LINE</code> the parameter file, "
        "<code>--set</code> the command line.</p>\n",
        f);
  fputs("<table>\n<tr><th>name</th><th>symbol</th><th>value</th><th>unit</th><th>source</th>"
        "<th>meaning</th></tr>\n",
        f);
  for (size_t i = 0; i < r->m->n_params; i++) {
    const shm_param_info *pi = &r->m->params[i];
    fputs("<tr><td><code>", f);
    html_text(f, pi->name);
    fputs("</code></td><td>", f);
    html_text(f, pi->symbol);
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.10g", shm_param_to_display(r->m, i, r->ps->value[i]));
    fputs("</td><td>", f);
    html_text(f, pi->unit);
    fputs("</td><td><code>", f);
    html_text(f, r->ps->source[i]);
    fputs("</code></td><td>", f);
    html_text(f, pi->description);
    fputs("</td></tr>\n", f);
  }
  fputs("</table>\n", f);
  if (!failed)
    rep_data(r, "parameters", NULL);
}

/* ---- eigenvalues, critical speeds, damping needed ----------------------- */

static void describe_crossings(rep_ctx *r) {
  FILE *f = r->body;
  const double mr_lo = max_re_at(r, r->iV, r->v_lo);
  if (r->n_crit == 0) {
    char msg[512];
    if (mr_lo < 0)
      snprintf(msg, sizeof msg,
               "Stable at every speed from %g to %g m/s: no eigenvalue crosses the imaginary "
               "axis in this range (max Re \u03bb at %g m/s: %.4g 1/s).",
               r->v_lo, r->v_hi, r->v_lo, mr_lo);
    else
      snprintf(msg, sizeof msg,
               "Unstable at every speed from %g to %g m/s (max Re \u03bb at %g m/s: %.4g 1/s).",
               r->v_lo, r->v_hi, r->v_lo, mr_lo);
    html_note(f, mr_lo < 0 ? "good" : "bad", msg);
    return;
  }
  fputs("<table>\n<tr><th>critical speed V [m/s]</th><th>\u03c9 [rad/s]</th>"
        "<th>stability change with increasing V</th></tr>\n",
        f);
  for (size_t i = 0; i < r->n_crit; i++) {
    fputs("<tr><td class=\"n\">", f);
    html_textf(f, "%.6g", r->crit_V[i]);
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.6g", r->crit_omega[i]);
    fputs("</td><td>", f);
    html_text(f, r->crit_change[i]);
    fputs("</td></tr>\n", f);
  }
  fputs("</table>\n", f);
  char msg[512];
  snprintf(msg, sizeof msg,
           "At the gear's parameters the equilibrium %s: it is %s at %g m/s; the first change "
           "is at V = %.5g m/s (\u03c9 = %.5g rad/s, %s).",
           r->unstable_somewhere ? "loses stability inside the speed range"
                                 : "stays stable over the speed range",
           mr_lo < 0 ? "stable" : "unstable", r->v_lo, r->crit_V[0], r->crit_omega[0],
           r->crit_change[0]);
  html_note(f, r->unstable_somewhere ? "bad" : "good", msg);
}

static void damping_needed(rep_ctx *r) {
  FILE *f = r->body;
  char range[96], solve[96], lo[40], hi[40], kl[40];
  const double klo = fmin(-200.0, 4.0 * r->k);
  snprintf(range, sizeof range, "%s=%s:%s", pname(r, r->iV), num(lo, sizeof lo, r->v_lo),
           num(hi, sizeof hi, r->v_hi));
  snprintf(solve, sizeof solve, "%s=%s:50", pname(r, r->ik), num(kl, sizeof kl, klo));
  shm_critical_result *d =
      rep_critical(r, "damping_needed",
                   "the damping k that keeps the gear stable over the speed range", 0, NULL,
                   NULL, range, solve);
  r->res->damping = d;
  fputs("<h3>Damping needed up to the highest speed</h3>\n", f);
  if (!d) {
    rep_failed(r, "damping_needed");
    return;
  }
  if (d->n_intervals == 0) {
    html_textf(f, "No damping k in [%g, 50] N m s/rad keeps the gear stable at every speed up "
                  "to %g m/s.",
               klo, r->v_hi);
    return;
  }
  fprintf(f, "<p>The values of k searched in [%g, 50] %s for which the gear is stable at every "
             "speed from %g to %g m/s (the ends where a boundary touches, with the speed at "
             "which that damping is critical):</p>\n<table>\n<tr><th>end</th><th>k [%s]</th>"
             "<th>limited by</th></tr>\n",
          klo, punit(r, r->ik), r->v_lo, r->v_hi, punit(r, r->ik));
  r->damping_ok = 0;
  const size_t q = d->param, p = d->require_param;
  for (size_t i = 0; i < d->n_intervals; i++)
    for (int end = 0; end < 2; end++) {
      const shm_stable_end *e = end ? &d->interval[i].hi : &d->interval[i].lo;
      const double k = shm_param_to_display(r->m, q, e->q);
      fputs("<tr><td>", f);
      html_text(f, end ? "max" : "min");
      fputs("</td><td class=\"n\">", f);
      html_textf(f, "%.6g", k);
      fputs("</td><td>", f);
      if (e->critical)
        html_textf(f, "critical at V = %.5g m/s", shm_param_to_display(r->m, p, e->p));
      else
        html_text(f, "the end of the search range");
      fputs("</td></tr>\n", f);
      if (end && (!r->damping_ok || k > r->damping_k_max)) {
        r->damping_ok = 1;
        r->damping_k_max = k;
      }
    }
  fputs("</table>\n", f);
  if (r->damping_ok)
    fprintf(f, "<p>So a damping of k &le; %.5g %s keeps the gear stable up to %g m/s "
               "(the gear has k = %g).</p>\n",
            r->damping_k_max, punit(r, r->ik), r->v_hi, r->k);
  rep_data(r, "damping_needed", NULL);
}

void sec_linear(rep_ctx *r) {
  rep_section(r, "linear", "2. Linear stability: eigenvalues against speed (Fig. 3)");
  FILE *f = r->body;
  if (!r->has_V) {
    html_note(f, "note", "This model has no speed parameter V: the speed sweeps do not apply.");
    return;
  }
  rep_progress(r, "section: linear stability");
  fputs("<p>The model linearised at its equilibrium; eigenvalues of the Jacobian (LAPACK "
        "<code>dgeev</code>) over the speed range, the gear's other parameters fixed. A "
        "positive real part means the straight run is unstable: shimmy starts from any small "
        "disturbance.</p>\n",
        f);
  char sweep[96], sweep2[96], range[96], lo[40], hi[40];
  num(lo, sizeof lo, r->v_lo);
  num(hi, sizeof hi, r->v_hi);
  snprintf(sweep, sizeof sweep, "%s=%s:%s:%d", pname(r, r->iV), lo, hi,
           npoints(r->v_lo, r->v_hi, 0.5, 401));
  const char *s1[] = {sweep};
  shm_eig_sweep_result *e = rep_eig(r, "eig_vs_V", "eigenvalues against V", 0, NULL, 1, s1, 1);
  r->res->eig_V = e;
  r->unstable_somewhere = 0;
  if (e) {
    for (size_t i = 0; i < e->n_points; i++)
      if (e->stable[i] == 0)
        r->unstable_somewhere = 1;
    char cap[256];
    snprintf(cap, sizeof cap,
             "Fig. 3a. Real and imaginary parts of the eigenvalues against V at the gear's "
             "parameters%s%.6g %s%s.",
             r->has_k ? " (k = " : "", r->has_k ? r->k : 0.0, r->has_k ? punit(r, r->ik) : "",
             r->has_k ? ")" : "");
    rep_figure(r, "eig_vs_V", cap);
  } else {
    rep_failed(r, "eig_vs_V");
  }

  /* Critical speeds. */
  snprintf(range, sizeof range, "%s=%s:%s", pname(r, r->iV), lo, hi);
  shm_critical_result *c = rep_critical(r, "critical_speeds",
                                        "critical speeds (crossings of the imaginary axis)", 0,
                                        NULL, range, NULL, NULL);
  r->res->crit = c;
  fputs("<h3>Critical speeds</h3>\n", f);
  r->n_crit = 0;
  if (c) {
    for (size_t i = 0; i < c->n_crossings && r->n_crit < 16; i++) {
      r->crit_V[r->n_crit] = shm_param_to_display(r->m, c->param, c->crossing[i].value);
      r->crit_omega[r->n_crit] = c->crossing[i].omega;
      snprintf(r->crit_change[r->n_crit], sizeof r->crit_change[0], "%s",
               shm_crossing_change(&c->crossing[i]));
      r->n_crit++;
    }
    describe_crossings(r);
    rep_data(r, "critical_speeds", "(bordered Newton on det(J) and the Hurwitz determinant, "
                                   "from a scan of the range)");
  } else {
    rep_failed(r, "critical_speeds");
  }
  r->unstable_at_V = max_re_at(r, r->iV, pval(r, r->iV)) > 0;

  if (r->has_e) {
    snprintf(sweep, sizeof sweep, "%s=%s:%s:%d", pname(r, r->iV), lo, hi,
             npoints(r->v_lo, r->v_hi, 1.0, 121));
    snprintf(sweep2, sizeof sweep2, "%s=-0.5:0.5:101", pname(r, r->ie));
    const char *s2[] = {sweep, sweep2};
    r->res->eig_Ve =
        rep_eig(r, "eig_V_e", "unstable region in the V-e plane", 0, NULL, 2, s2, 1);
    if (r->res->eig_Ve)
      rep_figure(r, "eig_V_e",
                 "Fig. 3b. Largest real part of the eigenvalues over the (V, e) plane, the "
                 "unstable region (max Re \u03bb > 0) inside its zero contour.");
    else
      rep_failed(r, "eig_V_e");
  }
  if (r->has_k)
    damping_needed(r);
}

/* ---- stability boundaries ------------------------------------------------ */

static shm_boundary_study_result *boundary_run(rep_ctx *r, const char *stem, const char *y,
                                               const char *family, const char *cap) {
  char x[96], lo[40], hi[40];
  snprintf(x, sizeof x, "%s=%s:%s", pname(r, r->iV), num(lo, sizeof lo, r->v_lo),
           num(hi, sizeof hi, r->v_hi));
  shm_boundary_study_result *b = rep_boundary(r, stem, cap, x, y, family, 0, 1);
  if (b)
    rep_figure(r, stem, cap);
  else
    rep_failed(r, stem);
  return b;
}

void sec_boundaries(rep_ctx *r) {
  rep_section(r, "boundaries", "3. Stability boundaries in parameter planes (Figs. 4\u20136)");
  FILE *f = r->body;
  if (!r->has_V || !r->has_k) {
    html_note(f, "note", "This model lacks V or k: the (V, e) and (V, k) planes do not apply.");
    return;
  }
  rep_progress(r, "section: stability boundaries");
  fputs("<p>The parameter-space method: the curves on which the linearised gear has an "
        "eigenvalue \u03bb = i\u03c9 (a pair crosses the imaginary axis: solid) or \u03bb = 0 "
        "(dashed), followed by pseudo-arclength continuation from a scan of the plane. Short "
        "ticks point to the unstable side. One curve set per value of a third parameter (the "
        "family), around the gear's own value.</p>\n",
        f);
  char y[96], fam[160], kl[40];
  if (r->has_e && r->has_c) {
    const double c = pval(r, r->ic);
    snprintf(y, sizeof y, "%s=-0.5:0.5", pname(r, r->ie));
    snprintf(fam, sizeof fam, "%s=%.10g,%.10g,%.10g", pname(r, r->ic), 0.5 * c, c, 1.5 * c);
    r->res->bnd_Ve_c = boundary_run(r, "boundary_V_e_c", y, fam,
                                    "Fig. 4. Stability boundaries in the (V, e) plane, family c "
                                    "(torsional stiffness).");
  }
  const double klo = fmin(-60.0, 1.5 * r->k);
  snprintf(y, sizeof y, "%s=%s:10", pname(r, r->ik), num(kl, sizeof kl, klo));
  if (r->has_sigma) {
    const double s = pval(r, r->isigma);
    snprintf(fam, sizeof fam, "%s=%.10g,%.10g,%.10g,%.10g,%.10g", pname(r, r->isigma), s / 6,
             s / 3, 2 * s / 3, s, 4 * s / 3);
    r->res->bnd_Vk_sigma =
        boundary_run(r, "boundary_V_k_sigma", y, fam,
                     "Fig. 5. Stability boundaries in the (V, k) plane, family \u03c3 (relaxation "
                     "length): stable below each curve.");
  }
  if (r->has_Fz) {
    const double fz = pval(r, r->iFz);
    snprintf(fam, sizeof fam, "%s=%.10g,%.10g,%.10g,%.10g", pname(r, r->iFz), 0.5 * fz, fz,
             1.5 * fz, 2 * fz);
    r->res->bnd_Vk_Fz =
        boundary_run(r, "boundary_V_k_Fz", y, fam,
                     "Fig. 6. Stability boundaries in the (V, k) plane, family Fz (vertical "
                     "force; kappa follows Fz).");
  }
}

/* ---- time histories ------------------------------------------------------ */

/* A simulation of the gear (or with `extra_set`) from `init`; a short run
 * (t_end given) is sampled finer. Its figure, or the failure. */
static shm_history *sim_run(rep_ctx *r, const char *stem, const char *init,
                            const char *extra_set, const char *t_end, const char *cap) {
  const char *sets[] = {extra_set};
  shm_history *h = rep_simulate(r, stem, cap, extra_set ? 1 : 0, sets, init, t_end,
                                t_end ? "0.0002" : NULL, NULL);
  if (h)
    rep_figure(r, stem, cap);
  else
    rep_failed(r, stem);
  return h;
}

void sec_time_histories(rep_ctx *r) {
  rep_section(r, "simulation", "4. Time histories and phase portraits (Figs. 7\u20139)");
  FILE *f = r->body;
  rep_progress(r, "section: time histories");
  const char *x0 = r->m->states[0].name;
  char small[64], large[64], cap[400], kset[64];
  fmt(small, sizeof small, "%s=0.01", x0);
  fmt(large, sizeof large, "%s=1", x0);
  const double V = pval(r, r->iV);
  fprintf(f, "<p>The nonlinear model integrated for 4 s (Dormand\u2013Prince 5(4), every "
             "switching surface of the tyre laws located) at the gear's speed V = %g m/s, from a "
             "small (%s<sub>0</sub> = 0.01) and a large (%s<sub>0</sub> = 1) disturbance. At "
             "these parameters the linearised gear is <strong>%s</strong>.</p>\n",
          V, x0, x0, r->unstable_at_V ? "unstable" : "stable");
  /* The damped (stable) contrast case of the paper: k = -100 for the nominal gear. */
  if (r->has_k && r->unstable_at_V) {
    const double kd = r->k < 0 ? 10 * r->k : -100.0;
    fmt(kset, sizeof kset, "%s=%.10g", pname(r, r->ik), kd);
    const int st = max_re_at(r, r->ik, kd) < 0;
    snprintf(cap, sizeof cap,
             "Fig. 7. Stronger damping, k = %g %s (%s at V = %g m/s), from %s0 = 0.01, first "
             "0.5 s: the response %s.",
             kd, punit(r, r->ik), st ? "linearly stable" : "still linearly unstable", V, x0,
             st ? "decays" : "grows");
    r->res->sim_damped = sim_run(r, "sim_damped", small, kset, "0.5", cap);
    const long ia = shm_model_role(r->m, SHM_ROLE_SLIP_ANGLE);
    const double amax =
        ia < 0 ? NAN
               : rep_history_max_abs(r->res->sim_damped, 1 + r->m->n_states + (size_t)ia, 0.0);
    const double delta = pval(r, shm_model_role(r->m, SHM_ROLE_SATURATION_SLIP));
    if (isfinite(amax) && isfinite(delta))
      fprintf(f, "<p>Largest slip angle of this run: |\u03b1| = %.3g rad, %s \u03b4 = %.3g rad: "
                 "the tyre laws stay %s, so this is %s the linear response.</p>\n",
              amax, amax < delta * M_PI / 180 ? "below" : "above", delta * M_PI / 180,
              amax < delta * M_PI / 180 ? "linear" : "partly saturated",
              amax < delta * M_PI / 180 ? "also" : "not");
  }
  char kk[64] = "";
  if (r->has_k)
    snprintf(kk, sizeof kk, " (k = %g)", r->k);
  snprintf(cap, sizeof cap, "Fig. 8. The gear as given%s, from %s0 = 0.01 rad: %s.", kk, x0,
           r->unstable_at_V ? "the motion grows to the limit cycle (from inside)"
                            : "the motion decays");
  r->res->sim_small = sim_run(r, "sim_small", small, NULL, NULL, cap);
  snprintf(cap, sizeof cap, "Fig. 9. The gear as given%s, from %s0 = 1 rad: %s.", kk, x0,
           r->unstable_at_V ? "the motion shrinks to the same limit cycle (from outside)"
                            : "the motion decays");
  r->res->sim_large = sim_run(r, "sim_large", large, NULL, NULL, cap);
  const double a_small = rep_history_max_abs(r->res->sim_small, 1, 3.5);
  const double a_large = rep_history_max_abs(r->res->sim_large, 1, 3.5);
  if (isfinite(a_small) && isfinite(a_large))
    fprintf(f, "<p>Over the last 0.5 s: max |%s| = %.5g rad from the small start, %.5g rad from "
               "the large one.</p>\n",
            x0, a_small, a_large);
}

/* ---- limit cycles from simulation ---------------------------------------- */

static void no_instability_note(rep_ctx *r, const char *what) {
  char msg[1024];
  snprintf(msg, sizeof msg,
           "The gear is stable at every speed from %g to %g m/s, so no limit cycle is born in "
           "this range: %s",
           r->v_lo, r->v_hi, what);
  html_note(r->body, "good", msg);
}

/* A table of what a limit-cycle or df run found at the gear's own k. */
void sec_limit_cycles(rep_ctx *r) {
  rep_section(r, "limit-cycles", "5. Limit cycles from simulation (Figs. 10\u201311)");
  FILE *f = r->body;
  if (!r->has_V) {
    html_note(f, "note", "This model has no speed parameter V.");
    return;
  }
  rep_progress(r, "section: limit cycles from simulation");
  const double v0 = fmax(10.0, r->v_lo);
  char sweep[96];
  fmt(sweep, sizeof sweep, "%s=%.17g:%.17g:%d", pname(r, r->iV), v0, r->v_hi,
      npoints(v0, r->v_hi, r->unstable_somewhere ? 2 : 5, r->unstable_somewhere ? 100 : 60));
  if (!r->unstable_somewhere) {
    /* Check from large disturbances that nothing else attracts. */
    shm_cycles_result *t = rep_cycles(r, "limit_cycles_sim",
                                      "simulations from small and large starts over V", sweep,
                                      "both", 0, "1e-5", NULL, 0);
    r->res->cycles = t;
    if (!t) {
      rep_failed(r, "limit_cycles_sim");
      return;
    }
    size_t n_dec = 0, n_cyc = 0, n = t->n_rows;
    for (size_t i = 0; i < n; i++) {
      n_dec += t->outcome[i] == SHM_SETTLE_DECAYED;
      n_cyc += t->outcome[i] == SHM_SETTLE_CYCLE;
    }
    r->n_sim = n;
    r->n_sim_decayed = n_dec;
    char what[700];
    if (n_dec == n) {
      snprintf(what, sizeof what,
               "simulated from %s0 = 0.01 and 1 at %zu speeds, all %zu runs decayed to the "
               "straight run (no large-amplitude cycle either).",
               r->m->states[0].name, n / 2, n);
      no_instability_note(r, what);
    } else {
      snprintf(what, sizeof what,
               "Linearly stable at every speed from %g to %g m/s, but of the simulations from "
               "%s0 = 0.01 and 1 at %zu speeds only %zu of %zu decayed: %zu settled on a "
               "cycle (a large disturbance that does not die out: subcritical shimmy) and %zu "
               "did not settle in the simulated time (outcome not-settled: a slow transient or "
               "a cycle not yet reached, not a settled value); see the CSV.",
               r->v_lo, r->v_hi, r->m->states[0].name, n / 2, n_dec, n, n_cyc,
               n - n_dec - n_cyc);
      html_note(f, "bad", what);
    }
    rep_data(r, "limit_cycles_sim", NULL);
    return;
  }
  fputs("<p>Each point simulated from the large disturbance until successive cycles agree "
        "(relative 1e-5 at the Poincar\u00e9 section \u03c8\u0307 = 0), each speed starting "
        "from the previous speed's cycle; amplitudes are half the peak-to-peak over the last "
        "cycle. One curve per damping value.</p>\n",
        f);
  r->res->cycles = rep_cycles(r, "limit_cycles_sim",
                              "limit-cycle amplitude and frequency over V and k", sweep, "large",
                              1, "1e-5", r->has_k ? r->k_family_spec : NULL, 1);
  if (r->res->cycles)
    rep_figure(r, "limit_cycles_sim",
               "Figs. 10\u201311. Limit-cycle amplitudes of \u03c8 and \u03b1 and the "
               "frequency \u03c9 against V from simulation, one curve per k (no point: the "
               "motion decayed).");
  else
    rep_failed(r, "limit_cycles_sim");
}

/* ---- describing functions ------------------------------------------------ */

void sec_describing(rep_ctx *r) {
  rep_section(r, "df", "6. Describing functions and the limit cycles they predict "
                       "(Figs. 13\u201316)");
  FILE *f = r->body;
  if (r->m->n_nonlin == 0) {
    html_note(f, "note", "This model declares no static nonlinearities: describing functions "
                         "do not apply.");
    return;
  }
  rep_progress(r, "section: describing functions");
  const struct shm_model_ext *ext = r->m->ext;
  if (ext && ext->df_block_diagram_html)
    fputs(ext->df_block_diagram_html, f);
  fputs("<p>Harmonic balance finds the amplitudes A of the nonlinearities' input at which the "
        "quasi-linear system has a pair \u00b1i\u03c9: the predicted limit cycles. Exact "
        "describing functions, and the paper's route: polynomial fits in A (degree 2, over "
        "the amplitudes of interest).</p>\n",
        f);
  char sweep[96], lo[40], hi[40];
  num(lo, sizeof lo, r->v_lo);
  num(hi, sizeof hi, r->v_hi);
  const char *fam = r->has_k ? r->k_family_spec : NULL;
  if (!r->unstable_somewhere) {
    shm_df_result *fn = rep_df(r, "df_functions", "the describing functions and their fits",
                               NULL, NULL, 0, NULL, 1);
    if (fn)
      rep_figure(r, "df_functions",
                 "Fig. 14. The describing functions of the tyre laws (exact) and their "
                 "polynomial fits.");
    else
      rep_failed(r, "df_functions");
    shm_df_free(fn);
    snprintf(sweep, sizeof sweep, "%s=%s:%s:%d", pname(r, r->iV), lo, hi,
             npoints(r->v_lo, r->v_hi, 1, 200));
    shm_df_result *d = rep_df(r, "df_exact", "harmonic balance over V at the gear's parameters",
                              sweep, NULL, 0, NULL, 0);
    r->res->df_exact = d;
    if (!d) {
      rep_failed(r, "df_exact");
      return;
    }
    const size_t n = d->n_cycles_total;
    char what[300];
    if (n == 0)
      snprintf(what, sizeof what,
               "the harmonic balance with the exact describing functions predicts no limit "
               "cycle at any speed either.");
    else
      snprintf(what, sizeof what,
               "but the harmonic balance predicts %zu cycle(s) over the speeds (see "
               "df_exact.csv): large-amplitude cycles around a stable equilibrium bound its "
               "basin.",
               n);
    no_instability_note(r, what);
    return;
  }
  snprintf(sweep, sizeof sweep, "%s=%s:%s:%d", pname(r, r->iV), lo, hi,
           npoints(r->v_lo, r->v_hi, 5, 60));
  r->res->df_exact = rep_df(r, "df_exact",
                            "exact describing functions, cycles over V and k, with simulation",
                            sweep, fam, 0, "1e-5", 1);
  if (r->res->df_exact)
    rep_figure(r, "df_exact",
               "Figs. 14\u201316. The describing functions and their fits (Fig. 14); frequency "
               "(Fig. 15) and amplitude of \u03b1 (Fig. 16) of the predicted cycles against V "
               "with the exact describing functions, one curve per k; markers: the cycle "
               "reached by simulation.");
  else
    rep_failed(r, "df_exact");
  snprintf(sweep, sizeof sweep, "%s=%s:%s:%d", pname(r, r->iV), lo, hi,
           npoints(r->v_lo, r->v_hi, 1, 200));
  r->res->df_poly =
      rep_df(r, "df_poly",
             "polynomial describing functions (the paper's closed form), over V and k", sweep,
             fam, 1, NULL, 1);
  if (r->res->df_poly)
    rep_figure(r, "df_poly",
               "Figs. 15\u201316 as in the paper: the same with the polynomial fits of the "
               "describing functions. The fit holds over the amplitudes it was fitted to; "
               "beyond, the predicted amplitude saturates.");
  else
    rep_failed(r, "df_poly");
}

/* ---- continuation --------------------------------------------------------- */

void sec_continuation(rep_ctx *r) {
  rep_section(r, "continuation", "7. Bifurcation diagram by continuation");
  FILE *f = r->body;
  if (!r->has_V) {
    html_note(f, "note", "This model has no speed parameter V.");
    return;
  }
  rep_progress(r, "section: continuation");
  fputs("<p>Pseudo-arclength continuation of the equilibrium in V; Hopf points (HB) located, "
        "with the first Lyapunov coefficient l1 (negative: supercritical, a stable cycle is "
        "born); the periodic orbits from each Hopf point by single shooting, with Floquet "
        "multipliers for their stability and fold (LP), period-doubling (PD) and torus (NS) "
        "tests. Stable solid, unstable dashed.</p>\n",
        f);
  char param[96], uz[96] = "", lo[40], hi[40];
  const double uzv[] = {30, 50, 70, 90};
  for (size_t i = 0; i < 4; i++)
    if (uzv[i] > r->v_lo && uzv[i] < r->v_hi)
      snprintf(uz + strlen(uz), sizeof uz - strlen(uz), "%s%g", uz[0] ? "," : "", uzv[i]);
  snprintf(param, sizeof param, "%s=%s:%s", pname(r, r->iV), num(lo, sizeof lo, r->v_lo),
           num(hi, sizeof hi, r->v_hi));
  /* No Hopf point in range: the equilibria alone. */
  const int cycles = r->unstable_somewhere;
  shm_continue_result *c =
      rep_continue(r, "continuation", "equilibria, Hopf points and cycles over V", param, NULL,
                   cycles && uz[0] ? uz : NULL, cycles, 1);
  r->res->cont = c;
  if (!c) {
    rep_failed(r, "continuation");
    return;
  }
  size_t n_special = 0, n_rows = 0;
  double re_lo = NAN, re_hi = NAN;
  rep_crow *rows = rep_cont_rows(c, &n_rows);
  for (size_t i = 0; i < n_rows; i++) {
    const rep_crow *w = &rows[i];
    if (!(re_lo <= w->max_re))
      re_lo = w->max_re;
    if (!(re_hi >= w->max_re))
      re_hi = w->max_re;
    if (!*w->type || !strcmp(w->type, "EP") || !strcmp(w->type, "UZ"))
      continue;
    if (n_special++ == 0)
      fputs("<table>\n<tr><th>branch</th><th>type</th><th>V [m/s]</th><th>\u03c9 [rad/s]</th>"
            "<th>\u03c8 amp. [rad]</th><th>\u03b1 amp. [rad]</th><th>l1</th></tr>\n",
            f);
    fputs("<tr><td>", f);
    html_text(f, w->kind);
    fputs("</td><td>", f);
    html_text(f, w->type);
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.6g", shm_param_to_display(r->m, c->param, w->param));
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.6g", w->omega);
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.4g", w->psi_amp);
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.4g", w->alpha_amp);
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.4g", w->l1);
    fputs("</td></tr>\n", f);
  }
  free(rows);
  if (n_special)
    fputs("</table>\n", f);
  if (n_special == 0) {
    char what[300];
    snprintf(what, sizeof what,
             "continuation of the equilibrium finds no Hopf point and no other bifurcation in "
             "the range (max Re \u03bb from %.4g to %.4g 1/s along the branch).",
             re_lo, re_hi);
    no_instability_note(r, what);
    rep_data(r, "continuation", NULL);
  } else {
    rep_figure(r, "continuation",
               "Bifurcation diagram: amplitudes of the equilibrium (0) and of the periodic "
               "orbits against V at the gear's parameters; stable solid, unstable dashed.");
  }
  if (r->has_k && r->unstable_somewhere) {
    char p2[96], kl[40];
    const double klo = fmin(-60.0, 1.5 * r->k);
    snprintf(p2, sizeof p2, "%s=%s:0", pname(r, r->ik), num(kl, sizeof kl, klo));
    r->res->hopf = rep_continue(r, "hopf_curve", "the Hopf curve in the (V, k) plane", param, p2,
                                NULL, 1, 1);
    if (r->res->hopf)
      rep_figure(r, "hopf_curve",
                 "The Hopf point continued in (V, k): the stability boundary by a third "
                 "method (compare Fig. 5 at the gear's \u03c3).");
    else
      rep_failed(r, "hopf_curve");
  }
}

/* ---- models with more: dry friction, landing ------------------------------ */

void sec_friction(rep_ctx *r) {
  if (r->iMd < 0)
    return;
  rep_section(r, "friction", "Dry friction: the inner, unstable limit cycle");
  FILE *f = r->body;
  const double md = pval(r, r->iMd);
  if (!(md > 0)) {
    html_note(f, "note", "This gear has no dry friction (Md = 0). With Md > 0 (--set Md=...) "
                         "this section shows the inner, unstable limit cycle that separates "
                         "decaying small disturbances from large ones that grow to shimmy.");
    return;
  }
  rep_progress(r, "section: dry friction");
  const char *x0 = r->m->states[0].name;
  char small[64], large[64];
  fmt(small, sizeof small, "%s=0.01", x0);
  fmt(large, sizeof large, "%s=1", x0);
  shm_history_free(sim_run(r, "friction_small", small, NULL, NULL,
                           "Dry friction: from a small disturbance (inside the inner cycle the "
                           "motion sticks)."));
  shm_history_free(sim_run(r, "friction_large", large, NULL, NULL,
                           "Dry friction: from a large disturbance (outside the inner cycle: "
                           "shimmy)."));
  shm_cycles_result *c = rep_cycles(r, "friction_cycles",
                                    "where small and large starts end with dry friction", NULL,
                                    "both", 0, NULL, NULL, 0);
  if (c)
    rep_data(r, "friction_cycles", "(bistable = 1: small and large disturbances end "
                                   "differently)");
  else
    rep_failed(r, "friction_cycles");
  shm_cycles_free(c);
}

/* Is the gear at the published case "NAME=VALUE NAME=VALUE ..." (display
 * units)? */
static int at_case(const rep_ctx *r, const char *spec) {
  char buf[256];
  snprintf(buf, sizeof buf, "%s", spec);
  int same = 1;
  for (char *tok = strtok(buf, " "); tok && same; tok = strtok(NULL, " ")) {
    char *eq = strchr(tok, '=');
    double v;
    if (!eq)
      return 0;
    *eq = '\0';
    const long i = shm_model_param_index(r->m, tok);
    same = i >= 0 && !shm_parse_double(eq + 1, &v) && fabs(pval(r, i) - v) < 1e-9;
  }
  return same;
}

void sec_landing(rep_ctx *r) {
  if (!r->m->initial)
    return;
  rep_section(r, "landing", "The landing run (Fig. 17)");
  rep_progress(r, "section: landing run");
  const struct shm_model_ext *ext = r->m->ext;
  const char *vars = ext ? ext->scenario_plot_vars : NULL;
  shm_history *h = rep_simulate(r, "landing_run", "the landing run, V and Fz varying with time",
                                0, NULL, NULL, "1", NULL, vars);
  const int ok = h != NULL;
  shm_history_free(h);
  if (ok) {
    /* Say which case this is: the published one, or the gear's own. */
    const char *pcase = ext ? ext->scenario_paper_case : NULL;
    const int paper = pcase && at_case(r, pcase);
    char other[300] = "";
    if (pcase && !paper) {
      size_t len = (size_t)snprintf(other, sizeof other, "; the paper's case is");
      char buf[256];
      snprintf(buf, sizeof buf, "%s", pcase);
      for (char *tok = strtok(buf, " "); tok && len < sizeof other; tok = strtok(NULL, " "))
        len += (size_t)snprintf(other + len, sizeof other - len, " --set %s", tok);
    }
    char cap[900];
    snprintf(cap, sizeof cap,
             "Fig. 17. The landing run at the gear's parameters (k = %g, \u03ba = %.6g, "
             "\u03c8\u2080 = %g): %s over the first second%s.",
             pval(r, shm_model_role(r->m, SHM_ROLE_TORSION_DAMPING)), pval(r, r->ikappa),
             pval(r, r->ipsi0),
             ext && ext->scenario_vars_text ? ext->scenario_vars_text : "the states",
             paper ? " (the paper's case)" : other);
    rep_figure(r, "landing_run", cap);
  } else
    rep_failed(r, "landing_run");
}

/* ---- Table 2: the methods and what they cost ------------------------------ */

void sec_methods(rep_ctx *r) {
  rep_section(r, "methods", "8. The methods side by side (Table 2 of the paper, measured)");
  FILE *f = r->body;
  static const struct {
    rep_method m;
    const char *name, *gives, *holds;
  } rows[] = {
      {REP_M_EIG, "Linearisation, eigenvalues (eig, critical)",
       "stability of the straight run, critical speeds, frequency at onset, the damping needed",
       "small disturbances only; says nothing about amplitudes"},
      {REP_M_BOUNDARY, "Parameter-space method (boundary)",
       "stability boundaries in two-parameter planes, families of them",
       "linear (as eigenvalues); any plane, closed form for the simple model"},
      {REP_M_DF, "Describing functions, harmonic balance (df)",
       "limit-cycle amplitude and frequency in closed form (polynomial fits) or by a 1-D scan",
       "cycles near-sinusoidal in \u03b1; polynomial fits only over the amplitudes fitted"},
      {REP_M_SIM, "Nonlinear time simulation (simulate)",
       "time histories, phase portraits, the response to a given disturbance",
       "everything the model holds (saturation, friction, time-varying V, Fz); one case per "
       "run"},
      {REP_M_LIMIT_CYCLE, "Limit cycles from simulation (limit-cycle)",
       "amplitude, frequency of the attracting cycles over sweeps; bistability",
       "attracting cycles only; slow near onset (weak growth)"},
      {REP_M_CONTINUE, "Continuation, shooting, Floquet (continue)",
       "bifurcation diagram: stable and unstable cycles, Hopf criticality, folds, torus "
       "bifurcations",
       "smooth branches; needs a starting point (Hopf)"},
  };
  fputs("<table>\n<tr><th>method</th><th>gives</th><th>holds where</th><th>runs</th>"
        "<th>wall time here [s]</th></tr>\n",
        f);
  double total = 0;
  for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    fputs("<tr><td>", f);
    html_text(f, rows[i].name);
    fputs("</td><td>", f);
    html_text(f, rows[i].gives);
    fputs("</td><td>", f);
    html_text(f, rows[i].holds);
    fputs("</td><td>", f);
    int first = 1;
    for (size_t k = 0; k < r->n_runs; k++)
      if (r->run[k].method == rows[i].m) {
        fputs(first ? "" : ", ", f);
        first = 0;
        fputs("<code>", f);
        html_text(f, r->run[k].stem);
        fputs("</code>", f);
      }
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.2f", r->method_seconds[rows[i].m]);
    fputs("</td></tr>\n", f);
    total += r->method_seconds[rows[i].m];
  }
  fprintf(f, "<tr><td colspan=\"4\">all analyses</td><td class=\"n\">%.2f</td></tr>\n</table>\n",
          total);
  fprintf(f, "<p>Wall time of each run (this machine, %d thread(s) for the sweeps):</p>\n"
             "<table>\n<tr><th>run (CSV)</th><th>what</th><th>wall time [s]</th></tr>\n",
          omp_get_max_threads());
  for (size_t k = 0; k < r->n_runs; k++) {
    fputs("<tr><td><code>", f);
    html_text(f, r->run[k].stem);
    fputs("</code></td><td>", f);
    html_text(f, r->run[k].what);
    if (r->run[k].failed)
      html_text(f, " (failed)");
    fputs("</td><td class=\"n\">", f);
    html_textf(f, "%.3f", r->run[k].seconds);
    fputs("</td></tr>\n", f);
  }
  fputs("</table>\n", f);
}
