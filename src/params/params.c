/* params.c: parameter sets: defaults, overrides, derived values, validation. */
#include "shimmy/params.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

shm_params *shm_params_create(const shm_model *model, shm_error *err) {
  if (!model) {
    shm_error_set(err, SHM_EINVAL, "params: no model given");
    return NULL;
  }
  const size_t n = model->n_params;
  if (n > SHM_MAX_PARAMS || (n > 0 && !model->params)) {
    shm_error_set(err, SHM_EINVAL, "params: model '%s' declares %zu parameters%s (at most %d)",
                  model->name ? model->name : "?", n, model->params ? "" : " but no table",
                  SHM_MAX_PARAMS);
    return NULL;
  }
  shm_params *ps = calloc(1, sizeof *ps);
  if (!ps) {
    shm_error_set(err, SHM_ENOMEM, "params: out of memory for model '%s'", model->name);
    return NULL;
  }
  ps->model = model;
  ps->value = calloc(n, sizeof *ps->value);
  ps->given = calloc(n, sizeof *ps->given);
  ps->source = calloc(n, sizeof *ps->source);
  if (!ps->value || !ps->given || !ps->source) {
    shm_params_destroy(ps);
    shm_error_set(err, SHM_ENOMEM, "params: out of memory for the %zu parameters of model '%s'", n,
                  model->name);
    return NULL;
  }
  for (size_t i = 0; i < n; i++) {
    ps->value[i] = model->params[i].def * model->params[i].to_si;
    snprintf(ps->source[i], sizeof ps->source[i], "%s",
             (model->params[i].flags & SHM_PARAM_DERIVED) ? "derived" : "default");
  }
  if (model->derive)
    model->derive(ps->value, ps->given, model->user);
  return ps;
}

shm_params *shm_params_clone(const shm_params *ps, shm_error *err) {
  if (!ps) {
    shm_error_set(err, SHM_EINVAL, "params: clone of a NULL parameter set");
    return NULL;
  }
  shm_params *c = shm_params_create(ps->model, err);
  if (!c)
    return NULL;
  const size_t n = ps->model->n_params;
  memcpy(c->value, ps->value, n * sizeof *c->value);
  memcpy(c->given, ps->given, n * sizeof *c->given);
  memcpy(c->source, ps->source, n * sizeof *c->source);
  return c;
}

void shm_params_destroy(shm_params *ps) {
  if (!ps)
    return;
  free(ps->value);
  free(ps->given);
  free(ps->source);
  free(ps);
}

int shm_parse_double(const char *s, double *out) {
  if (!s)
    return SHM_NUM_SYNTAX;
  while (*s == ' ' || *s == '\t')
    s++;
  if (!*s)
    return SHM_NUM_SYNTAX;
  const char *digits = s + (*s == '+' || *s == '-');
  if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))
    return SHM_NUM_HEX;
  char *end = NULL;
  errno = 0;
  const double v = strtod(s, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r' || *end == '\n'))
    end++;
  if (end == s || !end || *end != '\0')
    return SHM_NUM_SYNTAX;
  if (!isfinite(v) && errno != ERANGE)
    return SHM_NUM_NONFINITE; /* "inf", "nan" */
  /* glibc's strtod: ERANGE for overflow, underflow to 0 and subnormals */
  if (errno == ERANGE || !isfinite(v) || (v != 0 && !isnormal(v)))
    return SHM_NUM_RANGE;
  *out = v == 0 ? 0.0 : v; /* -0 reads as 0 */
  return 0;
}

const char *shm_parse_double_problem(int code) {
  switch (code) {
  case SHM_NUM_RANGE:
    return "is out of range (a number's magnitude must be 0 or from 2.2e-308 to 1.8e308)";
  case SHM_NUM_HEX:
    return "is hexadecimal (numbers are decimal, e.g. 16 or 1.5e-3)";
  case SHM_NUM_NONFINITE:
    return "is not a finite number";
  default:
    return "is not a number";
  }
}

double shm_param_to_si(const shm_model *model, size_t i, double display) {
  return display * model->params[i].to_si;
}

double shm_param_to_display(const shm_model *model, size_t i, double si) {
  return si / model->params[i].to_si;
}

double shm_params_display(const shm_params *ps, size_t i) {
  const double v = shm_param_to_display(ps->model, i, ps->value[i]);
  if (ps->given[i] || !(ps->model->params[i].flags & SHM_PARAM_DERIVED) || !isfinite(v))
    return v;
  char buf[40];
  snprintf(buf, sizeof buf, "%.15g", v);
  return strtod(buf, NULL);
}

/* Levenshtein distance, case-insensitive, for names up to 63 characters. */
static size_t edit_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b);
  if (la > 63 || lb > 63)
    return (size_t)-1;
  size_t row[64];
  for (size_t j = 0; j <= lb; j++)
    row[j] = j;
  for (size_t i = 1; i <= la; i++) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      const size_t up = row[j];
      const int ca = a[i - 1] | 0x20, cb = b[j - 1] | 0x20;
      const size_t sub = diag + (ca == cb ? 0 : 1);
      size_t best = up + 1 < row[j - 1] + 1 ? up + 1 : row[j - 1] + 1;
      row[j] = sub < best ? sub : best;
      diag = up;
    }
  }
  return row[lb];
}

const char *shm_params_suggest(const shm_model *model, const char *name) {
  const char *best = NULL;
  size_t best_d = (size_t)-1;
  for (size_t i = 0; i < model->n_params; i++) {
    const size_t d = edit_distance(name, model->params[i].name);
    if (d < best_d) {
      best_d = d;
      best = model->params[i].name;
    }
  }
  const size_t len = strlen(name);
  return (best && best_d <= (len < 4 ? 2 : len / 2 + 1)) ? best : NULL;
}

shm_status shm_params_lookup(const shm_model *model, const char *name, const char *what,
                             size_t *index, shm_error *err) {
  const long i = shm_model_param_index(model, name);
  if (i >= 0) {
    *index = (size_t)i;
    return SHM_OK;
  }
  /* the same quantity under another model's name (c on gear5d: c_psi) */
  for (size_t k = 0; k < shm_model_count(); k++) {
    const shm_model *o = shm_model_at(k);
    for (size_t r = 0; o != model && r < o->n_roles; r++) {
      const shm_role_binding *ob = &o->roles[r], *b = shm_model_role_binding(model, ob->role);
      if (shm_role_kind_of(ob->role) != SHM_ROLE_KIND_PARAM || strcmp(ob->name, name) != 0 ||
          !b)
        continue;
      if (b->sign == ob->sign)
        return shm_error_set(err, SHM_EUNKNOWN,
                             "%s: model '%s' has no parameter '%s' (did you mean '%s', its %s, "
                             "which model '%s' calls %s?)",
                             what, model->name, name, b->name, shm_role_label(ob->role),
                             o->name, name);
      return shm_error_set(err, SHM_EUNKNOWN,
                           "%s: model '%s' has no parameter '%s' (did you mean '%s', its %s? "
                           "model '%s' writes it %s = -%s: %s with the opposite sign)",
                           what, model->name, name, b->name, shm_role_label(ob->role), o->name,
                           name, b->name, b->name);
    }
  }
  const char *s = shm_params_suggest(model, name);
  if (s)
    return shm_error_set(err, SHM_EUNKNOWN,
                         "%s: model '%s' has no parameter '%s' (did you mean '%s'?)", what,
                         model->name, name, s);
  return shm_error_set(err, SHM_EUNKNOWN,
                       "%s: model '%s' has no parameter '%s' (see 'shimmy params --model %s')",
                       what, model->name, name, model->name);
}

static void format_bound(char *buf, size_t n, double v) {
  snprintf(buf, n, "%g", v);
}

shm_status shm_param_check_value(const shm_model *model, size_t i, double value, shm_error *err) {
  const shm_param_info *pi = &model->params[i];
  if (!isfinite(value))
    return shm_error_set(err, SHM_ERANGE, "%s must be a finite number (%s)", pi->name, pi->unit);
  const int lo_bad = (pi->flags & SHM_PARAM_LO_OPEN) ? !(value > pi->lo) : !(value >= pi->lo);
  const int hi_bad = (pi->flags & SHM_PARAM_HI_OPEN) ? !(value < pi->hi) : !(value <= pi->hi);
  if (lo_bad || hi_bad) {
    char lo[32], hi[32];
    format_bound(lo, sizeof lo, pi->lo);
    format_bound(hi, sizeof hi, pi->hi);
    const char *lop = (pi->flags & SHM_PARAM_LO_OPEN) ? ">" : ">=";
    const char *hip = (pi->flags & SHM_PARAM_HI_OPEN) ? "<" : "<=";
    if (isinf(pi->hi))
      return shm_error_set(err, SHM_ERANGE, "%s must be %s %s (%s), got %g", pi->name, lop, lo,
                           pi->unit, value);
    if (isinf(pi->lo))
      return shm_error_set(err, SHM_ERANGE, "%s must be %s %s (%s), got %g", pi->name, hip, hi,
                           pi->unit, value);
    return shm_error_set(err, SHM_ERANGE, "%s must be %s %s and %s %s (%s), got %g", pi->name,
                         lop, lo, hip, hi, pi->unit, value);
  }
  if ((pi->flags & SHM_PARAM_INTEGER) && value != floor(value))
    return shm_error_set(err, SHM_ERANGE, "%s must be a whole number, got %g", pi->name, value);
  return SHM_OK;
}

shm_status shm_params_set(shm_params *ps, const char *name, double value, const char *source,
                          shm_error *err) {
  size_t i;
  shm_status st = shm_params_lookup(ps->model, name, source ? source : "parameter", &i, err);
  if (st != SHM_OK)
    return st;
  st = shm_param_check_value(ps->model, i, value, err);
  if (st != SHM_OK)
    return st;
  ps->value[i] = shm_param_to_si(ps->model, i, value);
  ps->given[i] = 1;
  snprintf(ps->source[i], sizeof ps->source[i], "%s", source ? source : "set");
  return SHM_OK;
}

shm_status shm_params_assign(shm_params *ps, const char *assignment, const char *source,
                             shm_error *err) {
  const char *what = source ? source : "--set";
  const char *eq = strchr(assignment, '=');
  if (!eq || eq == assignment)
    return shm_error_set(err, SHM_EPARSE, "%s %s: expected NAME=VALUE", what, assignment);
  char name[64];
  const size_t len = (size_t)(eq - assignment);
  if (len >= sizeof name)
    return shm_error_set(err, SHM_EPARSE, "%s %s: parameter name too long", what, assignment);
  memcpy(name, assignment, len);
  name[len] = '\0';
  size_t i;
  shm_status st = shm_params_lookup(ps->model, name, what, &i, err);
  if (st != SHM_OK)
    return st;
  double v;
  const int bad = shm_parse_double(eq + 1, &v);
  if (bad)
    return shm_error_set(err, bad == SHM_NUM_RANGE ? SHM_ERANGE : SHM_EPARSE,
                         "%s %s: '%s' %s (%s in %s)", what, assignment, eq + 1,
                         shm_parse_double_problem(bad), name, ps->model->params[i].unit);
  st = shm_param_check_value(ps->model, i, v, err);
  if (st != SHM_OK) {
    char inner[sizeof err->msg];
    snprintf(inner, sizeof inner, "%s", err ? err->msg : "");
    return shm_error_set(err, st, "%s %s: %s", what, assignment, inner);
  }
  return shm_params_set(ps, name, v, what, err);
}

shm_status shm_params_finish(shm_params *ps, shm_error *err) {
  const shm_model *m = ps->model;
  if (m->derive)
    m->derive(ps->value, ps->given, m->user);
  for (size_t i = 0; i < m->n_params; i++) {
    if (!isfinite(ps->value[i]))
      return shm_error_set(err, SHM_ERANGE, "%s is not finite (derived from the others)",
                           m->params[i].name);
  }
  if (m->check) {
    char msg[400] = "";
    if (m->check(ps->value, msg, sizeof msg, m->user) != 0)
      return shm_error_set(err, SHM_ERANGE, "parameters of model '%s' are not physical: %s",
                           m->name, msg);
  }
  return SHM_OK;
}

void shm_params_eval(const shm_params *ps, size_t n, const size_t *idx, const double *si,
                     double *p_out) {
  const shm_model *m = ps->model;
  const size_t np = m->n_params < SHM_MAX_PARAMS ? m->n_params : SHM_MAX_PARAMS;
  unsigned char given[SHM_MAX_PARAMS];
  memcpy(p_out, ps->value, np * sizeof *p_out);
  memcpy(given, ps->given, np);
  for (size_t j = 0; j < n; j++) {
    p_out[idx[j]] = si[j];
    given[idx[j]] = 1;
  }
  if (m->derive)
    m->derive(p_out, given, m->user);
}
