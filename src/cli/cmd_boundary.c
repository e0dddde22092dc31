/* cmd_boundary.c: `shimmy boundary`, stability boundaries in a parameter
 * plane by the parameter-space method (numerical, any model), one curve set
 * per family value (in parallel over families), or the closed forms of the
 * somieski model (--closed-form). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_cli.h"

int cli_box_axis(const shm_model *m, const char *spec, const char *what, size_t *param,
                 double *lo, double *hi, char *note, size_t note_len) {
  shm_error err;
  note[0] = '\0';
  if (shm_range_parse(m, spec, what, param, lo, hi, &err) != SHM_OK)
    return cli_report(&err);
  const shm_param_info *pi = &m->params[*param];
  const double dlo = shm_param_to_display(m, *param, *lo);
  const double dhi = shm_param_to_display(m, *param, *hi);
  const double shift = 1e-3 * (dhi - dlo);
  double nlo = dlo, nhi = dhi;
  if ((pi->flags & SHM_PARAM_LO_OPEN) && dlo == pi->lo)
    nlo = dlo + shift;
  if ((pi->flags & SHM_PARAM_HI_OPEN) && dhi == pi->hi)
    nhi = dhi - shift;
  for (int k = 0; k < 2; k++)
    if (shm_param_check_value(m, *param, k ? nhi : nlo, &err) != SHM_OK)
      return cli_error(CLI_USAGE, "%s %s: %s", what, spec, err.msg);
  if (nlo != dlo || nhi != dhi)
    snprintf(note, note_len,
             "%s %s: %s must be %s %g (%s); the box is clipped to %s = %.10g:%.10g", what, spec,
             pi->name, nlo != dlo ? ">" : "<", nlo != dlo ? pi->lo : pi->hi, pi->unit, pi->name,
             nlo, nhi);
  *lo = shm_param_to_si(m, *param, nlo);
  *hi = shm_param_to_si(m, *param, nhi);
  return CLI_OK;
}

typedef struct {
  size_t xp, yp;
  double box[4]; /* SI: x_lo, x_hi, y_lo, y_hi */
  int has_family;
  shm_sweep family;
  shm_boundary_options opt;
  char notes[2][400];
} bnd_setup;

static int parse_setup(const shm_params *ps, const cli_args *args, bnd_setup *s) {
  const shm_model *m = ps->model;
  memset(s, 0, sizeof *s);
  shm_boundary_options_default(&s->opt);
  const char *xs = cli_get(args, "x"), *ys = cli_get(args, "y"), *fs = cli_get(args, "family");
  if (!xs || !ys)
    return cli_error(CLI_USAGE, "boundary: --x NAME=MIN:MAX and --y NAME=MIN:MAX are required");
  int rc = cli_box_axis(m, xs, "--x", &s->xp, &s->box[0], &s->box[1], s->notes[0],
                        sizeof s->notes[0]);
  if (rc == CLI_OK)
    rc = cli_box_axis(m, ys, "--y", &s->yp, &s->box[2], &s->box[3], s->notes[1],
                      sizeof s->notes[1]);
  if (rc != CLI_OK)
    return rc;
  if (s->xp == s->yp)
    return cli_error(CLI_USAGE, "boundary: --x and --y name the same parameter '%s'",
                     m->params[s->xp].name);
  if (fs) {
    shm_error err;
    if (shm_sweep_parse(m, fs, "--family", &s->family, &err) != SHM_OK)
      return cli_report(&err);
    s->has_family = 1;
    if (s->family.param == s->xp || s->family.param == s->yp) {
      shm_sweep_free(&s->family);
      s->has_family = 0;
      return cli_error(CLI_USAGE, "boundary: --family %s: '%s' is already the %s axis", fs,
                       m->params[s->family.param].name,
                       s->family.param == s->xp ? "x" : "y");
    }
    if (s->family.n > 1000) {
      shm_sweep_free(&s->family);
      s->has_family = 0;
      return cli_error(CLI_USAGE, "boundary: --family %s: at most 1000 values", fs);
    }
  }
  long scan;
  rc = cli_get_long(args, "scan", 41, 3, 2000, &scan);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "step", 0.005, 1e-6, 0.1, &s->opt.step_max);
  if (rc != CLI_OK)
    return rc;
  s->opt.scan_nx = s->opt.scan_ny = (size_t)scan;
  s->opt.step_init = fmin(s->opt.step_init, s->opt.step_max);
  const char *kind = cli_get(args, "kind");
  if (kind) {
    if (strcmp(kind, "complex") == 0)
      s->opt.want_real = 0;
    else if (strcmp(kind, "real") == 0)
      s->opt.want_complex = 0;
    else if (strcmp(kind, "both") != 0)
      return cli_error(CLI_USAGE, "--kind %s: expected complex, real or both", kind);
  }
  return CLI_OK;
}

static void family_label(const shm_model *m, const bnd_setup *s, size_t f, char *buf,
                         size_t len) {
  if (!s->has_family) {
    buf[0] = '\0';
    return;
  }
  snprintf(buf, len, "%s = %.10g", m->params[s->family.param].name,
           shm_param_to_display(m, s->family.param, s->family.value[f]));
}

/* "KIND curve at X = x, Y = y: REASON" of a curve that could not be followed. */
static void failure_text(const shm_model *m, const bnd_setup *s, const shm_boundary_failure *fl,
                         char *buf, size_t len) {
  snprintf(buf, len, "%s curve at %s = %.10g, %s = %.10g: %s", shm_boundary_kind_name(fl->kind),
           m->params[s->xp].name, shm_param_to_display(m, s->xp, fl->x), m->params[s->yp].name,
           shm_param_to_display(m, s->yp, fl->y), fl->reason);
}

static void header(shm_csv *csv, const shm_model *m, const bnd_setup *s, int closed_form) {
  const char *cols[14];
  size_t n = 0;
  cols[n++] = "family";
  cols[n++] = "kind";
  cols[n++] = "branch";
  cols[n++] = "point";
  cols[n++] = m->params[s->xp].name;
  cols[n++] = m->params[s->yp].name;
  cols[n++] = "omega";
  if (closed_form) {
    cols[n++] = "valid";
    cols[n++] = "in_box";
    cols[n++] = "note";
  } else {
    cols[n++] = "normal_x";
    cols[n++] = "normal_y";
    cols[n++] = "n_unstable_lo";
    cols[n++] = "n_unstable_hi";
  }
  shm_csv_header(csv, n, cols);
}

static void family_field(shm_csv *csv, const shm_model *m, const bnd_setup *s, size_t f) {
  if (s->has_family)
    shm_csv_num(csv, shm_param_to_display(m, s->family.param, s->family.value[f]));
  else
    shm_csv_str(csv, "");
}

static void box_comments(shm_csv *csv, const shm_model *m, const bnd_setup *s) {
  shm_csv_comment(csv, "box: %s in [%.10g, %.10g] %s, %s in [%.10g, %.10g] %s",
                  m->params[s->xp].name, shm_param_to_display(m, s->xp, s->box[0]),
                  shm_param_to_display(m, s->xp, s->box[1]), m->params[s->xp].unit,
                  m->params[s->yp].name, shm_param_to_display(m, s->yp, s->box[2]),
                  shm_param_to_display(m, s->yp, s->box[3]), m->params[s->yp].unit);
  for (int k = 0; k < 2; k++)
    if (s->notes[k][0])
      shm_csv_comment(csv, "note: %s", s->notes[k]);
  if (s->has_family)
    shm_csv_comment(csv, "family: %s (%s)", s->family.spec, m->params[s->family.param].unit);
}

/* --- numerical ------------------------------------------------------------ */

static int run_numerical(const cli_common *common, const shm_params *ps, bnd_setup *s) {
  const shm_model *m = ps->model;
  const size_t nf = s->has_family ? s->family.n : 1;
  shm_boundary_result *res = calloc(nf, sizeof *res);
  shm_error *errs = calloc(nf, sizeof *errs);
  shm_status *sts = calloc(nf, sizeof *sts);
  int rc = CLI_OK;
  if (!res || !errs || !sts) {
    free(res);
    free(errs);
    free(sts);
    return cli_error(CLI_FAIL, "boundary: out of memory");
  }
  const long lnf = (long)nf;
#pragma omp parallel for schedule(dynamic)
  for (long f = 0; f < lnf; f++) {
    shm_boundary_problem pb;
    memset(&pb, 0, sizeof pb);
    pb.ps = ps;
    pb.x = s->xp;
    pb.y = s->yp;
    pb.x_lo = s->box[0];
    pb.x_hi = s->box[1];
    pb.y_lo = s->box[2];
    pb.y_hi = s->box[3];
    if (s->has_family) {
      pb.n_fixed = 1;
      pb.fixed[0] = s->family.param;
      pb.fixed_si[0] = s->family.value[f];
    }
    sts[f] = shm_boundary_compute(&pb, &s->opt, &res[f], &errs[f]);
  }
  for (size_t f = 0; f < nf && rc == CLI_OK; f++)
    if (sts[f] != SHM_OK) {
      char lab[96];
      family_label(m, s, f, lab, sizeof lab);
      cli_error(CLI_FAIL, "boundary%s%s: %s", lab[0] ? " at " : "", lab, errs[f].msg);
      rc = (sts[f] == SHM_EINVAL || sts[f] == SHM_ERANGE) ? CLI_USAGE : CLI_FAIL;
    }
  /* Warnings: where a curve could not be followed. */
  for (size_t f = 0; f < nf && rc == CLI_OK; f++)
    for (size_t q = 0; q < res[f].n_failures; q++) {
      char lab[96];
      family_label(m, s, f, lab, sizeof lab);
      char what[400];
      failure_text(m, s, &res[f].failure[q], what, sizeof what);
      fprintf(stderr, "shimmy: warning: boundary%s%s: %s\n", lab[0] ? " at " : "", lab, what);
    }
  if (rc == CLI_OK && common->plot) {
    cli_boundary_family *fam = calloc(nf, sizeof *fam);
    char (*labels)[96] = calloc(nf, sizeof *labels);
    if (!fam || !labels)
      rc = cli_error(CLI_FAIL, "boundary: out of memory");
    for (size_t f = 0; rc == CLI_OK && f < nf; f++) {
      family_label(m, s, f, labels[f], sizeof labels[f]);
      fam[f].label = s->has_family ? labels[f] : "boundary";
      fam[f].res = &res[f];
    }
    if (rc == CLI_OK)
      rc = cli_plot_boundary(common->plot, m, s->xp, s->yp, s->box, nf, fam,
                             "Stability boundaries (ticks point to the unstable side)");
    free(fam);
    free(labels);
  }
  if (rc == CLI_OK) {
    shm_error err;
    shm_csv *csv = shm_csv_open(common->out, &err);
    if (!csv)
      rc = cli_report(&err);
    else {
      char settings[256];
      snprintf(settings, sizeof settings,
               "parameter-space method: bordered lambda = i*omega / lambda = 0, scan %zux%zu, "
               "pseudo-arclength step <= %g (box-scaled), newton_tol %g",
               s->opt.scan_nx, s->opt.scan_ny, s->opt.step_max, s->opt.newton_tol);
      shm_csv_provenance(csv, "boundary", ps, settings);
      box_comments(csv, m, s);
      shm_csv_comment(csv, "omega in rad/s (0 on real-root curves); normal_x, normal_y: unit "
                           "normal in box-scaled coordinates toward the side with more "
                           "unstable eigenvalues; n_unstable_lo/hi: eigenvalues with Re > 0 "
                           "on the two sides");
      for (size_t f = 0; f < nf; f++) {
        char lab[96];
        family_label(m, s, f, lab, sizeof lab);
        for (size_t b = 0; b < res[f].n_branches; b++) {
          const shm_boundary_branch *br = &res[f].branch[b];
          shm_csv_comment(csv, "%s%sbranch %zu (%s): %zu points, %s, ends: %s / %s", lab,
                          lab[0] ? ", " : "", b + 1, shm_boundary_kind_name(br->kind), br->n,
                          br->closed ? "closed" : "open", shm_boundary_end_name(br->end[0]),
                          shm_boundary_end_name(br->end[1]));
        }
        for (size_t r = 0; r < res[f].n_regions; r++)
          shm_csv_comment(csv, "%s%sregion: %d unstable eigenvalue(s) around %s = %.6g, %s = "
                               "%.6g (%zu scan nodes)",
                          lab, lab[0] ? ", " : "", res[f].region[r].n_unstable,
                          m->params[s->xp].name,
                          shm_param_to_display(m, s->xp, res[f].region[r].x),
                          m->params[s->yp].name,
                          shm_param_to_display(m, s->yp, res[f].region[r].y),
                          res[f].region[r].nodes);
        for (size_t q = 0; q < res[f].n_failures; q++) {
          char what[400];
          failure_text(m, s, &res[f].failure[q], what, sizeof what);
          shm_csv_comment(csv, "%s%scould not follow a %s", lab, lab[0] ? ", " : "", what);
        }
        shm_csv_comment(csv, "%s%sseeds %zu (duplicates %zu, neutral saddles %zu), %ld "
                             "Jacobian evaluations",
                        lab, lab[0] ? ", " : "", res[f].seeds, res[f].seeds_duplicate,
                        res[f].seeds_neutral_saddle, res[f].evaluations);
      }
      header(csv, m, s, 0);
      for (size_t f = 0; f < nf; f++)
        for (size_t b = 0; b < res[f].n_branches; b++) {
          const shm_boundary_branch *br = &res[f].branch[b];
          for (size_t i = 0; i < br->n; i++) {
            const shm_boundary_point *pt = &br->pt[i];
            family_field(csv, m, s, f);
            shm_csv_str(csv, shm_boundary_kind_name(br->kind));
            shm_csv_int(csv, (long)(b + 1));
            shm_csv_int(csv, (long)(i + 1));
            shm_csv_num(csv, shm_param_to_display(m, s->xp, pt->x));
            shm_csv_num(csv, shm_param_to_display(m, s->yp, pt->y));
            shm_csv_num(csv, pt->omega);
            shm_csv_num(csv, pt->nx);
            shm_csv_num(csv, pt->ny);
            shm_csv_int(csv, pt->n_unstable_lo);
            shm_csv_int(csv, pt->n_unstable_hi);
            shm_csv_end_row(csv);
          }
        }
      if (shm_csv_close(csv, &err) != SHM_OK)
        rc = cli_report(&err);
    }
  }
  for (size_t f = 0; f < nf; f++)
    shm_boundary_result_free(&res[f]);
  free(res);
  free(errs);
  free(sts);
  return rc;
}

/* --- closed forms (somieski) ------------------------------------------------ */

typedef struct {
  double x, y, omega;
  int kind, branch, valid, in_box;
  const char *note;
} cf_row;

static int run_closed_form(const cli_common *common, const cli_args *args, const shm_params *ps,
                           bnd_setup *s) {
  const shm_model *m = ps->model;
  if (strcmp(m->name, "somieski") != 0)
    return cli_error(CLI_USAGE, "boundary: --closed-form exists only for --model somieski");
  const int plane_e = s->yp == SHM_SOM_E;
  if (s->xp != SHM_SOM_V || (s->yp != SHM_SOM_K && s->yp != SHM_SOM_E))
    return cli_error(CLI_USAGE, "boundary: --closed-form needs --x V and --y k or --y e (the "
                                "(V, k) and (V, e) planes of MODEL.md s. 3)");
  long npts;
  int rc = cli_get_long(args, "points", 401, 2, 10000000, &npts);
  if (rc != CLI_OK)
    return rc;
  const size_t nf = s->has_family ? s->family.n : 1, np = (size_t)npts;
  const size_t max_rows = nf * np * 3;
  cf_row *rows = malloc(max_rows * sizeof *rows);
  size_t *fam_of = malloc(max_rows * sizeof *fam_of);
  if (!rows || !fam_of) {
    free(rows);
    free(fam_of);
    return cli_error(CLI_FAIL, "boundary: out of memory");
  }
  size_t nr = 0;
  static const char *spurious = "spurious: a1 < 0, no lambda = i*omega (real pair +-sqrt(-a1))";
  for (size_t f = 0; f < nf; f++)
    for (size_t i = 0; i < np; i++) {
      const double V = i + 1 == np ? s->box[1]
                                   : s->box[0] + (s->box[1] - s->box[0]) * (double)i /
                                                     (double)(np - 1);
      size_t idx[2] = {SHM_SOM_V, s->has_family ? s->family.param : SHM_SOM_V};
      double val[2] = {V, s->has_family ? s->family.value[f] : V};
      double p[SHM_MAX_PARAMS];
      shm_params_eval(ps, 2, idx, val, p);
      shm_somieski_root r[2];
      const int n = plane_e ? shm_somieski_boundary_e(p, r) : shm_somieski_boundary_k(p, r);
      for (int q = 0; q < n; q++) {
        cf_row *row = &rows[nr];
        fam_of[nr++] = f;
        row->x = V;
        row->y = r[q].value;
        row->omega = r[q].omega;
        row->kind = 0;
        row->branch = q + 1;
        row->valid = r[q].valid;
        row->in_box = r[q].value >= s->box[2] && r[q].value <= s->box[3];
        row->note = r[q].valid ? (q == 0 ? "lower root" : "upper root") : spurious;
      }
      if (plane_e) {
        cf_row *row = &rows[nr];
        fam_of[nr++] = f;
        row->x = V;
        row->y = shm_somieski_real_boundary_e(p);
        row->omega = 0.0;
        row->kind = 1;
        row->branch = 3;
        row->valid = 1;
        row->in_box = row->y >= s->box[2] && row->y <= s->box[3];
        row->note = "real root: e = (cMa Fz + c)/(cFa Fz)";
      }
    }
  if (common->plot) {
    cli_curve *cv = calloc(nf, sizeof *cv);
    double *xs = malloc((4 * nr + 1) * sizeof *xs), *ys = malloc((4 * nr + 1) * sizeof *ys);
    char (*labels)[96] = calloc(nf, sizeof *labels);
    if (!cv || !xs || !ys || !labels)
      rc = cli_error(CLI_FAIL, "boundary: out of memory");
    size_t k = 0;
    for (size_t f = 0; rc == CLI_OK && f < nf; f++) {
      cv[f].x = xs + k;
      cv[f].y = ys + k;
      const size_t k0 = k;
      for (int br = 1; br <= 3; br++) {
        int prev_ok = 0;
        for (size_t r = 0; r < nr; r++) {
          if (fam_of[r] != f || rows[r].branch != br)
            continue;
          const int ok = rows[r].valid && rows[r].in_box;
          if (!ok && prev_ok) {
            xs[k] = NAN;
            ys[k++] = NAN;
          }
          if (ok) {
            xs[k] = shm_param_to_display(m, s->xp, rows[r].x);
            ys[k++] = shm_param_to_display(m, s->yp, rows[r].y);
          }
          prev_ok = ok;
        }
        xs[k] = NAN;
        ys[k++] = NAN;
      }
      cv[f].n = k - k0;
      family_label(m, s, f, labels[f], sizeof labels[f]);
      cv[f].label = s->has_family ? labels[f] : "closed form";
    }
    if (rc == CLI_OK)
      rc = cli_plot_curves(common->plot, m, s->xp, s->yp, s->box, nf, cv,
                           "Stability boundaries, closed forms (MODEL.md s. 3)");
    free(cv);
    free(xs);
    free(ys);
    free(labels);
  }
  if (rc == CLI_OK) {
    shm_error err;
    shm_csv *csv = shm_csv_open(common->out, &err);
    if (!csv)
      rc = cli_report(&err);
    else {
      shm_csv_provenance(csv, "boundary", ps,
                         plane_e ? "closed form: A2 e^2 + A1 e + A0 = 0 and e = (cMa Fz + c)/(cFa Fz)"
                                 : "closed form: b1 k^2 + b2 k + b3 = 0");
      box_comments(csv, m, s);
      shm_csv_comment(csv, "valid = 1 where a1 > 0 (omega = sqrt(a1)); valid = 0 marks the "
                           "spurious root (a2 a1 = a0 with a1 < 0: not a boundary)");
      header(csv, m, s, 1);
      for (size_t r = 0; r < nr; r++) {
        family_field(csv, m, s, fam_of[r]);
        shm_csv_str(csv, rows[r].kind ? "real" : "complex");
        shm_csv_int(csv, rows[r].branch);
        shm_csv_int(csv, (long)(r + 1));
        shm_csv_num(csv, shm_param_to_display(m, s->xp, rows[r].x));
        shm_csv_num(csv, shm_param_to_display(m, s->yp, rows[r].y));
        shm_csv_num(csv, rows[r].omega);
        shm_csv_int(csv, rows[r].valid);
        shm_csv_int(csv, rows[r].in_box);
        shm_csv_str(csv, rows[r].note);
        shm_csv_end_row(csv);
      }
      if (shm_csv_close(csv, &err) != SHM_OK)
        rc = cli_report(&err);
    }
  }
  free(rows);
  free(fam_of);
  return rc;
}

static int run_boundary(const cli_common *common, const cli_args *args) {
  shm_params *ps;
  int rc = cli_load_params(common, &ps);
  if (rc != CLI_OK)
    return rc;
  bnd_setup s;
  rc = parse_setup(ps, args, &s);
  if (rc == CLI_OK) {
    for (int k = 0; k < 2; k++)
      if (s.notes[k][0])
        fprintf(stderr, "shimmy: note: %s\n", s.notes[k]);
    if (cli_get(args, "closed-form"))
      rc = run_closed_form(common, args, ps, &s);
    else
      rc = run_numerical(common, ps, &s);
  }
  if (s.has_family)
    shm_sweep_free(&s.family);
  shm_params_destroy(ps);
  return rc;
}

static const cli_option boundary_options[] = {
    {"x", 1, "NAME=MIN:MAX", "x-axis parameter and its range (required)", 0},
    {"y", 1, "NAME=MIN:MAX", "y-axis parameter and its range (required)", 0},
    {"family", 1, "NAME=V1,V2,...", "one curve set per value (or NAME=START:STOP:N)", 0},
    {"kind", 1, "K", "complex, real or both (default both)", 0},
    {"scan", 1, "N", "seeding grid of N x N nodes (default 41)", 0},
    {"step", 1, "H", "largest continuation step, box-scaled (default 0.005)", 0},
    {"closed-form", 0, NULL, "somieski only: the closed-form curves of MODEL.md s. 3 instead", 0},
    {"points", 1, "N", "--closed-form: speeds sampled (default 401)", 0},
    {NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_boundary = {
    .name = "boundary",
    .summary = "stability boundaries in a parameter plane (parameter-space method)",
    .usage = "--x NAME=MIN:MAX --y NAME=MIN:MAX [--family NAME=V1,V2,...] [--closed-form] "
             "[--out FILE] [--plot FILE]",
    .details =
        "Finds every curve in the box where the equilibrium has an eigenvalue lambda = i omega\n"
        "(kind complex: a pair crosses the imaginary axis) or lambda = 0 (kind real): seeds\n"
        "from a scan of the box, each branch followed by pseudo-arclength continuation of a\n"
        "bordered defining system, through turning points, to the box edges or back to its\n"
        "start (closed curves). CSV columns: family (value, empty without --family), kind,\n"
        "branch, point, the two parameters, omega [rad/s], normal_x, normal_y (unit normal in\n"
        "box-scaled coordinates toward the side with more unstable eigenvalues), n_unstable_lo,\n"
        "n_unstable_hi (eigenvalues with Re > 0 on the two sides). Comment lines list each\n"
        "branch's ends, the regions with their number of unstable eigenvalues, and any place\n"
        "where a curve could not be followed (also warned on standard error). A range end on\n"
        "an excluded bound (V=0, V must be > 0) is moved inside by 1e-3 of the range, with a\n"
        "note. Derived parameters follow the family (kappa follows Fz unless --set).\n"
        "--closed-form (somieski, (V, k) or (V, e) plane): both roots of the quadratics of\n"
        "MODEL.md s. 3 at --points speeds, columns valid (a1 > 0), in_box, note; the large\n"
        "positive k root is labelled spurious (there a1 < 0: no lambda = i omega).\n"
        "--plot draws the curves of every family, real-root curves dashed, with short ticks\n"
        "toward the unstable side (and region labels for a single family). Examples:\n"
        "  shimmy boundary --x V=0:180 --y e=-0.5:0.5 --family c=-50000,-100000,-150000\n"
        "  shimmy boundary --x V=0:90 --y k=-60:10 --family sigma=0.05,0.1,0.2,0.3,0.4 "
        "--plot fig5.svg",
    .options = boundary_options,
    .run = run_boundary,
    .uses_plot = 1,
};
