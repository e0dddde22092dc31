/* eig_track.c: the modes of an eigenvalue study followed across its grid,
 * and their names (shimmy/study_eig.h).
 *
 * Tracking. From one point to the next along the sweep, each mode is
 * matched to the eigenvalue whose mode shape b is closest to its shape a at
 * the point before, by the modal assurance criterion
 *   MAC(a, b) = |a^H b|^2 / ((a^H a)(b^H b))
 * (Allemang & Brown 1982, "A correlation coefficient for modal vector
 * analysis", Proc. 1st IMAC), 1 for parallel shapes and 0 for orthogonal
 * ones: shapes change little over a small step while eigenvalues may cross
 * in real part or frequency, where sorting them swaps two modes. Pairs are
 * taken greedily, the largest MAC of the pairs left first (ties: the lower
 * mode number, then the lower eigenvalue index). A mode with Im > 0 is not
 * matched to an eigenvalue with Im < 0 or back: a shape and its conjugate
 * can have a MAC near 1 when a state's rate dominates, and the conjugate is
 * the other member of the pair.
 *
 * Names. The participation factors of a mode summed over the states of each
 * motion (shm_model_ext.state_motion) say which motions the mode is made
 * of; the name lists the strong ones. */
#include "eig_track.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/model_ext.h"

/* MAC of the shapes a and b (n components each, real and imaginary parts). */
static double mac_of(size_t n, const double *ar, const double *ai, const double *br,
                     const double *bi) {
  double dr = 0, di = 0, aa = 0, bb = 0;
  for (size_t s = 0; s < n; s++) {
    /* conj(a) b */
    dr += ar[s] * br[s] + ai[s] * bi[s];
    di += ar[s] * bi[s] - ai[s] * br[s];
    aa += ar[s] * ar[s] + ai[s] * ai[s];
    bb += br[s] * br[s] + bi[s] * bi[s];
  }
  return aa > 0 && bb > 0 ? (dr * dr + di * di) / (aa * bb) : 0.0;
}

/* The point whose modes point k follows: the one before along the first
 * sweep, at a line's start the previous line's start; failed points are
 * passed over. (size_t)-1: none. */
static size_t predecessor(const shm_eig_sweep_result *r, size_t k) {
  const size_t n0 = r->n_sweeps ? r->sweep[0].n : 1;
  for (;;) {
    if (k == 0)
      return (size_t)-1;
    k = k % n0 ? k - 1 : k - n0;
    if (r->status[k] == SHM_OK)
      return k;
  }
}

static int conjugate_sides(double a, double b) { return (a > 0 && b < 0) || (a < 0 && b > 0); }

/* Point k's modes matched to those of point q. */
static void match(shm_eig_sweep_result *r, size_t q, size_t k, double *M, unsigned char *used) {
  const size_t n = r->n_states, nn = n * n;
  const size_t *tq = r->track + q * n;
  size_t *tk = r->track + k * n;
  for (size_t j = 0; j < n; j++) {
    const size_t a = tq[j];
    for (size_t i = 0; i < n; i++)
      M[j * n + i] =
          conjugate_sides(r->im[q * n + a], r->im[k * n + i])
              ? -1.0
              : mac_of(n, r->shape_re + q * nn + a * n, r->shape_im + q * nn + a * n,
                       r->shape_re + k * nn + i * n, r->shape_im + k * nn + i * n);
  }
  memset(used, 0, 2 * n);
  unsigned char *mode_done = used, *eig_done = used + n;
  for (size_t round = 0; round < n; round++) {
    size_t bj = n, bi = n;
    double best = -HUGE_VAL;
    for (size_t j = 0; j < n; j++)
      for (size_t i = 0; !mode_done[j] && i < n; i++)
        if (!eig_done[i] && M[j * n + i] > best) {
          best = M[j * n + i];
          bj = j;
          bi = i;
        }
    if (bj == n) { /* what is left has no comparable shape (not finite): in order */
      for (size_t j = 0, i = 0; j < n; j++) {
        if (mode_done[j])
          continue;
        while (eig_done[i])
          i++;
        eig_done[i] = mode_done[j] = 1;
        tk[j] = i;
        r->mac[k * n + j] = 0.0;
      }
      break;
    }
    mode_done[bj] = eig_done[bi] = 1;
    tk[bj] = bi;
    r->mac[k * n + bj] = best < 0 ? 0.0 : best;
  }
}

void shm_eig_track_modes(shm_eig_sweep_result *r) {
  const size_t n = r->n_states;
  double *M = malloc(n * n * sizeof *M);
  unsigned char *used = malloc(2 * n);
  for (size_t k = 0; k < r->n_points; k++) {
    const size_t q = predecessor(r, k);
    if (r->status[k] != SHM_OK || q == (size_t)-1 || !M || !used) {
      for (size_t j = 0; j < n; j++) {
        r->track[k * n + j] = j;
        r->mac[k * n + j] = NAN;
      }
      continue;
    }
    match(r, q, k, M, used);
  }
  free(M);
  free(used);
}

static const char *motion_of(const shm_model *m, size_t s) {
  const char *const *lab = m->ext ? m->ext->state_motion : NULL;
  return lab && lab[s] ? lab[s] : m->states[s].name;
}

/* Is s the first state of its motion; the motion's summed participation. */
static int motion_share(const shm_model *m, const double *part, size_t s, double *share) {
  const char *lab = motion_of(m, s);
  for (size_t t = 0; t < s; t++)
    if (strcmp(motion_of(m, t), lab) == 0)
      return 0;
  *share = 0.0;
  for (size_t t = s; t < m->n_states; t++)
    if (strcmp(motion_of(m, t), lab) == 0)
      *share += part[t];
  return 1;
}

size_t shm_eig_mode_name(const shm_model *m, const double *part, char *buf, size_t len) {
  enum { MAX_NAMED = 3 };
  size_t named[MAX_NAMED], n_named = 0, used = 0;
  double lead = 0.0;
  if (len)
    buf[0] = '\0';
  while (n_named < MAX_NAMED) {
    /* The strongest motion not yet named (ties: the first). */
    size_t best = m->n_states;
    double best_share = -1.0, share;
    for (size_t s = 0; s < m->n_states; s++) {
      int done = 0;
      for (size_t i = 0; i < n_named; i++)
        done |= named[i] == s;
      if (!done && motion_share(m, part, s, &share) && share > best_share) {
        best = s;
        best_share = share;
      }
    }
    if (best == m->n_states || (n_named > 0 && !(best_share >= 0.5 * lead)))
      break;
    if (n_named == 0)
      lead = best_share;
    const int w = snprintf(len > used ? buf + used : NULL, len > used ? len - used : 0, "%s%s",
                           n_named ? " + " : "", motion_of(m, best));
    if (w > 0)
      used += (size_t)w;
    named[n_named++] = best;
  }
  return n_named ? named[0] : 0;
}
