/* validation.c: the validation table. For the nominal gear, each quantitative
 * statement of the paper (MODEL.md) beside the value computed here, with the
 * tolerance used to call them in agreement; for any gear, the agreement
 * between the methods as numbers (critical speed and boundary by several
 * routes, describing function against simulation against continuation).
 * Numbers come from the CSV the sections wrote, from a few extra runs, and
 * from library calls. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report.h"
#include "shimmy/linear.h"

typedef struct {
  const char *group; /* "paper" or "methods" */
  char statement[400];
  char paper[200];
  char computed[600];
  char tol[200];
  char source[200];
  int agree; /* 1 yes, 0 no, -1 not checked (n/a: the reason in computed) */
} vrow;

#define MAX_VROWS 48
typedef struct {
  vrow row[MAX_VROWS];
  size_t n;
} vtable;

static vrow *add(vtable *v, const char *group, int agree, const char *source) {
  if (v->n == MAX_VROWS)
    return &v->row[MAX_VROWS - 1];
  vrow *r = &v->row[v->n++];
  memset(r, 0, sizeof *r);
  r->group = group;
  r->agree = agree;
  snprintf(r->source, sizeof r->source, "%s", source);
  return r;
}

#define SETF(field, ...) snprintf(field, sizeof field, __VA_ARGS__)

static int near_rel(double a, double b, double rtol) {
  return isfinite(a) && isfinite(b) && fabs(a - b) <= rtol * fabs(b);
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* Parameter `name` of the gear in SI. */
static double pval_si(const rep_ctx *r, const char *name) {
  const long i = shm_model_param_index(r->m, name);
  return i < 0 ? NAN : r->ps->value[i];
}

/* a == b to 1e-9 relative (absolute for |b| < 1). */
static int eq(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1.0, fabs(b)); }

/* Where a boundary curve (complex kind, family value fam, NAN: any) crosses
 * column xc = x0: the values of column yc, linearly interpolated between
 * consecutive points of a branch. Returns their number (at most max). */
static size_t curve_cross(const rep_table *t, double fam, const char *xc, double x0,
                          const char *yc, double *out, size_t max) {
  const long cf = rep_col(t, "family"), ck = rep_col(t, "kind"), cb = rep_col(t, "branch"),
             cx = rep_col(t, xc), cy = rep_col(t, yc);
  size_t n = 0;
  for (size_t i = 1; t && i < t->n_rows && n < max; i++) {
    if (strcmp(rep_str(t, i, ck), "complex") || strcmp(rep_str(t, i - 1, ck), "complex"))
      continue;
    if (strcmp(rep_str(t, i, cb), rep_str(t, i - 1, cb)) ||
        strcmp(rep_str(t, i, cf), rep_str(t, i - 1, cf)))
      continue;
    if (!isnan(fam) && !eq(rep_num(t, i, cf), fam))
      continue;
    const double xa = rep_num(t, i - 1, cx), xb = rep_num(t, i, cx);
    if ((xa - x0) * (xb - x0) > 0 || xa == xb)
      continue;
    if (xb == x0 && i + 1 < t->n_rows)
      continue; /* counted with the next segment */
    const double s = (x0 - xa) / (xb - xa);
    out[n++] = rep_num(t, i - 1, cy) + s * (rep_num(t, i, cy) - rep_num(t, i - 1, cy));
  }
  return n;
}

static double max_of(const double *v, size_t n) {
  double m = NAN;
  for (size_t i = 0; i < n; i++)
    if (!(m >= v[i]))
      m = v[i];
  return m;
}

/* Of the values curve_cross finds, the one nearest `target` (NAN if none). */
static double nearest_cross(const rep_table *t, double fam, const char *xc, double x0,
                            const char *yc, double target) {
  double y[16], best = NAN;
  const size_t n = curve_cross(t, fam, xc, x0, yc, y, 16);
  for (size_t i = 0; i < n; i++)
    if (!(fabs(best - target) <= fabs(y[i] - target)))
      best = y[i];
  return best;
}

/* The boundary value of k at speed V for one family (the largest crossing:
 * the gear is stable below it). */
static double k_boundary(const rep_table *t, double fam, double V) {
  double k[16];
  const size_t n = curve_cross(t, fam, "V", V, "k", k, 16);
  return n ? max_of(k, n) : NAN;
}

/* The first row of a df / limit-cycle table at V and k (any k if the table
 * has no k column); -1 if none. */
static long find_row(const rep_table *t, double V, double k) {
  const long cv = rep_col(t, "V"), ck = rep_col(t, "k");
  for (size_t i = 0; t && i < t->n_rows; i++)
    if (eq(rep_num(t, i, cv), V) && (ck < 0 || eq(rep_num(t, i, ck), k)))
      return (long)i;
  return -1;
}

/* The value of column `col` at row (from find_row; NAN for -1). */
static double cell(const rep_table *t, long row, const char *col) {
  return row < 0 ? NAN : rep_num(t, (size_t)row, rep_col(t, col));
}

/* Amplitude over the end of a simulation: max |x| over its last 0.5 s, or
 * its last fifth if it is shorter than 2.5 s. */
static double tail_amp(const rep_ctx *r, const char *stem, const char *col) {
  rep_table *t = rep_table_read(r->dir, stem);
  const long ct = rep_col(t, "t"), cx = rep_col(t, col);
  double tmax = 0, m = NAN;
  for (size_t i = 0; t && i < t->n_rows; i++)
    tmax = fmax(tmax, rep_num(t, i, ct));
  for (size_t i = 0; t && cx >= 0 && i < t->n_rows; i++)
    if (rep_num(t, i, ct) >= tmax - fmin(0.5, 0.2 * tmax)) {
      const double v = fabs(rep_num(t, i, cx));
      if (!(m >= v))
        m = v;
    }
  rep_table_free(t);
  return m;
}

/* (39): omega of the polynomial harmonic balance for e = a [rad/s]. */
static double omega39(const rep_ctx *r, double k, double V) {
  const double c = pval_si(r, "c"), kappa = pval_si(r, "kappa");
  const double sigma = pval_si(r, "sigma"), Iz = pval_si(r, "Iz");
  return sqrt((-c * sigma - kappa - k * V) / (Iz * sigma));
}

/* ---- the paper's statements (nominal gear) ------------------------------- */

static void paper_linear(rep_ctx *r, vtable *v) {
  /* One complex pair and one stable real root over V = 5..85 at k = -10. */
  rep_table *t = rep_table_read(r->dir, "eig_vs_V");
  if (t && r->m->n_states == 3) {
    size_t n = 0, good = 0;
    for (size_t i = 0; i < t->n_rows; i++) {
      if (rep_num(t, i, rep_col(t, "V")) > 85)
        continue;
      n++;
      int n_real_stable = 0, n_complex = 0;
      for (int j = 1; j <= 3; j++) {
        char re[16], im[16];
        snprintf(re, sizeof re, "re_%d", j);
        snprintf(im, sizeof im, "im_%d", j);
        const double a = rep_num(t, i, rep_col(t, re)), b = rep_num(t, i, rep_col(t, im));
        if (b == 0)
          n_real_stable += a < 0;
        else
          n_complex++;
      }
      good += n_real_stable == 1 && n_complex == 2;
    }
    vrow *w = add(v, "paper", n > 0 && good == n, "eig_vs_V.csv");
    SETF(w->statement, "Eigenvalues at k = \u221210, V = 5\u202685 m/s: one complex pair and one "
                       "stable real root (s. 2)");
    SETF(w->paper, "1 pair + 1 real root < 0");
    SETF(w->computed, "so at %zu of %zu speeds", good, n);
    SETF(w->tol, "every speed");
  }
  rep_table_free(t);

  /* Critical speed at k = -10. */
  if (r->n_crit > 0) {
    const double vc = r->crit_V[0];
    vrow *w = add(v, "paper", vc >= 16 && vc <= 25, "critical_speeds.csv");
    SETF(w->statement, "Critical speed at k = \u221210 N m s/rad (Figs. 3, 5)");
    SETF(w->paper, "16\u201325 m/s");
    SETF(w->computed, "%.4f m/s (\u03c9 = %.2f rad/s)", vc, r->crit_omega[0]);
    SETF(w->tol, "inside 16\u201325 m/s");
  }

  /* Critical speed at k = 0. */
  char range[96];
  snprintf(range, sizeof range, "V=%.17g:%.17g", r->v_lo, r->v_hi);
  const char *const o0[] = {"--set", "k=0", "--range", range, NULL};
  if (rep_run(r, REP_M_EIG, &cli_cmd_critical, "critical_k0", 0,
              "validation: critical speed at k = 0", o0) == CLI_OK) {
    t = rep_table_read(r->dir, "critical_k0");
    const double vc = t && t->n_rows ? rep_num(t, 0, rep_col(t, "V")) : NAN;
    vrow *w = add(v, "paper", fabs(vc - 15) <= 1.5, "critical_k0.csv");
    SETF(w->statement, "Without damping (k = 0) unstable above about 15 m/s (s. 4: \u03b1_lim "
                       "starts at V \u2248 15)");
    SETF(w->paper, "\u2248 15 m/s");
    SETF(w->computed, "%.4f m/s", vc);
    SETF(w->tol, "\u00b110 %%");
    rep_table_free(t);
  }

  /* Unstable caster range at V = 85. */
  const char *const o85[] = {"--set", "V=85", "--sweep", "e=-0.5:0.5:1001", NULL};
  if (rep_run(r, REP_M_EIG, &cli_cmd_eig, "eig_e_V85", 0,
              "validation: caster sweep at V = 85 m/s", o85) == CLI_OK) {
    t = rep_table_read(r->dir, "eig_e_V85");
    double lo = NAN, hi = NAN;
    const long ce = rep_col(t, "e"), cu = rep_col(t, "n_unstable");
    for (size_t i = 0; t && i < t->n_rows; i++)
      if (rep_num(t, i, cu) > 0) {
        const double e = rep_num(t, i, ce);
        if (isnan(lo))
          lo = e;
        hi = e;
      }
    vrow *w = add(v, "paper", fabs(lo + 0.1) <= 0.05 && fabs(hi - 0.35) <= 0.05 && lo > -0.1 &&
                                  hi < 0.36,
                  "eig_e_V85.csv");
    SETF(w->statement, "At V = 85 m/s, k = \u221210 the gear is unstable for caster lengths e "
                       "between about \u22120.1 and 0.35 m (Fig. 3)");
    SETF(w->paper, "\u22120.1 \u2026 0.35 m");
    SETF(w->computed, "%.3f \u2026 %.3f m (grid 0.001 m)", lo, hi);
    SETF(w->tol, "ends within 0.05 m, inside (\u22120.1, 0.36)");
    rep_table_free(t);
  }

  /* ... once V is above about 25 m/s: the lowest unstable speed over e. */
  t = rep_table_read(r->dir, "eig_V_e");
  if (t) {
    const long cv = rep_col(t, "V"), ce = rep_col(t, "e"), cu = rep_col(t, "n_unstable");
    double vmin = NAN, e_at = NAN;
    for (size_t i = 0; i < t->n_rows; i++) {
      const double e = rep_num(t, i, ce);
      if (rep_num(t, i, cu) > 0 && e > -0.1 && e < 0.35 && !(vmin <= rep_num(t, i, cv))) {
        vmin = rep_num(t, i, cv);
        e_at = e;
      }
    }
    vrow *w = add(v, "paper", vmin >= 20 && vmin <= 30, "eig_V_e.csv");
    SETF(w->statement, "\u2026 once V is above about 25 m/s (Fig. 3): the lowest unstable "
                       "speed for e in that range");
    SETF(w->paper, "\u2248 25 m/s");
    SETF(w->computed, "%.4g m/s (at e = %.2f m; grid 1 m/s)", vmin, e_at);
    SETF(w->tol, "\u00b120 %%");
    rep_table_free(t);
  }
}

static void paper_boundaries(rep_ctx *r, vtable *v) {
  rep_table *t = rep_table_read(r->dir, "boundary_V_k_sigma");
  if (t) {
    /* Below about 16 m/s stable for every k <= 0: the lowest speed of the
     * nominal-sigma boundary over k <= 0. */
    const long cf = rep_col(t, "family"), ck = rep_col(t, "kind"), cv = rep_col(t, "V"),
               cK = rep_col(t, "k");
    double vmin = NAN;
    for (size_t i = 0; i < t->n_rows; i++)
      if (!strcmp(rep_str(t, i, ck), "complex") && eq(rep_num(t, i, cf), 0.3) &&
          rep_num(t, i, cK) <= 0 && !(vmin <= rep_num(t, i, cv)))
        vmin = rep_num(t, i, cv);
    vrow *w = add(v, "paper", vmin >= 14.4 && vmin <= 17.6, "boundary_V_k_sigma.csv");
    SETF(w->statement, "Below about 16 m/s the gear is stable for every k \u2264 0 (Figs. 5\u20136)");
    SETF(w->paper, "\u2248 16 m/s");
    SETF(w->computed, "boundary reaches k \u2264 0 from V = %.4f m/s up", vmin);
    SETF(w->tol, "\u00b110 %%");

    /* sigma: small sigma more unstable at low speed, more stable at high speed. */
    const double s_lo = 0.05, s_hi = 0.4;
    const double a20 = k_boundary(t, s_lo, 20), b20 = k_boundary(t, s_hi, 20);
    const double a80 = k_boundary(t, s_lo, 80), b80 = k_boundary(t, s_hi, 80);
    w = add(v, "paper", a20 < b20 && a80 > b80, "boundary_V_k_sigma.csv");
    SETF(w->statement, "Small \u03c3 (< 0.1 m): more instability at low speed, more stability "
                       "at high speed; large \u03c3 the reverse (Fig. 5)");
    SETF(w->paper, "k_b(small \u03c3) < k_b(large \u03c3) at low V, > at high V");
    SETF(w->computed, "boundary k at V = 20: %.2f (\u03c3 = 0.05) vs %.2f (\u03c3 = 0.4); at V = "
                      "80: %.2f vs %.2f",
         a20, b20, a80, b80);
    SETF(w->tol, "the order of the boundaries");

    /* Larger V needs more negative k (nominal sigma). */
    const double Vs[] = {30, 45, 60, 75, 90};
    double kb[5];
    int mono = 1;
    for (size_t i = 0; i < 5; i++) {
      kb[i] = k_boundary(t, 0.3, Vs[i]);
      if (i && !(kb[i] < kb[i - 1]))
        mono = 0;
    }
    w = add(v, "paper", mono, "boundary_V_k_sigma.csv");
    SETF(w->statement, "Larger V needs more negative k (Fig. 5, \u03c3 = 0.3 m)");
    SETF(w->paper, "k_b falls with V");
    SETF(w->computed, "k_b = %.2f, %.2f, %.2f, %.2f, %.2f at V = 30, 45, 60, 75, 90", kb[0],
         kb[1], kb[2], kb[3], kb[4]);
    SETF(w->tol, "strictly decreasing");
    rep_table_free(t);
  }
  t = rep_table_read(r->dir, "boundary_V_k_Fz");
  if (t) {
    /* At the highest of these speeds where every family's boundary is inside the box. */
    const double fz[] = {4500, 9000, 13500, 18000}, speeds[] = {60, 45, 30, 25, 20};
    double kb[4], Vat = NAN;
    int mono = 1;
    for (size_t j = 0; j < 5 && isnan(Vat); j++) {
      int all = 1;
      for (size_t i = 0; i < 4; i++)
        all &= isfinite(kb[i] = k_boundary(t, fz[i], speeds[j]));
      if (all)
        Vat = speeds[j];
    }
    for (size_t i = 1; i < 4; i++)
      if (!(kb[i] < kb[i - 1]))
        mono = 0;
    vrow *w = add(v, "paper", mono, "boundary_V_k_Fz.csv");
    SETF(w->statement, "Larger Fz needs more negative k (Fig. 6)");
    SETF(w->paper, "k_b falls with Fz");
    SETF(w->computed, "k_b = %.2f, %.2f, %.2f, %.2f at Fz = 4500, 9000, 13500, 18000 N (V = %g "
                      "m/s: the highest of 60, 45, 30 ... m/s where every curve is in the plane)",
         kb[0], kb[1], kb[2], kb[3], Vat);
    SETF(w->tol, "strictly decreasing");
    rep_table_free(t);
  }
  t = rep_table_read(r->dir, "boundary_V_e_c");
  if (t) {
    /* Real-root boundary e = (cMa Fz + c)/(cFa Fz), independent of V. */
    const long cf = rep_col(t, "family"), ck = rep_col(t, "kind"), ce = rep_col(t, "e");
    const double Fz = pval_si(r, "Fz"), cFa = pval_si(r, "cFa"), cMa = pval_si(r, "cMa");
    double dev = 0;
    size_t n = 0;
    for (size_t i = 0; i < t->n_rows; i++)
      if (!strcmp(rep_str(t, i, ck), "real")) {
        const double e0 = (cMa * Fz + rep_num(t, i, cf)) / (cFa * Fz);
        dev = fmax(dev, fabs(rep_num(t, i, ce) - e0));
        n++;
      }
    vrow *w = add(v, "paper", n > 0 && dev < 1e-6, "boundary_V_e_c.csv");
    SETF(w->statement, "Real-root boundary in the (V, e) plane: e = (cM\u03b1 Fz + c)/(cF\u03b1 "
                       "Fz), independent of V (s. 3)");
    SETF(w->paper, "e = \u22120.378 m at c = \u22125e4");
    SETF(w->computed, "%zu points, largest |e \u2212 formula| = %.2g m", n, dev);
    SETF(w->tol, "< 1e-6 m");
    rep_table_free(t);
  }
}

static void paper_df(rep_ctx *r, vtable *v) {
  rep_table *t = rep_table_read(r->dir, "df_exact");
  if (t) {
    const long ck = rep_col(t, "k"), cc = rep_col(t, "cycle"), co = rep_col(t, "omega");
    double w0lo = NAN, w0hi = NAN, wlo = NAN, whi = NAN;
    for (size_t i = 0; i < t->n_rows; i++) {
      if (!(rep_num(t, i, cc) >= 1))
        continue;
      const double w = rep_num(t, i, co);
      if (!(wlo <= w))
        wlo = w;
      if (!(whi >= w))
        whi = w;
      if (rep_num(t, i, ck) == 0) {
        if (!(w0lo <= w))
          w0lo = w;
        if (!(w0hi >= w))
          w0hi = w;
      }
    }
    vrow *w = add(v, "paper", near_rel(w0lo, 318, 0.01) && near_rel(w0hi, 318, 0.01),
                  "df_exact.csv");
    SETF(w->statement, "Limit-cycle frequency \u03c9 \u2248 318 rad/s at k = 0 (s. 4, eq. 39)");
    SETF(w->paper, "\u2248 318 rad/s");
    SETF(w->computed, "%.2f \u2026 %.2f rad/s over V", w0lo, w0hi);
    SETF(w->tol, "\u00b11 %%");
    w = add(v, "paper", (whi - wlo) / wlo < 0.1, "df_exact.csv");
    SETF(w->statement, "\u2026 weakly dependent on V and k (s. 4)");
    SETF(w->paper, "weak");
    SETF(w->computed, "%.1f \u2026 %.1f rad/s over V = %g\u2026%g m/s, k = %s (spread %.1f %%)",
         wlo, whi, r->v_lo, r->v_hi, r->k_family_spec + 2, 100 * (whi - wlo) / wlo);
    SETF(w->tol, "spread < 10 %%");
    const long row = find_row(t, 100, -40);
    const double w100 = cell(t, row, "omega"), w39 = omega39(r, -40, 100);
    if (row >= 0) {
      w = add(v, "paper", near_rel(w100, w39, 0.005) && !near_rel(w100, 328, 0.01),
              "df_exact.csv");
      SETF(w->statement, "At k = \u221240, V = 100 m/s eq. (39) gives 338 rad/s; the OCR's "
                         "\u201c328 rad/s\u201d contradicts it (s. 4)");
      SETF(w->paper, "338 (eq. 39); not 328");
      SETF(w->computed, "%.2f rad/s (eq. 39 here: %.2f)", w100, w39);
      SETF(w->tol, "\u00b10.5 %% of (39)");
    }
  }
  rep_table *p = rep_table_read(r->dir, "df_poly");
  if (p) {
    const long cv = rep_col(p, "V"), ck = rep_col(p, "k"), ca = rep_col(p, "amplitude");
    double v_on = NAN, amax = NAN;
    for (size_t i = 0; i < p->n_rows; i++)
      if (rep_num(p, i, ck) == 0) {
        if (!(v_on <= rep_num(p, i, cv)))
          v_on = rep_num(p, i, cv);
        if (!(amax >= rep_num(p, i, ca)))
          amax = rep_num(p, i, ca);
      }
    vrow *w = add(v, "paper", fabs(v_on - 15) <= 1.5, "df_poly.csv");
    SETF(w->statement, "Polynomial describing functions: \u03b1_lim at k = 0 starts at V \u2248 "
                       "15 m/s (Fig. 16)");
    SETF(w->paper, "\u2248 15 m/s");
    rep_table *c0 = rep_table_read(r->dir, "critical_k0");
    SETF(w->computed, "first cycle at V = %g m/s (grid 1 m/s; onset from eigenvalues %.2f)",
         v_on, c0 && c0->n_rows ? rep_num(c0, 0, rep_col(c0, "V")) : NAN);
    rep_table_free(c0);
    SETF(w->tol, "\u00b11.5 m/s");
    w = add(v, "paper", amax >= 0.19 && amax <= 0.23, "df_poly.csv");
    SETF(w->statement, "\u2026 and reaches about 0.21 rad, staying below \u2248 0.22 rad (Fig. 16)");
    SETF(w->paper, "\u2248 0.21\u20130.22 rad");
    SETF(w->computed, "largest %.4f rad (V \u2264 %g m/s)", amax, r->v_hi);
    SETF(w->tol, "0.19\u20130.23 rad");
    /* Grows with V, falls with more damping. */
    size_t n_v = 0, bad_v = 0, n_k = 0, bad_k = 0;
    for (size_t i = 1; i < p->n_rows; i++) {
      const double V0 = rep_num(p, i - 1, cv), V1 = rep_num(p, i, cv);
      if (rep_num(p, i - 1, ck) == rep_num(p, i, ck) && V1 > V0) {
        n_v++;
        bad_v += rep_num(p, i, ca) < rep_num(p, i - 1, ca) - 1e-12;
      }
    }
    for (size_t i = 0; i < p->n_rows; i++)
      for (size_t j = 0; j < p->n_rows; j++)
        if (eq(rep_num(p, i, cv), rep_num(p, j, cv)) && rep_num(p, j, ck) < rep_num(p, i, ck)) {
          n_k++;
          bad_k += rep_num(p, j, ca) > rep_num(p, i, ca) + 1e-12;
        }
    w = add(v, "paper", n_v > 0 && n_k > 0 && bad_v == 0 && bad_k == 0, "df_poly.csv");
    SETF(w->statement, "\u03b1_lim grows with V and falls with more damping (s. 4)");
    SETF(w->paper, "monotone");
    SETF(w->computed, "grows with V in %zu of %zu steps; falls with damping in %zu of %zu pairs",
         n_v - bad_v, n_v, n_k - bad_k, n_k);
    SETF(w->tol, "all");
  }
  if (t && p) {
    /* Polynomial DF against simulation: good for k = -20..-40, worse for weak damping. */
    const long cv = rep_col(t, "V"), ck = rep_col(t, "k"), cs = rep_col(t, "sim_small_amplitude"),
               cso = rep_col(t, "sim_small_outcome");
    double e_strong = 0, e_weak = 0;
    size_t n_strong = 0, n_weak = 0;
    for (size_t i = 0; i < t->n_rows; i++) {
      if (strcmp(rep_str(t, i, cso), "cycle"))
        continue;
      const double V = rep_num(t, i, cv), k = rep_num(t, i, ck), as = rep_num(t, i, cs);
      const double ap = cell(p, find_row(p, V, k), "amplitude");
      if (!isfinite(ap))
        continue;
      const double e = rel(ap, as);
      if (k <= -20 && k >= -40) {
        e_strong = fmax(e_strong, e);
        n_strong++;
      } else if (k > -20) {
        e_weak = fmax(e_weak, e);
        n_weak++;
      }
    }
    vrow *w = add(v, "paper", n_strong > 0 && n_weak > 0 && e_strong < e_weak, "df_poly.csv, df_exact.csv");
    SETF(w->statement, "Polynomial describing functions against simulation: good for k = "
                       "\u221220\u2026\u221240, worse for weak damping (large \u03b1) (s. 4)");
    SETF(w->paper, "good vs worse");
    SETF(w->computed, "largest relative difference of \u03b1: %.1f %% (k = \u221220\u2026\u221240, "
                      "%zu points), %.1f %% (k > \u221220, %zu points)",
         100 * e_strong, n_strong, 100 * e_weak, n_weak);
    SETF(w->tol, "strong damping closer");
  }
  rep_table_free(t);
  rep_table_free(p);
}

static void paper_sim(rep_ctx *r, vtable *v) {
  const double a1 = tail_amp(r, "sim_small", "psi"), a2 = tail_amp(r, "sim_large", "psi");
  if (isfinite(a1) && isfinite(a2)) {
    vrow *w = add(v, "paper", near_rel(a1, a2, 0.01) && a1 > 0.01, "sim_small.csv, sim_large.csv");
    SETF(w->statement, "k = \u221210, V = 50 m/s: the same stable limit cycle from inside "
                       "(\u03c8\u2080 = 0.01 rad) and from outside (\u03c8\u2080 = 1 rad) (Figs. 8\u20139)");
    SETF(w->paper, "one cycle");
    SETF(w->computed, "max |\u03c8| over the last 0.5 s: %.6f and %.6f rad", a1, a2);
    SETF(w->tol, "\u00b11 %%");
  }
  const double ad = tail_amp(r, "sim_damped", "psi");
  if (isfinite(ad)) {
    vrow *w = add(v, "paper", ad < 1e-5, "sim_damped.csv");
    SETF(w->statement, "k = \u2212100, V = 50 m/s: the disturbance decays (Fig. 7)");
    SETF(w->paper, "decays");
    SETF(w->computed, "max |\u03c8| over 0.4\u20130.5 s: %.2g rad (from 0.01)", ad);
    SETF(w->tol, "< 1e-3 of \u03c8\u2080");
  }
  rep_table *t = rep_table_read(r->dir, "limit_cycles_sim");
  const long row = find_row(t, 50, -10);
  if (row >= 0) {
    const double w50 = cell(t, row, "omega"), w39 = omega39(r, -10, 50);
    vrow *w = add(v, "paper", near_rel(w50, w39, 0.005) && !near_rel(w50, 100 * M_PI, 0.01),
                  "limit_cycles_sim.csv");
    SETF(w->statement, "The paper's simulated frequency \u201c314.2 rad/s\u201d is 100\u03c0, a "
                       "sampling artefact; the cycle's frequency is near eq. (39) (s. 5)");
    SETF(w->paper, "not 314.2; \u2248 (39)");
    SETF(w->computed, "%.2f rad/s at k = \u221210, V = 50 (eq. 39: %.2f)", w50, w39);
    SETF(w->tol, "\u00b10.5 %% of (39), > 1 %% from 100\u03c0");
  }
  rep_table_free(t);
}

/* ---- agreement between the methods (any gear) ---------------------------- */

/* The first zero of max_re in the eig sweep, by linear interpolation. */
static double eig_crossing(const rep_ctx *r) {
  rep_table *t = rep_table_read(r->dir, "eig_vs_V");
  const long cv = rep_col(t, "V"), cm = rep_col(t, "max_re");
  double vc = NAN;
  for (size_t i = 1; t && i < t->n_rows && isnan(vc); i++) {
    const double a = rep_num(t, i - 1, cm), b = rep_num(t, i, cm);
    if (a < 0 && b >= 0) {
      const double va = rep_num(t, i - 1, cv), vb = rep_num(t, i, cv);
      vc = va + (vb - va) * (-a) / (b - a);
    }
  }
  rep_table_free(t);
  return vc;
}

/* The equilibrium branch's first Hopf point in the continuation. */
static int cont_hopf(const rep_ctx *r, double *V, double *omega, double *l1) {
  rep_table *t = rep_table_read(r->dir, "continuation");
  const long ck = rep_col(t, "kind"), ct = rep_col(t, "type");
  int found = 0;
  for (size_t i = 0; t && i < t->n_rows && !found; i++)
    if (!strcmp(rep_str(t, i, ck), "equilibrium") && !strcmp(rep_str(t, i, ct), "HB")) {
      *V = rep_num(t, i, rep_col(t, "V"));
      *omega = rep_num(t, i, rep_col(t, "omega"));
      *l1 = rep_num(t, i, rep_col(t, "l1"));
      found = 1;
    }
  rep_table_free(t);
  return found;
}

/* A gear without a stability change in range: the methods agree that it is
 * stable (or unstable) throughout. Simulations count by their outcome: a
 * run from the small start that settled on a cycle would contradict linear
 * stability; a settled cycle from the large start does not (it coexists with
 * the stable equilibrium); a run that did not settle in the simulated time is
 * neither, and is excluded (counted). */
static void methods_no_crossing(rep_ctx *r, vtable *v) {
  rep_table *e = rep_table_read(r->dir, "eig_vs_V");
  rep_table *s = rep_table_read(r->dir, "limit_cycles_sim");
  rep_table *c = rep_table_read(r->dir, "continuation");
  size_t n_eig = 0, n_stable = 0, n_sim = 0, n_dec = 0, n_hb = 0;
  size_t n_small_cycle = 0, n_large_cycle = 0, n_unsettled = 0;
  for (size_t i = 0; e && i < e->n_rows; i++, n_eig++)
    n_stable += rep_num(e, i, rep_col(e, "stable")) == 1;
  for (size_t i = 0; s && i < s->n_rows; i++, n_sim++) {
    const char *out = rep_str(s, i, rep_col(s, "outcome"));
    const int small = !strcmp(rep_str(s, i, rep_col(s, "start")), "small");
    if (!strcmp(out, "decayed"))
      n_dec++;
    else if (!strcmp(out, "cycle") && small)
      n_small_cycle++;
    else if (!strcmp(out, "cycle"))
      n_large_cycle++;
    else
      n_unsettled++;
  }
  for (size_t i = 0; c && i < c->n_rows; i++)
    n_hb += !strcmp(rep_str(c, i, rep_col(c, "type")), "HB");
  if (e && s && c) {
    const int stable = n_stable == n_eig;
    vrow *w = add(v, "methods", stable && n_small_cycle == 0 && n_hb == 0,
                  "eig_vs_V.csv, critical_speeds.csv, limit_cycles_sim.csv, continuation.csv");
    SETF(w->statement, "No stability change in the speed range, by four methods: eigenvalue "
                       "sweep, crossing search, simulation from small and large starts (settled "
                       "runs only), continuation of the equilibrium");
    SETF(w->paper, "\u2014");
    SETF(w->computed, "stable at %zu of %zu speeds; 0 crossings; %zu Hopf points; of %zu "
                      "simulations %zu decayed, %zu settled on a cycle from the small start "
                      "and %zu from the large one (a cycle around the stable equilibrium), "
                      "%zu did not settle in the simulated time (excluded)",
         n_stable, n_eig, n_hb, n_sim, n_dec, n_small_cycle, n_large_cycle, n_unsettled);
    SETF(w->tol, "all consistent");
  }
  rep_table_free(e);
  rep_table_free(s);
  rep_table_free(c);
}

static void methods_linear(rep_ctx *r, vtable *v) {
  if (r->n_crit == 0 && !r->unstable_somewhere)
    methods_no_crossing(r, v);
  if (r->n_crit == 0)
    return;
  const double vc = r->crit_V[0];
  const double ve = eig_crossing(r);
  double vb = NAN, vh = NAN, wh = NAN, l1 = NAN;
  rep_table *b = rep_table_read(r->dir, "boundary_V_k_sigma");
  if (b && r->has_k)
    vb = nearest_cross(b, pval_si(r, "sigma"), "k", r->k, "V", vc);
  cont_hopf(r, &vh, &wh, &l1);
  double d = 0;
  const double all[] = {ve, vb, vh};
  size_t n_routes = 0; /* the others that exist (a route whose run failed is n/a) */
  for (size_t i = 0; i < 3; i++)
    if (isfinite(all[i])) {
      d = fmax(d, rel(all[i], vc));
      n_routes++;
    }
  vrow *w = add(v, "methods", n_routes > 0 && d < 1e-3,
                "critical_speeds.csv, eig_vs_V.csv, boundary_V_k_sigma.csv, continuation.csv");
  SETF(w->statement, "Critical speed at the gear's k by four routes: crossing search (bordered "
                     "Newton), eigenvalue sweep (interpolated), boundary curve at k, Hopf point "
                     "of the continuation (nan: not available for this model or run)");
  SETF(w->paper, "\u2014");
  SETF(w->computed, "%.6f / %.6f / %.6f / %.6f m/s (largest relative difference %.1e)", vc, ve,
       vb, vh, d);
  SETF(w->tol, "< 1e-3");
  if (isfinite(wh)) {
    w = add(v, "methods", near_rel(wh, r->crit_omega[0], 1e-6), "critical_speeds.csv, continuation.csv");
    SETF(w->statement, "Frequency at onset: crossing search vs continuation's Hopf point; "
                       "criticality");
    SETF(w->paper, "\u2014");
    SETF(w->computed, "%.6f vs %.6f rad/s; l1 = %.3g (%s)", r->crit_omega[0], wh, l1,
         l1 < 0 ? "supercritical: a stable cycle is born" : "subcritical");
    SETF(w->tol, "< 1e-6 relative");
  }
  if (b && r->has_k) {
    /* Every boundary point really has Re(lambda) = 0. */
    const long cf = rep_col(b, "family"), ck = rep_col(b, "kind"), cv = rep_col(b, "V"),
               cK = rep_col(b, "k");
    const long iv = shm_model_param_index(r->m, "V"), ik = shm_model_param_index(r->m, "k"),
               is = shm_model_param_index(r->m, "sigma");
    double worst = 0;
    size_t n = 0;
    for (size_t i = 0; i < b->n_rows; i++) {
      if (strcmp(rep_str(b, i, ck), "complex"))
        continue;
      const size_t idx[3] = {(size_t)iv, (size_t)ik, (size_t)is};
      const double si[3] = {rep_num(b, i, cv), rep_num(b, i, cK), rep_num(b, i, cf)};
      double p[SHM_MAX_PARAMS], re[64], im[64];
      shm_params_eval(r->ps, 3, idx, si, p);
      shm_error err;
      if (r->m->n_states <= 64 && shm_linear_eig(r->m, p, re, im, &err) == SHM_OK) {
        worst = fmax(worst, fabs(re[0]));
        n++;
      }
    }
    w = add(v, "methods", n > 0 && worst < 1e-6, "boundary_V_k_sigma.csv");
    SETF(w->statement, "Boundary against eigenvalues: max Re \u03bb from LAPACK at every point "
                       "of the (V, k) boundaries (all \u03c3)");
    SETF(w->paper, "\u2014");
    SETF(w->computed, "%zu points, largest |max Re \u03bb| = %.2g 1/s", n, worst);
    SETF(w->tol, "< 1e-6 1/s");
  }
  rep_table *h = rep_table_read(r->dir, "hopf_curve");
  if (b && h) {
    const long ck = rep_col(h, "kind"), cv = rep_col(h, "V"), cK = rep_col(h, "k");
    double worst = 0;
    size_t n = 0;
    for (size_t i = 0; i < h->n_rows; i++) {
      if (strcmp(rep_str(h, i, ck), "hopf"))
        continue;
      const double k = rep_num(h, i, cK);
      const double best = nearest_cross(b, pval_si(r, "sigma"), "V", rep_num(h, i, cv), "k", k);
      if (isfinite(best)) {
        worst = fmax(worst, fabs(best - k));
        n++;
      }
    }
    w = add(v, "methods", n > 0 && worst < 0.01, "hopf_curve.csv, boundary_V_k_sigma.csv");
    SETF(w->statement, "Boundary (parameter-space method) against the Hopf curve continued in "
                       "(V, k)");
    SETF(w->paper, "\u2014");
    SETF(w->computed, "%zu Hopf-curve points, largest |\u0394k| = %.2g N m s/rad (boundary "
                      "interpolated linearly between its points)",
         n, worst);
    SETF(w->tol, "< 0.01 N m s/rad");
  }
  if (b && !strcmp(r->m->name, "somieski")) {
    char x[96], y[96];
    snprintf(x, sizeof x, "V=%.17g:%.17g", r->v_lo, r->v_hi);
    snprintf(y, sizeof y, "k=%.17g:10", fmin(-60.0, 1.5 * r->k));
    const char *const o[] = {"--x", x, "--y", y, "--closed-form", "--points", "181", NULL};
    if (rep_run(r, REP_M_BOUNDARY, &cli_cmd_boundary, "boundary_closed_form", 0,
                "validation: the closed-form (V, k) boundary of MODEL.md s. 3", o) == CLI_OK) {
      rep_table *c = rep_table_read(r->dir, "boundary_closed_form");
      const long cv = rep_col(c, "V"), cK = rep_col(c, "k"), cva = rep_col(c, "valid"),
                 cin = rep_col(c, "in_box");
      double worst = 0;
      size_t n = 0;
      for (size_t i = 0; c && i < c->n_rows; i++) {
        if (rep_num(c, i, cva) != 1 || rep_num(c, i, cin) != 1)
          continue;
        const double k = rep_num(c, i, cK);
        const double best = nearest_cross(b, pval_si(r, "sigma"), "V", rep_num(c, i, cv), "k", k);
        if (isfinite(best)) {
          worst = fmax(worst, fabs(best - k));
          n++;
        }
      }
      rep_table_free(c);
      w = add(v, "methods", n > 0 && worst < 0.01, "boundary_closed_form.csv");
      SETF(w->statement, "Numerical boundary against the closed form (quadratic in k, "
                         "MODEL.md s. 3)");
      SETF(w->paper, "\u2014");
      SETF(w->computed, "%zu speeds, largest |\u0394k| = %.2g N m s/rad", n, worst);
      SETF(w->tol, "< 0.01 N m s/rad");
    }
  }
  rep_table_free(h);
  rep_table_free(b);
}

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The first cycle row of type UZ of the continuation at speed V; -1 if none. */
static long cont_uz_row(const rep_table *c, double V) {
  const long ct = rep_col(c, "type"), ck = rep_col(c, "kind"), cv = rep_col(c, "V");
  for (size_t i = 0; c && i < c->n_rows; i++)
    if (!strcmp(rep_str(c, i, ct), "UZ") && !strcmp(rep_str(c, i, ck), "cycle") &&
        eq(rep_num(c, i, cv), V))
      return (long)i;
  return -1;
}

/* A simulated value in the comparison table: plain if settled on a cycle,
 * else the estimate marked with its outcome. */
static void sim_cell(FILE *f, double x, const char *outcome) {
  if (!isfinite(x) && !outcome[0]) {
    fputs("<td class=\"n\">\u2014</td>", f);
  } else if (!strcmp(outcome, "cycle") || !outcome[0]) {
    fprintf(f, "<td class=\"n\">%.5f</td>", x);
  } else {
    fprintf(f, "<td class=\"n\"><s>%.5f</s> ", x);
    html_text(f, outcome);
    fputs("</td>", f);
  }
}

/* Describing function, simulation and continuation at the gear's k. Writes
 * the comparison table into the page too. A simulated point counts only if
 * its run settled on a cycle (outcome "cycle"): a not-settled run's amplitude
 * is an estimate of a transient, not a value to compare. */
static void methods_cycles(rep_ctx *r, vtable *v) {
  if (!r->unstable_somewhere)
    return;
  rep_table *d = rep_table_read(r->dir, "df_exact");
  rep_table *p = rep_table_read(r->dir, "df_poly");
  rep_table *s = rep_table_read(r->dir, "limit_cycles_sim");
  rep_table *c = rep_table_read(r->dir, "continuation");
  if (!d || !s || !c)
    goto done;
  FILE *f = r->body;
  if (r->has_k)
    fprintf(f, "<h3>Limit cycles at the gear's damping (k = %g) by each method</h3>\n", r->k);
  else
    fputs("<h3>Limit cycles at the gear's parameters by each method</h3>\n", f);
  /* The UZ speeds of the cycle branches: several branches may pass the same
   * speed (one row per speed, sorted). */
  const long ct = rep_col(c, "type"), ck = rep_col(c, "kind"), cv = rep_col(c, "V");
  double speeds[64];
  size_t n_speeds = 0;
  for (size_t i = 0; i < c->n_rows && n_speeds < 64; i++) {
    if (strcmp(rep_str(c, i, ct), "UZ") || strcmp(rep_str(c, i, ck), "cycle"))
      continue;
    const double V = rep_num(c, i, cv);
    int seen = !isfinite(V);
    for (size_t j = 0; j < n_speeds && !seen; j++)
      seen = eq(speeds[j], V);
    if (!seen)
      speeds[n_speeds++] = V;
  }
  qsort(speeds, n_speeds, sizeof speeds[0], cmp_double);
  fputs("<table>\n<tr><th>V [m/s]</th><th>\u03b1 DF exact</th><th>\u03b1 DF poly</th>"
        "<th>\u03b1 simulation (df)</th><th>\u03b1 simulation (limit-cycle)</th>"
        "<th>\u03b1 continuation</th><th>\u03c9 DF</th><th>\u03c9 simulation</th>"
        "<th>\u03c9 continuation</th></tr>\n",
        f);
  double e_df = 0, e_sim = 0, e_w = 0;
  size_t n = 0, n_sim = 0, n_sim_pts = 0, n_unsettled = 0;
  double t_end = NAN, mult_max = NAN; /* of the runs that did not settle */
  for (size_t q = 0; q < n_speeds; q++) {
    const double V = speeds[q];
    const long rc = cont_uz_row(c, V);
    const double ac = cell(c, rc, "alpha_amp"), wc = cell(c, rc, "omega");
    const long rd = find_row(d, V, r->k), rs = find_row(s, V, r->k);
    const double ad = cell(d, rd, "amplitude"), wd = cell(d, rd, "omega");
    const double ads = cell(d, rd, "sim_small_amplitude");
    const char *ods = rd >= 0 ? rep_str(d, (size_t)rd, rep_col(d, "sim_small_outcome")) : "";
    const double ap = cell(p, find_row(p, V, r->k), "amplitude");
    const double as = cell(s, rs, "alpha_amp"), ws = cell(s, rs, "omega");
    const char *os = rs >= 0 ? rep_str(s, (size_t)rs, rep_col(s, "outcome")) : "";
    const int ok_ds = isfinite(ads) && !strcmp(ods, "cycle");
    const int ok_s = isfinite(as) && !strcmp(os, "cycle");
    fprintf(f, "<tr><td class=\"n\">%g</td><td class=\"n\">%.5f</td><td class=\"n\">%.5f</td>",
            V, ad, ap);
    sim_cell(f, ads, rd >= 0 ? ods : "");
    sim_cell(f, as, rs >= 0 ? os : "");
    fprintf(f, "<td class=\"n\">%.5f</td><td class=\"n\">%.2f</td>", ac, wd);
    if (ok_s || !isfinite(ws))
      fprintf(f, "<td class=\"n\">%.2f</td>", ws);
    else
      fprintf(f, "<td class=\"n\"><s>%.2f</s></td>", ws);
    fprintf(f, "<td class=\"n\">%.2f</td></tr>\n", wc);
    if (!isfinite(ac))
      continue;
    /* Simulation against continuation: settled points only. */
    n_sim_pts += (rs >= 0 && isfinite(as)) + (rd >= 0 && isfinite(ads));
    n_unsettled += (rs >= 0 && isfinite(as) && !ok_s) + (rd >= 0 && isfinite(ads) && !ok_ds);
    if (rs >= 0 && isfinite(as) && !ok_s && !(t_end >= cell(s, rs, "t_end")))
      t_end = cell(s, rs, "t_end");
    if (((rs >= 0 && isfinite(as) && !ok_s) || (rd >= 0 && isfinite(ads) && !ok_ds)) &&
        !(mult_max >= cell(c, rc, "max_mult")))
      mult_max = cell(c, rc, "max_mult");
    if (ok_s || ok_ds) {
      if (ok_s)
        e_sim = fmax(e_sim, rel(as, ac));
      if (ok_ds)
        e_sim = fmax(e_sim, rel(ads, ac));
      n_sim++;
    }
    if (isfinite(ad)) {
      e_df = fmax(e_df, rel(ad, ac));
      e_w = fmax(e_w, rel(wd, wc));
      if (ok_s)
        e_w = fmax(e_w, rel(ws, wc));
      n++;
    }
  }
  fputs("</table>\n<p>\u03b1: amplitude of the slip angle [rad] (half the peak-to-peak); "
        "\u03c9 [rad/s]. DF: harmonic balance (assumes \u03b1 sinusoidal); simulation: settled "
        "to 1e-5 at the Poincar\u00e9 section (a struck-through value did not settle in the "
        "simulated time: its outcome is shown, and it is not compared); continuation: "
        "shooting, exact at these speeds (UZ points).</p>\n",
        f);
  if (n_unsettled) {
    char msg[768];
    snprintf(msg, sizeof msg,
             "%zu of %zu simulated points at these speeds did not settle on a cycle to the "
             "settling tolerance within the simulated time (up to %g s; outcome not-settled or "
             "decayed), so they are excluded from the comparison with continuation: their "
             "amplitudes are estimates of a transient, not settled values. A cycle is approached "
             "slowly where its largest nontrivial Floquet multiplier is close to 1 (here up to "
             "%.4f from the continuation), as it is near a Hopf point.",
             n_unsettled, n_sim_pts, t_end, mult_max);
    html_note(f, "note", msg);
  }
  if (n_speeds) {
    vrow *w;
    if (n_sim) {
      w = add(v, "methods", e_sim < 1e-3, "limit_cycles_sim.csv, df_exact.csv, continuation.csv");
      SETF(w->computed, "largest relative difference of \u03b1: %.1e (%zu speeds; %zu of %zu "
                        "simulated points excluded as not settled)",
           e_sim, n_sim, n_unsettled, n_sim_pts);
    } else {
      w = add(v, "methods", -1, "limit_cycles_sim.csv, df_exact.csv, continuation.csv");
      SETF(w->computed, "not compared: none of the %zu simulated points at the %zu UZ speeds "
                        "settled on a cycle in the simulated time (not-settled estimates are "
                        "not settled values)",
           n_sim_pts, n_speeds);
    }
    SETF(w->statement, "Limit cycle at the gear's k: simulation (settled) against continuation "
                       "(shooting), at the UZ speeds");
    SETF(w->paper, "\u2014");
    SETF(w->tol, "< 1e-3 (settling tolerance 1e-5)");
  }
  if (n) {
    vrow *w = add(v, "methods", e_df < 0.05, "df_exact.csv, continuation.csv");
    SETF(w->statement, "Describing function (exact) against continuation at the gear's k");
    SETF(w->paper, "\u2014");
    SETF(w->computed, "largest relative difference of \u03b1: %.1f %%; of \u03c9 (DF%s and "
                      "continuation): %.2f %%",
         100 * e_df, n_sim ? ", settled simulation" : "", 100 * e_w);
    SETF(w->tol, "\u03b1 < 5 %% (a first-harmonic approximation)");
  }
done:
  rep_table_free(d);
  rep_table_free(p);
  rep_table_free(s);
  rep_table_free(c);
}

/* ---- the table ------------------------------------------------------------ */

static const char *agree_word(int agree) {
  return agree > 0 ? "yes" : agree == 0 ? "no" : "n/a";
}

static int write_csv(const rep_ctx *r, const vtable *v) {
  char path[1400];
  snprintf(path, sizeof path, "%s/validation.csv", r->dir);
  shm_error err;
  shm_csv *csv = shm_csv_open(path, &err);
  if (!csv)
    return cli_report(&err);
  shm_csv_provenance(csv, "report", r->ps, "validation: the paper's statements (MODEL.md) and "
                                           "the agreement between methods");
  const char *head[] = {"group", "statement", "paper", "computed", "tolerance", "agree", "data"};
  shm_csv_header(csv, 7, head);
  for (size_t i = 0; i < v->n; i++) {
    const vrow *w = &v->row[i];
    shm_csv_str(csv, w->group);
    shm_csv_str(csv, w->statement);
    shm_csv_str(csv, w->paper);
    shm_csv_str(csv, w->computed);
    shm_csv_str(csv, w->tol);
    shm_csv_str(csv, agree_word(w->agree));
    shm_csv_str(csv, w->source);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, &err) == SHM_OK ? CLI_OK : cli_report(&err);
}

static void write_rows(FILE *f, const vtable *v, const char *group) {
  fputs("<table class=\"validation\">\n<tr><th>#</th><th>statement</th><th>paper</th>"
        "<th>computed here</th><th>tolerance</th><th>agree</th><th>data</th></tr>\n",
        f);
  size_t k = 0;
  for (size_t i = 0; i < v->n; i++) {
    const vrow *w = &v->row[i];
    if (strcmp(w->group, group))
      continue;
    fprintf(f, "<tr class=\"%s\"><td>%zu</td><td>", w->agree > 0 ? "yes" : w->agree ? "na" : "no",
            ++k);
    html_text(f, w->statement);
    fputs("</td><td>", f);
    html_text(f, w->paper);
    fputs("</td><td>", f);
    html_text(f, w->computed);
    fputs("</td><td>", f);
    html_text(f, w->tol);
    fprintf(f, "</td><td class=\"%s\">%s</td><td>",
            w->agree > 0 ? "yes" : w->agree ? "na" : "no", agree_word(w->agree));
    /* Links to each data file named. */
    char src[200];
    snprintf(src, sizeof src, "%s", w->source);
    int first = 1;
    for (char *tok = strtok(src, ", "); tok; tok = strtok(NULL, ", ")) {
      fputs(first ? "" : " ", f);
      first = 0;
      fputs("<a href=\"", f);
      html_text(f, tok);
      fputs("\">", f);
      html_text(f, tok);
      fputs("</a>", f);
    }
    fputs("</td></tr>\n", f);
  }
  fputs("</table>\n", f);
}

size_t sec_validation(rep_ctx *r, size_t *n_rows) {
  rep_section(r, "validation", "9. Validation");
  rep_progress(r, "section: validation");
  FILE *f = r->body;
  vtable *v = calloc(1, sizeof *v);
  *n_rows = 0;
  if (!v)
    return 0;
  if (r->nominal) {
    paper_linear(r, v);
    paper_boundaries(r, v);
    paper_df(r, v);
    paper_sim(r, v);
    fputs("<h3>The paper's statements</h3>\n<p>Each quantitative statement of Somieski (1997), "
          "as cleaned up in MODEL.md, beside the value computed in this run for the nominal "
          "gear, with the tolerance used to judge agreement (\u201cabout\u201d read as "
          "\u00b110 % unless the paper's figure gives a range).</p>\n",
          f);
    write_rows(f, v, "paper");
  } else {
    html_note(f, "note", "This is not the paper's nominal gear (model somieski at the Table 1 "
                         "values), so the paper's statements are not checked here; the "
                         "agreement between the methods is.");
  }
  const size_t n_paper = v->n;
  fputs("<h3>Agreement between the methods</h3>\n", f);
  methods_cycles(r, v); /* writes its comparison table */
  methods_linear(r, v);
  if (v->n > n_paper)
    write_rows(f, v, "methods");
  else
    html_note(f, "note", "No method comparison applies: there is no critical speed or limit "
                         "cycle in the range to compare.");
  size_t bad = 0, na = 0;
  for (size_t i = 0; i < v->n; i++) {
    bad += v->row[i].agree == 0;
    na += v->row[i].agree < 0;
  }
  char msg[256];
  if (na)
    snprintf(msg, sizeof msg, "%zu of %zu checks agree (%zu more not checked: n/a, the reason "
                              "in the row).",
             v->n - na - bad, v->n - na, na);
  else
    snprintf(msg, sizeof msg, "%zu of %zu checks agree.", v->n - bad, v->n);
  html_note(f, bad ? "bad" : "good", msg);
  if (write_csv(r, v) == CLI_OK)
    fputs("<p>As CSV: <a href=\"validation.csv\">validation.csv</a>.</p>\n", f);
  else
    r->n_failed++;
  *n_rows = v->n - na;
  r->n_valid_na = na;
  free(v);
  return bad;
}
