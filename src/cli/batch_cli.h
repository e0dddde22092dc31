/* batch_cli.h: what `shimmy batch` (cmd_batch.c) is made of besides the
 * study: the gears it runs (batch_gears.c: a gear file or the samples of a
 * tolerance study) and its output (batch_output.c: the CSV streamed row by
 * row, resumed after an interruption, and the tolerance summary). */
#ifndef SHIMMY_CLI_BATCH_H
#define SHIMMY_CLI_BATCH_H

#include <stddef.h>

#include "cli.h"
#include "shimmy/sample.h"
#include "shimmy/study_batch.h"

#define BATCH_MAX_COLS 64

/* The gears as a table of parameter values: a row per gear, a column per
 * parameter given. */
typedef struct {
  size_t n_rows, n_cols;
  size_t col[BATCH_MAX_COLS];
  double *value;    /* [n_rows * n_cols] display, NAN empty or bad */
  char **id;        /* [n_rows] */
  char **bad;       /* [n_rows] the first bad cell's message, or NULL */
} batch_gears;

void batch_gears_free(batch_gears *t);
/* --gears FILE: a header of parameter names (and an optional id column),
 * a row per gear; a bad cell rejects its row with a message. CLI_OK or the
 * printed error's code. */
int batch_read_gears(const shm_model *m, const char *path, batch_gears *t);
/* --sample N --dist ...: the sampled values as a gear table (dist[] gets
 * the distributions, *n_dist their number). */
int batch_sample_gears(const shm_model *m, const cli_args *args, long n, batch_gears *t,
                       shm_dist *dist, size_t *n_dist);

/* The study's per-gear callback: the gear's row into csv. */
typedef struct {
  shm_csv *csv;
  const shm_params *ps;
  const shm_batch_options *o;
  const char *const *ids;
} batch_stream;
int batch_stream_gear(void *user, const shm_batch_result *r, size_t gear);
/* The tolerance study's summary of a --sample run: --summary FILE (or the
 * probability of shimmy on standard error) and the ranking figure --plot.
 * notes: the seed's and the distributions' lines of the summary's CSV. */
int batch_summary(const shm_batch_result *r, const shm_batch_options *o, const shm_params *ps,
                  const char *summary, const char *plot, const char *const *notes,
                  size_t n_notes);

#endif
