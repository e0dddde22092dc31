/* test_study_eig_modes.c: the modes of the eigenvalue study (shimmy/study_eig.h
 * with modes; shm_eigen_modes of linear.h).
 *
 * (a) Tracking through a crossing. A test-only model of two uncoupled
 *     oscillators, x1'' + 2 a1 x1' + (a1^2 + b1^2) x1 = 0 with a1 = 0.1 p,
 *     b1 = p (p the swept parameter), and x2 the same with a2 = 1.5, b2 =
 *     10: eigenvalues -a1 +- i b1 and -a2 +- i b2 in closed form. Their real
 *     parts cross at p = 15 (where the eigenvalues' order swaps them) and
 *     their frequencies at p = 10. Each tracked mode must keep its
 *     oscillator's closed-form eigenvalue at every point of p = 5 ... 20, and
 *     its name (the motion of that oscillator's states).
 * (b) zeta and f against the closed forms: zeta = a / sqrt(a^2 + b^2),
 *     f = b / (2 pi), for every mode of (a); and against -Re/|lambda|,
 *     Im/(2 pi) of the study's own eigenvalues on somieski, gear5d and
 *     landing.
 * (c) Names and participation factors on somieski and gear5d: the right and
 *     left eigenvectors by inverse iteration on a finite-difference
 *     Jacobian (complex Gaussian elimination written here: no LAPACK, no
 *     analytic Jacobian), the participation factors |r_s l_s| / sum, their
 *     sums by motion, the leading motion against the first word of the
 *     mode's name; the mode shapes against J v = lambda v; and the physics
 *     known by hand: somieski's complex pair is torsion, its real root the
 *     tyre; gear5d's pair near 74 rad/s is lateral bending, near 58 rad/s
 *     torsion.
 * (d) The modes' CSV: a row per point and mode of Im >= 0, its columns. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"

/* ---- (a), (b): two uncoupled oscillators ---------------------------------- */

static const double A2 = 1.5, B2 = 10.0, SLOPE = 0.1;

static void osc_coeffs(double p, double *a1, double *b1) {
  *a1 = SLOPE * p;
  *b1 = p;
}

static int osc_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                   void *user) {
  (void)t, (void)mode, (void)user;
  double a1, b1;
  osc_coeffs(p[0], &a1, &b1);
  dx[0] = x[1];
  dx[1] = -(a1 * a1 + b1 * b1) * x[0] - 2 * a1 * x[1];
  dx[2] = x[3];
  dx[3] = -(A2 * A2 + B2 * B2) * x[2] - 2 * A2 * x[3];
  return 0;
}

static const shm_var_info osc_states[] = {
    {"x1", "m", "first oscillator"},
    {"x1_dot", "m/s", "its rate"},
    {"x2", "m", "second oscillator"},
    {"x2_dot", "m/s", "its rate"},
};
static const shm_param_info osc_params[] = {
    {"p", "p", "rad/s", 1, 5, 0, HUGE_VAL, SHM_PARAM_LO_OPEN, "frequency of the first"},
};
static const char *const osc_motion[] = {"first", "first", "second", "second"};
static const struct shm_model_ext osc_ext = {.state_motion = osc_motion};
static const shm_model osc_model = {
    .name = "two_oscillators",
    .description = "two uncoupled damped oscillators (test only)",
    .n_states = 4,
    .states = osc_states,
    .n_params = 1,
    .params = osc_params,
    .rhs = osc_rhs,
    .ext = &osc_ext,
};

static shm_params *params_of(const shm_model *m, size_t n_set, const char *const *set) {
  shm_params *ps = shm_params_create(m, NULL);
  CHECK(ps != NULL);
  for (size_t i = 0; i < n_set; i++)
    CHECK_STATUS(shm_params_assign(ps, set[i], "--set", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  return ps;
}

static shm_eig_sweep_result *run_modes(const shm_params *ps, const char *spec) {
  shm_eig_sweep_options o = shm_eig_sweep_options_default();
  o.modes = 1;
  if (spec) {
    CHECK_STATUS(shm_sweep_parse(ps->model, spec, "--sweep", &o.sweep[0], NULL), SHM_OK);
    o.n_sweeps = 1;
  }
  shm_eig_sweep_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_OK);
  if (spec)
    shm_sweep_free(&o.sweep[0]);
  CHECK(r != NULL && r->has_modes && r->n_failed == 0);
  return r;
}

static void crossing(void) {
  CHECK_STATUS(shm_model_validate(&osc_model, NULL), SHM_OK);
  shm_params *ps = params_of(&osc_model, 0, NULL);
  shm_eig_sweep_result *r = run_modes(ps, "p=5:20:31");
  const size_t ns = 4;
  /* At p = 5 the first oscillator's pair leads (-0.5 > -1.5): modes 1, 2 are
   * it (+i, -i), modes 3, 4 the second. */
  int swapped = 0;
  for (size_t k = 0; k < r->n_points; k++) {
    const double p = r->value[k];
    double a1, b1;
    osc_coeffs(p, &a1, &b1);
    const double want_re[4] = {-a1, -a1, -A2, -A2}, want_im[4] = {b1, -b1, B2, -B2};
    const char *want_name[4] = {"first", "first", "second", "second"};
    for (size_t j = 0; j < ns; j++) {
      const size_t e = k * ns + r->track[k * ns + j];
      CHECK_CLOSE(r->re[e], want_re[j], 1e-9, 1e-12);
      CHECK_CLOSE(r->im[e], want_im[j], 1e-9, 1e-12);
      /* (b) closed forms */
      const double a = -want_re[j], b = want_im[j];
      CHECK_CLOSE(r->zeta[e], a / sqrt(a * a + b * b), 1e-9, 0);
      CHECK_CLOSE(r->freq[e], b / (2 * M_PI), 1e-9, 0);
      char name[64];
      shm_eig_mode_name(&osc_model, r->part + e * ns, name, sizeof name);
      CHECK(strcmp(name, want_name[j]) == 0);
      if (k > 0)
        CHECK(r->mac[k * ns + j] > 0.99);
      else
        CHECK(isnan(r->mac[j]));
    }
    /* The sorted order itself swaps the oscillators past p = 15. */
    if (p > 15.0 + 1e-9 && fabs(r->re[k * ns] + A2) < 1e-9)
      swapped = 1;
  }
  CHECK(swapped);
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* ---- (c): independent eigenvectors --------------------------------------- */

#define NMAX 18

/* x = A^-1 b by Gaussian elimination with partial pivoting (A destroyed). */
static int csolve(size_t n, double complex *A, double complex *b) {
  for (size_t c = 0; c < n; c++) {
    size_t piv = c;
    for (size_t i = c + 1; i < n; i++)
      if (cabs(A[i * n + c]) > cabs(A[piv * n + c]))
        piv = i;
    if (cabs(A[piv * n + c]) == 0)
      return -1;
    for (size_t j = 0; j < n; j++) {
      const double complex t = A[c * n + j];
      A[c * n + j] = A[piv * n + j];
      A[piv * n + j] = t;
    }
    const double complex t = b[c];
    b[c] = b[piv];
    b[piv] = t;
    for (size_t i = c + 1; i < n; i++) {
      const double complex f = A[i * n + c] / A[c * n + c];
      for (size_t j = c; j < n; j++)
        A[i * n + j] -= f * A[c * n + j];
      b[i] -= f * b[c];
    }
  }
  for (size_t i = n; i-- > 0;) {
    for (size_t j = i + 1; j < n; j++)
      b[i] -= A[i * n + j] * b[j];
    b[i] /= A[i * n + i];
  }
  return 0;
}

/* An eigenvector of J (transposed if `left`) for the eigenvalue near mu, by
 * inverse iteration from (1, 1, ...). */
static void inverse_iteration(size_t n, const double *J, int left, double complex mu,
                              double complex *v) {
  double complex M[NMAX * NMAX];
  for (size_t i = 0; i < n; i++)
    v[i] = 1.0;
  for (int it = 0; it < 6; it++) {
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < n; j++)
        M[i * n + j] = (left ? J[j * n + i] : J[i * n + j]) - (i == j ? mu : 0);
    CHECK(csolve(n, M, v) == 0);
    double norm = 0;
    for (size_t i = 0; i < n; i++)
      norm = fmax(norm, cabs(v[i]));
    for (size_t i = 0; i < n; i++)
      v[i] /= norm;
  }
}

static const char *motion(const shm_model *m, size_t s) {
  return m->ext && m->ext->state_motion ? m->ext->state_motion[s] : m->states[s].name;
}

/* Every eigenvalue at the gear's point: participation, leading motion and
 * shape against independent eigenvectors; the names by hand. */
static void names_independent(const char *model, size_t n_set, const char *const *set,
                              const char *const *want_names, const double *want_im) {
  const shm_model *m = shm_model_find(model);
  shm_params *ps = params_of(m, n_set, set);
  shm_eig_sweep_result *r = run_modes(ps, NULL);
  const size_t n = m->n_states;
  double x[NMAX], J[NMAX * NMAX];
  CHECK(shm_model_equilibrium(m, ps->value, x) == 0);
  CHECK_STATUS(shm_jacobian_fd(m, ps->value, 0.0, x, 0u, J, NULL), SHM_OK);
  double jnorm = 0;
  for (size_t i = 0; i < n * n; i++)
    jnorm = fmax(jnorm, fabs(J[i]));
  size_t n_named = 0;
  for (size_t i = 0; i < n; i++) {
    const double complex lam = r->re[i] + I * r->im[i];
    /* A shift small against the eigenvalue's distance to the others. */
    const double complex mu = lam + 1e-7 * (1 + cabs(lam));
    double complex rv[NMAX], lv[NMAX];
    inverse_iteration(n, J, 0, mu, rv);
    inverse_iteration(n, J, 1, mu, lv);
    double p[NMAX], sum = 0;
    for (size_t s = 0; s < n; s++)
      sum += p[s] = cabs(rv[s] * lv[s]);
    /* The leading motion from these participations. */
    size_t lead = 0;
    double lead_share = -1;
    for (size_t s = 0; s < n; s++) {
      CHECK_CLOSE(r->part[i * n + s], p[s] / sum, 1e-5, 1e-7);
      double share = 0;
      for (size_t t = 0; t < n; t++)
        if (strcmp(motion(m, t), motion(m, s)) == 0)
          share += p[t] / sum;
      if (share > lead_share + 1e-12) {
        lead_share = share;
        lead = s;
      }
    }
    char name[200];
    shm_eig_mode_name(m, r->part + i * n, name, sizeof name);
    CHECK(strncmp(name, motion(m, lead), strlen(motion(m, lead))) == 0);
    /* The shape: J v = lambda v, and 1 in the state of largest participation. */
    double complex v[NMAX];
    double res = 0, vmax = 0;
    size_t dom = 0;
    for (size_t s = 0; s < n; s++) {
      v[s] = r->shape_re[i * n + s] + I * r->shape_im[i * n + s];
      vmax = fmax(vmax, cabs(v[s]));
      if (r->part[i * n + s] > r->part[i * n + dom])
        dom = s;
    }
    CHECK_CLOSE(creal(v[dom]), 1.0, 0, 1e-15);
    CHECK_CLOSE(cimag(v[dom]), 0.0, 0, 1e-15);
    for (size_t s = 0; s < n; s++) {
      double complex jv = 0;
      for (size_t t = 0; t < n; t++)
        jv += J[s * n + t] * v[t];
      res = fmax(res, cabs(jv - lam * v[s]));
    }
    CHECK(res <= 1e-6 * (jnorm + cabs(lam)) * vmax);
    /* The names known by hand, for the eigenvalues with Im >= 0. */
    for (size_t w = 0; want_names[w]; w++)
      if (fabs(r->im[i] - want_im[w]) < 0.1 * fabs(want_im[w]) + 1e-9 &&
          (want_im[w] != 0 || r->im[i] == 0)) {
        CHECK(strcmp(name, want_names[w]) == 0);
        if (strcmp(name, want_names[w]) != 0)
          fprintf(stderr, "  %s: eigenvalue %g%+gi is '%s', expected '%s'\n", model, r->re[i],
                  r->im[i], name, want_names[w]);
        n_named++;
      }
    /* (b) zeta and f against the eigenvalue by hand */
    CHECK_CLOSE(r->zeta[i], -r->re[i] / cabs(lam), 1e-14, 0);
    CHECK_CLOSE(r->freq[i], r->im[i] / (2 * M_PI), 1e-14, 0);
  }
  size_t n_want = 0;
  while (want_names[n_want])
    n_want++;
  CHECK(n_named == n_want);
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* (b) zeta and f of the default study (without modes) on the landing model. */
static void zeta_f_default(void) {
  const char *set[] = {"k=-10", "kappa=0"};
  shm_params *ps = params_of(shm_model_find("landing"), 2, set);
  shm_eig_sweep_options o = shm_eig_sweep_options_default();
  shm_eig_sweep_result *r = NULL;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, NULL), SHM_OK);
  CHECK(r && !r->has_modes && !r->part && !r->track);
  for (size_t i = 0; r && i < r->n_states; i++) {
    const double mag = sqrt(r->re[i] * r->re[i] + r->im[i] * r->im[i]);
    CHECK_CLOSE(r->zeta[i], -r->re[i] / mag, 1e-14, 0);
    CHECK_CLOSE(r->freq[i], r->im[i] / (2 * M_PI), 1e-14, 0);
  }
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* ---- (d) the CSV ---------------------------------------------------------- */

static void modes_csv(const char *shimmy) {
  clicsv *t = clicsv_run("%s eig --sweep V=20:60:3 --shapes", shimmy);
  CHECK(t != NULL);
  if (!t)
    return;
  /* Somieski: one pair (one row of Im >= 0) and one real root per point. */
  CHECK(t->n_rows == 6);
  const long im = clicsv_col(t, "im"), mode = clicsv_col(t, "mode"), p = clicsv_col(t, "p_psi"),
             sr = clicsv_col(t, "y1_re"), f = clicsv_col(t, "f");
  CHECK(im >= 0 && mode >= 0 && p >= 0 && sr >= 0 && f >= 0);
  for (size_t k = 0; im >= 0 && f >= 0 && k < t->n_rows; k++) {
    CHECK(clicsv_num(t, k, (size_t)im) >= 0);
    CHECK_CLOSE(clicsv_num(t, k, (size_t)f), clicsv_num(t, k, (size_t)im) / (2 * M_PI), 1e-15,
                0);
  }
  clicsv_free(t);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SHIMMY\n", argv[0]);
    return 2;
  }
  crossing();
  {
    const char *names[] = {"torsion", "tyre lag", NULL};
    const double im[] = {320.0, 0.0};
    names_independent("somieski", 0, NULL, names, im);
    const char *set[] = {"V=80"};
    names_independent("somieski", 1, set, names, im);
  }
  {
    const char *names[] = {"lateral bending", "torsion", "tyre lag", NULL};
    const double im[] = {74.0, 58.5, 0.0};
    names_independent("gear5d", 0, NULL, names, im);
  }
  zeta_f_default();
  modes_csv(argv[1]);
  return check_summary("test_study_eig_modes");
}
