/* csv.h: CSV output with provenance, written atomically.
 *
 * A file is written to a temporary name in its folder and renamed onto the
 * target only by shm_csv_close; shm_csv_abort (or an error) removes it, so a
 * failed run leaves no partial file. Standard output (path NULL or "-") is
 * written as it goes. Numbers are written in the shortest form that reads
 * back to the same double. */
#ifndef SHIMMY_CSV_H
#define SHIMMY_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "shimmy/params.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct shm_csv shm_csv;

shm_csv *shm_csv_open(const char *path, shm_error *err);

/* A writer on an open stream f, written as it goes like standard output
 * (each row reaches f as it ends); shm_csv_close flushes f but does not
 * close it. For a file appended to row by row (a resumable study). */
shm_csv *shm_csv_open_stream(FILE *f, shm_error *err);

/* A '#' comment line (printf-style). */
void shm_csv_comment(shm_csv *csv, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Provenance comments: program version, model, every parameter (display
 * units, with its source), and `settings` (e.g. "method=dopri5 rtol=1e-08"). */
void shm_csv_provenance(shm_csv *csv, const char *command, const shm_params *ps,
                        const char *settings);

/* Fields of the current row; shm_csv_end_row ends it. A number that is not
 * finite is written as an empty field, and -0 as 0. */
void shm_csv_str(shm_csv *csv, const char *s);
void shm_csv_num(shm_csv *csv, double v);
/* n numbers in a row (the same as n shm_csv_num, with one check for room). */
void shm_csv_nums(shm_csv *csv, const double *v, size_t n);
void shm_csv_int(shm_csv *csv, long v);
void shm_csv_end_row(shm_csv *csv);

/* A header row from n names. */
void shm_csv_header(shm_csv *csv, size_t n, const char *const *names);

/* Flush (for streaming to a terminal or pipe). */
void shm_csv_flush(shm_csv *csv);

/* Finish: flush, check for write errors, rename into place. Frees csv. */
shm_status shm_csv_close(shm_csv *csv, shm_error *err);

/* Discard: remove the temporary file. Frees csv; NULL-safe. */
void shm_csv_abort(shm_csv *csv);

/* The shortest decimal that reads back as v (closest to v among those);
 * plain notation from 1e-6 to 1e21, exponent form (1.5e-7, 1e+21) outside;
 * buf needs 32 bytes (the longest text is 25). Zero is "0" whatever its sign;
 * non-finite values are written as "nan"/"inf"/"-inf" (a CSV field gets
 * nothing for them: shm_csv_num). */
void shm_format_double(char *buf, size_t len, double v);

/* The parameter table of ps (the CSV of `shimmy params`; path NULL or "-":
 * standard output): a comment with the version and the model, then the
 * columns name, value (display units), unit, source (default, derived,
 * FILE:LINE or --set), range (valid values in interval notation, e.g.
 * "(0; 90)", "> 0", "any"), symbol, description, a row per parameter in the model's order. */
shm_status shm_params_write_csv(const shm_params *ps, const char *path, shm_error *err);

/* A parameter's valid range: interval notation where both ends are bounded
 * ("[-90; 90]"), a comparison where one is ("> 0", "<= 5"), "any" where
 * none is: no "inf" in a CSV. */
void shm_param_range_text(const shm_param_info *pi, char *buf, size_t n);

/* The description of a model (`shimmy models --model NAME`): a comment with
 * the model's name and description, then the columns kind (state,
 * parameter, output, switching, nonlinearity), name, unit (display unit for
 * a parameter, the input's unit for a nonlinearity), default (parameters),
 * range (parameters), role (the role it plays, model.h shm_role, with "
 * (sign -1)" where the model stores the negative), description. */
shm_status shm_model_write_csv(const shm_model *m, const char *path, shm_error *err);

/* Atomic output of any file: open a temporary sibling of `path` for writing
 * and later commit (rename) or discard it. A `path` that exists and is
 * neither a regular file nor a folder (/dev/null, a pipe, a terminal) is
 * written directly: it cannot be replaced, and must not be. */
typedef struct {
  char path[1024];
  char tmp[1040];
  FILE *f;
  int direct;    /* writing to path itself (not a regular file) */
  int temp_slot; /* its entry in the registry of temporaries, 0: none */
} shm_atomic_file;

shm_status shm_atomic_open(shm_atomic_file *af, const char *path, const char *mode,
                           shm_error *err);
/* The same without a stream, for writers that open a file by name (PLplot):
 * the file to write is shm_atomic_name(af), then commit or discard. */
shm_status shm_atomic_reserve(shm_atomic_file *af, const char *path, shm_error *err);
const char *shm_atomic_name(const shm_atomic_file *af);
shm_status shm_atomic_commit(shm_atomic_file *af, shm_error *err);
void shm_atomic_discard(shm_atomic_file *af);

/* Temporaries on a signal. Every temporary file of shm_atomic_* is in a
 * process-wide registry from its creation to its commit or discard; a folder
 * being filled for a later rename (a report's DIR.tmp-XXXXXX) is added with
 * shm_temp_register_dir (it stays listed: once renamed or removed there is
 * nothing of that name left to remove). shm_temp_cleanup, for a signal
 * handler (async-signal-safe: system calls only), removes them all and
 * finishes a commit already under way (its file is complete), so that no
 * half-written output is left and an older file of the name stays intact. */
void shm_temp_register_dir(const char *path);
void shm_temp_cleanup(void);

#ifdef __cplusplus
}
#endif
#endif
