/* csv.c: CSV writer with provenance and atomic commit. */
#include "shimmy/csv.h"
#include "shimmy/plausible.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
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

/* The text of v into p[NUM_MAX] (no terminating zero); its length. Zero of
 * either sign is "0" (a "-0" only says on which side rounding left it). */
static size_t format_double(char *p, double v) {
  if (v == 0) {
    *p = '0';
    return 1;
  }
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

/* The registry of temporary outputs (see csv.h). A slot's paths are written
 * while it is free and published by the release store of its state, so a
 * signal handler (on whatever thread) that reads the state with acquire sees
 * them whole; the mutex only orders the writers among themselves. */
enum { TEMP_FREE, TEMP_FILE, TEMP_DIR, TEMP_COMMITTING };
#define TEMP_SLOTS 128
static struct {
  char tmp[1040], final[1024];
  _Atomic int state;
} temp_slot[TEMP_SLOTS];
static pthread_mutex_t temp_lock = PTHREAD_MUTEX_INITIALIZER;

/* The slot's number + 1, or 0 when the registry is full (the output is then
 * only not removed on a signal). */
static int temp_register(const char *tmp, const char *final, int state) {
  int got = 0;
  pthread_mutex_lock(&temp_lock);
  for (int i = 0; i < TEMP_SLOTS && !got; i++)
    if (atomic_load_explicit(&temp_slot[i].state, memory_order_relaxed) == TEMP_FREE) {
      snprintf(temp_slot[i].tmp, sizeof temp_slot[i].tmp, "%s", tmp);
      snprintf(temp_slot[i].final, sizeof temp_slot[i].final, "%s", final);
      atomic_store_explicit(&temp_slot[i].state, state, memory_order_release);
      got = i + 1;
    }
  pthread_mutex_unlock(&temp_lock);
  return got;
}

static void temp_set(int slot, int state) {
  if (slot > 0)
    atomic_store_explicit(&temp_slot[slot - 1].state, state, memory_order_release);
}

/* forget af's temporary (gone or renamed); once only, as slots are reused */
static void temp_release(shm_atomic_file *af);

void shm_temp_register_dir(const char *path) { (void)temp_register(path, "", TEMP_DIR); }

/* Remove `name` in folder `at` and, if it is a folder, all below it, with
 * system calls only (no malloc, no stdio: async-signal-safe). Depth-bounded;
 * symbolic links are removed, not followed. */
static void remove_tree_at(int at, const char *name, int depth) {
  if (unlinkat(at, name, 0) == 0 || errno == ENOENT || depth > 8)
    return;
  const int fd = openat(at, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0)
    return;
  _Alignas(8) char buf[4096];
  for (int removed = 1; removed;) { /* passes until one removes nothing */
    removed = 0;
    lseek(fd, 0, SEEK_SET);
    for (long n; (n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;) {
      for (long off = 0; off < n;) {
        /* struct linux_dirent64: d_ino, d_off, d_reclen, d_type, d_name */
        unsigned short reclen;
        memcpy(&reclen, buf + off + 16, sizeof reclen);
        const char *entry = buf + off + 19;
        off += reclen;
        if (strcmp(entry, ".") == 0 || strcmp(entry, "..") == 0)
          continue;
        remove_tree_at(fd, entry, depth + 1);
        removed = 1;
      }
    }
  }
  close(fd);
  unlinkat(at, name, AT_REMOVEDIR);
}

void shm_temp_cleanup(void) {
  for (int i = 0; i < TEMP_SLOTS; i++) {
    const int st = atomic_load_explicit(&temp_slot[i].state, memory_order_acquire);
    if (st == TEMP_FILE)
      unlink(temp_slot[i].tmp);
    else if (st == TEMP_DIR)
      remove_tree_at(AT_FDCWD, temp_slot[i].tmp, 0);
    else if (st == TEMP_COMMITTING) /* complete: finish the commit */
      rename(temp_slot[i].tmp, temp_slot[i].final);
  }
}

static void temp_release(shm_atomic_file *af) {
  temp_set(af->temp_slot, TEMP_FREE);
  af->temp_slot = 0;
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
  af->temp_slot = temp_register(af->tmp, af->path, TEMP_FILE);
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
    temp_release(af);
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
      temp_release(af);
      return shm_error_set(err, SHM_EIO, "%s: write error", af->path);
    }
  }
  if (af->direct || !af->tmp[0])
    return SHM_OK;
  /* mkstemp creates mode 0600; give the file the usual permissions. */
  (void)chmod(af->tmp, 0644);
  /* from here a signal finishes the commit instead of removing the file */
  temp_set(af->temp_slot, TEMP_COMMITTING);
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
    temp_release(af);
    return shm_error_set(err, SHM_EIO, "%s: cannot replace the file (%s)", af->path,
                         strerror(e));
  }
  if (rename(af->tmp, af->path) != 0) {
    const int e = errno;
    remove(af->tmp);
    af->tmp[0] = '\0';
    temp_release(af);
    return shm_error_set(err, SHM_EIO, "%s: cannot rename into place (%s)", af->path,
                         strerror(e));
  }
  af->tmp[0] = '\0';
  temp_release(af);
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
  temp_release(af);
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
    csv->af.temp_slot = 0;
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
    shm_format_double(num, sizeof num, shm_params_display(ps, i));
    shm_csv_comment(csv, "param %s = %s %s (%s)", m->params[i].name, num, m->params[i].unit,
                    ps->source[i]);
  }
  if (settings && *settings)
    shm_csv_comment(csv, "settings: %s", settings);
  shm_plausibility pl;
  shm_params_plausibility(ps, &pl);
  for (size_t i = 0; i < pl.n; i++)
    shm_csv_comment(csv, "warning: %s", pl.text[i]);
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

/* A CSV field: the number, or nothing for a value that is not finite (no
 * "inf" or "nan" in any CSV: an empty field is "no value", which every CSV
 * reader takes as missing; the columns' docs say when a field is empty). */
static size_t format_field(char *p, double v) {
  return isfinite(v) ? format_double(p, v) : 0;
}

void shm_csv_num(shm_csv *csv, double v) {
  char *p = room(csv, 1 + NUM_MAX);
  if (csv->fields++)
    *p++ = ',';
  p += format_field(p, v);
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
      p += format_field(p, v[done + i]);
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
