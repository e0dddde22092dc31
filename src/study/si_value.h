/* si_value.h: checking an SI value a study's options give for a parameter. */
#ifndef SHIMMY_STUDY_SI_VALUE_H
#define SHIMMY_STUDY_SI_VALUE_H

#include <stddef.h>

#include "shimmy/model.h"
#include "shimmy/status.h"

/* shm_param_check_value on the display value of `si`, allowing the few ulps
 * that the round trip display -> SI -> display can add at a closed bound
 * (90 deg * (pi/180) / (pi/180) need not be 90). */
shm_status shm_study_check_si(const shm_model *m, size_t param, double si, shm_error *err);

#endif
