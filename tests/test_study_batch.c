/* test_study_batch.c: the batch study (shimmy/study_batch.h) and the
 * sampling it is fed by (shimmy/sample.h).
 *
 * Independent values:
 *   - critical speeds of somieski gears from the Hurwitz condition of the
 *     characteristic cubic lambda^3 + a2 lambda^2 + a1 lambda + a0
 *     (shm_somieski_charpoly): a complex pair crosses where a2 a1 = a0
 *     (a1 > 0), found here by bisection on V; the damping needed up to
 *     V_max is the k where a2 a1 = a0 at V_max, by bisection on k;
 *   - splitmix64 from seed 1234567 and xoshiro256** from the state
 *     {1, 2, 3, 4}: the authors' published first outputs;
 *   - Phi^-1(0.975) = 1.959963984540054 (tables);
 *   - the Wilson interval of 5 of 20 at z = 1.96 by hand: 0.11186 ... 0.46871;
 *   - Spearman of (1..5) with (5, 6, 7, 8, 7) by hand: ranks 1, 2, 3.5, 5,
 *     3.5, rho = 8 / sqrt(10 * 9.5) = 0.820783.
 * And: the CLI's CSV equals the study's numbers; threads 1 and 2 agree bit
 * for bit; progress and cancellation; bad options. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"

static const char *shimmy;

/* a2 a1 - a0 of somieski at k (N m s/rad) and V (m/s). */
static double hurwitz(const shm_params *ps, double k, double v) {
  double p[SHM_MAX_PARAMS];
  const size_t idx[2] = {SHM_SOM_K, SHM_SOM_V};
  const double si[2] = {k, v};
  shm_params_eval(ps, 2, idx, si, p);
  double a[3];
  shm_somieski_charpoly(p, a);
  return a[2] * a[1] - a[0];
}

/* The root of f between lo and hi (a sign change) by bisection. */
static double bisect_v(const shm_params *ps, double k, double lo, double hi) {
  const double flo = hurwitz(ps, k, lo);
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    if ((hurwitz(ps, k, mid) > 0) == (flo > 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static double bisect_k(const shm_params *ps, double v, double lo, double hi) {
  const double flo = hurwitz(ps, lo, v);
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    if ((hurwitz(ps, mid, v) > 0) == (flo > 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void test_generators(void) {
  uint64_t st = 1234567;
  const uint64_t sm[5] = {6457827717110365317ULL, 3203168211198807973ULL,
                          9817491932198370423ULL, 4593380528125082431ULL,
                          16408922859458223821ULL};
  for (int i = 0; i < 5; i++)
    CHECK(shm_splitmix64(&st) == sm[i]);
  shm_rng g = {{1, 2, 3, 4}};
  const uint64_t xo[6] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL,
                          1216172134540287360ULL, 607988272756665600ULL};
  for (int i = 0; i < 6; i++)
    CHECK(shm_rng_next(&g) == xo[i]);
  CHECK_CLOSE(shm_normal_quantile(0.975), 1.959963984540054, 1e-14, 0);
  CHECK_CLOSE(shm_normal_quantile(0.5), 0.0, 0, 1e-16);
  CHECK_CLOSE(shm_normal_quantile(1e-10), -6.361340902404056, 1e-13, 0);
  double lo, hi;
  shm_wilson_interval(5, 20, 1.96, &lo, &hi);
  CHECK_CLOSE(lo, 0.11186, 0, 1e-5);
  CHECK_CLOSE(hi, 0.46871, 0, 1e-5);
  const double x[5] = {1, 2, 3, 4, 5}, y[5] = {5, 6, 7, 8, 7};
  CHECK_CLOSE(shm_spearman(x, y, 5), 0.820783, 0, 1e-6);
}

static void test_sampling(void) {
  const shm_model *m = shm_model_find("somieski");
  shm_dist d[2];
  shm_error err;
  CHECK(shm_dist_parse(m, "k=normal:-10:1", "--dist", &d[0], &err) == SHM_OK);
  CHECK(shm_dist_parse(m, "sigma=uniform:0.27:0.33", "--dist", &d[1], &err) == SHM_OK);
  CHECK(shm_dist_parse(m, "k=gauss:1:2", "--dist", &d[1], &err) == SHM_EUNKNOWN);
  CHECK(shm_dist_parse(m, "k=normal:1:-2", "--dist", &d[1], &err) == SHM_ERANGE);
  CHECK(shm_dist_parse(m, "sigma=uniform:0.27:0.33", "--dist", &d[1], &err) == SHM_OK);
  enum { N = 50 };
  double a[N * 2], b[N * 2];
  CHECK(shm_sample_draw(d, 2, N, 42, 1, a, &err) == SHM_OK);
  CHECK(shm_sample_draw(d, 2, N, 42, 1, b, &err) == SHM_OK);
  CHECK(memcmp(a, b, sizeof a) == 0); /* reproducible from the seed */
  CHECK(shm_sample_draw(d, 2, N, 43, 1, b, &err) == SHM_OK);
  CHECK(memcmp(a, b, sizeof a) != 0);
  /* Latin hypercube: every stratum of sigma's uniform holds one point */
  int seen[N] = {0};
  for (int i = 0; i < N; i++) {
    const int s = (int)floor((a[i * 2 + 1] - 0.27) / 0.06 * N);
    if (s >= 0 && s < N)
      seen[s]++;
  }
  int all_one = 1;
  for (int s = 0; s < N; s++)
    all_one &= seen[s] == 1;
  CHECK(all_one);
  /* plain Monte Carlo: the first point's uniforms are the generator's first two */
  CHECK(shm_sample_draw(d, 2, N, 42, 0, b, &err) == SHM_OK);
  shm_rng g;
  shm_rng_seed(&g, 42);
  const double u0 = shm_rng_uniform(&g), u1 = shm_rng_uniform(&g);
  CHECK_CLOSE(b[0], -10 + shm_normal_quantile(u0), 1e-15, 0);
  CHECK_CLOSE(b[1], 0.27 + 0.06 * u1, 1e-15, 0);
}

static int count_calls(void *user, size_t done, size_t total) {
  size_t *last = user;
  if (done < last[0] || done > total)
    last[1] = 1; /* out of order */
  last[0] = done;
  last[2]++;
  return 0;
}

static int cancel_now(void *user, size_t done, size_t total) {
  (void)user;
  (void)done;
  (void)total;
  return 1;
}

static void test_study(void) {
  shm_params *ps = shm_params_create(shm_model_find("somieski"), NULL);
  shm_error err;
  CHECK(shm_params_finish(ps, &err) == SHM_OK);
  const size_t cols[1] = {SHM_SOM_K};
  const double ks[3] = {-10, -20, -40};
  shm_batch_options o = shm_batch_options_default();
  o.n_gears = 3;
  o.n_columns = 1;
  o.column = cols;
  o.value = ks;
  o.require_stable = 1;
  o.require_lo = 5;
  o.require_hi = 90;
  o.control.threads = 1;
  shm_batch_result *r = NULL;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_OK);
  if (!r)
    return;
  CHECK_CLOSE(r->gear[0].v_crit, 20.511049178860, 1e-11, 0);
  const double k_need = bisect_k(ps, 90, -60, -40);
  for (size_t i = 0; i < 3; i++) {
    const shm_batch_gear *g = &r->gear[i];
    CHECK(g->status == SHM_OK && g->n_crossings == 1);
    CHECK_CLOSE(g->v_crit, bisect_v(ps, ks[i], 1, 150), 1e-10, 0);
    /* the damping needed at V_max: k <= k_need */
    CHECK(g->n_intervals == 1 && g->damping_max_critical == 1);
    CHECK_CLOSE(g->damping_max, k_need, 1e-8, 0);
    CHECK_CLOSE(g->damping_max_speed, 90, 1e-9, 0);
  }
  printf("V_crit %.12g %.12g %.12g, k needed up to 90 m/s %.12g\n", r->gear[0].v_crit,
         r->gear[1].v_crit, r->gear[2].v_crit, r->gear[0].damping_max);
  /* threads 1 and 2 */
  o.control.threads = 2;
  shm_batch_result *r2 = NULL;
  CHECK(shm_batch_run(ps, &o, &r2, &err) == SHM_OK);
  CHECK(r2 && memcmp(r->gear, r2->gear, 3 * sizeof *r->gear) == 0);
  shm_batch_free(r2);
  /* the CLI's CSV */
  FILE *f = fopen("test_study_batch_gears.csv", "w");
  fprintf(f, "id,k\nA,-10\nB,-20\nC,-40\n");
  fclose(f);
  clicsv *t = clicsv_run("%s batch --gears test_study_batch_gears.csv --require-stable V=5:90 "
                         "--threads 1", shimmy);
  CHECK(t && t->n_rows == 3);
  for (size_t i = 0; t && i < 3 && i < t->n_rows; i++) {
    CHECK(clicsv_num(t, i, clicsv_col(t, "V_crit")) == r->gear[i].v_crit);
    CHECK(clicsv_num(t, i, clicsv_col(t, "max_re")) == r->gear[i].max_re);
    CHECK(clicsv_num(t, i, clicsv_col(t, "k_max")) == r->gear[i].damping_max);
  }
  clicsv_free(t);
  remove("test_study_batch_gears.csv");
  shm_batch_free(r);
  /* progress and cancellation */
  o.require_stable = 0;
  size_t calls[3] = {0, 0, 0};
  o.control.progress = count_calls;
  o.control.user = calls;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_OK);
  CHECK(calls[1] == 0 && calls[0] == 3 && calls[2] >= 1);
  shm_batch_free(r);
  o.control.progress = cancel_now;
  o.control.threads = 1; /* the callback runs on thread 0 only: make sure it gets a point */
  r = NULL;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_ECANCELED && r == NULL);
  o.control.progress = NULL;
  /* bad options */
  o.n_scan = 1;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_EINVAL && strstr(err.msg, "n_scan"));
  o.n_scan = 401;
  o.lo = 50;
  o.hi = 10;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_ERANGE && strstr(err.msg, "lo, hi"));
  o.lo = o.hi = NAN;
  o.n_gears = 0;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_EINVAL && strstr(err.msg, "n_gears"));
  /* a bad row fails alone, naming its column */
  const double bad[3] = {-10, INFINITY, -40};
  o.n_gears = 3;
  o.value = bad;
  CHECK(shm_batch_run(ps, &o, &r, &err) == SHM_OK);
  CHECK(r && r->n_failed == 1 && r->gear[1].status != SHM_OK &&
        strstr(r->gear[1].message, "column k") && r->gear[0].status == SHM_OK &&
        r->gear[2].status == SHM_OK);
  shm_batch_free(r);
  shm_params_destroy(ps);
}

int main(int argc, char **argv) {
  shimmy = argc > 1 ? argv[1] : "shimmy";
  test_generators();
  test_sampling();
  test_study();
  return check_summary("test_study_batch");
}
