/* test_plugin.c: plugin models (model.h, "Plugin models"). The checks of
 * shm_model_validate, one fault at a time on copies of the built-in
 * somieski; the example plugins of examples/plugin/ and the faulty ones of
 * tests/plugin/bad_plugin.c built with the C compiler and loaded by
 * shm_model_load; the somieski plugin's right-hand side, Jacobian and
 * outputs bit for bit against the built-in model's (a second, independent
 * implementation of the same equations); the freeplay plugin's dead-zone
 * spring against its closed form: the law itself, the describing function
 * the plugin gives, and the numerical projection of its law (shm_df_project
 * split at the kinks) against Gelb & Vander Velde's closed form
 * (shm_df_dead_zone). */
#include <stdlib.h>
#include <unistd.h>

#include "check.h"
#include "shimmy/shimmy.h"

static char dir[256];

/* Build `source` (relative to the source tree) with `flags` into dir/out. */
static int build(const char *source, const char *flags, const char *out, char *path,
                 size_t n) {
  snprintf(path, n, "%s/%s", dir, out);
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "'%s' -shared -fPIC -w -I'%s/include' %s '%s/%s' -o '%s' -lm",
           SHIMMY_TEST_CC, SHIMMY_SOURCE_DIR, flags, SHIMMY_SOURCE_DIR, source, path);
  const int rc = system(cmd);
  if (rc != 0)
    fprintf(stderr, "test_plugin: '%s' failed (%d)\n", cmd, rc);
  return rc;
}

/* validate(m) fails with a message containing `part`. */
static void expect_invalid(const shm_model *m, const char *part) {
  shm_error err;
  shm_error_clear(&err);
  CHECK_STATUS(shm_model_validate(m, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, part);
}

static void test_validate(void) {
  const shm_model *s = &shm_model_somieski;
  CHECK_STATUS(shm_model_validate(s, NULL), SHM_OK);
  CHECK_STATUS(shm_model_validate(NULL, NULL), SHM_EINVAL);
  shm_model m = *s;
  m.name = "";
  expect_invalid(&m, "no name");
  m = *s;
  m.n_states = 0;
  expect_invalid(&m, "'somieski': no states");
  m = *s;
  m.rhs = NULL;
  expect_invalid(&m, "no rhs()");

  /* Parameters: a copy of the table with one fault. */
  shm_param_info pars[64];
  memcpy(pars, s->params, s->n_params * sizeof *pars);
  m = *s;
  m.params = pars;
  pars[SHM_SOM_K].name = "V";
  expect_invalid(&m, "parameter name 'V' used twice");
  memcpy(pars, s->params, s->n_params * sizeof *pars);
  pars[SHM_SOM_SIGMA].def = 0.0; /* sigma > 0 */
  expect_invalid(&m, "the default of parameter 'sigma' is outside its range");
  memcpy(pars, s->params, s->n_params * sizeof *pars);
  pars[SHM_SOM_DELTA].def = 95.0; /* delta < 90 deg */
  expect_invalid(&m, "parameter 'delta' is outside its range");
  memcpy(pars, s->params, s->n_params * sizeof *pars);
  pars[SHM_SOM_A].to_si = 0.0;
  expect_invalid(&m, "parameter 'a' has to_si = 0");
  memcpy(pars, s->params, s->n_params * sizeof *pars);
  pars[SHM_SOM_A].lo = 1.0;
  pars[SHM_SOM_A].hi = 0.5;
  expect_invalid(&m, "parameter 'a' has the empty range");
  memcpy(pars, s->params, s->n_params * sizeof *pars);
  m.derive = NULL; /* kappa is derived */
  expect_invalid(&m, "parameter 'kappa' is flagged derived but the model has no derive()");

  /* States and outputs share the CSV columns. */
  shm_var_info outs[3];
  memcpy(outs, s->outputs, sizeof outs);
  outs[1].name = "psi";
  m = *s;
  m.outputs = outs;
  expect_invalid(&m, "state or output name 'psi' used twice");

  /* The functions behind the counts. */
  m = *s;
  m.output = NULL;
  expect_invalid(&m, "outputs but no output()");
  m = *s;
  m.switching = NULL;
  expect_invalid(&m, "switching surfaces but no switching()");
  m = *s;
  m.rhs_quasi = NULL;
  expect_invalid(&m, "nonlinearities but no nonlin array or rhs_quasi()");
  m = *s;
  m.taylor = NULL;
  expect_invalid(&m, "taylor_switching set but no taylor()");
  shm_nonlinearity nl[3];
  memcpy(nl, s->nonlin, sizeof nl);
  nl[1].name = "Mz";
  m = *s;
  m.nonlin = nl;
  expect_invalid(&m, "nonlinearity name 'Mz' used twice");
  memcpy(nl, s->nonlin, sizeof nl);
  nl[2].law = NULL;
  expect_invalid(&m, "nonlinearity 2 lacks");

  /* Roles. */
  shm_role_binding roles[32];
  memcpy(roles, s->roles, s->n_roles * sizeof *roles);
  m = *s;
  m.roles = roles;
  roles[0].name = "U";
  expect_invalid(&m, "role 'forward speed' names parameter 'U', which the model does not have");
  memcpy(roles, s->roles, s->n_roles * sizeof *roles);
  roles[8].name = "V"; /* the torsion angle is a state: V is a parameter */
  expect_invalid(&m, "role 'torsion angle' names state 'V'");
  memcpy(roles, s->roles, s->n_roles * sizeof *roles);
  roles[1].role = SHM_ROLE_SPEED;
  expect_invalid(&m, "role 'forward speed' bound twice");
  memcpy(roles, s->roles, s->n_roles * sizeof *roles);
  roles[2].sign = 0;
  expect_invalid(&m, "has sign 0");
  memcpy(roles, s->roles, s->n_roles * sizeof *roles);
  roles[3].role = SHM_ROLE_PARAM_END_;
  expect_invalid(&m, "role 3 is no known role");
}

/* Loading `path` fails, the message naming the file and containing `part`. */
static void expect_load_error(const char *path, const char *part) {
  const shm_model *m = (const shm_model *)1;
  void *h = (void *)1;
  shm_error err;
  shm_error_clear(&err);
  CHECK_STATUS(shm_model_load(path, &m, &h, &err), SHM_EINVAL);
  CHECK(m == NULL && h == NULL);
  CHECK_CONTAINS(err.msg, path);
  CHECK_CONTAINS(err.msg, part);
}

static void test_bad_plugins(void) {
  static const struct {
    const char *flag, *part;
  } faults[] = {
      {"-DFAULT_ABI", "built for model ABI 2, this shimmy loads ABI 1"},
      {"-DFAULT_NO_ENTRY", "no function shm_plugin_model"},
      {"-DFAULT_NO_ABI", "no symbol shm_plugin_abi"},
      {"-DFAULT_NULL", "shm_plugin_model() returned NULL"},
      {"-DFAULT_NO_STATES", "model 'decay': no states"},
      {"-DFAULT_NO_RHS", "model 'decay': no rhs()"},
      {"-DFAULT_DUP_PARAM", "parameter name 'r' used twice"},
      {"-DFAULT_DUP_STATE", "state or output name 'x' used twice"},
      {"-DFAULT_RANGE", "the default of parameter 'V' is outside its range"},
      {"-DFAULT_ROLE", "names parameter 'U', which the model does not have"},
  };
  char path[512];
  for (size_t i = 0; i < sizeof faults / sizeof faults[0]; i++) {
    char out[64];
    snprintf(out, sizeof out, "bad%zu.so", i);
    if (build("tests/plugin/bad_plugin.c", faults[i].flag, out, path, sizeof path) != 0) {
      CHECK(0);
      continue;
    }
    expect_load_error(path, faults[i].part);
  }
  /* Not a shared object; no file; a folder. */
  snprintf(path, sizeof path, "%s/text.so", dir);
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (f) {
    fputs("not a shared object\n", f);
    fclose(f);
  }
  expect_load_error(path, "not a loadable shared object");
  snprintf(path, sizeof path, "%s/missing.so", dir);
  expect_load_error(path, "cannot open the plugin");
  expect_load_error(dir, "not a file");

  /* The same source without a fault loads, and runs: x' = -r x. */
  CHECK(build("tests/plugin/bad_plugin.c", "", "decay.so", path, sizeof path) == 0);
  const shm_model *m;
  void *h;
  shm_error err;
  CHECK_STATUS(shm_model_load(path, &m, &h, &err), SHM_OK);
  if (h) {
    const double x = 0.5, p[2] = {2.0, 10.0};
    double dx = 0.0;
    CHECK(m->rhs(0.0, &x, &dx, p, 0, m->user) == 0 && dx == -1.0);
    shm_model_unload(h);
  }
  shm_model_unload(NULL);
}

/* The somieski plugin computes what the built-in model does, bit for bit,
 * in every mode (friction on) and on both sides of the tyre kinks. */
static void test_somieski_plugin(void) {
  char path[512];
  if (build("examples/plugin/somieski.c", "-O2", "somieski.so", path, sizeof path) != 0) {
    CHECK(0);
    return;
  }
  const shm_model *m;
  void *h;
  shm_error err;
  CHECK_STATUS(shm_model_load(path, &m, &h, &err), SHM_OK);
  if (!h)
    return;
  const shm_model *s = &shm_model_somieski;
  CHECK(strcmp(m->name, "somieski-plugin") == 0);
  CHECK(m->n_states == s->n_states && m->n_params == s->n_params && m->n_switch == s->n_switch);
  shm_params *ps = shm_params_create(s, &err);
  CHECK_STATUS(shm_params_set(ps, "Md", 20.0, NULL, &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_OK);
  const double *p = ps->value;
  const double xs[][3] = {{0.01, -0.3, 0.002}, {-0.2, 4.0, 0.04}, {0.3, 0.0, -0.08},
                          {0.0, 0.0, 0.0},     {0.05, 2.0, 0.3}};
  int same = 1;
  for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
    for (unsigned mode = 0; mode < 4; mode++) {
      double a[9], b[9], ya[3], yb[3], ga[6], gb[6];
      s->rhs(0.0, xs[i], a, p, mode, s->user);
      m->rhs(0.0, xs[i], b, p, mode, m->user);
      same &= memcmp(a, b, 3 * sizeof *a) == 0;
      s->jacobian(0.0, xs[i], a, p, mode, s->user);
      m->jacobian(0.0, xs[i], b, p, mode, m->user);
      same &= memcmp(a, b, sizeof a) == 0;
      s->output(0.0, xs[i], p, mode, ya, s->user);
      m->output(0.0, xs[i], p, mode, yb, m->user);
      same &= memcmp(ya, yb, sizeof ya) == 0;
      s->switching(0.0, xs[i], p, mode, ga, s->user);
      m->switching(0.0, xs[i], p, mode, gb, m->user);
      same &= memcmp(ga, gb, sizeof ga) == 0;
      double xa[3], xb[3];
      for (size_t which = 0; which < 7; which++) {
        const size_t w = which == 6 ? (size_t)-1 : which;
        memcpy(xa, xs[i], sizeof xa);
        memcpy(xb, xs[i], sizeof xb);
        same &= s->mode_at(0.0, xa, p, mode, w, s->user) == m->mode_at(0.0, xb, p, mode, w,
                                                                          m->user);
        same &= memcmp(xa, xb, sizeof xa) == 0;
      }
    }
  CHECK(same);
  shm_params_destroy(ps);
  shm_model_unload(h);
}

/* The freeplay plugin's spring: the dead zone, and its describing function
 * three ways. */
static void test_freeplay_plugin(void) {
  char path[512];
  if (build("examples/plugin/freeplay.c", "-O2", "freeplay.so", path, sizeof path) != 0) {
    CHECK(0);
    return;
  }
  const shm_model *m;
  void *h;
  shm_error err;
  CHECK_STATUS(shm_model_load(path, &m, &h, &err), SHM_OK);
  if (!h)
    return;
  shm_params *ps = shm_params_create(m, &err);
  CHECK_STATUS(shm_params_set(ps, "beta", 1.0, NULL, &err), SHM_OK); /* deg */
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_OK);
  const double *p = ps->value;
  const long ic = shm_model_param_index(m, "c"), ib = shm_model_param_index(m, "beta");
  CHECK(ic >= 0 && ib >= 0);
  const double c = p[ic], beta = p[ib];
  CHECK_CLOSE(beta, M_PI / 180.0, 1e-15, 0);
  CHECK(strcmp(m->nonlin[0].name, "Mc") == 0 && strcmp(m->nonlin[0].input, "psi") == 0);
  /* The law: zero in the gap, c (psi -+ beta) outside, as in the rhs: the
   * moment enters psi'' = M / Iz (tyre at y1 = 0, psi_dot = 0). */
  const double psis[] = {-3 * beta, -beta, -0.5 * beta, 0.0, 0.9 * beta, 1.5 * beta, 10 * beta};
  const long iz = shm_model_param_index(m, "Iz");
  for (size_t i = 0; i < sizeof psis / sizeof psis[0]; i++) {
    const double u = psis[i];
    const double want = fabs(u) <= beta ? 0.0 : c * (u - copysign(beta, u));
    CHECK_CLOSE(m->nonlin[0].law(u, p, m->user), want, 1e-15, 1e-12);
    const double x[3] = {u, 0.0, 0.0};
    double dx[3];
    CHECK(m->rhs(0.0, x, dx, p, 0, m->user) == 0);
    CHECK_CLOSE(dx[1] * p[iz], want, 1e-14, 1e-12);
  }
  /* The describing function: the plugin's closed form, and the library's
   * projection of the law, against shm_df_dead_zone. */
  const double amps[] = {0.5 * beta, beta, 1.001 * beta, 1.3 * beta, 2 * beta, 5 * beta,
                         50 * beta};
  for (size_t i = 0; i < sizeof amps / sizeof amps[0]; i++) {
    const double want = shm_df_dead_zone(amps[i], c, beta);
    double exact, projected;
    CHECK_STATUS(shm_df_model_exact(m, 0, p, amps[i], &exact, &err), SHM_OK);
    CHECK_STATUS(shm_df_model_project(m, 0, p, amps[i], &projected, &err), SHM_OK);
    CHECK_CLOSE(exact, want, 1e-13, 1e-9);
    CHECK_CLOSE(projected, want, 1e-9, 1e-6);
  }
  /* The gap's kinks stop the integrators: switching functions psi -+ beta. */
  const double x[3] = {0.25 * beta, 0.0, 0.0};
  double g[6];
  m->switching(0.0, x, p, 0, g, m->user);
  CHECK_CLOSE(g[4], -0.75 * beta, 1e-14, 0);
  CHECK_CLOSE(g[5], 1.25 * beta, 1e-14, 0);
  shm_params_destroy(ps);
  shm_model_unload(h);
}

static void remove_dir(void) {
  char cmd[512];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0)
    fprintf(stderr, "test_plugin: could not remove %s\n", dir);
}

int main(void) {
  const char *tmp = getenv("TMPDIR");
  snprintf(dir, sizeof dir, "%s/shimmy-plugin-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
  if (!mkdtemp(dir)) {
    perror("test_plugin: mkdtemp");
    return 1;
  }
  CHECK(shm_model_is_plugin_path("./gear.so") && shm_model_is_plugin_path("gear.so") &&
        shm_model_is_plugin_path("lib/gear") && !shm_model_is_plugin_path("somieski") &&
        !shm_model_is_plugin_path("gear5d") && !shm_model_is_plugin_path(NULL));
  test_validate();
  test_bad_plugins();
  test_somieski_plugin();
  test_freeplay_plugin();
  remove_dir();
  return check_summary("test_plugin");
}
