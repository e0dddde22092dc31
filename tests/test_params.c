/* test_params.c: defaults, derived values, INI files, overrides, errors, sweeps. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "check.h"
#include "shimmy/shimmy.h"

static const shm_model *M;

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  fputs(text, f);
  fclose(f);
}

static void test_defaults_and_derived(void) {
  shm_params *ps = shm_params_create(M, NULL);
  CHECK(ps != NULL);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  /* Table 1, in SI: delta 5 deg, alpha_g 10 deg. */
  CHECK_CLOSE(ps->value[SHM_SOM_DELTA], 5 * M_PI / 180, 1e-15, 0);
  CHECK_CLOSE(ps->value[SHM_SOM_ALPHA_G], 10 * M_PI / 180, 1e-15, 0);
  CHECK_CLOSE(ps->value[SHM_SOM_SIGMA], 0.3, 0, 0);
  /* kappa = -0.15 a^2 cFa Fz = -0.15 * 0.01 * 20 * 9000 = -270 */
  CHECK_CLOSE(ps->value[SHM_SOM_KAPPA], -270, 1e-14, 0);
  /* kappa follows Fz unless given: Fz = 13500 -> -405 */
  CHECK_STATUS(shm_params_set(ps, "Fz", 13500, "test", NULL), SHM_OK);
  shm_params_finish(ps, NULL);
  CHECK_CLOSE(ps->value[SHM_SOM_KAPPA], -405, 1e-14, 0);
  /* ... also in a sweep evaluation (a = 0.2 -> -0.15*0.04*20*13500 = -1620) */
  double p[SHM_MAX_PARAMS];
  const size_t idx = SHM_SOM_A;
  const double a2 = 0.2;
  shm_params_eval(ps, 1, &idx, &a2, p);
  CHECK_CLOSE(p[SHM_SOM_KAPPA], -1620, 1e-14, 0);
  CHECK_CLOSE(ps->value[SHM_SOM_A], 0.1, 0, 0); /* ps untouched */
  /* Given kappa stays. */
  CHECK_STATUS(shm_params_assign(ps, "kappa=0", "--set", NULL), SHM_OK);
  shm_params_set(ps, "Fz", 4500, "test", NULL);
  shm_params_finish(ps, NULL);
  CHECK_CLOSE(ps->value[SHM_SOM_KAPPA], 0, 0, 0);
  CHECK_CONTAINS(ps->source[SHM_SOM_KAPPA], "--set");
  shm_params_destroy(ps);
}

static void test_errors(void) {
  shm_error err;
  /* Creation: no model, a model with more parameters than a set holds. */
  CHECK(shm_params_create(NULL, &err) == NULL);
  CHECK_STATUS(err.status, SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "no model");
  shm_model huge = *M;
  huge.n_params = SHM_MAX_PARAMS + 1;
  CHECK(shm_params_create(&huge, &err) == NULL);
  CHECK_STATUS(err.status, SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "257 parameters");
  CHECK(shm_params_clone(NULL, &err) == NULL);
  CHECK_STATUS(err.status, SHM_EINVAL);

  shm_params *ps = shm_params_create(M, &err);
  CHECK(ps != NULL);
  shm_params *copy = shm_params_clone(ps, &err);
  CHECK(copy != NULL && copy->model == M && copy->value[SHM_SOM_V] == ps->value[SHM_SOM_V]);
  shm_params_destroy(copy);
  CHECK_STATUS(shm_params_assign(ps, "sigmaa=0.3", "--set", &err), SHM_EUNKNOWN);
  CHECK_CONTAINS(err.msg, "did you mean 'sigma'");
  CHECK_STATUS(shm_params_assign(ps, "Vel=3", "--set", &err), SHM_EUNKNOWN);
  CHECK_CONTAINS(err.msg, "'V'");
  CHECK_STATUS(shm_params_assign(ps, "sigma=-0.3", "--set", &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "sigma must be > 0 (m)");
  CHECK_STATUS(shm_params_assign(ps, "V=0", "--set", &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "V must be > 0");
  CHECK_STATUS(shm_params_assign(ps, "Iz=-1", "--set", &err), SHM_ERANGE);
  CHECK_STATUS(shm_params_assign(ps, "delta=0", "--set", &err), SHM_ERANGE);
  CHECK_STATUS(shm_params_assign(ps, "alpha_g=-2", "--set", &err), SHM_ERANGE);
  CHECK_STATUS(shm_params_assign(ps, "k=abc", "--set", &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, "'abc' is not a number");
  CHECK_STATUS(shm_params_assign(ps, "k=1e999", "--set", &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "out of range");
  /* 1e-320 is a subnormal double (below DBL_MIN = 2.2e-308): out of range, not "not a number" */
  CHECK_STATUS(shm_params_assign(ps, "V=1e-320", "--set", &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "'1e-320' is out of range");
  CHECK_STATUS(shm_params_assign(ps, "V=0x10", "--set", &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, "hexadecimal");
  CHECK_STATUS(shm_params_assign(ps, "k=-0x1p3", "--set", &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, "hexadecimal");
  double v = 1;
  CHECK(shm_parse_double("-0", &v) == 0 && v == 0 && !signbit(v)); /* -0 reads as 0 */
  CHECK(shm_parse_double("2.2250738585072014e-308", &v) == 0); /* DBL_MIN itself */
  CHECK_STATUS(shm_params_assign(ps, "k=nan", "--set", &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, "not a finite number");
  CHECK_STATUS(shm_params_assign(ps, "k=inf", "--set", &err), SHM_EPARSE);
  CHECK_STATUS(shm_params_assign(ps, "k", "--set", &err), SHM_EPARSE);
  CHECK_STATUS(shm_params_assign(ps, "=3", "--set", &err), SHM_EPARSE);
  CHECK_STATUS(shm_params_assign(ps, "k=-5 2", "--set", &err), SHM_EPARSE);
  /* Nothing was changed by the failed sets. */
  CHECK_CLOSE(ps->value[SHM_SOM_SIGMA], 0.3, 0, 0);
  CHECK_CLOSE(ps->value[SHM_SOM_V], 50, 0, 0);
  shm_params_destroy(ps);
}

static void test_ini(void) {
  char path[] = "/tmp/shimmy-test-XXXXXX";
  const int fd = mkstemp(path);
  close(fd);
  shm_params *ps = shm_params_create(M, NULL);
  shm_error err;
  write_file(path, "; a gear\n[parameters]\nV = 62.5\nk=-20 ; inline comment\n"
                   "delta = 4.5\n");
  CHECK_STATUS(shm_params_load_ini(ps, path, &err), SHM_OK);
  CHECK_CLOSE(ps->value[SHM_SOM_V], 62.5, 0, 0);
  CHECK_CLOSE(ps->value[SHM_SOM_K], -20, 0, 0);
  CHECK_CLOSE(ps->value[SHM_SOM_DELTA], 4.5 * M_PI / 180, 1e-15, 0);
  CHECK_CONTAINS(ps->source[SHM_SOM_K], ":4");
  /* --set after the file wins */
  CHECK_STATUS(shm_params_assign(ps, "k=-30", "--set", &err), SHM_OK);
  CHECK_CLOSE(ps->value[SHM_SOM_K], -30, 0, 0);

  write_file(path, "[parameters]\nV = 50\nsigmo = 0.3\n");
  CHECK_STATUS(shm_params_load_ini(ps, path, &err), SHM_EUNKNOWN);
  CHECK_CONTAINS(err.msg, ":3");
  CHECK_CONTAINS(err.msg, "sigma");
  write_file(path, "[parameters]\nV = 50\n\nsigma = -1\nk = zz\n");
  CHECK_STATUS(shm_params_load_ini(ps, path, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, ":4");
  write_file(path, "[params]\nV = 50\n");
  CHECK_STATUS(shm_params_load_ini(ps, path, &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, "unknown section [params]");
  write_file(path, "[parameters]\nV = 50\nthis line has no equals sign\n");
  CHECK_STATUS(shm_params_load_ini(ps, path, &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, ":3");
  /* A comment longer than inih's 200-character line buffer ending in
   * "V = 80": Debian's inih read the tail as line 3 of a 2-line file. */
  char text[1200];
  snprintf(text, sizeof text, "[parameters]\n; %0400d V = 80\nk = -20\n", 0);
  write_file(path, text);
  shm_params *fresh = shm_params_create(M, &err);
  CHECK_STATUS(shm_params_load_ini(fresh, path, &err), SHM_OK);
  CHECK_CLOSE(fresh->value[SHM_SOM_V], 50, 0, 0); /* the default: the comment set nothing */
  CHECK_CLOSE(fresh->value[SHM_SOM_K], -20, 0, 0);
  CHECK_CONTAINS(fresh->source[SHM_SOM_K], ":3");
  snprintf(text, sizeof text, "[parameters]\nk = -20 ; %0400d V = 80\n", 0);
  write_file(path, text); /* a long inline comment */
  CHECK_STATUS(shm_params_load_ini(fresh, path, &err), SHM_OK);
  CHECK_CLOSE(fresh->value[SHM_SOM_V], 50, 0, 0);
  snprintf(text, sizeof text, "[parameters]\nk = -%0300d\n", 20);
  write_file(path, text); /* a NAME = VALUE too long for inih: an error at its line */
  CHECK_STATUS(shm_params_load_ini(fresh, path, &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, ":2: line longer than 198 characters");
  write_file(path, "[parameters]\nV = 50\n  80\n"); /* inih: a continuation, V = 80 */
  CHECK_STATUS(shm_params_load_ini(fresh, path, &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, ":3: an indented line");
  write_file(path, "[parameters]\nV = 50\nk = -20\nV = 60\n");
  CHECK_STATUS(shm_params_load_ini(fresh, path, &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, ":4: 'V' given twice (first at line 2)");
  FILE *f = fopen(path, "wb");
  fwrite("[parameters]\nV = 5\0" "0\n", 1, 20, f);
  fclose(f);
  CHECK_STATUS(shm_params_load_ini(fresh, path, &err), SHM_EPARSE);
  CHECK_CONTAINS(err.msg, ":2: a NUL byte");
  shm_params_destroy(fresh);
  CHECK_STATUS(shm_params_load_ini(ps, "/tmp", &err), SHM_EIO);
  CHECK_CONTAINS(err.msg, "is a folder");
  CHECK_STATUS(shm_params_load_ini(ps, "/dev/zero", &err), SHM_EIO);
  CHECK_CONTAINS(err.msg, "not a regular file");
  remove(path);
  CHECK_STATUS(shm_params_load_ini(ps, path, &err), SHM_EIO);
  CHECK_CONTAINS(err.msg, "cannot open");
  shm_params_destroy(ps);
}

static void test_sweeps(void) {
  shm_sweep sw;
  shm_error err;
  CHECK_STATUS(shm_sweep_parse(M, "V=5:85:81", "--sweep", &sw, &err), SHM_OK);
  CHECK(sw.n == 81 && sw.param == SHM_SOM_V);
  CHECK_CLOSE(sw.value[0], 5, 0, 0);
  CHECK_CLOSE(sw.value[1], 6, 1e-15, 0);
  CHECK_CLOSE(sw.value[80], 85, 0, 0);
  shm_sweep_free(&sw);
  CHECK_STATUS(shm_sweep_parse(M, "delta=2,4.5,8", "--sweep", &sw, &err), SHM_OK);
  CHECK(sw.n == 3);
  CHECK_CLOSE(sw.value[1], 4.5 * M_PI / 180, 1e-15, 0);
  shm_sweep_free(&sw);
  CHECK_STATUS(shm_sweep_parse(M, "k=-60:0:1", "--sweep", &sw, &err), SHM_OK);
  CHECK(sw.n == 1 && sw.value[0] == -60);
  shm_sweep_free(&sw);
  CHECK_STATUS(shm_sweep_parse(M, "V=0:85:10", "--sweep", &sw, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "V must be > 0");
  CHECK_STATUS(shm_sweep_parse(M, "V=5:85:0", "--sweep", &sw, &err), SHM_ERANGE);
  CHECK_STATUS(shm_sweep_parse(M, "V=5:85:2.5", "--sweep", &sw, &err), SHM_ERANGE);
  CHECK_STATUS(shm_sweep_parse(M, "V=5:85", "--sweep", &sw, &err), SHM_EPARSE);
  CHECK_STATUS(shm_sweep_parse(M, "V=5:5:3", "--sweep", &sw, &err), SHM_ERANGE);
  CHECK_STATUS(shm_sweep_parse(M, "W=5:85:3", "--sweep", &sw, &err), SHM_EUNKNOWN);
  CHECK_STATUS(shm_sweep_parse(M, "V=1,x", "--sweep", &sw, &err), SHM_EPARSE);
  CHECK_STATUS(shm_sweep_parse(M, "V=", "--sweep", &sw, &err), SHM_EPARSE);
  size_t param;
  double lo, hi;
  CHECK_STATUS(shm_range_parse(M, "e=-0.5:0.5", "--y", &param, &lo, &hi, &err), SHM_OK);
  CHECK(param == SHM_SOM_E && lo == -0.5 && hi == 0.5);
  CHECK_STATUS(shm_range_parse(M, "e=0.5:-0.5", "--y", &param, &lo, &hi, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "empty or inverted");
  CHECK_STATUS(shm_range_parse(M, "e=0.5:0.5", "--y", &param, &lo, &hi, &err), SHM_ERANGE);
  /* Built from numbers: the values of the hand-computed ends and step (V =
   * 5 + i, delta in degrees to radians), and the parse's range checks. */
  CHECK_STATUS(shm_sweep_linear(M, SHM_SOM_V, 5, 85, 81, &sw, &err), SHM_OK);
  CHECK(sw.n == 81 && sw.param == SHM_SOM_V && sw.value[0] == 5 && sw.value[80] == 85);
  CHECK_CLOSE(sw.value[37], 42, 1e-15, 0);
  shm_sweep_free(&sw);
  const double deg[] = {2, 4.5, 8};
  CHECK_STATUS(shm_sweep_list(M, SHM_SOM_DELTA, 3, deg, &sw, &err), SHM_OK);
  CHECK(sw.n == 3);
  CHECK_CLOSE(sw.value[1], 4.5 * M_PI / 180, 1e-15, 0);
  shm_sweep_free(&sw);
  CHECK_STATUS(shm_sweep_linear(M, SHM_SOM_V, 0, 85, 10, &sw, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "V must be > 0");
  CHECK_STATUS(shm_sweep_linear(M, SHM_SOM_V, 5, 5, 3, &sw, &err), SHM_ERANGE);
  CHECK_STATUS(shm_sweep_linear(M, SHM_SOM_V, 5, 85, 0, &sw, &err), SHM_ERANGE);
  CHECK_STATUS(shm_sweep_linear(M, M->n_params, 5, 85, 3, &sw, &err), SHM_EINVAL);
}

static void test_grid(void) {
  shm_sweep sw[2];
  CHECK_STATUS(shm_sweep_parse(M, "V=10:30:3", "--sweep", &sw[0], NULL), SHM_OK);
  CHECK_STATUS(shm_sweep_parse(M, "k=-1,-2", "--sweep", &sw[1], NULL), SHM_OK);
  /* k = 4 of 6: V index 4 % 3 = 1 (V = 20), k index 4 / 3 = 1 (k = -2) */
  size_t idx[2];
  double si[2];
  shm_sweep_grid_point(sw, 2, 4, idx, si);
  CHECK(idx[0] == SHM_SOM_V && idx[1] == SHM_SOM_K);
  CHECK_CLOSE(si[0], 20, 0, 0);
  CHECK_CLOSE(si[1], -2, 0, 0);
  shm_sweep_grid_point(sw, 2, 2, idx, si);
  CHECK_CLOSE(si[0], 30, 0, 0);
  CHECK_CLOSE(si[1], -1, 0, 0);
  shm_sweep_free(&sw[0]);
  shm_sweep_free(&sw[1]);
}

static void test_format(void) {
  char buf[32];
  const double vals[] = {0.1, 1.0 / 3.0, -2.385e-300, 1e22, 5e-324, 314.15926535897931};
  for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
    shm_format_double(buf, sizeof buf, vals[i]);
    CHECK(strtod(buf, NULL) == vals[i]);
  }
  shm_format_double(buf, sizeof buf, 0.1);
  CHECK(strcmp(buf, "0.1") == 0);
}

int main(void) {
  M = shm_model_find("somieski");
  test_defaults_and_derived();
  test_errors();
  test_ini();
  test_sweeps();
  test_grid();
  test_format();
  return check_summary("test_params");
}
