/* somieski_boundary.c: closed-form stability boundaries of the somieski model
 * (docs/model.md s. 3), an independent route to check the numerical ones, offered
 * to the analyses through the model's extension table (model_ext.h).
 *
 * lambda^3 + a2 lambda^2 + a1 lambda + a0 has lambda = i omega iff
 * a0 = a2 omega^2 and omega^2 = a1, i.e. a2 a1 - a0 = 0 with a1 > 0.
 * (a2 a1 - a0) sigma^2 Iz^2 V is quadratic in k and in e; the coefficients
 * below are docs/model.md's, checked symbolically (sympy: the difference expands to
 * 0 for both) and numerically in tests/test_boundary.c. Roots by the stable
 * quadratic formula q = -(b + sign(b) sqrt(D)) / 2, roots q/a and c/q. */
#include <math.h>

#include "shimmy/model_ext.h"
#include "shimmy/somieski.h"

void shm_somieski_kv_coeffs(const double *p, double b[3]) {
  const double V = p[SHM_SOM_V], a = p[SHM_SOM_A], e = p[SHM_SOM_E], Iz = p[SHM_SOM_IZ];
  const double Fz = p[SHM_SOM_FZ], c = p[SHM_SOM_C], cFa = p[SHM_SOM_CFA];
  const double cMa = p[SHM_SOM_CMA], kap = p[SHM_SOM_KAPPA], s = p[SHM_SOM_SIGMA];
  const double T = a * e * cFa - a * cMa - e * e * cFa + e * cMa;
  b[0] = s * V * V;
  b[1] = -Iz * V * V * V + V * s * (Fz * T + c * s + 2.0 * kap);
  b[2] = V * V * Iz * (Fz * (cMa * s + a * cMa - e * cMa + e * e * cFa - a * e * cFa - e * s * cFa) -
                       kap) +
         kap * s * Fz * T + c * kap * s * s + kap * kap * s;
}

void shm_somieski_ev_coeffs(const double *p, double A[3]) {
  const double V = p[SHM_SOM_V], a = p[SHM_SOM_A], Iz = p[SHM_SOM_IZ], k = p[SHM_SOM_K];
  const double Fz = p[SHM_SOM_FZ], c = p[SHM_SOM_C], cFa = p[SHM_SOM_CFA];
  const double cMa = p[SHM_SOM_CMA], kap = p[SHM_SOM_KAPPA], s = p[SHM_SOM_SIGMA];
  A[0] = Fz * cFa * (Iz * V * V - k * s * V - kap * s);
  A[1] = -Iz * Fz * V * V * (a * cFa + s * cFa + cMa) + Fz * s * k * V * (a * cFa + cMa) +
         Fz * s * kap * (a * cFa + cMa);
  A[2] = -Iz * k * V * V * V + V * V * (Iz * Fz * cMa * (a + s) - Iz * kap + s * k * k) +
         V * s * k * (-Fz * a * cMa + c * s + 2.0 * kap) - Fz * a * cMa * kap * s +
         c * kap * s * s + kap * kap * s;
}

static int quad_roots(const double q[3], double r[2]) {
  const double a = q[0], b = q[1], c = q[2];
  if (a == 0.0) {
    if (b == 0.0)
      return 0;
    r[0] = -c / b;
    return 1;
  }
  const double D = b * b - 4.0 * a * c;
  if (D < 0.0)
    return 0;
  const double t = -0.5 * (b + copysign(sqrt(D), b));
  if (t == 0.0) {
    r[0] = r[1] = 0.0;
    return 2;
  }
  double x1 = t / a, x2 = c / t;
  if (x1 > x2) {
    const double s = x1;
    x1 = x2;
    x2 = s;
  }
  r[0] = x1;
  r[1] = x2;
  return 2;
}

/* omega from a1 at p with parameter `which` replaced by v. */
static void validate(const double *p, int which, double v, shm_somieski_root *r) {
  double q[SHM_SOM_NPARAMS], a[3];
  for (int i = 0; i < SHM_SOM_NPARAMS; i++)
    q[i] = p[i];
  q[which] = v;
  shm_somieski_charpoly(q, a);
  r->value = v;
  r->valid = a[1] > 0.0;
  r->omega = r->valid ? sqrt(a[1]) : 0.0;
}

int shm_somieski_boundary_k(const double *p, shm_somieski_root r[2]) {
  double b[3], x[2];
  shm_somieski_kv_coeffs(p, b);
  const int n = quad_roots(b, x);
  for (int i = 0; i < n; i++)
    validate(p, SHM_SOM_K, x[i], &r[i]);
  return n;
}

int shm_somieski_boundary_e(const double *p, shm_somieski_root r[2]) {
  double A[3], x[2];
  shm_somieski_ev_coeffs(p, A);
  const int n = quad_roots(A, x);
  for (int i = 0; i < n; i++)
    validate(p, SHM_SOM_E, x[i], &r[i]);
  return n;
}

double shm_somieski_real_boundary_e(const double *p) {
  return (p[SHM_SOM_CMA] * p[SHM_SOM_FZ] + p[SHM_SOM_C]) / (p[SHM_SOM_CFA] * p[SHM_SOM_FZ]);
}

/* --- The extension table ---------------------------------------------------- */

static const char *const spurious_note =
    "spurious: a1 < 0, no lambda = i*omega (real pair +-sqrt(-a1))";

/* The roots of a quadratic as points of branches 1 (lower) and 2 (upper). */
static size_t quadratic_points(int n, const shm_somieski_root r[2],
                               shm_closed_boundary_point *out) {
  for (int q = 0; q < n; q++) {
    out[q].y = r[q].value;
    out[q].omega = r[q].omega;
    out[q].real_root = 0;
    out[q].branch = q + 1;
    out[q].valid = r[q].valid;
    out[q].note = r[q].valid ? (q == 0 ? "lower root" : "upper root") : spurious_note;
  }
  return (size_t)n;
}

static size_t kv_points(const double *p, shm_closed_boundary_point *out) {
  shm_somieski_root r[2];
  return quadratic_points(shm_somieski_boundary_k(p, r), r, out);
}

/* The complex-root quadratic's roots, then the real-root line as branch 3. */
static size_t ev_points(const double *p, shm_closed_boundary_point *out) {
  shm_somieski_root r[2];
  const size_t n = quadratic_points(shm_somieski_boundary_e(p, r), r, out);
  shm_closed_boundary_point *pt = &out[n];
  pt->y = shm_somieski_real_boundary_e(p);
  pt->omega = 0.0;
  pt->real_root = 1;
  pt->branch = 3;
  pt->valid = 1;
  pt->note = "real root: e = (cMa Fz + c)/(cFa Fz)";
  return n + 1;
}

static const shm_closed_boundary_plane somieski_planes[] = {
    {SHM_ROLE_SPEED, SHM_ROLE_TORSION_DAMPING, "closed form: b1 k^2 + b2 k + b3 = 0", 2,
     kv_points},
    {SHM_ROLE_SPEED, SHM_ROLE_CASTER,
     "closed form: A2 e^2 + A1 e + A0 = 0 and e = (cMa Fz + c)/(cFa Fz)", 3, ev_points},
};

/* The motions of psi, psi_dot and y1, for the names of the modes. */
static const char *const somieski_motion[] = {"torsion", "torsion", "tyre lag"};

const struct shm_model_ext shm_somieski_ext = {
    .n_closed_boundaries = sizeof somieski_planes / sizeof somieski_planes[0],
    .closed_boundaries = somieski_planes,
    .df_block_diagram_html = shm_somieski_df_diagram_html,
    .paper = &shm_somieski_paper,
    .state_motion = somieski_motion,
};
