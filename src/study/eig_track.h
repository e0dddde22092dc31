/* eig_track.h: the tracking of the modes of an eigenvalue study across its
 * grid (shimmy/study_eig.h, track and mac; eig_track.c). */
#ifndef SHIMMY_STUDY_EIG_TRACK_H
#define SHIMMY_STUDY_EIG_TRACK_H

#include "shimmy/study_eig.h"

/* Fills r->track and r->mac from r's eigenvalues and mode shapes (r from a
 * run with modes, every point computed). */
void shm_eig_track_modes(shm_eig_sweep_result *r);

#endif
