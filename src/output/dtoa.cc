// dtoa.cc: shortest round-trip decimal of a double for the C library, on
// C++17 std::to_chars (libstdc++'s Ryu), laid out by ECMAScript's rule:
// plain decimal for 1e-6 <= |v| < 1e21 (and zero), exponent form ("1.5e-7",
// "1e+21") outside; "-0" for negative zero. This is the output
// double-conversion's ToShortest gave with the same settings (checked equal
// on 10^7 random doubles), at less than half its cost (callgrind,
// docs/benchmarks.md).
// Fast path: below 2^53 to_chars' shortest fixed form is that layout (past
// 2^53 it would print the exact integer, not the shortest digits padded with
// zeros). Comparing with the double literal 1e-6 picks the same side as the
// shortest digits' decimal exponent: a double below it cannot print as 1e-6.
// The text goes straight into the caller's buffer, without a terminating
// zero: the CSV writer lays a row out in place (src/output/csv.c).
#include <charconv>
#include <cmath>

// The longest text of a finite double: "-2.2250738585072014e-308" is 24
// characters, the plain form at most "-0.0000012345678901234567" (25).
extern "C" int shm_dtoa_shortest(double v, char *buf);

extern "C" int shm_dtoa_shortest(double v, char *buf) {
  const double a = std::fabs(v);
  if (a == 0.0 || (a >= 1e-6 && a < 9007199254740992.0)) {
    const std::to_chars_result r = std::to_chars(buf, buf + 32, v, std::chars_format::fixed);
    return r.ec == std::errc() ? (int)(r.ptr - buf) : -1;
  }
  char sci[40];
  const std::to_chars_result r =
      std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific);
  if (r.ec != std::errc())
    return -1;
  // sci = [-]D[.DDD]e(+|-)XX[X]: the digits and the decimal exponent
  const char *p = sci, *end = r.ptr;
  char digits[24];
  int n = 0, k = 0, exp10 = 0;
  if (*p == '-')
    buf[k++] = *p++;
  for (; p < end && *p != 'e'; p++)
    if (*p != '.' && n < (int)sizeof digits)
      digits[n++] = *p;
  if (p + 2 >= end)
    return -1;
  const bool eneg = p[1] == '-';
  for (p += 2; p < end; p++)
    exp10 = 10 * exp10 + (*p - '0');
  if (eneg)
    exp10 = -exp10;
  if (exp10 >= 15 && exp10 < 21) { // 2^53 <= |v| < 1e21: digits, then zeros
    for (int i = 0; i <= exp10; i++)
      buf[k++] = i < n ? digits[i] : '0';
    if (n > exp10 + 1) {
      buf[k++] = '.';
      for (int i = exp10 + 1; i < n; i++)
        buf[k++] = digits[i];
    }
    return k;
  }
  // exponent form, without the exponent's leading zero ("e-07" -> "e-7")
  buf[k++] = digits[0];
  if (n > 1) {
    buf[k++] = '.';
    for (int i = 1; i < n; i++)
      buf[k++] = digits[i];
  }
  buf[k++] = 'e';
  buf[k++] = exp10 < 0 ? '-' : '+';
  const int ae = exp10 < 0 ? -exp10 : exp10;
  if (ae >= 100)
    buf[k++] = (char)('0' + ae / 100);
  if (ae >= 10)
    buf[k++] = (char)('0' + ae / 10 % 10);
  buf[k++] = (char)('0' + ae % 10);
  return k;
}
