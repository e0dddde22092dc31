/* sweep.c: parsing of parameter sweeps "NAME=START:STOP:N" and "NAME=V1,V2,...". */
#include "shimmy/sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/params.h"

/* Split "NAME=REST" into name (into buf) and REST; look up the parameter. */
static shm_status split_name(const shm_model *model, const char *spec, const char *what,
                             char *name, size_t name_len, const char **rest, size_t *param,
                             shm_error *err) {
  const char *eq = strchr(spec, '=');
  if (!eq || eq == spec || (size_t)(eq - spec) >= name_len)
    return shm_error_set(err, SHM_EPARSE, "%s %s: expected NAME=START:STOP:N or NAME=V1,V2,...",
                         what, spec);
  memcpy(name, spec, (size_t)(eq - spec));
  name[eq - spec] = '\0';
  *rest = eq + 1;
  return shm_params_lookup(model, name, what, param, err);
}

/* Split s at `sep` into at most `max` fields copied into fields[][64]. */
static size_t split(const char *s, char sep, char fields[][64], size_t max, int *too_long) {
  size_t n = 0;
  *too_long = 0;
  while (n < max) {
    const char *end = strchr(s, sep);
    const size_t len = end ? (size_t)(end - s) : strlen(s);
    if (len >= 64) {
      *too_long = 1;
      return n;
    }
    memcpy(fields[n], s, len);
    fields[n][len] = '\0';
    n++;
    if (!end)
      return n;
    s = end + 1;
  }
  return n + 1; /* more fields than max */
}

static shm_status check_all(const shm_model *model, const char *what, const char *spec,
                            const shm_sweep *sw, shm_error *err) {
  for (size_t i = 0; i < sw->n; i++) {
    const double v = shm_param_to_display(model, sw->param, sw->value[i]);
    shm_status st = shm_param_check_value(model, sw->param, v, err);
    if (st != SHM_OK) {
      char inner[sizeof err->msg];
      snprintf(inner, sizeof inner, "%s", err ? err->msg : "");
      return shm_error_set(err, st, "%s %s: %s", what, spec, inner);
    }
  }
  return SHM_OK;
}

/* n values from a to b (display units, both ends included) into sw->value (SI). */
static shm_status fill_linear(const shm_model *model, double a, double b, size_t n,
                              shm_sweep *sw) {
  sw->n = n;
  sw->value = malloc(n * sizeof *sw->value);
  if (!sw->value)
    return SHM_ENOMEM;
  for (size_t i = 0; i < n; i++) {
    const double s = n == 1 ? 0.0 : (double)i / (double)(n - 1);
    /* b - a overflows for ends near +-1.8e308: then a(1-s) + b s */
    const double span = b - a;
    const double v = i + 1 == n && n > 1 ? b
                     : isfinite(span)     ? a + s * span
                                          : a * (1.0 - s) + b * s;
    sw->value[i] = shm_param_to_si(model, sw->param, v);
  }
  return SHM_OK;
}

shm_status shm_sweep_linear(const shm_model *model, size_t param, double start, double stop,
                            size_t n, shm_sweep *sw, shm_error *err) {
  memset(sw, 0, sizeof *sw);
  if (param >= model->n_params)
    return shm_error_set(err, SHM_EINVAL, "sweep: no parameter %zu in model %s", param,
                         model->name);
  sw->param = param;
  snprintf(sw->spec, sizeof sw->spec, "%s=%.17g:%.17g:%zu", model->params[param].name, start,
           stop, n);
  if (n < 1 || n > SHM_SWEEP_MAX_POINTS || !isfinite(start) || !isfinite(stop) ||
      (n > 1 && start == stop))
    return shm_error_set(err, SHM_ERANGE,
                         "sweep %s: need finite ends, distinct for more than one point, and "
                         "1 to %d points",
                         sw->spec, SHM_SWEEP_MAX_POINTS);
  if (fill_linear(model, start, stop, n, sw) != SHM_OK)
    return shm_error_set(err, SHM_ENOMEM, "sweep %s: out of memory", sw->spec);
  const shm_status st = check_all(model, "sweep", sw->spec, sw, err);
  if (st != SHM_OK)
    shm_sweep_free(sw);
  return st;
}

shm_status shm_sweep_list(const shm_model *model, size_t param, size_t n, const double *values,
                          shm_sweep *sw, shm_error *err) {
  memset(sw, 0, sizeof *sw);
  if (param >= model->n_params || n < 1 || n > SHM_SWEEP_MAX_POINTS)
    return shm_error_set(err, SHM_EINVAL, "sweep: parameter %zu, %zu values: no such sweep",
                         param, n);
  sw->param = param;
  size_t len = (size_t)snprintf(sw->spec, sizeof sw->spec, "%s=", model->params[param].name);
  sw->value = malloc(n * sizeof *sw->value);
  if (!sw->value)
    return shm_error_set(err, SHM_ENOMEM, "sweep %s...: out of memory", sw->spec);
  sw->n = n;
  for (size_t i = 0; i < n; i++) {
    if (len < sizeof sw->spec)
      len += (size_t)snprintf(sw->spec + len, sizeof sw->spec - len, "%s%.17g", i ? "," : "",
                              values[i]);
    sw->value[i] = shm_param_to_si(model, param, values[i]);
  }
  const shm_status st = check_all(model, "sweep", sw->spec, sw, err);
  if (st != SHM_OK)
    shm_sweep_free(sw);
  return st;
}

shm_status shm_sweep_parse(const shm_model *model, const char *spec, const char *what,
                           shm_sweep *sw, shm_error *err) {
  memset(sw, 0, sizeof *sw);
  snprintf(sw->spec, sizeof sw->spec, "%s", spec);
  char name[64];
  const char *rest = NULL;
  shm_status st = split_name(model, spec, what, name, sizeof name, &rest, &sw->param, err);
  if (st != SHM_OK)
    return st;
  const char *unit = model->params[sw->param].unit;
  if (strchr(rest, ':')) {
    char f[4][64];
    int too_long;
    const size_t nf = split(rest, ':', f, 3, &too_long);
    double a, b, nd;
    for (size_t k = 0; !too_long && nf == 3 && k < 3; k++) {
      double ignored;
      const int bad = shm_parse_double(f[k], &ignored);
      if (bad && bad != SHM_NUM_SYNTAX)
        return shm_error_set(err, SHM_EPARSE, "%s %s: '%s' %s", what, spec, f[k],
                             shm_parse_double_problem(bad));
    }
    if (too_long || nf != 3 || shm_parse_double(f[0], &a) || shm_parse_double(f[1], &b) ||
        shm_parse_double(f[2], &nd))
      return shm_error_set(err, SHM_EPARSE,
                           "%s %s: expected %s=START:STOP:N with numbers (%s) and a count",
                           what, spec, name, unit);
    if (nd < 1 || nd != floor(nd) || nd > SHM_SWEEP_MAX_POINTS)
      return shm_error_set(err, SHM_ERANGE,
                           "%s %s: the number of points N must be a whole number from 1 to %d",
                           what, spec, SHM_SWEEP_MAX_POINTS);
    if (nd > 1 && a == b)
      return shm_error_set(err, SHM_ERANGE, "%s %s: START equals STOP but N > 1", what, spec);
    st = fill_linear(model, a, b, (size_t)nd, sw);
    if (st != SHM_OK)
      return shm_error_set(err, st, "%s %s: out of memory", what, spec);
  } else {
    size_t count = 1;
    for (const char *c = rest; *c; c++)
      count += *c == ',';
    sw->value = malloc(count * sizeof *sw->value);
    if (!sw->value)
      return shm_error_set(err, SHM_ENOMEM, "%s %s: out of memory", what, spec);
    const char *s = rest;
    for (size_t i = 0; i < count; i++) {
      const char *end = strchr(s, ',');
      char field[64];
      const size_t len = end ? (size_t)(end - s) : strlen(s);
      double v;
      int bad;
      if (len >= sizeof field) {
        shm_sweep_free(sw);
        return shm_error_set(err, SHM_EPARSE, "%s %s: value too long", what, spec);
      }
      memcpy(field, s, len);
      field[len] = '\0';
      if ((bad = shm_parse_double(field, &v)) != 0) {
        shm_sweep_free(sw);
        return shm_error_set(err, SHM_EPARSE,
                             "%s %s: '%s' %s (expected %s=V1,V2,... in %s or "
                             "%s=START:STOP:N)",
                             what, spec, field, shm_parse_double_problem(bad), name, unit, name);
      }
      sw->value[i] = shm_param_to_si(model, sw->param, v);
      sw->n = i + 1;
      s = end ? end + 1 : s + len;
    }
  }
  st = check_all(model, what, spec, sw, err);
  if (st != SHM_OK)
    shm_sweep_free(sw);
  return st;
}

shm_status shm_range_parse(const shm_model *model, const char *spec, const char *what,
                           size_t *param, double *lo_si, double *hi_si, shm_error *err) {
  char name[64];
  const char *rest = NULL;
  shm_status st = split_name(model, spec, what, name, sizeof name, &rest, param, err);
  if (st != SHM_OK)
    return st;
  char f[3][64];
  int too_long;
  const size_t nf = split(rest, ':', f, 2, &too_long);
  double a, b;
  for (size_t k = 0; !too_long && nf == 2 && k < 2; k++) {
    double ignored;
    const int bad = shm_parse_double(f[k], &ignored);
    if (bad && bad != SHM_NUM_SYNTAX)
      return shm_error_set(err, SHM_EPARSE, "%s %s: '%s' %s", what, spec, f[k],
                           shm_parse_double_problem(bad));
  }
  if (too_long || nf != 2 || shm_parse_double(f[0], &a) || shm_parse_double(f[1], &b))
    return shm_error_set(err, SHM_EPARSE, "%s %s: expected %s=MIN:MAX in %s", what, spec, name,
                         model->params[*param].unit);
  if (!(b > a))
    return shm_error_set(err, SHM_ERANGE, "%s %s: the range is empty or inverted (MIN >= MAX)",
                         what, spec);
  *lo_si = shm_param_to_si(model, *param, a);
  *hi_si = shm_param_to_si(model, *param, b);
  return SHM_OK;
}

void shm_sweep_free(shm_sweep *sw) {
  if (!sw)
    return;
  free(sw->value);
  sw->value = NULL;
  sw->n = 0;
}

void shm_sweep_grid_point(const shm_sweep *sweeps, size_t n, size_t k, size_t *idx, double *si) {
  for (size_t s = 0; s < n; s++) {
    const size_t ns = sweeps[s].n;
    idx[s] = sweeps[s].param;
    si[s] = sweeps[s].value[k % ns];
    k /= ns;
  }
}
