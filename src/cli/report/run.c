/* run.c: running the commands into the report folder (with the gear's
 * options and a timer), progress on standard error, and the folder itself:
 * filled as a temporary sibling, renamed into place when complete. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "report.h"

double rep_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void rep_add_time(rep_ctx *r, rep_method method, double seconds) {
  r->method_seconds[method] += seconds;
  r->method_runs[method]++;
}

void rep_progress(const rep_ctx *r, const char *fmt, ...) {
  if (r->quiet)
    return;
  va_list ap;
  va_start(ap, fmt);
  fputs("shimmy report: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}

#define REP_MAX_ARGV 320

/* The command's standard error goes to a temporary file while it runs, so a
 * failed run's message can be quoted in its section; it is copied to the real
 * standard error afterwards. */
typedef struct {
  int saved; /* the real standard error, -1 if not redirected */
  FILE *tmp;
} err_capture;

static void capture_begin(err_capture *c) {
  c->saved = -1;
  c->tmp = tmpfile();
  if (!c->tmp)
    return;
  fflush(stderr);
  c->saved = dup(STDERR_FILENO);
  if (c->saved < 0 || dup2(fileno(c->tmp), STDERR_FILENO) < 0) {
    if (c->saved >= 0)
      close(c->saved);
    c->saved = -1;
    fclose(c->tmp);
    c->tmp = NULL;
  }
}

/* Restore standard error, echo what was written, keep its last message. */
static void capture_end(err_capture *c, char *last, size_t size) {
  if (size)
    last[0] = '\0';
  if (c->saved < 0)
    return;
  fflush(stderr);
  dup2(c->saved, STDERR_FILENO);
  close(c->saved);
  rewind(c->tmp);
  char line[1024];
  while (fgets(line, sizeof line, c->tmp)) {
    fputs(line, stderr);
    size_t n = strlen(line);
    while (n && (line[n - 1] == '\n' || line[n - 1] == '\r'))
      line[--n] = '\0';
    if (n && size)
      snprintf(last, size, "%s", line);
  }
  fclose(c->tmp);
  c->tmp = NULL;
}

int rep_run(rep_ctx *r, rep_method method, const cli_command *cmd, const char *stem, int plot,
            const char *what, const char *const *opts) {
  char out[1200], fig[1200];
  snprintf(out, sizeof out, "%s/%s.csv", r->dir, stem);
  snprintf(fig, sizeof fig, "%s/%s.svg", r->dir, stem);
  char *argv[REP_MAX_ARGV];
  int argc = 0;
  argv[argc++] = (char *)"--model";
  argv[argc++] = (char *)r->common->model_name;
  if (r->common->params_file) {
    argv[argc++] = (char *)"--params";
    argv[argc++] = (char *)r->common->params_file;
  }
  for (size_t i = 0; i < r->common->n_sets && argc < REP_MAX_ARGV - 8; i++) {
    argv[argc++] = (char *)"--set";
    argv[argc++] = (char *)r->common->sets[i];
  }
  for (size_t i = 0; opts && opts[i] && argc < REP_MAX_ARGV - 4; i++)
    argv[argc++] = (char *)opts[i];
  argv[argc++] = (char *)"--out";
  argv[argc++] = out;
  if (plot) {
    argv[argc++] = (char *)"--plot";
    argv[argc++] = fig;
  }
  cli_common common;
  cli_args args;
  int help = 0;
  const double t0 = rep_now();
  err_capture cap;
  capture_begin(&cap);
  int rc = cli_parse(cmd, argc, argv, &common, &args, &help);
  if (rc == CLI_OK) {
    common.threads = r->common->threads;
    rc = cmd->run(&common, &args);
  }
  char reason[400];
  capture_end(&cap, reason, sizeof reason);
  const double dt = rep_now() - t0;
  rep_add_time(r, method, dt);
  if (r->n_runs < REP_MAX_RUNS) {
    rep_run_rec *rec = &r->run[r->n_runs++];
    snprintf(rec->stem, sizeof rec->stem, "%s", stem);
    snprintf(rec->what, sizeof rec->what, "%s", what);
    rec->method = method;
    rec->seconds = dt;
    rec->rc = rc;
    snprintf(rec->reason, sizeof rec->reason, "%s", rc != CLI_OK ? reason : "");
  }
  if (rc != CLI_OK) {
    r->n_failed++;
    rep_progress(r, "[%2zu] %-24s FAILED (exit %d): %s", r->n_runs, stem, rc, what);
  } else {
    rep_progress(r, "[%2zu] %-24s %6.2f s  %s", r->n_runs, stem, dt, what);
  }
  return rc;
}

int rep_file_exists(const rep_ctx *r, const char *name) {
  char path[1400];
  snprintf(path, sizeof path, "%s/%s", r->dir, name);
  return access(path, F_OK) == 0;
}

int rep_dir_status(const char *path) {
  struct stat st;
  if (stat(path, &st) != 0)
    return 0;
  if (!S_ISDIR(st.st_mode))
    return -1;
  char index[1200];
  snprintf(index, sizeof index, "%s/index.html", path);
  if (access(index, F_OK) == 0)
    return 1;
  DIR *d = opendir(path);
  if (!d)
    return -1;
  int empty = 1;
  for (struct dirent *e; (e = readdir(d));)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
      empty = 0;
  closedir(d);
  return empty ? 1 : -1;
}

int rep_dir_create(rep_ctx *r) {
  snprintf(r->dir, sizeof r->dir, "%s.tmp-XXXXXX", r->final_dir);
  if (!mkdtemp(r->dir))
    return cli_error(CLI_USAGE, "--out %s: cannot create a folder beside it (%s)", r->final_dir,
                     strerror(errno));
  shm_temp_register_dir(r->dir); /* removed on SIGINT, SIGTERM, SIGHUP */
  return CLI_OK;
}

/* Remove path and everything below it (no symbolic links followed). */
static void remove_tree(const char *path) {
  struct stat st;
  if (lstat(path, &st) != 0)
    return;
  if (S_ISDIR(st.st_mode)) {
    DIR *d = opendir(path);
    if (d) {
      for (struct dirent *e; (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
          continue;
        char sub[2048];
        snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
        remove_tree(sub);
      }
      closedir(d);
    }
    rmdir(path);
  } else {
    unlink(path);
  }
}

void rep_dir_discard(rep_ctx *r) {
  if (r->dir[0])
    remove_tree(r->dir);
  r->dir[0] = '\0';
}

int rep_dir_commit(rep_ctx *r) {
  char old[1100] = "";
  if (rep_dir_status(r->final_dir) == 1) {
    /* An earlier report: move it aside (onto a fresh empty folder, which
     * rename replaces), move the new one in, then delete the old one. */
    snprintf(old, sizeof old, "%s.old-XXXXXX", r->final_dir);
    if (!mkdtemp(old) || rename(r->final_dir, old) != 0) {
      if (old[0])
        rmdir(old);
      return cli_error(CLI_FAIL, "--out %s: cannot replace the earlier report (%s)",
                       r->final_dir, strerror(errno));
    }
  }
  if (rename(r->dir, r->final_dir) != 0) {
    const int e = errno;
    if (old[0])
      rename(old, r->final_dir);
    return cli_error(CLI_FAIL, "--out %s: cannot move the report into place (%s)", r->final_dir,
                     strerror(e));
  }
  r->dir[0] = '\0';
  if (old[0])
    remove_tree(old);
  return CLI_OK;
}
