/* batch_gears.c: the gears of `shimmy batch`: a CSV of gears (--gears) or
 * the samples of a tolerance study (--sample, --dist, --lhs, --seed). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch_cli.h"

void batch_gears_free(batch_gears *t) {
  for (size_t i = 0; i < t->n_rows; i++) {
    free(t->id[i]);
    free(t->bad[i]);
  }
  free(t->id);
  free(t->bad);
  free(t->value);
}

/* Split a line at commas (no quoting in a gear file) into f[], trimming blanks. */
static size_t split(char *line, char **f, size_t max) {
  size_t n = 0;
  for (char *p = line, *tok; n < max && (tok = strsep(&p, ",")) != NULL;) {
    while (*tok == ' ' || *tok == '\t')
      tok++;
    char *e = tok + strlen(tok);
    while (e > tok && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n'))
      *--e = '\0';
    f[n++] = tok;
  }
  return n;
}

/* --gears FILE: a header of parameter names (and an optional id column),
 * then a gear a row. Bad cells mark their row (reported later by row and
 * column), a bad header stops with exit 2. */
int batch_read_gears(const shm_model *m, const char *path, batch_gears *t) {
  memset(t, 0, sizeof *t);
  FILE *f = fopen(path, "r");
  if (!f)
    return cli_error(CLI_USAGE, "--gears %s: cannot open (%s)", path, strerror(errno));
  char line[8192];
  char *fld[BATCH_MAX_COLS + 1];
  long id_col = -1;
  size_t n_fields = 0, lineno = 0, cap = 0;
  int rc = CLI_OK, have_header = 0;
  while (rc == CLI_OK && fgets(line, sizeof line, f)) {
    lineno++;
    if (line[0] == '#' || strspn(line, " \t\r\n") == strlen(line))
      continue;
    const size_t n = split(line, fld, BATCH_MAX_COLS + 1);
    if (!have_header) {
      if (n > BATCH_MAX_COLS) {
        rc = cli_error(CLI_USAGE, "--gears %s: at most %d columns", path, BATCH_MAX_COLS);
        break;
      }
      n_fields = n;
      for (size_t j = 0; j < n && rc == CLI_OK; j++) {
        if (strcmp(fld[j], "id") == 0 && id_col < 0) {
          id_col = (long)j;
          continue;
        }
        size_t idx;
        shm_error err;
        if (shm_params_lookup(m, fld[j], "--gears", &idx, &err) != SHM_OK)
          rc = cli_error(CLI_USAGE, "%s: line %zu, column %zu: %s", path, lineno, j + 1, err.msg);
        else
          t->col[t->n_cols++] = idx;
      }
      have_header = 1;
      continue;
    }
    if (t->n_rows == cap) {
      cap = cap ? 2 * cap : 64;
      double *nv = realloc(t->value, cap * (t->n_cols ? t->n_cols : 1) * sizeof *nv);
      char **ni = realloc(t->id, cap * sizeof *ni), **nb = ni ? realloc(t->bad, cap * sizeof *nb) : NULL;
      if (nv)
        t->value = nv;
      if (ni)
        t->id = ni;
      if (nb)
        t->bad = nb;
      if (!nv || !ni || !nb) {
        rc = cli_error(CLI_FAIL, "--gears %s: out of memory", path);
        break;
      }
    }
    const size_t i = t->n_rows++;
    char msg[400] = "";
    char num[32];
    snprintf(num, sizeof num, "%zu", i + 1);
    t->id[i] = strdup(id_col >= 0 && (size_t)id_col < n ? fld[id_col] : num);
    if (n != n_fields)
      snprintf(msg, sizeof msg, "%zu fields, the header has %zu (line %zu)", n, n_fields,
               lineno);
    for (size_t j = 0, c = 0; j < n_fields; j++) {
      if ((long)j == id_col)
        continue;
      double v = NAN;
      if (j < n && fld[j][0] && shm_parse_double(fld[j], &v) != 0 && !msg[0]) {
        snprintf(msg, sizeof msg, "column %s: '%s' is not a number (line %zu)",
                 m->params[t->col[c]].name, fld[j], lineno);
        v = NAN;
      }
      t->value[i * t->n_cols + c++] = v;
    }
    t->bad[i] = msg[0] ? strdup(msg) : NULL;
  }
  fclose(f);
  if (rc == CLI_OK && t->n_rows == 0)
    rc = cli_error(CLI_USAGE, "--gears %s: no gears (a header line, then a gear a row)", path);
  return rc;
}

/* --sample N --dist ...: the sampled values as a gear table. */
int batch_sample_gears(const shm_model *m, const cli_args *args, long n, batch_gears *t,
                       shm_dist *dist, size_t *n_dist) {
  memset(t, 0, sizeof *t);
  *n_dist = 0;
  shm_error err;
  for (size_t a = 0; a < args->n; a++) {
    if (strcmp(args->name[a], "dist") != 0)
      continue;
    if (*n_dist == BATCH_MAX_COLS)
      return cli_error(CLI_USAGE, "--dist: at most %d", BATCH_MAX_COLS);
    if (shm_dist_parse(m, args->value[a], "--dist", &dist[*n_dist], &err) != SHM_OK)
      return cli_report(&err);
    t->col[*n_dist] = dist[*n_dist].param;
    ++*n_dist;
  }
  if (*n_dist == 0)
    return cli_error(CLI_USAGE, "batch: --sample needs at least one --dist NAME=KIND:A:B");
  long seed = 1;
  int rc = cli_get_long(args, "seed", 1, 0, 0x7fffffffffffffffL, &seed);
  if (rc != CLI_OK)
    return rc;
  t->n_rows = (size_t)n;
  t->n_cols = *n_dist;
  t->value = malloc((size_t)n * *n_dist * sizeof *t->value);
  t->id = calloc((size_t)n, sizeof *t->id);
  t->bad = calloc((size_t)n, sizeof *t->bad);
  if (!t->value || !t->id || !t->bad)
    return cli_error(CLI_FAIL, "batch: out of memory");
  if (shm_sample_draw(dist, *n_dist, (size_t)n, (uint64_t)seed, cli_get(args, "lhs") != NULL,
                      t->value, &err) != SHM_OK)
    return cli_report(&err);
  for (size_t i = 0; i < (size_t)n; i++) {
    char num[32];
    snprintf(num, sizeof num, "%zu", i + 1);
    t->id[i] = strdup(num);
  }
  return CLI_OK;
}
