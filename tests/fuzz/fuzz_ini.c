/* fuzz_ini.c: libFuzzer target for the parameter-file reader
 * (shm_params_load_ini): any bytes as a file, read into a fresh somieski
 * set; it must fail cleanly or succeed with a finished, finite set. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "shimmy/shimmy.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static char path[64];
  if (!path[0]) {
    snprintf(path, sizeof path, "/tmp/shimmy-fuzz-ini-%ld.ini", (long)getpid());
  }
  FILE *f = fopen(path, "wb");
  if (!f)
    return 0;
  fwrite(data, 1, size, f);
  fclose(f);
  shm_params *ps = shm_params_create(shm_model_find("somieski"), NULL);
  shm_error err;
  shm_error_clear(&err);
  if (shm_params_load_ini(ps, path, &err) == SHM_OK && shm_params_finish(ps, &err) == SHM_OK)
    for (size_t i = 0; i < ps->model->n_params; i++)
      if (!isfinite(ps->value[i]))
        abort(); /* a finished set is finite */
  shm_params_destroy(ps);
  remove(path);
  return 0;
}
