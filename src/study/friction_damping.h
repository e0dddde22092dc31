/* friction_damping.h: the friction-aware damping needed of the critical
 * study (friction_damping.c; shimmy/study_critical.h, friction_q). */
#ifndef SHIMMY_STUDY_FRICTION_DAMPING_H
#define SHIMMY_STUDY_FRICTION_DAMPING_H

#include "shimmy/study_critical.h"

/* Fill r's friction fields from its require-stable answer (intervals, range),
 * where the model's friction moment is > 0 and r->param is its torsional
 * damping; else leave friction_applies 0. */
void critical_friction_damping(const shm_params *ps, shm_critical_result *r);

#endif
