/* stats.c: the Wilson score interval and Spearman's rank correlation
 * (shimmy/sample.h states both formulas). */
#include <math.h>
#include <stdlib.h>

#include "shimmy/sample.h"

void shm_wilson_interval(size_t k, size_t n, double z, double *lo, double *hi) {
  const double nn = (double)n, p = (double)k / nn, z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z / denom * sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  *lo = fmax(0.0, centre - half);
  *hi = fmin(1.0, centre + half);
}

typedef struct {
  double v;
  size_t i;
} ranked;

static int by_value(const void *a, const void *b) {
  const ranked *x = a, *y = b;
  if (x->v != y->v)
    return x->v < y->v ? -1 : 1;
  return x->i < y->i ? -1 : (x->i > y->i);
}

/* Ranks 1 ... n of v[n] into r[n], ties their mean rank. */
static void rank(const double *v, size_t n, ranked *tmp, double *r) {
  for (size_t i = 0; i < n; i++) {
    tmp[i].v = v[i];
    tmp[i].i = i;
  }
  qsort(tmp, n, sizeof *tmp, by_value);
  for (size_t a = 0; a < n;) {
    size_t b = a;
    while (b + 1 < n && tmp[b + 1].v == tmp[a].v)
      b++;
    const double mean = 0.5 * (double)(a + b) + 1;
    for (size_t k = a; k <= b; k++)
      r[tmp[k].i] = mean;
    a = b + 1;
  }
}

double shm_spearman(const double *x, const double *y, size_t n) {
  double *buf = malloc(4 * (n ? n : 1) * sizeof *buf);
  ranked *tmp = malloc((n ? n : 1) * sizeof *tmp);
  double rho = NAN;
  if (!buf || !tmp)
    goto done;
  double *xs = buf, *ys = buf + n, *rx = buf + 2 * n, *ry = buf + 3 * n;
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (!isnan(x[i]) && !isnan(y[i])) {
      xs[m] = x[i];
      ys[m] = y[i];
      m++;
    }
  if (m < 3)
    goto done;
  rank(xs, m, tmp, rx);
  rank(ys, m, tmp, ry);
  double mx = 0, my = 0;
  for (size_t i = 0; i < m; i++) {
    mx += rx[i];
    my += ry[i];
  }
  mx /= (double)m;
  my /= (double)m;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < m; i++) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  if (sxx > 0 && syy > 0)
    rho = sxy / sqrt(sxx * syy);
done:
  free(buf);
  free(tmp);
  return rho;
}
