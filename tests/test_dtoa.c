/* test_dtoa.c: the CSV writer's numbers (shm_format_double, src/output/dtoa.cc):
 * known texts, and on random doubles the three properties that define them:
 * the text reads back as the same double, it has the fewest significant
 * digits that do, and among those it is the closest (checked against the
 * correctly rounded printf %.*e of that many digits); plus the layout rule
 * (plain from 1e-6 to 1e21, exponent form outside). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "shimmy/csv.h"

/* Python's repr(float.fromhex(...)) (CPython 3.11: David Gay's shortest
 * round trip, an implementation independent of to_chars), its digits laid
 * out by the rule above: "1e-07" -> "1e-7", "100.0" -> "100",
 * "1.2345678901234568e+20" -> "123456789012345680000". */
static const struct {
  double v;
  const char *text;
} known[] = {
    {0x0p+0, "0"},
    {-0x0p+0, "0"}, /* zero is "0" whatever its sign */
    {0x0.0000000000001p-1022, "5e-324"},
    {0x0.0000000000002p-1022, "1e-323"},
    {0x0.0000000000004p-1022, "2e-323"},
    {0x0.000000000001p-1022, "8e-323"},
    {0x0.0000000000014p-1022, "1e-322"},
    {0x0.000000000013p-1022, "1.5e-321"},
    {0x0.fffffffffffffp-1022, "2.225073858507201e-308"},
    {0x1p-1022, "2.2250738585072014e-308"},
    {0x1.fffffffffffffp+1023, "1.7976931348623157e+308"},
    {-0x1.fffffffffffffp+1023, "-1.7976931348623157e+308"},
    {0x1.ad7f29abcaf48p-24, "1e-7"},
    {0x1.421f5f40d8376p-23, "1.5e-7"},
    {0x1.0c6f7a0b5ed8dp-20, "0.000001"},
    {0x1.4b3fd5942cd96p-20, "0.000001234"},
    {0x1.999999999999ap-4, "0.1"},
    {0x1.3333333333333p-2, "0.3"},
    {0x1.5555555555555p-2, "0.3333333333333333"},
    {-0x1.4p+1, "-2.5"},
    {0x1.9p+6, "100"},
    {0x1.c6bf52634p+49, "1000000000000000"},
    {0x1.fffffffffffffp+52, "9007199254740991"},
    {0x1p+53, "9007199254740992"},
    {0x1.0000000000001p+53, "9007199254740994"},
    {0x1.ac53a7e04bcdap+66, "123456789012345680000"},
    {0x1.b1ae4d6e2ef5p+69, "1e+21"},
    {0x1.b1ae4d6e2ef4fp+69, "999999999999999900000"},
    {0x1.0f0cf064dd592p+73, "1e+22"},
    {0x1.1eb2d66005835p+997, "1.5e+300"},
    {0x1p-1000, "9.332636185032189e-302"},
    {0x1p+1000, "1.0715086071862673e+301"},
    {0x0.05c0ab9347ed7p-1022, "5e-310"},
    {0x1.e240c9fbe76c9p+16, "123456.789"},
    {-0x1.0624dd2f1a9fcp-10, "-0.001"},
    {0x1.1666666666666p+2, "4.35"},
    {0x1.bf647612f3696p-18, "0.000006666666666666667"},
};

/* A number's significant digits (no leading or trailing zeros) and the
 * decimal exponent of the first: 0.00123 -> "123", -3. */
static void decompose(const char *s, char *digits, int *exp10) {
  int n = 0, point = -1, lead = 0, e = 0;
  const char *p = s + (*s == '-');
  for (; *p && *p != 'e'; p++) {
    if (*p == '.') {
      point = n + lead;
    } else if (n == 0 && *p == '0') {
      lead++;
    } else {
      digits[n++] = *p;
    }
  }
  if (*p == 'e')
    e = atoi(p + 1);
  if (point < 0)
    point = n + lead;
  while (n > 0 && digits[n - 1] == '0')
    n--;
  digits[n] = '\0';
  *exp10 = point - lead - 1 + e;
}

static uint64_t rng = 0x9e3779b97f4a7c15ULL;
static uint64_t next(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return rng;
}

static void check_one(double v) {
  char text[32], want[32], got_d[32], want_d[32];
  shm_format_double(text, sizeof text, v);
  /* reads back as v, sign of zero included */
  const double back = strtod(text, NULL);
  CHECK(memcmp(&back, &v, sizeof v) == 0);
  /* the fewest digits that read back, and the closest with as many */
  int n = 1;
  for (; n < 17; n++) {
    snprintf(want, sizeof want, "%.*e", n - 1, v);
    if (strtod(want, NULL) == v)
      break;
  }
  snprintf(want, sizeof want, "%.*e", n - 1, v);
  int got_e, want_e;
  decompose(text, got_d, &got_e);
  decompose(want, want_d, &want_e);
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  if ((bits & ((1ULL << 52) - 1)) == 0) {
    /* a power of two: its interval is narrower below, where printf's nearest
     * may fall outside and a same-length decimal above still reads back */
    CHECK(strlen(got_d) <= strlen(want_d));
  } else if (strcmp(got_d, want_d) != 0 || got_e != want_e) {
    CHECK(!"shortest closest digits");
    fprintf(stderr, "  %a: got %s, printf %s\n", v, text, want);
  }
  /* the layout */
  CHECK((strchr(text, 'e') == NULL) == (v == 0 || (got_e >= -6 && got_e < 21)));
}

int main(void) {
  char buf[32];
  for (size_t i = 0; i < sizeof known / sizeof known[0]; i++) {
    shm_format_double(buf, sizeof buf, known[i].v);
    if (strcmp(buf, known[i].text) != 0) {
      CHECK(!"known text");
      fprintf(stderr, "  %a: got %s, want %s\n", known[i].v, buf, known[i].text);
    }
  }
  shm_format_double(buf, sizeof buf, NAN);
  CHECK(strcmp(buf, "nan") == 0);
  shm_format_double(buf, sizeof buf, -INFINITY);
  CHECK(strcmp(buf, "-inf") == 0);
  /* the smallest subnormals (the widest rounding intervals), then random doubles:
   * any bits, subnormals, and the plain range 1e-6 .. 1e21 */
  for (uint64_t t = 1; t < 4096; t++) {
    double v;
    memcpy(&v, &t, sizeof v);
    check_one(v);
  }
  for (long i = 0; i < 100000; i++) {
    uint64_t u = next();
    if (i % 3 == 1)
      u &= 0x800fffffffffffffULL;
    else if (i % 3 == 2)
      u = (u & 0x800fffffffffffffULL) | ((uint64_t)(1003 + u % 80) << 52);
    double v;
    memcpy(&v, &u, sizeof v);
    if (isfinite(v))
      check_one(v);
  }
  return check_summary("test_dtoa");
}
