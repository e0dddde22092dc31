/* hopf_curve.c: two-parameter continuation of Hopf points (continuation.h).
 *
 * u = (x, v, w, omega, mu1, mu2) in R^(3n+3), F in R^(3n+2):
 *   f(x; mu) = 0,  J(x; mu) v + omega w = 0,  J(x; mu) w - omega v = 0,
 *   <v_r, v> + <w_r, w> - 1 = 0,  <v_r, w> - <w_r, v> = 0,
 * with (v_r, w_r) the eigenvector at the previous point (J (v + i w) =
 * i omega (v + i w); the two scalar conditions fix its length and phase).
 * The Jacobian is by central differences of F (step eps^(1/3) max(|u_i|, 1)),
 * second derivatives of f entering through differences of the model's
 * Jacobian: adequate for the small models here (n <= 32). Test function: the
 * first Lyapunov coefficient (GH where it changes sign). The curve stops at
 * the box, or where omega falls to zero (a Bogdanov-Takens point?).
 * Reference: Kuznetsov, Elements of Applied Bifurcation Theory, 10.3.1
 * (the standard extended system). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "continuation/branch.h"
#include "continuation/pal.h"
#include "shimmy/linear.h"

#define NMAX SHM_ORBIT_MAX_STATES
#define OMEGA_MIN_FRAC 1e-6

typedef struct {
  const shm_params *ps;
  const shm_model *m;
  size_t idx[2], n;
  shm_branch *br;
  double vr[NMAX], wr[NMAX];
  double omega0;
  /* cache of the last full eval */
  double u[3 * NMAX + 3], l1, max_re, p[SHM_MAX_PARAMS];
  int l1_ok;
} hc_ctx;

static shm_status hc_F(hc_ctx *c, const double *u, double *F, shm_error *err) {
  const size_t n = c->n;
  const double *x = u, *v = u + n, *w = u + 2 * n, om = u[3 * n];
  double p[SHM_MAX_PARAMS], J[NMAX * NMAX];
  cont_params(c->ps, 2, c->idx, u + 3 * n + 1, p);
  if (c->m->rhs(0.0, x, F, p, 0u, c->m->user) != 0)
    return shm_error_set(err, SHM_ERHS, "Hopf curve: right-hand side failed");
  shm_status st = shm_jacobian(c->m, p, 0.0, x, 0u, J, err);
  if (st != SHM_OK)
    return st;
  double a = 0, b = 0;
  for (size_t i = 0; i < n; i++) {
    double jv = 0, jw = 0;
    for (size_t k = 0; k < n; k++) {
      jv += J[i * n + k] * v[k];
      jw += J[i * n + k] * w[k];
    }
    F[n + i] = jv + om * w[i];
    F[2 * n + i] = jw - om * v[i];
    a += c->vr[i] * v[i] + c->wr[i] * w[i];
    b += c->vr[i] * w[i] - c->wr[i] * v[i];
  }
  F[3 * n] = a - 1.0;
  F[3 * n + 1] = b;
  return SHM_OK;
}

static shm_status hc_eval(void *vc, const double *u, double *F, double *J, int full,
                          double *tests, shm_error *err) {
  hc_ctx *c = vc;
  const size_t n = c->n, nu = 3 * n + 3, nf = nu - 1;
  shm_status st = hc_F(c, u, F, err);
  if (st != SHM_OK)
    return st;
  if (J) {
    double up[3 * NMAX + 3], Fp[3 * NMAX + 2], Fm[3 * NMAX + 2];
    memcpy(up, u, nu * sizeof *up);
    for (size_t j = 0; j < nu; j++) {
      const double h = cbrt(DBL_EPSILON) * fmax(fabs(u[j]), 1.0);
      up[j] = u[j] + h;
      if ((st = hc_F(c, up, Fp, err)) != SHM_OK)
        return st;
      up[j] = u[j] - h;
      if ((st = hc_F(c, up, Fm, err)) != SHM_OK)
        return st;
      up[j] = u[j];
      for (size_t i = 0; i < nf; i++)
        J[i * nu + j] = (Fp[i] - Fm[i]) / (2 * h);
    }
  }
  if (!full)
    return SHM_OK;
  memcpy(c->u, u, nu * sizeof *u);
  cont_params(c->ps, 2, c->idx, u + 3 * n + 1, c->p);
  shm_hopf_info h;
  shm_error e2;
  c->l1_ok = shm_hopf_analyse(c->m, c->p, u, 1, &h, &e2) == SHM_OK;
  c->l1 = c->l1_ok ? h.l1 : 0.0;
  double re[NMAX], im[NMAX], Jx[NMAX * NMAX];
  c->max_re = 0.0;
  if (shm_jacobian(c->m, c->p, 0.0, u, 0u, Jx, NULL) == SHM_OK &&
      shm_eigenvalues(n, Jx, re, im, NULL) == SHM_OK)
    c->max_re = re[0];
  tests[0] = c->l1;
  return SHM_OK;
}

static void hc_reference(void *vc, const double *u, double *t) {
  hc_ctx *c = vc;
  (void)t;
  memcpy(c->vr, u + c->n, c->n * sizeof *c->vr);
  memcpy(c->wr, u + 2 * c->n, c->n * sizeof *c->wr);
}

static shm_status hc_record(void *vc, const double *u, shm_point_type type, shm_error *err) {
  hc_ctx *c = vc;
  const size_t n = c->n;
  shm_cont_point pt;
  memset(&pt, 0, sizeof pt);
  pt.type = type;
  pt.param = u[3 * n + 1]; /* = the cached c->u, exact at located values */
  pt.param2 = u[3 * n + 2];
  pt.omega = fabs(c->u[3 * n]);
  pt.period = pt.omega > 0 ? 2 * M_PI / pt.omega : 0.0;
  pt.l1 = c->l1;
  pt.max_re = c->max_re;
  pt.stable = c->l1 < 0;
  double y[2 * NMAX];
  memcpy(y, c->u, n * sizeof *y);
  if (c->m->n_outputs)
    c->m->output(0.0, c->u, c->p, 0u, y + n, c->m->user);
  return branch_push(c->br, &pt, c->u, y, y, err);
}

static void hc_relabel(void *vc, shm_point_type type) {
  hc_ctx *c = vc;
  if (c->br->n)
    c->br->pt[c->br->n - 1].type = type;
}

static size_t hc_count(void *vc) { return ((hc_ctx *)vc)->br->n; }

static int hc_stop(void *vc, const double *u, char *why, size_t len) {
  hc_ctx *c = vc;
  if (fabs(u[3 * c->n]) < OMEGA_MIN_FRAC * c->omega0) {
    snprintf(why, len, "omega fell to zero at %s = %.10g, %s = %.10g (Bogdanov-Takens?)",
             c->m->params[c->idx[0]].name, u[3 * c->n + 1], c->m->params[c->idx[1]].name,
             u[3 * c->n + 2]);
    return 1;
  }
  return 0;
}

shm_status shm_cont_hopf_curve(const shm_params *ps, size_t ip, double lo, double hi, size_t ip2,
                               double lo2, double hi2, const double *x_hopf, double mu_hopf,
                               const shm_cont_options *opt, shm_branch *br, shm_error *err) {
  shm_cont_options def;
  if (!opt) {
    shm_cont_options_default(&def);
    opt = &def;
  }
  if (!ps || !br || !x_hopf)
    return shm_error_set(err, SHM_EINVAL, "Hopf curve: NULL argument");
  const shm_model *m = ps->model;
  if (ip >= m->n_params || ip2 >= m->n_params || ip == ip2)
    return shm_error_set(err, SHM_EINVAL, "Hopf curve: need two different parameters");
  const double mu2 = ps->value[ip2];
  if (!(lo < hi) || !(lo2 < hi2) || !(mu_hopf >= lo && mu_hopf <= hi) ||
      !(mu2 >= lo2 && mu2 <= hi2))
    return shm_error_set(err, SHM_EINVAL,
                         "Hopf curve: the start (%s = %g, %s = %g) is outside the box [%g, %g] x "
                         "[%g, %g]",
                         m->params[ip].name, mu_hopf, m->params[ip2].name, mu2, lo, hi, lo2, hi2);
  hc_ctx c;
  memset(&c, 0, sizeof c);
  c.ps = ps;
  c.m = m;
  c.idx[0] = ip;
  c.idx[1] = ip2;
  c.n = m->n_states;
  c.br = br;
  const size_t n = c.n, nu = 3 * n + 3;
  if (n > NMAX || m->n_outputs > NMAX)
    return shm_error_set(err, SHM_EINVAL, "Hopf curve: model '%s' has too many states", m->name);
  branch_setup(br, SHM_BRANCH_HOPF_CURVE, n, n + m->n_outputs, ip, ip2);
  double p[SHM_MAX_PARAMS];
  const double mu[2] = {mu_hopf, mu2};
  cont_params(ps, 2, c.idx, mu, p);
  shm_hopf_info h;
  shm_status st = shm_hopf_analyse(m, p, x_hopf, 0, &h, err);
  if (st != SHM_OK)
    return st;
  double u0[3 * NMAX + 3], t0[3 * NMAX + 3];
  memcpy(u0, x_hopf, n * sizeof *u0);
  memcpy(u0 + n, h.q_re, n * sizeof *u0);
  memcpy(u0 + 2 * n, h.q_im, n * sizeof *u0);
  u0[3 * n] = h.omega;
  u0[3 * n + 1] = mu_hopf;
  u0[3 * n + 2] = mu2;
  c.omega0 = h.omega;
  memcpy(c.vr, h.q_re, n * sizeof *c.vr);
  memcpy(c.wr, h.q_im, n * sizeof *c.wr);
  unsigned char block[3 * NMAX + 3];
  memset(block, 0, sizeof block);
  for (size_t i = n; i < 3 * n; i++)
    block[i] = 1;
  block[3 * n] = 2;
  block[3 * n + 1] = block[3 * n + 2] = 3;
  double scale[3 * NMAX + 3];
  for (size_t i = 0; i < 3 * n; i++)
    scale[i] = 1.0;
  scale[3 * n] = fmax(fabs(h.omega), 1e-300);
  scale[3 * n + 1] = cont_param_scale(opt->param_scale, lo, hi);
  scale[3 * n + 2] = cont_param_scale(opt->param2_scale, lo2, hi2);
  pal_problem pb = {0};
  pb.scale = scale;
  pb.n = nu;
  pb.ip = 3 * n + 1;
  pb.lo = lo;
  pb.hi = hi;
  pb.has_ip2 = 1;
  pb.ip2 = 3 * n + 2;
  pb.lo2 = lo2;
  pb.hi2 = hi2;
  pb.block = block;
  pb.n_tests = 1;
  pb.test_type[0] = SHM_PT_GH;
  pb.ctx = &c;
  pb.eval = hc_eval;
  pb.reference = hc_reference;
  pb.record = hc_record;
  pb.relabel_last = hc_relabel;
  pb.stop = hc_stop;
  pb.count = hc_count;
  /* Correct the start with mu1 fixed (the Hopf point of a one-parameter run
   * is located to its own tolerance), then the tangent with increasing mu1. */
  shm_error e2;
  if ((st = pal_correct_natural(&pb, opt, u0, mu_hopf, &e2)) != SHM_OK)
    return shm_error_set(err, st, "Hopf curve: the start does not converge: %s", e2.msg);
  if ((st = pal_tangent(&pb, opt, u0, t0, err)) != SHM_OK)
    return st;
  /* Backwards first, reversed, then forwards from the start. */
  st = pal_run_both(&pb, opt, u0, t0, PAL_RECORD_FIRST | PAL_TESTS_FIRST, PAL_TESTS_FIRST, br,
                    NULL, NULL, br->stop_reason, sizeof br->stop_reason, err);
  return st;
}
