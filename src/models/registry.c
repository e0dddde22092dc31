/* registry.c: the list of models, and lookups by name. Add a model here. */
#include <stdio.h>
#include <string.h>

#include "shimmy/gear5d.h"
#include "shimmy/landing.h"
#include "shimmy/model.h"
#include "shimmy/somieski.h"

static const shm_model *const registry[] = {
    &shm_model_somieski,
    &shm_model_gear5d,
    &shm_model_landing,
};

size_t shm_model_count(void) { return sizeof registry / sizeof registry[0]; }

const shm_model *shm_model_at(size_t i) { return i < shm_model_count() ? registry[i] : NULL; }

const shm_model *shm_model_find(const char *name) {
  for (size_t i = 0; name && i < shm_model_count(); i++)
    if (strcmp(registry[i]->name, name) == 0)
      return registry[i];
  return NULL;
}

const shm_model *shm_model_named(const char *name, shm_error *err) {
  const shm_model *m = shm_model_find(name);
  if (m)
    return m;
  char known[256] = "";
  size_t len = 0;
  for (size_t i = 0; i < shm_model_count() && len < sizeof known; i++)
    len += (size_t)snprintf(known + len, sizeof known - len, "%s%s", i ? ", " : "",
                            registry[i]->name);
  shm_error_set(err, SHM_EINVAL,
                "unknown model '%s' (known: %s; or a plugin's file, e.g. ./mygear.so)",
                name ? name : "(null)", known);
  return NULL;
}

static long find_var(const shm_var_info *v, size_t n, const char *name) {
  for (size_t i = 0; name && i < n; i++)
    if (strcmp(v[i].name, name) == 0)
      return (long)i;
  return -1;
}

long shm_model_state_index(const shm_model *m, const char *name) {
  return find_var(m->states, m->n_states, name);
}

long shm_model_output_index(const shm_model *m, const char *name) {
  return find_var(m->outputs, m->n_outputs, name);
}

long shm_model_param_index(const shm_model *m, const char *name) {
  for (size_t i = 0; name && i < m->n_params; i++)
    if (strcmp(m->params[i].name, name) == 0)
      return (long)i;
  return -1;
}

int shm_model_equilibrium(const shm_model *m, const double *p, double *x) {
  if (m->equilibrium)
    return m->equilibrium(p, x, m->user);
  for (size_t i = 0; i < m->n_states; i++)
    x[i] = 0.0;
  return 0;
}

int shm_model_initial_state(const shm_model *m, const double *p, double *x) {
  if (m->initial)
    return m->initial(p, x, m->user);
  for (size_t i = 0; i < m->n_states; i++)
    x[i] = 0.0;
  return 0;
}

unsigned shm_model_initial_mode(const shm_model *m, double t, double *x, const double *p) {
  return m->mode_at ? m->mode_at(t, x, p, 0u, (size_t)-1, m->user) : 0u;
}

int shm_model_rhs_at(const shm_model *m, double t, const double *x, const double *p,
                     double *dx) {
  if (!m->mode_at)
    return m->rhs(t, x, dx, p, 0u, m->user);
  if (m->n_states > SHM_MODEL_RHS_AT_MAX)
    return -1;
  double xc[SHM_MODEL_RHS_AT_MAX];
  memcpy(xc, x, m->n_states * sizeof *xc);
  const unsigned mode = shm_model_initial_mode(m, t, xc, p);
  return m->rhs(t, xc, dx, p, mode, m->user);
}

shm_role_kind shm_role_kind_of(shm_role role) {
  if (role > SHM_ROLE_NONE && role < SHM_ROLE_PARAM_END_)
    return SHM_ROLE_KIND_PARAM;
  if (role > SHM_ROLE_PARAM_END_ && role < SHM_ROLE_STATE_END_)
    return SHM_ROLE_KIND_STATE;
  if (role > SHM_ROLE_STATE_END_ && role < SHM_ROLE_OUTPUT_END_)
    return SHM_ROLE_KIND_OUTPUT;
  return SHM_ROLE_KIND_NONE;
}

const char *shm_role_label(shm_role role) {
  switch (role) {
  case SHM_ROLE_SPEED: return "forward speed";
  case SHM_ROLE_TORSION_DAMPING: return "torsional damping";
  case SHM_ROLE_TORSION_STIFFNESS: return "torsional stiffness";
  case SHM_ROLE_CASTER: return "caster length";
  case SHM_ROLE_RELAXATION_LENGTH: return "relaxation length";
  case SHM_ROLE_VERTICAL_LOAD: return "vertical load";
  case SHM_ROLE_TREAD_DAMPING: return "tread-width moment coefficient";
  case SHM_ROLE_FRICTION_MOMENT: return "dry friction moment";
  case SHM_ROLE_INITIAL_TORSION: return "initial torsion angle";
  case SHM_ROLE_SATURATION_SLIP: return "saturation slip angle";
  case SHM_ROLE_SPEED_RATE: return "deceleration of the speed";
  case SHM_ROLE_TORSION_ANGLE: return "torsion angle";
  case SHM_ROLE_TORSION_RATE: return "torsion rate";
  case SHM_ROLE_TYRE_DEFLECTION: return "tyre lateral deflection";
  case SHM_ROLE_SLIP_ANGLE: return "slip angle";
  case SHM_ROLE_SIDE_FORCE: return "side force";
  default: return "no role";
  }
}

const shm_role_binding *shm_model_role_binding(const shm_model *m, shm_role role) {
  for (size_t i = 0; m && i < m->n_roles; i++)
    if (m->roles[i].role == role)
      return &m->roles[i];
  return NULL;
}

long shm_model_role(const shm_model *m, shm_role role) {
  const shm_role_binding *b = shm_model_role_binding(m, role);
  if (!b)
    return -1;
  switch (shm_role_kind_of(role)) {
  case SHM_ROLE_KIND_PARAM: return shm_model_param_index(m, b->name);
  case SHM_ROLE_KIND_STATE: return shm_model_state_index(m, b->name);
  case SHM_ROLE_KIND_OUTPUT: return shm_model_output_index(m, b->name);
  default: return -1;
  }
}
