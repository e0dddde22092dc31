/* rng.c: splitmix64 and xoshiro256** (shimmy/sample.h).
 *
 * splitmix64 (Steele, Lea & Flood 2014): state += 0x9e3779b97f4a7c15, then
 * the finaliser z = (z ^ z>>30) * 0xbf58476d1ce4e5b9, (z ^ z>>27) *
 * 0x94d049bb133111eb, z ^ z>>31. xoshiro256** (Blackman & Vigna 2021):
 * output rotl(s1 * 5, 7) * 9, then the xor-shift-rotate state update. Both
 * as in the authors' reference code (prng.di.unimi.it). */
#include "shimmy/sample.h"

uint64_t shm_splitmix64(uint64_t *state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void shm_rng_seed(shm_rng *g, uint64_t seed) {
  for (int i = 0; i < 4; i++)
    g->s[i] = shm_splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t shm_rng_next(shm_rng *g) {
  uint64_t *s = g->s;
  const uint64_t result = rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double shm_rng_uniform(shm_rng *g) {
  return ((double)(shm_rng_next(g) >> 11) + 0.5) * 0x1.0p-53;
}

uint64_t shm_rng_below(shm_rng *g, uint64_t n) {
  /* Reject the top partial copy of 0 ... n-1 in the 64-bit range. */
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do
    x = shm_rng_next(g);
  while (x >= limit);
  return x % n;
}
