/* test_model.c: the Somieski model's right-hand side, Jacobian, outputs,
 * switching surfaces and closed forms, against values computed by hand (an
 * independent Python transcription of docs/model.md eqs. 1-9, recorded below). */
#include <math.h>

#include "check.h"
#include "shimmy/shimmy.h"

/* Parameters: Table 1 with V = 62.5 m/s, e = 0.16 m, k = -10 (kappa derived = -270). */
static shm_params *make_params(void) {
  shm_params *ps = shm_params_create(shm_model_find("somieski"), NULL);
  shm_params_set(ps, "V", 62.5, "test", NULL);
  shm_params_set(ps, "e", 0.16, "test", NULL);
  shm_params_set(ps, "k", -10, "test", NULL);
  shm_params_finish(ps, NULL);
  return ps;
}

static void test_rhs(const shm_model *m, const double *p) {
  /* state, f(state), (alpha, Fy, Mz): inside both limits, beyond delta, beyond alpha_g */
  static const double cases[3][9] = {
      {0.02385, -1.5, 0.004, -1.5, -2985.186060163333, 0.56729166666666664,
       0.013332543294145679, 2399.8577929462222, -237.68881329193732},
      {0.02385, -1.5, -0.041, -1.5, 791.47427690673749, 9.9422916666666676,
       -0.13582520021798644, -15707.963267948966, 641.72015403490298},
      {-0.1, 3.7, 0.071, 3.7000000000000002, 7433.7418771281646, -20.819666666666667,
       0.23239081505172346, 15707.963267948966, 0.0}};
  for (int c = 0; c < 3; c++) {
    double f[3], y[3];
    CHECK_STATUS(m->rhs(0.0, cases[c], f, p, 0, m->user), 0);
    m->output(0.0, cases[c], p, 0, y, m->user);
    for (int i = 0; i < 3; i++) {
      CHECK_CLOSE(f[i], cases[c][3 + i], 1e-13, 1e-12);
      CHECK_CLOSE(y[i], cases[c][6 + i], 1e-13, 1e-12);
    }
  }
}

static void test_jacobian(const shm_model *m, const double *p) {
  /* Analytic against central differences away from the kinks. */
  const double states[3][3] = {{0.02385, -1.5, 0.004}, {0.02385, -1.5, -0.041},
                               {-0.1, 3.7, 0.071}};
  for (int c = 0; c < 3; c++) {
    double Ja[9], Jf[9];
    CHECK_STATUS(shm_jacobian(m, p, 0.0, states[c], 0, Ja, NULL), SHM_OK);
    CHECK_STATUS(shm_jacobian_fd(m, p, 0.0, states[c], 0, Jf, NULL), SHM_OK);
    for (int i = 0; i < 9; i++)
      CHECK_CLOSE(Ja[i], Jf[i], 1e-7, 1e-7 * 3e5);
  }
  /* At the origin the Jacobian is the matrix A of eq. 12. */
  double J[9], cc[5];
  const double x0[3] = {0, 0, 0};
  shm_jacobian(m, p, 0.0, x0, 0, J, NULL);
  shm_somieski_coeffs(p, cc);
  const double A[9] = {0, 1, 0, cc[0], cc[1], cc[2], p[SHM_SOM_V], cc[3], cc[4]};
  for (int i = 0; i < 9; i++)
    CHECK_CLOSE(J[i], A[i], 1e-15, 1e-15);
  /* Hand values of c1..c5 at this point: c1 = -1e5, c2 = -10 - 270/62.5 = -14.32,
   * c3 = (-2 - 0.16*20)*9000/0.3 = -156000, c4 = 0.06, c5 = -62.5/0.3. */
  CHECK_CLOSE(cc[0], -1e5, 1e-15, 0);
  CHECK_CLOSE(cc[1], -14.32, 1e-15, 0);
  CHECK_CLOSE(cc[2], -156000, 1e-14, 0);
  CHECK_CLOSE(cc[3], 0.06, 1e-14, 0);
  CHECK_CLOSE(cc[4], -62.5 / 0.3, 1e-15, 0);
}

static void test_charpoly(const shm_model *m, const double *p) {
  /* Eigenvalues of the Jacobian are the roots of the characteristic polynomial. */
  double re[3], im[3], rr[3], ri[3], a[3];
  CHECK_STATUS(shm_linear_eig(m, p, re, im, NULL), SHM_OK);
  shm_somieski_charpoly(p, a);
  const double coef[4] = {a[0], a[1], a[2], 1.0};
  CHECK_STATUS(shm_poly_roots(3, coef, rr, ri, NULL), SHM_OK);
  for (int i = 0; i < 3; i++) {
    CHECK_CLOSE(re[i], rr[i], 1e-9, 1e-9);
    CHECK_CLOSE(im[i], ri[i], 1e-9, 1e-9);
    /* and p(lambda) = 0 evaluated directly, in complex arithmetic */
    const double x = re[i], y = im[i];
    double pr = 1.0, pi = 0.0; /* Horner */
    for (int j = 2; j >= 0; j--) {
      const double nr = pr * x - pi * y + a[j], ni = pr * y + pi * x;
      pr = nr;
      pi = ni;
    }
    const double scale = fabs(a[0]) + fabs(a[1]) * hypot(x, y);
    CHECK(hypot(pr, pi) < 1e-10 * scale);
  }
  /* One complex pair and one stable real root (paper). */
  CHECK(im[0] > 0 && im[1] == -im[0] && im[2] == 0.0 && re[2] < 0);
  /* Trace of A = sum of eigenvalues = c2 + c5. */
  double cc[5];
  shm_somieski_coeffs(p, cc);
  CHECK_CLOSE(re[0] + re[1] + re[2], cc[1] + cc[4], 1e-12, 0);
}

static void test_switching(const shm_model *m, const double *p) {
  /* Each surface is zero exactly where |alpha| equals its limit. */
  const double lim[4] = {5, -5, 10, -10};
  for (int s = 0; s < 4; s++) {
    const double x[3] = {0, 0, 0.3 * tan(lim[s] * M_PI / 180)};
    double g[8]; /* the model writes n_switch (6) values; the first four are the kinks */
    m->switching(0, x, p, 0, g, m->user);
    CHECK_CLOSE(g[s], 0.0, 0, 1e-15);
    double y[3];
    m->output(0, x, p, 0, y, m->user);
    CHECK_CLOSE(fabs(y[0]), fabs(lim[s]) * M_PI / 180, 1e-14, 0);
  }
  /* The tyre laws are continuous at their kinks. */
  const double d = p[SHM_SOM_DELTA], ag = p[SHM_SOM_ALPHA_G];
  CHECK_CLOSE(shm_somieski_side_force(p, d * (1 + 1e-12)), shm_somieski_side_force(p, d), 1e-11,
              0);
  CHECK_CLOSE(shm_somieski_aligning_moment(p, ag * (1 - 1e-12)), 0.0, 0, 1e-10);
  /* Peak of the sine arch: cMa alpha_g / pi at alpha_g / 2. */
  CHECK_CLOSE(shm_somieski_aligning_moment(p, ag / 2), -2 * ag / M_PI, 1e-15, 0);
}

/* Every model's roles name a variable of the role's kind, in the unit the
 * role is documented with (model.h), once each, with a sign of +-1. */
static void test_roles(const shm_model *m) {
  static const struct {
    shm_role role;
    const char *unit;
  } units[] = {
      {SHM_ROLE_SPEED, "m/s"},           {SHM_ROLE_TORSION_DAMPING, "N m s/rad"},
      {SHM_ROLE_TORSION_STIFFNESS, "N m/rad"}, {SHM_ROLE_CASTER, "m"},
      {SHM_ROLE_RELAXATION_LENGTH, "m"}, {SHM_ROLE_VERTICAL_LOAD, "N"},
      {SHM_ROLE_TREAD_DAMPING, "N m^2/rad"}, {SHM_ROLE_FRICTION_MOMENT, "N m"},
      {SHM_ROLE_INITIAL_TORSION, "rad"}, {SHM_ROLE_SATURATION_SLIP, "deg"}, {SHM_ROLE_SPEED_RATE, "m/s^2"},
      {SHM_ROLE_TORSION_ANGLE, "rad"},
      {SHM_ROLE_TORSION_RATE, "rad/s"},  {SHM_ROLE_TYRE_DEFLECTION, "m"},
      {SHM_ROLE_SLIP_ANGLE, "rad"},      {SHM_ROLE_SIDE_FORCE, "N"},
  };
  for (size_t i = 0; i < m->n_roles; i++) {
    const shm_role_binding *b = &m->roles[i];
    CHECK(shm_model_role_binding(m, b->role) == b); /* no role twice */
    CHECK(b->sign == 1 || b->sign == -1);
    const long j = shm_model_role(m, b->role);
    CHECK(j >= 0);
    if (j < 0) {
      fprintf(stderr, "%s: role %s names '%s', which it does not have\n", m->name,
              shm_role_label(b->role), b->name);
      continue;
    }
    const char *unit = NULL;
    switch (shm_role_kind_of(b->role)) {
    case SHM_ROLE_KIND_PARAM: unit = m->params[j].unit; break;
    case SHM_ROLE_KIND_STATE: unit = m->states[j].unit; break;
    case SHM_ROLE_KIND_OUTPUT: unit = m->outputs[j].unit; break;
    default: CHECK(0);
    }
    for (size_t u = 0; unit && u < sizeof units / sizeof units[0]; u++)
      if (units[u].role == b->role && strcmp(unit, units[u].unit) != 0) {
        CHECK(0);
        fprintf(stderr, "%s: role %s: '%s' is in %s, expected %s\n", m->name,
                shm_role_label(b->role), b->name, unit, units[u].unit);
      }
  }
  CHECK(shm_model_role(m, SHM_ROLE_NONE) == -1);
  CHECK(shm_role_kind_of(SHM_ROLE_PARAM_END_) == SHM_ROLE_KIND_NONE);
}

/* The paper's claims of a model (model_ext.h) are well formed: texts given,
 * a known quantity, roles the model has, checks on values the quantity
 * yields. The somieski claims' closed forms give the paper's numbers at
 * Table 1: eq. (39) 338 rad/s at k = -40, V = 100 (s. 4) and the real-root
 * boundary e = -0.378 m at c = -5e4 (s. 3). */
static void test_paper_claims(const shm_model *m) {
  const shm_paper_claims *pc = m->ext ? m->ext->paper : NULL;
  if (!pc)
    return;
  CHECK(pc->reference != NULL && pc->n_claims > 0);
  shm_params *d = shm_params_create(m, NULL);
  CHECK_STATUS(shm_params_finish(d, NULL), SHM_OK);
  size_t n_ref = 0;
  for (size_t i = 0; i < pc->n_claims; i++) {
    const shm_paper_claim *c = &pc->claim[i];
    CHECK(c->statement && c->paper && c->tolerance && c->computed);
    CHECK(c->quantity >= SHM_CLAIM_EIG_PAIR_AND_REAL && c->quantity <= SHM_CLAIM_CYCLE_OMEGA_AT);
    CHECK(c->role == SHM_ROLE_NONE || shm_model_role(m, c->role) >= 0);
    CHECK(c->role2 == SHM_ROLE_NONE || shm_model_role(m, c->role2) >= 0);
    CHECK(c->n_at <= SHM_CLAIM_MAX_AT && c->n_fam <= SHM_CLAIM_MAX_AT);
    CHECK(c->check[0].kind != 0);
    for (size_t j = 0; j < SHM_CLAIM_MAX_CHECKS && c->check[j].kind; j++)
      CHECK(c->check[j].i < 16 && c->check[j].j < 16 && c->check[j].kind <= SHM_CHECK_DECREASING);
    if (!c->reference || m != shm_model_find("somieski"))
      continue;
    double p[SHM_MAX_PARAMS];
    for (size_t k = 0; k < m->n_params; k++)
      p[k] = d->value[k];
    if (c->quantity == SHM_CLAIM_DF_OMEGA_AT) {
      p[SHM_SOM_V] = c->at[0];
      p[SHM_SOM_K] = c->at[1];
      CHECK_CLOSE(c->reference(p), 338, 0, 0.5); /* eq. (39), s. 4 */
      n_ref++;
    } else if (c->quantity == SHM_CLAIM_REAL_BOUNDARY_REFERENCE) {
      p[SHM_SOM_C] = -5e4;
      CHECK_CLOSE(c->reference(p), -0.378, 0, 0.0005); /* s. 3 */
      n_ref++;
    }
  }
  if (m == shm_model_find("somieski"))
    CHECK(n_ref == 2);
  shm_params_destroy(d);
}

int main(void) {
  const shm_model *m = shm_model_find("somieski");
  CHECK(m != NULL);
  CHECK(m == &shm_model_somieski);
  CHECK(shm_model_find("no-such-model") == NULL);
  {
    shm_error err;
    CHECK(shm_model_named("somieski", &err) == m);
    CHECK(shm_model_named("no-such-model", &err) == NULL && err.status == SHM_EINVAL);
    CHECK(strstr(err.msg, "'no-such-model'") && strstr(err.msg, "somieski, gear5d, landing"));
  }
  shm_params *ps = make_params();
  CHECK_CLOSE(ps->value[SHM_SOM_KAPPA], -270, 1e-15, 0);
  test_rhs(m, ps->value);
  test_jacobian(m, ps->value);
  test_charpoly(m, ps->value);
  test_switching(m, ps->value);
  /* Every model in the registry is complete. */
  for (size_t i = 0; i < shm_model_count(); i++) {
    const shm_model *mi = shm_model_at(i);
    CHECK(mi->rhs && mi->output && mi->n_states > 0 && mi->n_params <= SHM_MAX_PARAMS);
    CHECK(shm_model_find(mi->name) == mi);
    CHECK(mi->n_switch == 0 || (mi->switching && mi->switch_names));
    shm_error err;
    CHECK_STATUS(shm_model_validate(mi, &err), SHM_OK); /* as every plugin must */
    test_roles(mi);
    test_paper_claims(mi);
    /* Every built-in model has the roles the studies need. */
    CHECK(shm_model_role(mi, SHM_ROLE_SPEED) >= 0);
    CHECK(shm_model_role(mi, SHM_ROLE_TORSION_ANGLE) >= 0);
    CHECK(shm_model_role(mi, SHM_ROLE_TORSION_DAMPING) >= 0);
  }
  shm_params_destroy(ps);
  return check_summary("test_model");
}
