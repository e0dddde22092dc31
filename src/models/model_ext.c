/* model_ext.c: looking things up in a model's extension table (model_ext.h). */
#include "shimmy/model_ext.h"

const shm_closed_boundary_plane *shm_model_closed_boundary(const shm_model *m, size_t x,
                                                           size_t y) {
  if (!m || !m->ext)
    return NULL;
  for (size_t i = 0; i < m->ext->n_closed_boundaries; i++) {
    const shm_closed_boundary_plane *pl = &m->ext->closed_boundaries[i];
    const long xi = shm_model_role(m, pl->x), yi = shm_model_role(m, pl->y);
    if (xi >= 0 && yi >= 0 && (size_t)xi == x && (size_t)yi == y)
      return pl;
  }
  return NULL;
}
