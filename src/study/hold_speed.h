/* hold_speed.h: limit cycles need a constant speed. A model whose speed
 * changes with time (a non-zero SHM_ROLE_SPEED_RATE parameter, e.g.
 * braking) is not autonomous and has no limit cycle: a simulation only
 * follows a drifting one. The studies that settle cycles by simulation
 * (cycles, df's comparison) hold that parameter at 0 unless a sweep varies
 * it, and say so in a note. */
#ifndef SHIMMY_STUDY_HOLD_SPEED_H
#define SHIMMY_STUDY_HOLD_SPEED_H

#include <stddef.h>

#include "shimmy/params.h"
#include "shimmy/sweep.h"

/* The index of the parameter to hold at 0, or -1 (none, already 0, or
 * swept); with one, *note is a malloc'ed sentence saying so (else NULL). */
long shm_hold_speed(const shm_params *ps, const shm_sweep *sweeps, size_t n_sweeps, char **note);

#endif
