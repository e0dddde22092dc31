/* csv.c: CSV writer with provenance and atomic commit. */
#include "shimmy/csv.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Rows are laid out in buf and handed to stdio a block at a time: a
 * fputs/fputc per field and separator cost more than formatting the number
 * (callgrind: ~190 instructions a field). The block is small on purpose:
 * each fresh 4 KiB page a process touches costs about as much as a write()
 * of it here, so a large buffer is slower than a few more system calls. */
#define CSV_BUF 16384
#define NUM_MAX 32 /* room for a number (dtoa.cc: the text is <= 25 characters) */

struct shm_csv {
  shm_atomic_file af;
  FILE *out;
  int to_stdout;
  int fields; /* fields written in the current row */
  int write_errno; /* the first failed write() to the file, or 0 */
  size_t len; /* bytes waiting in buf */
  char buf[CSV_BUF];
};

/* Implemented in dtoa.cc (std::to_chars, shortest round-trip): the text of a
 * finite v into buf[32], without a terminating zero; its length, or -1. */
int shm_dtoa_shortest(double v, char *buf);

/* The text of v into p[NUM_MAX] (no terminating zero); its length. */
static size_t format_double(char *p, double v) {
  if (!isfinite(v)) {
    const char *s = isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    const size_t n = strlen(s);
    memcpy(p, s, n);
    return n;
  }
  const int n = shm_dtoa_shortest(v, p);
  return n >= 0 ? (size_t)n : (size_t)snprintf(p, NUM_MAX, "%.17g", v);
}

void shm_format_double(char *buf, size_t len, double v) {
  char num[NUM_MAX];
  const size_t n = format_double(num, v);
  snprintf(buf, len, "%.*s", (int)n, num);
}

/* The temporary sibling of path, created (fd into *fd), or for a path that
 * exists and is neither a regular file nor a folder, nothing (*fd = -1,
 * af->direct). A folder fails at the rename (shm_csv_open refuses it first). */
static shm_status atomic_create(shm_atomic_file *af, const char *path, int *fd,
                                shm_error *err) {
  memset(af, 0, sizeof *af);
  *fd = -1;
  if (strlen(path) >= sizeof af->path)
    return shm_error_set(err, SHM_EINVAL, "%s: path too long", path);
  snprintf(af->path, sizeof af->path, "%s", path);
  struct stat sb;
  if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode) && !S_ISDIR(sb.st_mode)) {
    af->direct = 1;
    return SHM_OK;
  }
  snprintf(af->tmp, sizeof af->tmp, "%s.tmpXXXXXX", path);
  *fd = mkstemp(af->tmp);
  if (*fd < 0) {
    af->tmp[0] = '\0';
    return shm_error_set(err, SHM_EIO, "%s: cannot create the file (%s)", path, strerror(errno));
  }
  return SHM_OK;
}

shm_status shm_atomic_open(shm_atomic_file *af, const char *path, const char *mode,
                           shm_error *err) {
  int fd;
  const shm_status st = atomic_create(af, path, &fd, err);
  if (st != SHM_OK)
    return st;
  if (af->direct) {
    af->f = fopen(path, mode);
    if (!af->f)
      return shm_error_set(err, SHM_EIO, "%s: cannot open (%s)", path, strerror(errno));
    return SHM_OK;
  }
  af->f = fdopen(fd, mode);
  if (!af->f) {
    close(fd);
    remove(af->tmp);
    af->tmp[0] = '\0';
    return shm_error_set(err, SHM_EIO, "%s: cannot open the file (%s)", path, strerror(errno));
  }
  return SHM_OK;
}

shm_status shm_atomic_reserve(shm_atomic_file *af, const char *path, shm_error *err) {
  int fd;
  const shm_status st = atomic_create(af, path, &fd, err);
  if (st == SHM_OK && fd >= 0)
    close(fd);
  return st;
}

const char *shm_atomic_name(const shm_atomic_file *af) { return af->direct ? af->path : af->tmp; }

shm_status shm_atomic_commit(shm_atomic_file *af, shm_error *err) {
  if (af->f) {
    const int bad = ferror(af->f) != 0;
    const int cl = fclose(af->f);
    af->f = NULL;
    if (bad || cl != 0) {
      if (af->tmp[0])
        remove(af->tmp);
      af->tmp[0] = '\0';
      return shm_error_set(err, SHM_EIO, "%s: write error", af->path);
    }
  }
  if (af->direct || !af->tmp[0])
    return SHM_OK;
  /* mkstemp creates mode 0600; give the file the usual permissions. */
  (void)chmod(af->tmp, 0644);
  /* An older file of that name goes first: rename() over an existing file
   * makes ext4 (auto_da_alloc) start writing the new one's data out within
   * the call, ~0.6 ms of the benchmark's ~8 ms (strace -T: 1.0-1.4 ms
   * against 0.4-0.5 ms for unlink + rename). The old file is only removed
   * once the new one is complete, so a failed run still leaves it intact;
   * only between these two calls is there no file of that name (and should
   * the rename then fail, none at all). */
  if (unlink(af->path) != 0 && errno != ENOENT && errno != EISDIR) { /* a folder: rename fails */
    const int e = errno;
    remove(af->tmp);
    af->tmp[0] = '\0';
    return shm_error_set(err, SHM_EIO, "%s: cannot replace the file (%s)", af->path,
                         strerror(e));
  }
  if (rename(af->tmp, af->path) != 0) {
    const int e = errno;
    remove(af->tmp);
    af->tmp[0] = '\0';
    return shm_error_set(err, SHM_EIO, "%s: cannot rename into place (%s)", af->path,
                         strerror(e));
  }
  af->tmp[0] = '\0';
  return SHM_OK;
}

void shm_atomic_discard(shm_atomic_file *af) {
  if (af->f) {
    fclose(af->f);
    af->f = NULL;
  }
  if (af->tmp[0]) {
    remove(af->tmp);
    af->tmp[0] = '\0';
  }
}

shm_csv *shm_csv_open(const char *path, shm_error *err) {
  /* malloc, not calloc: clearing buf would touch its pages for nothing. */
  shm_csv *csv = malloc(sizeof *csv);
  if (csv) {
    csv->out = NULL;
    csv->to_stdout = 0;
    csv->fields = 0;
    csv->write_errno = 0;
    csv->len = 0;
    csv->af.f = NULL;
    csv->af.tmp[0] = '\0';
  }
  if (!csv) {
    shm_error_set(err, SHM_ENOMEM, "out of memory");
    return NULL;
  }
  if (!path || strcmp(path, "-") == 0) {
    csv->out = stdout;
    csv->to_stdout = 1;
    return csv;
  }
  struct stat sb;
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) {
    free(csv);
    shm_error_set(err, SHM_EINVAL, "%s: is a folder", path);
    return NULL;
  }
  if (shm_atomic_open(&csv->af, path, "w", err) != SHM_OK) {
    free(csv);
    return NULL;
  }
  csv->out = csv->af.f;
  return csv;
}

shm_csv *shm_csv_open_stream(FILE *f, shm_error *err) {
  shm_csv *csv = shm_csv_open(NULL, err);
  if (csv)
    csv->out = f;
  return csv;
}

/* Hand the bytes waiting in buf on: to stdio for standard output (which
 * buffers it as it would any output); to a file in one write(), after what
 * stdio holds of it (the comments). Through stdio's 4 KiB buffer a block
 * took two write() calls (4 KiB, then 12 KiB): 61 for the benchmark's CSV
 * instead of 16. */
static void spill(shm_csv *csv) {
  if (!csv->len)
    return;
  if (csv->to_stdout) {
    fwrite(csv->buf, 1, csv->len, csv->out);
  } else if (fflush(csv->out) != 0) {
    csv->write_errno = errno ? errno : EIO;
  } else {
    const int fd = fileno(csv->out);
    for (size_t done = 0; done < csv->len && !csv->write_errno;) {
      const ssize_t w = write(fd, csv->buf + done, csv->len - done);
      if (w > 0)
        done += (size_t)w;
      else if (w < 0 && errno != EINTR)
        csv->write_errno = errno;
    }
  }
  csv->len = 0;
}

/* Room for n more bytes at buf + len (n <= CSV_BUF). */
static char *room(shm_csv *csv, size_t n) {
  if (csv->len + n > sizeof csv->buf)
    spill(csv);
  return csv->buf + csv->len;
}

static void put(shm_csv *csv, const char *s, size_t n) {
  if (n > sizeof csv->buf) {
    spill(csv);
    fwrite(s, 1, n, csv->out);
    return;
  }
  memcpy(room(csv, n), s, n);
  csv->len += n;
}

static void put_char(shm_csv *csv, char c) {
  *room(csv, 1) = c;
  csv->len++;
}

void shm_csv_comment(shm_csv *csv, const char *fmt, ...) {
  spill(csv);
  va_list ap;
  va_start(ap, fmt);
  fputs("# ", csv->out);
  vfprintf(csv->out, fmt, ap);
  fputc('\n', csv->out);
  va_end(ap);
}

void shm_csv_provenance(shm_csv *csv, const char *command, const shm_params *ps,
                        const char *settings) {
  const shm_model *m = ps->model;
  shm_csv_comment(csv, "shimmy %s %s", shm_version(), command);
  shm_csv_comment(csv, "model: %s", m->name);
  for (size_t i = 0; i < m->n_params; i++) {
    char num[32];
    shm_format_double(num, sizeof num, shm_param_to_display(m, i, ps->value[i]));
    shm_csv_comment(csv, "param %s = %s %s (%s)", m->params[i].name, num, m->params[i].unit,
                    ps->source[i]);
  }
  if (settings && *settings)
    shm_csv_comment(csv, "settings: %s", settings);
}

static void sep(shm_csv *csv) {
  if (csv->fields++)
    put_char(csv, ',');
}

void shm_csv_str(shm_csv *csv, const char *s) {
  sep(csv);
  if (strpbrk(s, ",\"\n")) {
    put_char(csv, '"');
    for (; *s; s++) {
      if (*s == '"')
        put_char(csv, '"');
      put_char(csv, *s);
    }
    put_char(csv, '"');
  } else {
    put(csv, s, strlen(s));
  }
}

void shm_csv_num(shm_csv *csv, double v) {
  char *p = room(csv, 1 + NUM_MAX);
  if (csv->fields++)
    *p++ = ',';
  p += format_double(p, v);
  csv->len = (size_t)(p - csv->buf);
}

void shm_csv_nums(shm_csv *csv, const double *v, size_t n) {
  for (size_t done = 0; done < n;) {
    /* room for as many as the block holds at once */
    const size_t per = 1 + NUM_MAX, fit = sizeof csv->buf / per;
    const size_t m = n - done < fit ? n - done : fit;
    char *p = room(csv, m * per);
    for (size_t i = 0; i < m; i++) {
      if (csv->fields++)
        *p++ = ',';
      p += format_double(p, v[done + i]);
    }
    csv->len = (size_t)(p - csv->buf);
    done += m;
  }
}

void shm_csv_int(shm_csv *csv, long v) {
  char num[24];
  sep(csv);
  put(csv, num, (size_t)snprintf(num, sizeof num, "%ld", v));
}

void shm_csv_end_row(shm_csv *csv) {
  put_char(csv, '\n');
  csv->fields = 0;
  /* Standard output gets each row as it ends, as stdio would have had it. */
  if (csv->to_stdout)
    spill(csv);
}

void shm_csv_header(shm_csv *csv, size_t n, const char *const *names) {
  for (size_t i = 0; i < n; i++)
    shm_csv_str(csv, names[i]);
  shm_csv_end_row(csv);
}

void shm_csv_flush(shm_csv *csv) {
  spill(csv);
  fflush(csv->out);
}

shm_status shm_csv_close(shm_csv *csv, shm_error *err) {
  shm_status st = SHM_OK;
  spill(csv);
  if (csv->to_stdout) {
    if (fflush(csv->out) != 0 || ferror(csv->out))
      st = shm_error_set(err, SHM_EIO, "%s: write error",
                         csv->out == stdout ? "standard output" : "stream");
  } else if (csv->write_errno) {
    shm_atomic_discard(&csv->af);
    st = shm_error_set(err, SHM_EIO, "%s: write error (%s)", csv->af.path,
                       strerror(csv->write_errno));
  } else {
    st = shm_atomic_commit(&csv->af, err);
  }
  free(csv);
  return st;
}

void shm_csv_abort(shm_csv *csv) {
  if (!csv)
    return;
  if (csv->to_stdout) {
    spill(csv);
    fflush(csv->out);
  }
  else
    shm_atomic_discard(&csv->af);
  free(csv);
}
