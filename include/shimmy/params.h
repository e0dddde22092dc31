/* params.h: a parameter set for a model.
 *
 * Precedence: the model's defaults, then an INI file (section [parameters],
 * lines NAME = VALUE), then NAME=VALUE overrides. Values are typed in display
 * units (shm_param_info.unit: the tyre-law angles in degrees, everything else
 * SI) and stored in SI. Derived parameters (e.g. kappa = -0.15 a^2 cFa Fz) are
 * recomputed from the others unless the user set them. */
#ifndef SHIMMY_PARAMS_H
#define SHIMMY_PARAMS_H

#include <stddef.h>

#include "shimmy/model.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most parameters a model may have. */
#define SHM_MAX_PARAMS 256

typedef struct {
  const shm_model *model;
  double *value;        /* [n_params] SI, derived values filled by shm_params_finish */
  unsigned char *given; /* [n_params] 1 where the user set the value */
  char (*source)[96];   /* [n_params] "default", "derived", "gear.ini:12", "--set" */
} shm_params;

/* Defaults of `model` with derived values filled; the caller owns the set
 * (shm_params_destroy). NULL with the reason in err: SHM_EINVAL (no model, or
 * one with more than SHM_MAX_PARAMS parameters), SHM_ENOMEM. */
shm_params *shm_params_create(const shm_model *model, shm_error *err);
/* A copy of ps (values, given flags, sources), or NULL with err as above. */
shm_params *shm_params_clone(const shm_params *ps, shm_error *err);
void shm_params_destroy(shm_params *ps); /* NULL-safe */

/* Set parameter `name` to `value` in display units. Checks the name (an
 * unknown one gets the closest known name suggested), finiteness and the
 * range. `source` (may be NULL) is recorded for provenance. */
shm_status shm_params_set(shm_params *ps, const char *name, double value, const char *source,
                          shm_error *err);

/* Parse "NAME=VALUE" (VALUE a number in display units) and set it. */
shm_status shm_params_assign(shm_params *ps, const char *assignment, const char *source,
                             shm_error *err);

/* Read an INI file: section [parameters], lines NAME = VALUE, ';' or '#'
 * comments. Errors name the file and line. */
shm_status shm_params_load_ini(shm_params *ps, const char *path, shm_error *err);

/* Recompute derived values and run the model's consistency check. Call after
 * the last set; the analyses assume a finished set. */
shm_status shm_params_finish(shm_params *ps, shm_error *err);

/* The finished SI vector with some parameters replaced: p_out = ps->value with
 * p_out[idx[j]] = si[j] for j < n, derived values recomputed for the
 * parameters the user did not set and that are not in idx. Thread-safe (reads
 * ps only). */
void shm_params_eval(const shm_params *ps, size_t n, const size_t *idx, const double *si,
                     double *p_out);

/* Check a display-unit value against parameter i's range; message on error. */
shm_status shm_param_check_value(const shm_model *model, size_t i, double value, shm_error *err);

/* Conversions between display units and SI for parameter i. */
double shm_param_to_si(const shm_model *model, size_t i, double display);
double shm_param_to_display(const shm_model *model, size_t i, double si);

/* Parameter i of ps in display units, as a table shows it: a derived value
 * the user did not set rounded to 15 significant digits, so that the float
 * noise of its formula does not show (kappa = -0.15 a^2 cFa Fz at Fz = 32400
 * is -972, not -971.9999999999998); any other value as stored. */
double shm_params_display(const shm_params *ps, size_t i);

/* The known parameter name closest to `name` (edit distance), or NULL. */
const char *shm_params_suggest(const shm_model *model, const char *name);

/* Parse a whole finite decimal number (surrounding blanks allowed, nothing
 * else): 0 on success, else one of SHM_NUM_* saying what is wrong. Decimal
 * only: hexadecimal ("0x10"), "inf" and "nan" are refused, as are values a
 * double cannot hold (|v| > 1.8e308) or holds only without full precision
 * (subnormal, 0 < |v| < 2.2e-308, or one that underflows to 0). */
enum { SHM_NUM_SYNTAX = -1, SHM_NUM_RANGE = -2, SHM_NUM_HEX = -3, SHM_NUM_NONFINITE = -4 };
int shm_parse_double(const char *s, double *out);
/* The words for a non-zero result of shm_parse_double, to follow the text
 * ("'0x10' is hexadecimal (...)"). */
const char *shm_parse_double_problem(int code);

/* Index of parameter `name`, or an SHM_EUNKNOWN error with a suggestion;
 * `what` names the input in the message (e.g. "--set"). */
shm_status shm_params_lookup(const shm_model *model, const char *name, const char *what,
                             size_t *index, shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
