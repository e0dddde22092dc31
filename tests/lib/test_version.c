/* test_version.c: the version macros of <shimmy/version.h> against the
 * library's run-time shm_version(), with this program linked against the
 * shared library libshimmy.so (not the tests' static copy), and against the
 * version the build was configured with (PROJECT_VERSION, passed by CMake as
 * SHIMMY_PROJECT_VERSION and also spelled in the library's file name). */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "shimmy/shimmy.h"

int main(void) {
  char from_numbers[64];
  snprintf(from_numbers, sizeof from_numbers, "%d.%d.%d", SHM_VERSION_MAJOR, SHM_VERSION_MINOR,
           SHM_VERSION_PATCH);
  CHECK(strcmp(SHM_VERSION_STRING, from_numbers) == 0);
  CHECK(strcmp(shm_version(), SHM_VERSION_STRING) == 0);
  CHECK(strcmp(shm_version(), SHIMMY_PROJECT_VERSION) == 0);
  if (strcmp(shm_version(), SHM_VERSION_STRING) != 0)
    fprintf(stderr, "shm_version() = %s, SHM_VERSION_STRING = %s\n", shm_version(),
            SHM_VERSION_STRING);
  CHECK(SHM_VERSION_NUMBER ==
        SHM_VERSION_MAJOR * 10000 + SHM_VERSION_MINOR * 100 + SHM_VERSION_PATCH);
  CHECK(SHM_VERSION_NUMBER >= SHM_VERSION_ENCODE(0, 1, 0));
  return check_summary("test_version");
}
