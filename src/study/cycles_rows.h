/* cycles_rows.h (private): rows of a limit-cycle result as bytes, to carry
 * the rows one MPI rank computed to rank 0 (distribute.h). */
#ifndef SHIMMY_STUDY_CYCLES_ROWS_H
#define SHIMMY_STUDY_CYCLES_ROWS_H

#include "shimmy/study_cycles.h"
#include "study/distribute.h"

/* Rows row0 ... row0 + n - 1: every per-row field but start (which each
 * rank resolves itself), messages as strings. */
void shm_cycles_pack_rows(const shm_cycles_result *r, size_t row0, size_t n, shm_dist_buf *b);
void shm_cycles_unpack_rows(shm_cycles_result *r, size_t row0, size_t n, shm_dist_reader *in);

#endif
