/* batch_output.c: the output of `shimmy batch`: the CSV streamed a row per
 * gear as the study finishes it, resumed from FILE.part after an
 * interruption (--resume), and the summary of a tolerance study. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "batch_cli.h"
#include "plot_ranking.h"

int batch_stream_gear(void *user, const shm_batch_result *r, size_t gear) {
  batch_stream *s = user;
  shm_batch_csv_gear(s->csv, r, s->ps, s->o, s->ids, gear);
  return 0;
}

/* The head this run writes, as text (for --resume's check). */
char *batch_head_text(const shm_batch_result *r, const shm_params *ps,
                      const shm_batch_options *o, size_t *len) {
  char *buf = NULL;
  FILE *mem = open_memstream(&buf, len);
  if (!mem)
    return NULL;
  shm_error err;
  shm_csv *csv = shm_csv_open_stream(mem, &err);
  if (csv) {
    shm_batch_csv_head(csv, r, ps, o);
    shm_csv_close(csv, &err);
  }
  fclose(mem);
  return buf;
}

/* --resume: the rows of FILE.part already written after a head equal to
 * this run's; the file is cut after the last whole row. */
int batch_resume_rows(const char *part, const char *head, size_t head_len, size_t n_gears,
                      size_t *done) {
  *done = 0;
  FILE *f = fopen(part, "r");
  if (!f)
    return CLI_OK; /* nothing to resume: start afresh */
  char *text = NULL;
  size_t cap = 0, len = 0;
  for (;;) {
    if (len + 65536 > cap) {
      char *nt = realloc(text, cap = 2 * cap + 65536);
      if (!nt) {
        free(text);
        fclose(f);
        return cli_error(CLI_FAIL, "--resume: out of memory");
      }
      text = nt;
    }
    const size_t got = fread(text + len, 1, cap - len, f);
    len += got;
    if (got == 0)
      break;
  }
  fclose(f);
  int rc = CLI_OK;
  if (len < head_len || memcmp(text, head, head_len) != 0) {
    rc = cli_error(CLI_USAGE, "--resume: %s was written by a different run (its provenance, "
                              "settings or columns differ): remove it or leave out --resume",
                   part);
  } else {
    size_t end = head_len;
    for (size_t k = head_len; k < len; k++)
      if (text[k] == '\n') {
        ++*done;
        end = k + 1;
      }
    if (*done > n_gears)
      rc = cli_error(CLI_USAGE, "--resume: %s has more rows than there are gears", part);
    else if (truncate(part, (off_t)end) != 0)
      rc = cli_error(CLI_FAIL, "--resume: %s: cannot cut the partial row (%s)", part,
                     strerror(errno));
  }
  free(text);
  return rc;
}

int batch_summary(const shm_batch_result *r, const shm_batch_options *o, const shm_params *ps,
                  const char *summary, const char *plot, const char *const *notes,
                  size_t n_notes) {
  shm_tolerance_summary s;
  shm_error err;
  if (shm_tolerance_summarize(r, o, 1.959963984540054, &s, &err) != SHM_OK) /* 95 % */
    return cli_report(&err);
  if (summary && shm_tolerance_write_csv(&s, r, ps, notes, n_notes, summary, &err) != SHM_OK)
    return cli_report(&err);
  if (!summary)
    fprintf(stderr, "shimmy: p_shimmy = %g (95%% Wilson %g ... %g), %zu of %zu\n", s.p, s.p_lo,
            s.p_hi, s.n_unstable, s.n);
  return plot ? cli_plot_ranking(&s, ps, plot) : CLI_OK;
}
