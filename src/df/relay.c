/* relay.c: the ideal relay f(u) = level sign(u), N = 4 level/(pi A); with
 * level = -Md it is Coulomb friction -Md sign(v) on a velocity input v of
 * amplitude A (the dry friction of docs/model.md s. 6). */
#include <math.h>

#include "shimmy/df.h"

double shm_df_relay_f(double u, double level) {
  return u > 0.0 ? level : (u < 0.0 ? -level : 0.0);
}

double shm_df_relay(double A, double level) {
  if (A == 0.0)
    return level == 0.0 ? 0.0 : copysign(HUGE_VAL, level);
  return 4.0 * level / (M_PI * A);
}
