/* plausible.h: what a parameter set says about the gear before any study:
 * values whose sign or size make the gear statically divergent or are
 * physically implausible, as plain sentences for a warning.
 *
 * Each model writes its quantities in its own convention (model.h, roles:
 * somieski the paper's, with a restoring stiffness and a damping negative;
 * gear5d positive magnitudes). The checks read a parameter through its role
 * and the role's sign, so that they judge the physical quantity whatever the
 * model's convention, and name the model's own parameter and sign:
 *
 *   - a torsional stiffness, torsional damping or tread-width moment
 *     coefficient whose physical value (sign * value) is negative: a spring
 *     that pushes the wheel away from centre, a damper that feeds energy in;
 *   - a saturation slip angle of the side force below 1 degree (tyres
 *     saturate at about 5 to 15 degrees; a value typed in rad, say);
 *   - a real eigenvalue of the linearised gear (at the equilibrium, the set's
 *     own point) above zero: the gear is statically divergent there (it turns
 *     away from centre without oscillating).
 *
 * Never prints; the command line prints the findings on standard error, the
 * CSV provenance (csv.h) records them as "# warning:" lines and the report
 * shows them beside the parameter table. */
#ifndef SHIMMY_PLAUSIBLE_H
#define SHIMMY_PLAUSIBLE_H

#include <stddef.h>

#include "shimmy/params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most findings one set gives, and the room for each sentence. */
#define SHM_PLAUSIBLE_MAX 8
#define SHM_PLAUSIBLE_TEXT 512

typedef struct {
  size_t n;
  char text[SHM_PLAUSIBLE_MAX][SHM_PLAUSIBLE_TEXT];
} shm_plausibility;

/* The findings about the finished set ps into *out (out->n = 0: none). */
void shm_params_plausibility(const shm_params *ps, shm_plausibility *out);

#ifdef __cplusplus
}
#endif
#endif
