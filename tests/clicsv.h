/* clicsv.h: run a shimmy command and read the CSV it writes, for the study
 * tests that check a library study against what the command line writes
 * for the same arguments (the numbers are shortest round-trip decimals, so
 * strtod gives back the exact doubles).
 *
 *   clicsv *t = clicsv_run("%s eig --sweep V=5:85:17", shimmy);
 *   long c = clicsv_col(t, "max_re");
 *   double v = clicsv_num(t, row, c);   // NAN for an empty field
 *   clicsv_free(t);
 *
 * '#' lines are skipped; the first other line is the header. Fields are
 * plain or double-quoted ("" inside quotes is a quote). */
#ifndef SHIMMY_TEST_CLICSV_H
#define SHIMMY_TEST_CLICSV_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  size_t n_cols, n_rows;
  char **head;   /* [n_cols] */
  char **cell;   /* [n_rows * n_cols] */
  char *text;    /* the storage the strings point into */
} clicsv;

/* Split line in place at commas outside quotes; returns the field count. */
static size_t clicsv_split_(char *line, char ***out) {
  size_t n = 0, cap = 16;
  char **f = malloc(cap * sizeof *f);
  char *r = line, *w = line;
  for (;;) {
    if (n == cap)
      f = realloc(f, (cap *= 2) * sizeof *f);
    f[n++] = w;
    int quoted = 0, end = 0;
    if (*r == '"') {
      quoted = 1;
      r++;
    }
    for (;;) {
      if (*r == '\0') {
        end = 1;
        break;
      }
      if (quoted && *r == '"') {
        if (r[1] == '"') {
          *w++ = '"';
          r += 2;
          continue;
        }
        quoted = 0;
        r++;
        continue;
      }
      if (!quoted && *r == ',') {
        r++;
        *w++ = '\0';
        break;
      }
      *w++ = *r++;
    }
    if (end) {
      *w = '\0';
      break;
    }
  }
  *out = f;
  return n;
}

static void clicsv_free(clicsv *t) {
  if (!t)
    return;
  free(t->head);
  free(t->cell);
  free(t->text);
  free(t);
}

/* Read a CSV from a stream; NULL if it has no header. */
static clicsv *clicsv_read(FILE *in) {
  size_t len = 0, cap = 1 << 16;
  char *text = malloc(cap);
  for (size_t got; (got = fread(text + len, 1, cap - len - 1, in)) > 0;)
    if ((len += got) + 1 == cap)
      text = realloc(text, cap *= 2);
  text[len] = '\0';
  clicsv *t = calloc(1, sizeof *t);
  t->text = text;
  size_t cells_cap = 0;
  for (char *line = text; line && *line;) {
    char *nl = strchr(line, '\n');
    if (nl)
      *nl = '\0';
    if (nl && nl > line && nl[-1] == '\r')
      nl[-1] = '\0';
    char *next = nl ? nl + 1 : NULL;
    if (line[0] != '#' && line[0] != '\0') {
      char **f;
      size_t n = clicsv_split_(line, &f);
      if (!t->head) {
        t->head = f;
        t->n_cols = n;
      } else {
        if ((t->n_rows + 1) * t->n_cols > cells_cap) {
          cells_cap = cells_cap ? 2 * cells_cap : 64 * t->n_cols;
          t->cell = realloc(t->cell, cells_cap * sizeof *t->cell);
        }
        for (size_t j = 0; j < t->n_cols; j++)
          t->cell[t->n_rows * t->n_cols + j] = j < n ? f[j] : (char *)"";
        t->n_rows++;
        free(f);
      }
    }
    line = next;
  }
  if (!t->head) {
    clicsv_free(t);
    return NULL;
  }
  return t;
}

/* Run the command (printf-style; its CSV on standard output, so give no
 * --out) and read what it writes; NULL if it fails or writes no CSV. */
static clicsv *clicsv_run(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
static clicsv *clicsv_run(const char *fmt, ...) {
  char cmd[4096];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(cmd, sizeof cmd, fmt, ap);
  va_end(ap);
  FILE *p = popen(cmd, "r");
  if (!p)
    return NULL;
  clicsv *t = clicsv_read(p);
  if (pclose(p) != 0) {
    fprintf(stderr, "clicsv: '%s' failed\n", cmd);
    clicsv_free(t);
    return NULL;
  }
  return t;
}

/* The column named `name`, or -1. */
static long clicsv_col(const clicsv *t, const char *name) {
  for (size_t j = 0; t && j < t->n_cols; j++)
    if (strcmp(t->head[j], name) == 0)
      return (long)j;
  return -1;
}

static const char *clicsv_str(const clicsv *t, size_t row, long col) {
  if (!t || col < 0 || (size_t)col >= t->n_cols || row >= t->n_rows)
    return "";
  return t->cell[row * t->n_cols + (size_t)col];
}

/* The cell as a number: NAN if empty or not a number. */
static double clicsv_num(const clicsv *t, size_t row, long col) {
  const char *s = clicsv_str(t, row, col);
  char *end;
  const double v = strtod(s, &end);
  return (*s && !*end) ? v : NAN;
}

#endif
