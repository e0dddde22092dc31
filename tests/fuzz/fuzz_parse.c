/* fuzz_parse.c: libFuzzer target for the text parsers of the options:
 * shm_parse_double, shm_params_assign (--set), shm_sweep_parse (--sweep)
 * and shm_range_parse (--param NAME=MIN:MAX), on the input as one string
 * (cut at 4 KiB). Properties checked: a number accepted is finite, normal or
 * zero, and not -0; a sweep's values pass the parameter's own check; a range
 * is finite and increasing. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/shimmy.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char text[4097];
  const size_t n = size < 4096 ? size : 4096;
  memcpy(text, data, n);
  text[n] = '\0';
  double v;
  if (shm_parse_double(text, &v) == 0 &&
      (!isfinite(v) || (v != 0 && !isnormal(v)) || (v == 0 && signbit(v))))
    abort();
  (void)shm_parse_double_problem(shm_parse_double(text, &v));
  const shm_model *m = shm_model_find("somieski");
  shm_params *ps = shm_params_create(m, NULL);
  shm_error err;
  shm_error_clear(&err);
  (void)shm_params_assign(ps, text, "--set", &err);
  shm_sweep sw;
  if (shm_sweep_parse(m, text, "--sweep", &sw, &err) == SHM_OK) {
    for (size_t i = 0; i < sw.n; i++)
      if (shm_param_check_value(m, sw.param, shm_param_to_display(m, sw.param, sw.value[i]),
                                NULL) != SHM_OK)
        abort();
    shm_sweep_free(&sw);
  }
  size_t ip;
  double lo, hi;
  if (shm_range_parse(m, text, "--param", &ip, &lo, &hi, &err) == SHM_OK &&
      !(isfinite(lo) && isfinite(hi) && lo < hi))
    abort();
  shm_params_destroy(ps);
  return 0;
}
