/* test_linear.c: eigenvalues (LAPACK) and the dense solvers of src/linear
 * against closed forms and hand-worked solutions, and the paper's statements
 * on linear stability checked by computation (docs/model.md s. 2). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "linear/dense.h"
#include "shimmy/shimmy.h"

static const shm_model *M;

/* Largest real part at parameters p with V (and optionally e) replaced. */
static double max_re(const shm_params *ps, double V, double e) {
  const size_t idx[2] = {SHM_SOM_V, SHM_SOM_E};
  const double val[2] = {V, e};
  double p[SHM_MAX_PARAMS], re[3], im[3];
  shm_params_eval(ps, 2, idx, val, p);
  shm_linear_eig(M, p, re, im, NULL);
  return re[0];
}

/* Independent route: Hurwitz. For lambda^3 + a2 l^2 + a1 l + a0 all roots are
 * in the left half plane iff a2 > 0, a0 > 0 and a2 a1 > a0. */
static int hurwitz_stable(const shm_params *ps, double V, double e) {
  const size_t idx[2] = {SHM_SOM_V, SHM_SOM_E};
  const double val[2] = {V, e};
  double p[SHM_MAX_PARAMS], a[3];
  shm_params_eval(ps, 2, idx, val, p);
  shm_somieski_charpoly(p, a);
  return a[2] > 0 && a[0] > 0 && a[2] * a[1] > a[0];
}

/* The speed where max Re crosses zero in [lo, hi] (stable at lo), by bisection. */
static double critical_speed(const shm_params *ps, double e, double lo, double hi) {
  for (int i = 0; i < 100; i++) {
    const double mid = 0.5 * (lo + hi);
    if (max_re(ps, mid, e) < 0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void test_companion(void) {
  /* (z - 2.385)(z + 1)(z^2 + 2z + 5) : roots 2.385, -1, -1 +- 2i */
  const double r = 2.385;
  /* (z - r)(z + 1) = z^2 + (1 - r) z - r; times (z^2 + 2 z + 5) */
  const double q1 = 1 - r, q0 = -r;
  const double c[5] = {5 * q0, 2 * q0 + 5 * q1, q0 + 2 * q1 + 5, q1 + 2, 1};
  double re[4], im[4];
  CHECK_STATUS(shm_poly_roots(4, c, re, im, NULL), SHM_OK);
  CHECK_CLOSE(re[0], r, 1e-13, 0);
  CHECK_CLOSE(im[0], 0, 0, 1e-13);
  CHECK_CLOSE(re[1], -1, 1e-12, 0);
  CHECK_CLOSE(im[1], 2, 1e-12, 0);
  CHECK_CLOSE(re[2], -1, 1e-12, 0);
  CHECK_CLOSE(im[2], -2, 1e-12, 0);
  CHECK_CLOSE(re[3], -1, 1e-12, 0);
  /* A matrix with known eigenvalues: upper triangular. */
  const double T[9] = {-3.5, 7, 1, 0, 0.25, 2, 0, 0, -10};
  CHECK_STATUS(shm_eigenvalues(3, T, re, im, NULL), SHM_OK);
  CHECK_CLOSE(re[0], 0.25, 1e-14, 0);
  CHECK_CLOSE(re[1], -3.5, 1e-14, 0);
  CHECK_CLOSE(re[2], -10, 1e-14, 0);
  /* Errors: non-finite entries, zero leading coefficient. */
  const double bad[4] = {1, NAN, 0, 1};
  shm_error err;
  CHECK_STATUS(shm_eigenvalues(2, bad, re, im, &err), SHM_ENONFINITE);
  CHECK_CONTAINS(err.msg, "not finite");
  const double c0[3] = {1, 2, 0};
  CHECK_STATUS(shm_poly_roots(2, c0, re, im, &err), SHM_EINVAL);
}

/* The dense solvers of src/linear against solutions worked by hand. */
static void test_dense(void) {
  /* 2x + y + z = 5, 4x - 6y = -2, -2x + 7y + 2z = 9: x = (1, 1, 2), det -16
   * (cofactors along the first row: 2 (-12) - 1 (8) + 1 (16)); the first
   * pivot is the 4 of row 2. */
  const double A0[9] = {2, 1, 1, 4, -6, 0, -2, 7, 2};
  double A[9], b[3] = {5, -2, 9};
  int piv[3];
  memcpy(A, A0, sizeof A);
  CHECK(shm_linear_solve(3, A, b, piv) == 0);
  CHECK_CLOSE(b[0], 1, 1e-15, 0);
  CHECK_CLOSE(b[1], 1, 1e-15, 0);
  CHECK_CLOSE(b[2], 2, 1e-15, 0);
  memcpy(A, A0, sizeof A);
  CHECK(shm_lu_factor(3, A, piv) == 0);
  CHECK_CLOSE(shm_lu_det(3, A, piv), -16, 1e-15, 0);
  CHECK_CLOSE(shm_lu_min_pivot(3, A), 1.0, 1e-15, 0); /* U = [4 -6 0; 0 4 1; 0 0 1], one swap */
  double x[3] = {5, -2, 9};
  CHECK(shm_lu_solve(3, A, piv, 0, x) == 0);
  CHECK_CLOSE(x[2], 2, 1e-15, 0);
  /* A^T y = (4, 10, 7), the column sums weighted by y = (1, 2, 3) */
  double y[3] = {4, 10, 7};
  CHECK(shm_lu_solve(3, A, piv, 1, y) == 0);
  CHECK_CLOSE(y[0], 1, 1e-15, 0);
  CHECK_CLOSE(y[1], 2, 1e-15, 0);
  CHECK_CLOSE(y[2], 3, 1e-15, 0);
  /* singular: the second row twice the first */
  double S[4] = {1, 2, 2, 4};
  CHECK(shm_lu_factor(2, S, piv) > 0);
  /* Complex: A = [1 2i; 3 4], z = (1 + i, 2 - i): A z = (3 + 5i, 11 - i),
   * A^H z = (7 - 2i, 10 - 6i). */
  const double complex C0[4] = {1, 2 * I, 3, 4};
  double complex C[4], z[2] = {3 + 5 * I, 11 - I};
  memcpy(C, C0, sizeof C);
  CHECK(shm_linear_zsolve(2, C, z, piv) == 0);
  CHECK(cabs(z[0] - (1 + I)) < 1e-15 && cabs(z[1] - (2 - I)) < 1e-15);
  memcpy(C, C0, sizeof C);
  CHECK(shm_zlu_factor(2, C, piv) == 0);
  double complex zn[2] = {3 + 5 * I, 11 - I}, zh[2] = {7 - 2 * I, 10 - 6 * I};
  CHECK(shm_zlu_solve(2, C, piv, 0, zn) == 0 && shm_zlu_solve(2, C, piv, 1, zh) == 0);
  CHECK(cabs(zn[0] - (1 + I)) < 1e-15 && cabs(zn[1] - (2 - I)) < 1e-15);
  CHECK(cabs(zh[0] - (1 + I)) < 1e-15 && cabs(zh[1] - (2 - I)) < 1e-15);
  /* Least squares: the line c0 + c1 t through (0, 1), (1, 2), (2, 4); the
   * normal equations [3 3; 3 5] c = (7, 10) give c = (5/6, 3/2). */
  double L[6] = {1, 0, 1, 1, 1, 2}, r[3] = {1, 2, 4};
  CHECK(shm_linear_lstsq(3, 2, L, r) == 0);
  CHECK_CLOSE(r[0], 5.0 / 6.0, 1e-14, 0);
  CHECK_CLOSE(r[1], 1.5, 1e-14, 0);
  /* SVD of [0 -2; 3 0]: singular values 3, 2 */
  double Q[4] = {0, -2, 3, 0}, sv[2], U[4], VT[4];
  CHECK(shm_linear_svd(2, Q, sv, U, VT) == 0);
  CHECK_CLOSE(sv[0], 3, 1e-15, 0);
  CHECK_CLOSE(sv[1], 2, 1e-15, 0);
  /* Eigenvectors of [1 1; 0 2]: lambda 1 with (1, 0), lambda 2 with (1, 1)/sqrt 2 */
  double E[4] = {1, 1, 0, 2}, wr[2], wi[2], VR[4];
  CHECK(shm_linear_eig_vectors(2, E, wr, wi, NULL, VR) == 0);
  for (int j = 0; j < 2; j++) {
    const double lam = wr[j], v0 = VR[j], v1 = VR[2 + j];
    CHECK(wi[j] == 0.0 && (fabs(lam - 1) < 1e-15 || fabs(lam - 2) < 1e-15));
    CHECK_CLOSE(fabs(v0), lam == 1 ? 1 : sqrt(0.5), 1e-15, 0);
    CHECK_CLOSE(fabs(v1), lam == 1 ? 0 : sqrt(0.5), 0, 1e-15);
  }
}

static void test_paper_statements(void) {
  shm_params *ps = shm_params_create(M, NULL);
  shm_params_finish(ps, NULL);

  /* k = -10 (Table 1): stable at low speed, unstable from a speed between 16
   * and 25 m/s (Fig. 3; docs/model.md s. 2). */
  shm_params_set(ps, "k", -10, "test", NULL);
  shm_params_finish(ps, NULL);
  CHECK(max_re(ps, 5, 0.1) < 0);
  const double vc10 = critical_speed(ps, 0.1, 5, 85);
  printf("critical speed, k = -10, e = 0.1: %.6f m/s\n", vc10);
  CHECK(vc10 > 16 && vc10 < 25);
  /* Hurwitz agrees on both sides of it. */
  CHECK(hurwitz_stable(ps, vc10 * 0.999, 0.1));
  CHECK(!hurwitz_stable(ps, vc10 * 1.001, 0.1));
  /* Above it, unstable up to 85 m/s (a complex pair: oscillatory). */
  for (double V = vc10 + 0.5; V <= 85; V += 2.5)
    CHECK(max_re(ps, V, 0.1) > 0);

  /* k = 0: unstable above about 15 m/s. */
  shm_params_set(ps, "k", 0, "test", NULL);
  shm_params_finish(ps, NULL);
  const double vc0 = critical_speed(ps, 0.1, 1, 85);
  printf("critical speed, k = 0, e = 0.1: %.6f m/s\n", vc0);
  CHECK(vc0 > 13 && vc0 < 17);
  CHECK(vc0 < vc10); /* damping raises the critical speed */

  /* k = -10, V = 85: the unstable caster range lies inside (-0.1, 0.36) m. */
  shm_params_set(ps, "k", -10, "test", NULL);
  shm_params_finish(ps, NULL);
  double e_lo = NAN, e_hi = NAN;
  for (int i = 0; i <= 2000; i++) {
    const double e = -0.5 + i * 0.0005;
    if (max_re(ps, 85, e) > 0) {
      if (isnan(e_lo))
        e_lo = e;
      e_hi = e;
    }
    CHECK((max_re(ps, 85, e) > 0) == !hurwitz_stable(ps, 85, e));
  }
  printf("unstable caster range at V = 85, k = -10: [%.4f, %.4f] m\n", e_lo, e_hi);
  CHECK(e_lo > -0.1 && e_hi < 0.36);
  CHECK(e_lo < 0.0 && e_hi > 0.3); /* and it is most of that interval */
  shm_params_destroy(ps);
}

int main(void) {
  M = shm_model_find("somieski");
  test_companion();
  test_dense();
  test_paper_statements();
  return check_summary("test_linear");
}
