/* ini.c: parameter files. Section [parameters], lines NAME = VALUE, ';' or
 * '#' comments.
 *
 * The file is read here, whole and bounded, and its lines are checked before
 * inih parses them: Debian builds inih with a fixed line buffer (INI_MAX_LINE
 * 200) and reads the tail of a longer line as a line of its own, with an
 * indented line taken as a continuation of the value before it, and without
 * line numbers for the handler. So the reader
 *   - refuses what is not a regular file (a folder, a device, a FIFO) and a
 *     file larger than SHM_INI_MAX_BYTES, and a NUL byte;
 *   - drops comments before inih sees them (a whole-line comment, and an
 *     inline one: ';' at the start or after a blank, inih's own rule), so a
 *     comment may be as long as it likes;
 *   - refuses an indented line (inih would take it as a continuation, which
 *     silently changes the value before it) and a line whose NAME = VALUE
 *     part does not fit inih's buffer, naming FILE:LINE;
 *   - counts the lines, and refuses a parameter given twice in the file. */
#include <errno.h>
#include <fcntl.h>
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "shimmy/params.h"

#define SHM_INI_MAX_BYTES (1 << 20)
#define SHM_INI_LINE (INI_MAX_LINE - 2) /* the longest line inih reads whole */

typedef struct {
  const char *text; /* the whole file, NUL-terminated */
  const char *next; /* the next line to hand to inih */
  int lineno;       /* the line inih is parsing */
  shm_params *ps;
  const char *path;
  int *first_line; /* per parameter: the file line that set it, 0: none */
  shm_error *err;
  shm_status status;
} ini_ctx;

/* Hand inih the next line, comments removed (checked beforehand to fit). */
static char *next_line(char *str, int num, void *stream) {
  ini_ctx *c = stream;
  if (!*c->next)
    return NULL;
  const char *end = strchr(c->next, '\n');
  size_t len = end ? (size_t)(end - c->next) : strlen(c->next);
  const char *rest = c->next + len + (end != NULL);
  const char *s = c->next;
  while (s < c->next + len && (*s == ' ' || *s == '\t'))
    s++;
  if (*s == '#' || *s == ';')
    len = 0;
  for (size_t i = 0; i < len; i++)
    if (c->next[i] == ';' && (i == 0 || c->next[i - 1] == ' ' || c->next[i - 1] == '\t')) {
      len = i;
      break;
    }
  if (len > (size_t)num - 2)
    len = (size_t)num - 2; /* not reached: check_lines refused it */
  memcpy(str, c->next, len);
  str[len] = '\n';
  str[len + 1] = '\0';
  c->next = rest;
  c->lineno++;
  return str;
}

/* The checks inih cannot make: NUL bytes, indented and over-long lines. */
static shm_status check_lines(const char *path, const char *text, size_t n, shm_error *err) {
  int lineno = 1;
  for (size_t i = 0; i < n; lineno++) {
    const char *line = text + i;
    const char *nl = memchr(line, '\n', n - i);
    const size_t len = nl ? (size_t)(nl - line) : n - i;
    i += len + 1;
    if (memchr(line, '\0', len))
      return shm_error_set(err, SHM_EPARSE, "%s:%d: a NUL byte (not a text file?)", path, lineno);
    size_t b = 0;
    while (b < len && (line[b] == ' ' || line[b] == '\t' || line[b] == '\r'))
      b++;
    if (b == len || line[b] == '#' || line[b] == ';')
      continue; /* blank or a comment, however long */
    if (b > 0)
      return shm_error_set(err, SHM_EPARSE,
                           "%s:%d: an indented line (it would continue the value before it); "
                           "start NAME = VALUE at the beginning of the line",
                           path, lineno);
    size_t content = len;
    for (size_t k = 1; k < len; k++)
      if (line[k] == ';' && (line[k - 1] == ' ' || line[k - 1] == '\t')) {
        content = k;
        break;
      }
    if (content > SHM_INI_LINE)
      return shm_error_set(err, SHM_EPARSE,
                           "%s:%d: line longer than %d characters before its comment", path,
                           lineno, SHM_INI_LINE);
  }
  return SHM_OK;
}

static int params_ini_entry(void *user, const char *section, const char *name,
                            const char *value) {
  ini_ctx *c = user;
  const int lineno = c->lineno;
  if (c->status != SHM_OK) /* inih goes on after an error: keep the first */
    return 0;
  char where[600];
  snprintf(where, sizeof where, "%s:%d", c->path, lineno);
  if (strcmp(section, "parameters") != 0) {
    c->status = shm_error_set(c->err, SHM_EPARSE,
                              "%s: unknown section [%s] (expected [parameters])", where, section);
    return 0;
  }
  if (!name || !value) {
    c->status = shm_error_set(c->err, SHM_EPARSE, "%s: expected NAME = VALUE", where);
    return 0;
  }
  size_t i;
  c->status = shm_params_lookup(c->ps->model, name, where, &i, c->err);
  if (c->status != SHM_OK)
    return 0;
  if (c->first_line[i]) {
    c->status = shm_error_set(c->err, SHM_EPARSE, "%s: '%s' given twice (first at line %d)",
                              where, name, c->first_line[i]);
    return 0;
  }
  c->first_line[i] = lineno;
  char assignment[512];
  snprintf(assignment, sizeof assignment, "%s=%s", name, value);
  c->status = shm_params_assign(c->ps, assignment, where, c->err);
  return c->status == SHM_OK;
}

/* The whole file into *text (NUL-terminated, *n bytes), bounded. */
static shm_status read_bounded(const char *path, char **text, size_t *n, shm_error *err) {
  *text = NULL;
  /* O_NONBLOCK: opening a FIFO does not wait for a writer */
  const int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    return shm_error_set(err, SHM_EIO, "--params %s: cannot open the file (%s)", path,
                         strerror(errno));
  struct stat sb;
  if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
    const int dir = S_ISDIR(sb.st_mode);
    close(fd);
    return shm_error_set(err, SHM_EIO, "--params %s: %s", path,
                         dir ? "is a folder" : "not a regular file (a device, FIFO or socket)");
  }
  char *buf = malloc(SHM_INI_MAX_BYTES + 1);
  if (!buf) {
    close(fd);
    return shm_error_set(err, SHM_ENOMEM, "--params %s: out of memory", path);
  }
  size_t len = 0;
  while (len <= SHM_INI_MAX_BYTES) {
    const ssize_t r = read(fd, buf + len, SHM_INI_MAX_BYTES + 1 - len);
    if (r == 0)
      break;
    if (r < 0 && errno == EINTR)
      continue;
    if (r < 0) {
      const int e = errno;
      close(fd);
      free(buf);
      return shm_error_set(err, SHM_EIO, "--params %s: cannot read the file (%s)", path,
                           strerror(e));
    }
    len += (size_t)r;
  }
  close(fd);
  if (len > SHM_INI_MAX_BYTES) {
    free(buf);
    return shm_error_set(err, SHM_EIO, "--params %s: larger than %d bytes (not a parameter file?)",
                         path, SHM_INI_MAX_BYTES);
  }
  buf[len] = '\0';
  *text = buf;
  *n = len;
  return SHM_OK;
}

shm_status shm_params_load_ini(shm_params *ps, const char *path, shm_error *err) {
  char *text = NULL;
  size_t n = 0;
  shm_status st = read_bounded(path, &text, &n, err);
  if (st == SHM_OK)
    st = check_lines(path, text, n, err);
  int *first_line = st == SHM_OK ? calloc(ps->model->n_params + 1, sizeof *first_line) : NULL;
  if (st == SHM_OK && !first_line)
    st = shm_error_set(err, SHM_ENOMEM, "--params %s: out of memory", path);
  if (st != SHM_OK) {
    free(text);
    return st;
  }
  ini_ctx c = {text, text, 0, ps, path, first_line, err, SHM_OK};
  const int line = ini_parse_stream(next_line, &c, params_ini_entry, &c);
  free(first_line);
  free(text);
  if (line == 0)
    return SHM_OK;
  if (c.status != SHM_OK)
    return c.status;
  if (line < 0)
    return shm_error_set(err, SHM_EIO, "--params %s: cannot read the file", path);
  return shm_error_set(err, SHM_EPARSE,
                       "%s:%d: malformed line (expected [parameters] or NAME = VALUE)", path,
                       line);
}
