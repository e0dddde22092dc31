// dtoa.cc: shortest round-trip decimal of a double for the C library, laid
// out by ECMAScript's rule: plain decimal for 1e-6 <= |v| < 1e21 (and zero),
// exponent form ("1.5e-7", "1e+21") outside; "-0" for negative zero. This is
// the output double-conversion's ToShortest gave with the same settings.
//
// The digits: Schubfach (R. Giulietti, "The Schubfach way to render doubles",
// 2020; as in the JDK's DoubleToDecimal, less its Java-only rule of at least
// two digits): the shortest decimal in v's rounding interval, the closest to
// v among those, ties to even: the digits std::to_chars (libstdc++'s Ryu)
// gives. With to_chars and the layout a number cost ~580 instructions, with
// this ~330 (callgrind, the benchmark's 28 007 numbers); the output is
// byte-identical to the to_chars version on the benchmark CSV, on 10^8
// random doubles (subnormals, powers of ten and two, integers, -0) and on
// every subnormal below 2^24 2^-1074 (tests/test_dtoa.c keeps a smaller
// check of the same properties).
// The text goes straight into the caller's buffer, without a terminating
// zero: the CSV writer lays a row out in place (src/output/csv.c).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "pow10_table.h"

extern "C" int shm_dtoa_shortest(double v, char *buf);

namespace {

__extension__ typedef unsigned __int128 u128;

inline uint64_t mul_high(uint64_t a, uint64_t b) { return (uint64_t)(((u128)a * b) >> 64); }

// floor(q log10(2)), floor(q log10(3/4 2)), floor(e log2(10)) for the ranges
// used here (the JDK's MathUtils).
inline int flog10pow2(int q) { return (int)(((int64_t)q * 661971961083LL) >> 41); }
inline int flog10_three_quarters_pow2(int q) {
  return (int)(((int64_t)q * 661971961083LL - 274743187321LL) >> 41);
}
inline int flog2pow10(int e) { return (int)(((int64_t)e * 913124641741LL) >> 38); }

// (g1 2^63 + g0) cp 2^-127, rounded to odd: the scaled interval bounds.
inline uint64_t round_odd(uint64_t g1, uint64_t g0, uint64_t cp) {
  const uint64_t x1 = mul_high(g0, cp);
  const uint64_t y0 = g1 * cp;
  const uint64_t y1 = mul_high(g1, cp);
  const uint64_t z = (y0 >> 1) + x1;
  const uint64_t vbp = y1 + (z >> 63);
  const uint64_t mask63 = (1ULL << 63) - 1;
  return vbp | (((z & mask63) + mask63) >> 63);
}

struct decimal {
  uint64_t f; // v = f 10^e
  int e;
};

// The shortest decimal of c 2^q (c > 0), c = 2^52 <=> the interval is
// asymmetric (a power of two that is not the smallest normal).
decimal to_decimal(int q, uint64_t c, bool asymmetric) {
  const uint64_t out = c & 1; // odd c: the bounds are not in the interval
  const uint64_t cb = c << 2, cbr = cb + 2;
  uint64_t cbl;
  int k;
  if (!asymmetric) {
    cbl = cb - 2;
    k = flog10pow2(q);
  } else {
    cbl = cb - 1;
    k = flog10_three_quarters_pow2(q);
  }
  const int h = q + flog2pow10(-k) + 2;
  const uint64_t g1 = shm_pow10_g[k + 324][0], g0 = shm_pow10_g[k + 324][1];
  const uint64_t vb = round_odd(g1, g0, cb << h);
  const uint64_t vbl = round_odd(g1, g0, cbl << h);
  const uint64_t vbr = round_odd(g1, g0, cbr << h);
  const uint64_t s = vb >> 2;
  if (s >= 100) {
    // one digit fewer: s rounded down and up to a multiple of 10
    const uint64_t sp10 = 10 * mul_high(s, 115292150460684698ULL << 4);
    const uint64_t tp10 = sp10 + 10;
    const bool upin = vbl + out <= sp10 << 2;
    const bool wpin = (tp10 << 2) + out <= vbr;
    if (upin != wpin)
      return {upin ? sp10 : tp10, k};
  }
  const uint64_t t = s + 1;
  const bool uin = vbl + out <= s << 2;
  const bool win = (t << 2) + out <= vbr;
  if (uin != win)
    return {uin ? s : t, k};
  // both in: the closer to v, ties to even
  const int64_t cmp = (int64_t)(vb - ((s + t) << 1));
  return {cmp < 0 || (cmp == 0 && (s & 1) == 0) ? s : t, k};
}

// The shortest decimal of the smallest subnormals, whose rounding interval is
// too wide for the method (it finds 9.9e-323 for 20 2^-1074, not 1e-322; the
// JDK scales them by 10 and keeps two digits, as Java wants). Checked against
// to_chars on every subnormal up to 2^24 2^-1074: only t <= 20 differ. Here
// the first n-digit rounding of v that reads back as v: printf rounds
// exactly, and no n-digit decimal is closer, so it is the one to_chars gives.
decimal tiny_subnormal(double v) {
  char s[32];
  for (int n = 1; n < 17; n++) {
    std::snprintf(s, sizeof s, "%.*e", n - 1, v);
    if (std::strtod(s, nullptr) == v)
      break;
  }
  // s = D[.DDD]e-3XX
  decimal dec = {0, 0};
  const char *p = s;
  for (; *p != 'e'; p++)
    if (*p != '.') {
      dec.f = 10 * dec.f + (uint64_t)(*p - '0');
      dec.e--;
    }
  dec.e += (int)std::strtol(p + 1, nullptr, 10) + 1;
  return dec;
}

const char two_digits[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                          "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                          "8081828384858687888990919293949596979899";

// Eight digits of v < 10^8 into p, two at a time.
inline void put8(char *p, uint32_t v) {
  const uint32_t hi = v / 10000, lo = v % 10000;
  std::memcpy(p, two_digits + 2 * (hi / 100), 2);
  std::memcpy(p + 2, two_digits + 2 * (hi % 100), 2);
  std::memcpy(p + 4, two_digits + 2 * (lo / 100), 2);
  std::memcpy(p + 6, two_digits + 2 * (lo % 100), 2);
}

const uint64_t pow10[20] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
                            10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL,
                            100000000000ULL, 1000000000000ULL, 10000000000000ULL,
                            100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
                            100000000000000000ULL, 1000000000000000000ULL,
                            10000000000000000000ULL};

// The decimal digits of 0 < f < 10^18 laid out at the end of tmp[24]; *n
// gets their count and the result points at the first. Fixed blocks of eight
// and no loop: a digit pair at a time in a loop cost twice as much.
const char *digits_of(uint64_t f, char *tmp, int *n) {
  // the digit count from the bit length: log10(2) ~ 1233 / 4096
  const int t = ((64 - __builtin_clzll(f)) * 1233) >> 12;
  *n = t + (f >= pow10[t]);
  const uint64_t hi = f / 100000000;
  put8(tmp + 16, (uint32_t)(f % 100000000));
  if (*n > 8)
    put8(tmp + 8, (uint32_t)(hi % 100000000));
  if (*n > 16)
    put8(tmp, (uint32_t)(hi / 100000000));
  return tmp + 24 - *n;
}

// Removes the trailing decimal zeros of dec.f (a multiple of 10): by eight,
// four, two and one at a time (a loop of one at a time cost ~15 divisions a
// number in the time column, 0.001 ... 4, whose decimals come with 15 zeros).
void strip_zeros(decimal *dec) {
  while (dec->f % 100000000 == 0) {
    dec->f /= 100000000;
    dec->e += 8;
  }
  if (dec->f % 10000 == 0) {
    dec->f /= 10000;
    dec->e += 4;
  }
  if (dec->f % 100 == 0) {
    dec->f /= 100;
    dec->e += 2;
  }
  if (dec->f % 10 == 0) {
    dec->f /= 10;
    dec->e += 1;
  }
}

} // namespace

// The longest text: "-2.2250738585072014e-308" is 24 characters, the plain
// form at most "-0.0000012345678901234567" (25). buf needs 48 bytes: the
// plain forms are laid out with fixed-length copies that write up to 42.
extern "C" int shm_dtoa_shortest(double v, char *buf) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const uint64_t t = bits & ((1ULL << 52) - 1);
  const int bq = (int)(bits >> 52) & 0x7ff;
  int k = 0;
  if (bits >> 63)
    buf[k++] = '-';
  if (bq == 0x7ff)
    return -1; // not finite: the caller's business
  decimal dec;
  if (bq == 0 && t == 0) {
    buf[k++] = '0';
    return k;
  } else if (bq == 0) {
    dec = t < 64 ? tiny_subnormal(std::fabs(v)) : to_decimal(-1074, t, false);
  } else {
    const int mq = 1075 - bq; // v = c 2^-mq
    const uint64_t c = (1ULL << 52) | t;
    if (0 < mq && mq < 53 && ((c >> mq) << mq) == c)
      dec = {c >> mq, 0}; // an integer below 2^53: its digits are the shortest
    else
      dec = to_decimal(-mq, c, t == 0 && bq > 1);
  }
  if (dec.f % 10 == 0)
    strip_zeros(&dec);
  // the digits at the end of tmp[0..24), followed by 24 bytes that the
  // fixed-length copies below may read past them
  char tmp[48];
  std::memset(tmp + 24, 0, 24);
  int n;
  const char *d = digits_of(dec.f, tmp, &n);
  const int e10 = dec.e + n - 1; // v = d[0].d[1...] 10^e10
  char *p = buf + k;
  if (e10 >= -6 && e10 < 21) {
    // copies of a fixed 24 bytes (whole registers, no length-dependent
    // copy loop), past the end of the text: up to buf + 42
    if (e10 >= n - 1) { // an integer: the digits, then zeros
      std::memcpy(p, d, 24);
      std::memcpy(p + n, "000000000000000000000000", 24);
      p += e10 + 1;
    } else if (e10 >= 0) { // the point inside the digits
      std::memcpy(p, d, 24);
      p[e10 + 1] = '.';
      std::memcpy(p + e10 + 2, d + e10 + 1, 24);
      p += n + 1;
    } else { // 0.000ddd
      std::memcpy(p, "0.000000", 8);
      std::memcpy(p + 1 - e10, d, 24);
      p += 1 - e10 + n;
    }
    return (int)(p - buf);
  }
  // exponent form, without leading zeros in the exponent ("e-7", "e+21")
  *p++ = d[0];
  if (n > 1) {
    *p++ = '.';
    std::memcpy(p, d + 1, (size_t)(n - 1));
    p += n - 1;
  }
  *p++ = 'e';
  *p++ = e10 < 0 ? '-' : '+';
  const int ae = e10 < 0 ? -e10 : e10;
  if (ae >= 100)
    *p++ = (char)('0' + ae / 100);
  if (ae >= 10)
    *p++ = (char)('0' + ae / 10 % 10);
  *p++ = (char)('0' + ae % 10);
  return (int)(p - buf);
}
