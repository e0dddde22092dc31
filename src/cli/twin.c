/* twin.c: the static `shimmy` hands runs that draw figures to its dynamic twin.
 *
 * Only in the static executable (CMakeLists.txt, SHIMMY_STATIC_EXE). It has
 * no PLplot: PLplot exists only as shared libraries, and a static glibc
 * cannot load one safely. So main() asks cli_draws_figures() once the
 * options are parsed and checked, before anything is computed or written,
 * and a run that will draw execv()s the dynamic build of the same sources
 * (shimmy-plot, which opens PLplot with dlopen) with the same arguments and
 * environment; the process, its exit status and its output are then the
 * twin's. The twin is $SHIMMY_PLOT_EXE if set, else shimmy-plot in this
 * executable's own folder (the build folder), else SHIMMY_PLOT_TWIN_REL
 * relative to it (the installed layout: bin/shimmy and
 * libexec/shimmy/shimmy-plot). */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

#ifndef SHIMMY_PLOT_TWIN
#define SHIMMY_PLOT_TWIN "shimmy-plot"
#endif

/* Set in the twin's environment: a "twin" that is itself a static shimmy
 * (SHIMMY_PLOT_EXE naming the wrong program) must not re-exec forever. */
#define REEXEC_MARK "SHIMMY_PLOT_REEXEC"

#define WHY "figures are drawn by " SHIMMY_PLOT_TWIN ", the dynamic build of shimmy (PLplot is " \
            "a shared library, which this static shimmy cannot load)"

/* This executable's path into path, and the length of its folder with the
 * trailing '/' (0 if unknown). */
static size_t self_path(char *path, size_t size) {
  const ssize_t n = readlink("/proc/self/exe", path, size - 1);
  if (n <= 0 || (size_t)n >= size - 1) {
    path[0] = '\0';
    return 0;
  }
  path[n] = '\0';
  const char *slash = strrchr(path, '/');
  return slash ? (size_t)(slash - path) + 1 : 0;
}

int cli_exec_twin(char **argv) {
  char self[PATH_MAX];
  const size_t dir_len = self_path(self, sizeof self);
  const char *env = getenv("SHIMMY_PLOT_EXE");
  if (env && !*env)
    env = NULL;
  if (getenv(REEXEC_MARK))
    return cli_error(CLI_USAGE, "%s; but %s%s is a static shimmy too (started for the figures "
                     "by %s): set SHIMMY_PLOT_EXE to %s", WHY, env ? "SHIMMY_PLOT_EXE=" : "",
                     env ? env : self, getenv(REEXEC_MARK), SHIMMY_PLOT_TWIN);
  if (setenv(REEXEC_MARK, self[0] ? self : "shimmy", 1) != 0)
    return cli_error(CLI_FAIL, "%s; setenv: %s", WHY, strerror(errno));

  if (env) {
    execv(env, argv);
    return cli_error(CLI_USAGE, "%s; cannot run SHIMMY_PLOT_EXE=%s: %s", WHY, env,
                     strerror(errno));
  }
  if (!dir_len)
    return cli_error(CLI_USAGE, "%s; this program's folder is unknown (/proc/self/exe): set "
                     "SHIMMY_PLOT_EXE to %s", WHY, SHIMMY_PLOT_TWIN);
  char beside[PATH_MAX + 64];
  snprintf(beside, sizeof beside, "%.*s%s", (int)dir_len, self, SHIMMY_PLOT_TWIN);
  execv(beside, argv);
  int e = errno;
#ifdef SHIMMY_PLOT_TWIN_REL
  char installed[PATH_MAX + 128];
  snprintf(installed, sizeof installed, "%.*s%s", (int)dir_len, self, SHIMMY_PLOT_TWIN_REL);
  if (e == ENOENT) {
    execv(installed, argv);
    if (errno != ENOENT)
      return cli_error(CLI_USAGE, "%s; cannot run %s: %s", WHY, installed, strerror(errno));
    return cli_error(CLI_USAGE, "%s; not found: %s, nor %s (build the target %s, or set "
                     "SHIMMY_PLOT_EXE to it)", WHY, beside, installed, SHIMMY_PLOT_TWIN);
  }
#endif
  if (e == ENOENT)
    return cli_error(CLI_USAGE, "%s; not found: %s (build the target %s, or set "
                     "SHIMMY_PLOT_EXE to it)", WHY, beside, SHIMMY_PLOT_TWIN);
  return cli_error(CLI_USAGE, "%s; cannot run %s: %s", WHY, beside, strerror(e));
}
