/* resume.h: a command's CSV streamed so that a killed run can be resumed.
 *
 * With --out FILE the rows go into FILE.part as they are computed, and
 * FILE.part is renamed to FILE at the end. With --resume, a FILE.part left
 * by a killed run is continued: its head (provenance, settings, columns)
 * must be byte for byte the head this run writes; its whole items (an item:
 * rows_per_item lines, e.g. a point's rows of every start) are kept, a
 * partial one is cut, and the command computes only the items after them,
 * so that the final file is that of an uninterrupted run. Without --out (or
 * --out -) the CSV goes to standard output and there is nothing to resume. */
#ifndef SHIMMY_CLI_RESUME_H
#define SHIMMY_CLI_RESUME_H

#include <stddef.h>
#include <stdio.h>

#include "shimmy/csv.h"

typedef struct {
  char part[1100]; /* FILE.part; "" for standard output */
  FILE *f;
  shm_csv *csv;    /* the rows go here */
  size_t done;     /* items already in FILE.part (resumed) */
} cli_stream;

/* The text write_head(csv, user) writes (NULL if memory runs out). */
char *cli_head_text(void (*write_head)(shm_csv *csv, const void *user), const void *user,
                    size_t *len);

/* Open the stream of --out `out` (see above) and write the head (unless
 * resuming): head is the text cli_head_text gave. Returns CLI_OK, or the
 * error (reported) naming the file. */
int cli_stream_open(cli_stream *s, const char *out, int resume, const char *head,
                    size_t head_len, size_t n_items, size_t rows_per_item);

/* End the stream: with ok (the run succeeded, rc CLI_OK), close it and move
 * FILE.part to `out`; else drop the rows not yet flushed and leave FILE.part
 * for --resume. Returns rc, or the error (reported) of closing. */
int cli_stream_close(cli_stream *s, const char *out, int rc);

#endif
