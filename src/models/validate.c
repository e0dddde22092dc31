/* validate.c: the consistency checks of a model descriptor (model.h,
 * shm_model_validate), run on every plugin before it is used and passed by
 * the built-in models (tests/test_model.c). They are the facts the analyses
 * take for granted: every count has its array and function, every name can
 * be looked up unambiguously, every default is a valid value, every role
 * names a variable of its kind. */
#include <math.h>
#include <string.h>

#include "shimmy/model.h"
#include "shimmy/params.h"

static int named(const char *s) { return s && s[0]; }

/* The first repeated name among a[0..n) and b[0..nb), or NULL. */
static const char *repeated_name(const shm_var_info *a, size_t n, const shm_var_info *b,
                                 size_t nb) {
  for (size_t i = 0; i < n + nb; i++) {
    const char *si = i < n ? a[i].name : b[i - n].name;
    for (size_t j = i + 1; j < n + nb; j++)
      if (strcmp(si, j < n ? a[j].name : b[j - n].name) == 0)
        return si;
  }
  return NULL;
}

static shm_status check_vars(const char *model, const char *kind, const shm_var_info *v,
                             size_t n, shm_error *err) {
  if (n > 0 && !v)
    return shm_error_set(err, SHM_EINVAL, "model '%s': %zu %ss but no %ss array", model, n,
                         kind, kind);
  for (size_t i = 0; i < n; i++)
    if (!named(v[i].name) || !v[i].unit)
      return shm_error_set(err, SHM_EINVAL, "model '%s': %s %zu has no name or no unit", model,
                           kind, i);
  return SHM_OK;
}

static shm_status check_params(const shm_model *m, shm_error *err) {
  if (m->n_params > SHM_MAX_PARAMS)
    return shm_error_set(err, SHM_EINVAL, "model '%s': %zu parameters (at most %d)", m->name,
                         m->n_params, SHM_MAX_PARAMS);
  if (m->n_params > 0 && !m->params)
    return shm_error_set(err, SHM_EINVAL, "model '%s': %zu parameters but no params array",
                         m->name, m->n_params);
  for (size_t i = 0; i < m->n_params; i++) {
    const shm_param_info *pi = &m->params[i];
    if (!named(pi->name) || !pi->unit)
      return shm_error_set(err, SHM_EINVAL, "model '%s': parameter %zu has no name or no unit",
                           m->name, i);
    for (size_t j = 0; j < i; j++)
      if (strcmp(m->params[j].name, pi->name) == 0)
        return shm_error_set(err, SHM_EINVAL, "model '%s': parameter name '%s' used twice",
                             m->name, pi->name);
    if (!(pi->to_si > 0.0) || !isfinite(pi->to_si))
      return shm_error_set(err, SHM_EINVAL, "model '%s': parameter '%s' has to_si = %g "
                           "(expected a positive finite factor)", m->name, pi->name, pi->to_si);
    if (!(pi->lo <= pi->hi))
      return shm_error_set(err, SHM_EINVAL, "model '%s': parameter '%s' has the empty range "
                           "lo = %g > hi = %g", m->name, pi->name, pi->lo, pi->hi);
    shm_error range;
    if (shm_param_check_value(m, i, pi->def, &range) != SHM_OK)
      return shm_error_set(err, SHM_EINVAL, "model '%s': the default of parameter '%s' is "
                           "outside its range: %s", m->name, pi->name, range.msg);
    if ((pi->flags & SHM_PARAM_DERIVED) && !m->derive)
      return shm_error_set(err, SHM_EINVAL, "model '%s': parameter '%s' is flagged derived "
                           "but the model has no derive()", m->name, pi->name);
  }
  return SHM_OK;
}

static shm_status check_functions(const shm_model *m, shm_error *err) {
  const char *missing = NULL;
  if (m->n_outputs > 0 && !m->output)
    missing = "outputs but no output()";
  else if (m->n_switch > 0 && (!m->switching || !m->switch_names))
    missing = "switching surfaces but no switching() or switch_names";
  else if (m->n_nonlin > 0 && (!m->nonlin || !m->rhs_quasi))
    missing = "nonlinearities but no nonlin array or rhs_quasi()";
  else if (m->taylor_switching && !m->taylor)
    missing = "taylor_switching set but no taylor()";
  if (missing)
    return shm_error_set(err, SHM_EINVAL, "model '%s': %s", m->name, missing);
  for (size_t i = 0; i < m->n_switch; i++)
    if (!named(m->switch_names[i]))
      return shm_error_set(err, SHM_EINVAL, "model '%s': switching surface %zu has no name",
                           m->name, i);
  for (size_t i = 0; i < m->n_nonlin; i++) {
    const shm_nonlinearity *nl = &m->nonlin[i];
    if (!named(nl->name) || !named(nl->input) || !nl->signal || !nl->law)
      return shm_error_set(err, SHM_EINVAL, "model '%s': nonlinearity %zu lacks a name, an "
                           "input name, signal() or law()", m->name, i);
    for (size_t j = 0; j < i; j++)
      if (strcmp(m->nonlin[j].name, nl->name) == 0)
        return shm_error_set(err, SHM_EINVAL, "model '%s': nonlinearity name '%s' used twice",
                             m->name, nl->name);
  }
  return SHM_OK;
}

static const char *role_kind_name(shm_role_kind k) {
  return k == SHM_ROLE_KIND_PARAM ? "parameter" : k == SHM_ROLE_KIND_STATE ? "state" : "output";
}

static shm_status check_roles(const shm_model *m, shm_error *err) {
  if (m->n_roles > 0 && !m->roles)
    return shm_error_set(err, SHM_EINVAL, "model '%s': %zu roles but no roles array", m->name,
                         m->n_roles);
  for (size_t i = 0; i < m->n_roles; i++) {
    const shm_role_binding *b = &m->roles[i];
    const shm_role_kind kind = shm_role_kind_of(b->role);
    if (kind == SHM_ROLE_KIND_NONE)
      return shm_error_set(err, SHM_EINVAL, "model '%s': role %zu is no known role (%d)",
                           m->name, i, (int)b->role);
    for (size_t j = 0; j < i; j++)
      if (m->roles[j].role == b->role)
        return shm_error_set(err, SHM_EINVAL, "model '%s': role '%s' bound twice", m->name,
                             shm_role_label(b->role));
    if (!named(b->name) || shm_model_role(m, b->role) < 0)
      return shm_error_set(err, SHM_EINVAL, "model '%s': role '%s' names %s '%s', which the "
                           "model does not have", m->name, shm_role_label(b->role),
                           role_kind_name(kind), b->name ? b->name : "(null)");
    if (b->sign != 1 && b->sign != -1)
      return shm_error_set(err, SHM_EINVAL, "model '%s': role '%s' has sign %d (expected +1 "
                           "or -1)", m->name, shm_role_label(b->role), b->sign);
  }
  return SHM_OK;
}

shm_status shm_model_validate(const shm_model *m, shm_error *err) {
  if (!m)
    return shm_error_set(err, SHM_EINVAL, "no model descriptor (NULL)");
  if (!named(m->name))
    return shm_error_set(err, SHM_EINVAL, "the model has no name");
  if (m->n_states == 0 || !m->states)
    return shm_error_set(err, SHM_EINVAL, "model '%s': no states", m->name);
  if (!m->rhs)
    return shm_error_set(err, SHM_EINVAL, "model '%s': no rhs()", m->name);
  shm_status st = check_vars(m->name, "state", m->states, m->n_states, err);
  if (st == SHM_OK)
    st = check_vars(m->name, "output", m->outputs, m->n_outputs, err);
  if (st != SHM_OK)
    return st;
  const char *dup = repeated_name(m->states, m->n_states, m->outputs, m->n_outputs);
  if (dup)
    return shm_error_set(err, SHM_EINVAL, "model '%s': state or output name '%s' used twice",
                         m->name, dup);
  st = check_params(m, err);
  if (st == SHM_OK)
    st = check_functions(m, err);
  if (st == SHM_OK)
    st = check_roles(m, err);
  return st;
}
