// dtoa.cc: the shortest round-trip decimal of a double, for the C library.
//
// The digits are std::to_chars' (C++17; libstdc++ implements it with Ryu,
// Adams 2018): the shortest decimal that reads back as v, the closest to v
// among those, ties to even. They are laid out by ECMAScript's
// Number::toString rule: plain decimal for 1e-6 <= |v| < 1e21 (and zero),
// with no trailing zeros after the point and no point after an integer;
// exponent form outside ("1.5e-7", "1e+21": the exponent signed, without
// leading zeros); "-0" for negative zero.
// The text goes straight into the caller's buffer, without a terminating
// zero: the CSV writer lays a row out in place (src/output/csv.c).
#include <charconv>
#include <cstring>

extern "C" int shm_dtoa_shortest(double v, char *buf);

// The longest text of a finite double: the plain form at most
// "-0.0000012345678901234567" (25 characters), the exponent form
// "-2.2250738585072014e-308" (24). buf needs 32 bytes.
extern "C" int shm_dtoa_shortest(double v, char *buf) {
  // sci = [-]D[.DDD]e(+|-)XX[X]
  char sci[32];
  const std::to_chars_result r =
      std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific);
  if (r.ec != std::errc())
    return -1;
  const char *p = sci, *const end = r.ptr;
  int k = 0;
  if (*p == '-')
    buf[k++] = *p++;
  char digits[20];
  int n = 0;
  for (; p < end && *p != 'e'; p++)
    if (*p != '.' && n < (int)sizeof digits)
      digits[n++] = *p;
  if (p + 2 >= end || n < 1 || n > 17)
    return -1; // not finite: the caller's business
  int e10 = 0; // v = D.DDD 10^e10
  for (const char *q = p + 2; q < end; q++)
    e10 = 10 * e10 + (*q - '0');
  if (p[1] == '-')
    e10 = -e10;
  if (n == 1 && digits[0] == '0') { // zero: "0", "-0"
    buf[k++] = '0';
    return k;
  }
  if (e10 >= 21 || e10 < -6) { // exponent form
    buf[k++] = digits[0];
    if (n > 1) {
      buf[k++] = '.';
      std::memcpy(buf + k, digits + 1, (size_t)(n - 1));
      k += n - 1;
    }
    buf[k++] = 'e';
    buf[k++] = e10 < 0 ? '-' : '+';
    const int ae = e10 < 0 ? -e10 : e10;
    if (ae >= 100)
      buf[k++] = (char)('0' + ae / 100);
    if (ae >= 10)
      buf[k++] = (char)('0' + ae / 10 % 10);
    buf[k++] = (char)('0' + ae % 10);
    return k;
  }
  if (e10 < 0) { // 0.000DDD
    buf[k++] = '0';
    buf[k++] = '.';
    for (int i = -1; i > e10; i--)
      buf[k++] = '0';
    std::memcpy(buf + k, digits, (size_t)n);
    return k + n;
  }
  // the integer part (the digits, then zeros), then the rest after a point
  for (int i = 0; i <= e10; i++)
    buf[k++] = i < n ? digits[i] : '0';
  if (n > e10 + 1) {
    buf[k++] = '.';
    std::memcpy(buf + k, digits + e10 + 1, (size_t)(n - e10 - 1));
    k += n - e10 - 1;
  }
  return k;
}
