/* bench_dtoa.c: the time to format a number as the CSV writer does
 * (shortest round-trip digits, src/output/dtoa.cc, straight into a buffer
 * as csv.c lays out its rows; shm_format_double adds a copy through
 * snprintf).
 *
 *   bench_dtoa FILE.csv [REPEAT]
 *
 * Reads every number of the CSV's data rows (e.g. the simulation
 * benchmark's 28 007), formats them all REPEAT times (default 500) and
 * prints the mean time a number. docs/benchmarks.md quotes it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The library's digit writer (as src/output/csv.c declares it): the text
 * of a finite v into buf[32] without a terminating zero, its length. */
int shm_dtoa_shortest(double v, char *buf);

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: bench_dtoa FILE.csv [REPEAT]\n");
    return 2;
  }
  FILE *f = fopen(argv[1], "r");
  const long reps = argc > 2 ? atol(argv[2]) : 500;
  if (!f || reps < 1) {
    fprintf(stderr, "bench_dtoa: cannot read '%s' or bad repeat count\n", argv[1]);
    return 2;
  }
  size_t n = 0, cap = 1 << 16;
  double *v = malloc(cap * sizeof *v);
  char line[8192];
  int header = 1;
  while (v && fgets(line, sizeof line, f)) {
    if (line[0] == '#')
      continue;
    if (header) { /* the column names */
      header = 0;
      continue;
    }
    for (char *p = line;;) {
      char *e;
      const double x = strtod(p, &e);
      if (e == p)
        break;
      if (n == cap) {
        double *w = realloc(v, 2 * cap * sizeof *v);
        if (!w)
          break;
        v = w;
        cap *= 2;
      }
      v[n++] = x;
      p = *e == ',' ? e + 1 : e;
    }
  }
  fclose(f);
  if (!v || n == 0) {
    fprintf(stderr, "bench_dtoa: no numbers in '%s'\n", argv[1]);
    free(v);
    return 2;
  }
  char buf[64];
  size_t total = 0;
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (long r = 0; r < reps; r++)
    for (size_t i = 0; i < n; i++) {
      total += (size_t)shm_dtoa_shortest(v[i], buf);
    }
  clock_gettime(CLOCK_MONOTONIC, &b);
  const double t = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
  printf("numbers %zu repeat %ld ns_per_number %.1f (check %zu)\n", n, reps,
         1e9 * t / (double)reps / (double)n, total);
  free(v);
  return 0;
}
