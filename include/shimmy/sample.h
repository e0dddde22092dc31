/* sample.h: random samples of parameters for tolerance studies, and the
 * statistics that summarise them.
 *
 * The generator. xoshiro256** (Blackman & Vigna, "Scrambled linear
 * pseudorandom number generators", ACM TOMS 47, 2021), its 256-bit state
 * seeded from one 64-bit seed by four successive outputs of splitmix64
 * (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
 * OOPSLA 2014), as the authors recommend. Uniform doubles in (0, 1) are
 * ((x >> 11) + 0.5) 2^-53. The same seed gives the same numbers on every
 * platform.
 *
 * Distributions (values in the parameter's display units), each drawn by
 * its inverse CDF from one uniform u, so that Latin hypercube sampling
 * applies to all of them:
 *   normal:MEAN:SD          SD > 0; inverse CDF by Acklam's rational
 *                           approximation refined by one Halley step on
 *                           erfc (relative error ~1e-15).
 *   uniform:LO:HI           LO < HI.
 *   lognormal:MU:SIGMA      ln x normal with mean MU and SD SIGMA > 0.
 *   triangular:LO:MODE:HI   LO <= MODE <= HI, LO < HI.
 *
 * A sample of n points for d parameters (shm_sample_draw), point-major:
 *   plain Monte Carlo: the uniforms in order point 0 parameter 0, point 0
 *     parameter 1, ...;
 *   Latin hypercube: for each parameter in turn, a random permutation pi
 *     of 0 ... n-1 (Fisher-Yates, indices by rejection), then point i's
 *     uniform is (pi(i) + u_i) / n: every one of the n equal-probability
 *     strata of every parameter holds exactly one point.
 *
 * Statistics:
 *   shm_wilson_interval: the Wilson score interval of a binomial
 *     proportion (Wilson 1927; Agresti & Coull 1998),
 *       centre = (p + z^2/2n) / (1 + z^2/n),
 *       half   = z / (1 + z^2/n) sqrt(p (1 - p)/n + z^2/4n^2),
 *     p = k/n; z = 1.959963984540054 for 95 %.
 *   shm_spearman: Spearman's rank correlation, the Pearson correlation of
 *     the ranks (ties get their mean rank); pairs with a NAN are left out.
 *
 * Thread safety: a generator is one caller's; the functions have no
 * global state. */
#ifndef SHIMMY_SAMPLE_H
#define SHIMMY_SAMPLE_H

#include <stddef.h>
#include <stdint.h>

#include "shimmy/model.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint64_t s[4];
} shm_rng;

/* splitmix64: advance *state and return the next output. */
uint64_t shm_splitmix64(uint64_t *state);
/* Seed xoshiro256** from one number (see above). */
void shm_rng_seed(shm_rng *g, uint64_t seed);
/* The next 64 bits of xoshiro256**. */
uint64_t shm_rng_next(shm_rng *g);
/* A uniform double in (0, 1), never 0 or 1. */
double shm_rng_uniform(shm_rng *g);
/* A uniform integer in 0 ... n-1 (n >= 1), without bias. */
uint64_t shm_rng_below(shm_rng *g, uint64_t n);

typedef enum {
  SHM_DIST_NORMAL = 0,
  SHM_DIST_UNIFORM,
  SHM_DIST_LOGNORMAL,
  SHM_DIST_TRIANGULAR
} shm_dist_kind;

typedef struct {
  size_t param;       /* the parameter sampled (index in the model) */
  shm_dist_kind kind;
  double a, b, c;     /* normal: mean, sd; uniform: lo, hi; lognormal: mu, sigma;
                         triangular: lo, mode, hi (display units) */
  char spec[128];     /* the text it was parsed from */
} shm_dist;

/* Parse "NAME=KIND:A:B[:C]" for model (see above); `what` names the option
 * in messages ("--dist"). SHM_EUNKNOWN for a parameter or kind not known,
 * SHM_EPARSE or SHM_ERANGE for bad numbers. */
shm_status shm_dist_parse(const shm_model *model, const char *spec, const char *what,
                          shm_dist *d, shm_error *err);

/* The value of d at probability u in (0, 1) (display units). */
double shm_dist_quantile(const shm_dist *d, double u);

/* The inverse of the standard normal CDF at u in (0, 1). */
double shm_normal_quantile(double u);

/* n points of the d distributions into value[n * d] (display units,
 * point-major), from seed; lhs: Latin hypercube. SHM_EINVAL for n = 0 or
 * d = 0, SHM_ENOMEM. */
shm_status shm_sample_draw(const shm_dist *dist, size_t d, size_t n, uint64_t seed, int lhs,
                           double *value, shm_error *err);

/* The Wilson score interval of k successes in n > 0 trials at normal
 * quantile z (> 0) into [*lo, *hi]. */
void shm_wilson_interval(size_t k, size_t n, double z, double *lo, double *hi);

/* Spearman's rank correlation of x[n] and y[n] (pairs with a NAN left
 * out); NAN if fewer than 3 pairs remain or either is constant. */
double shm_spearman(const double *x, const double *y, size_t n);

#ifdef __cplusplus
}
#endif
#endif
