/* plot_off.c: the static shimmy's copy of the plot module (src/output/plot.c
 * compiled with SHIMMY_NO_PLPLOT, no dlopen), linked statically like it. The
 * static shimmy hands every run that draws to its dynamic twin; a figure
 * reached in it anyway must fail cleanly: SHM_EIO, a message naming the file
 * and the reason, no file left, no crash; and the next figure likewise. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "shimmy/plot.h"

int main(void) {
  char dir[256], path[300];
  snprintf(dir, sizeof dir, "%s/shimmy-plot-off-XXXXXX",
           getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  if (!mkdtemp(dir)) {
    perror("mkdtemp");
    return 1;
  }
  snprintf(path, sizeof path, "%s/fig.svg", dir);
  for (int round = 0; round < 2; round++) {
    shm_error err;
    shm_plot *p = shm_plot_create(path, 1, 1, &err);
    CHECK(p != NULL);
    CHECK_STATUS(shm_plot_panel(p, NULL), SHM_OK);
    const double x[] = {0, 1, 2}, y[] = {1, 0, 1};
    CHECK_STATUS(shm_plot_line(p, 3, x, y, NULL, "a line"), SHM_OK);
    CHECK_STATUS(shm_plot_finish(p, &err), SHM_EIO);
    CHECK_CONTAINS(err.msg, path);
    CHECK_CONTAINS(err.msg, "cannot draw figures");
    CHECK_CONTAINS(err.msg, "shimmy-plot");
    shm_plot_destroy(p);
    struct stat st;
    CHECK(stat(path, &st) != 0);
  }
  CHECK(rmdir(dir) == 0); /* nothing else was left in it either */
  return check_summary("plot_off");
}
