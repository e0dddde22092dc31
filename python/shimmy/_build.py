"""_build.py: the cffi (API mode) build of shimmy's Python module, shimmy._shimmy.

    /usr/bin/python3 _build.py OUT_DIR --include DIR [--include DIR] --lib DIR [--rpath DIR]

compiles a C module against the public headers (<shimmy/shimmy.h> in the
--include folders), links it with libshimmy in --lib (found at run time in
the --rpath folders, else by the dynamic loader's search) and writes
OUT_DIR/shimmy/_shimmy*.so. The declarations below are the
part of the C API the package calls; structures end in `...;` so that the C
compiler, not this file, decides their layout."""
import argparse

import cffi

CDEF = r"""
typedef int... shm_status;
#define SHM_OK ...
#define SHM_EINVAL ...
#define SHM_ERANGE ...
#define SHM_EPARSE ...
#define SHM_EUNKNOWN ...
#define SHM_ENOMEM ...
#define SHM_EIO ...
#define SHM_ECANCELED ...
typedef struct { shm_status status; char msg[...]; ...; } shm_error;
const char *shm_strerror(int status);
const char *shm_version(void);

typedef struct { const char *name; const char *unit; const char *description; ...; } shm_var_info;
typedef struct {
  const char *name; const char *symbol; const char *unit; double to_si; double def;
  double lo, hi; unsigned flags; const char *description; ...;
} shm_param_info;
#define SHM_PARAM_LO_OPEN ...
#define SHM_PARAM_HI_OPEN ...
#define SHM_PARAM_DERIVED ...
#define SHM_PARAM_INTEGER ...
typedef struct shm_model {
  const char *name; const char *description;
  size_t n_states; const shm_var_info *states;
  size_t n_params; const shm_param_info *params;
  size_t n_outputs; const shm_var_info *outputs;
  ...;
} shm_model;
size_t shm_model_count(void);
const shm_model *shm_model_at(size_t i);
const shm_model *shm_model_find(const char *name);
typedef int... shm_role;
#define SHM_ROLE_SPEED ...
long shm_model_role(const shm_model *m, shm_role role);
int shm_model_initial_state(const shm_model *m, const double *p, double *x);
int shm_model_equilibrium(const shm_model *m, const double *p, double *x);

typedef struct { const shm_model *model; double *value; unsigned char *given; char (*source)[96]; ...; } shm_params;
shm_params *shm_params_create(const shm_model *model, shm_error *err);
void shm_params_destroy(shm_params *ps);
shm_status shm_params_set(shm_params *ps, const char *name, double value, const char *source,
                          shm_error *err);
shm_status shm_params_load_ini(shm_params *ps, const char *path, shm_error *err);
shm_status shm_params_finish(shm_params *ps, shm_error *err);
double shm_param_to_display(const shm_model *model, size_t i, double si);
shm_status shm_params_lookup(const shm_model *model, const char *name, const char *what,
                             size_t *index, shm_error *err);

typedef struct { size_t param; size_t n; double *value; char spec[...]; ...; } shm_sweep;
shm_status shm_sweep_parse(const shm_model *model, const char *spec, const char *what,
                           shm_sweep *sw, shm_error *err);
shm_status shm_range_parse(const shm_model *model, const char *spec, const char *what,
                           size_t *param, double *lo_si, double *hi_si, shm_error *err);
void shm_sweep_free(shm_sweep *sw);

typedef int (*shm_progress_fn)(void *user, size_t done, size_t total);
typedef struct { int threads; shm_progress_fn progress; void *user; ...; } shm_study_control;
extern "Python" int shimmy_py_progress(void *user, size_t done, size_t total);

typedef struct { double rtol; double atol; ...; } shm_ode_options;
void shm_ode_options_default(shm_ode_options *opt);
typedef struct shm_ode_method shm_ode_method;
size_t shm_ode_method_count(void);
const shm_ode_method *shm_ode_method_at(size_t i);
const shm_ode_method *shm_ode_method_find(const char *name);
const char *shm_ode_method_name(const shm_ode_method *m);
int shm_ode_method_needs_series(const shm_ode_method *m);
int shimmy_py_has_taylor(const shm_model *m);

typedef struct { long steps; long rejected; long rhs_evals; ...; } shm_ode_stats;
typedef struct {
  size_t n_states, n_outputs; size_t n; size_t width; double *rows; shm_ode_stats stats; ...;
} shm_history;
shm_status shm_simulate_history(const shm_model *model, const double *p,
                                const shm_ode_method *method, const shm_ode_options *opt,
                                const double *x0, double t_end, double dt, shm_history **out,
                                shm_error *err);
void shm_history_free(shm_history *h);

#define SHM_EIG_MAX_SWEEPS ...
typedef struct { size_t n_sweeps; shm_sweep sweep[...]; shm_study_control control; ...; }
  shm_eig_sweep_options;
typedef struct {
  size_t n_sweeps; size_t n_points, n_states; double *value; double *re, *im; double *max_re;
  int *stable; int *n_unstable; shm_status *status; char **message; size_t n_failed;
  double *zeta; double *freq; ...;
} shm_eig_sweep_result;
shm_eig_sweep_options shm_eig_sweep_options_default(void);
shm_status shm_eig_sweep_run(const shm_params *ps, const shm_eig_sweep_options *o,
                             shm_eig_sweep_result **out, shm_error *err);
void shm_eig_sweep_free(shm_eig_sweep_result *r);

typedef int... shm_boundary_kind;
typedef struct { double value; double omega; shm_boundary_kind kind; int n_unstable_below;
                 int n_unstable_above; ...; } shm_crossing;
typedef struct { double q; int critical; double p; double omega; shm_boundary_kind kind; ...; }
  shm_stable_end;
typedef struct { shm_stable_end lo, hi; ...; } shm_stable_interval;
typedef int... shm_critical_question;
#define SHM_CRITICAL_CROSSINGS ...
#define SHM_CRITICAL_REQUIRE_STABLE ...
typedef struct {
  shm_critical_question question; size_t param; double lo, hi; shm_sweep sweep; size_t n_scan;
  size_t require_param; double require_lo, require_hi; size_t grid_nodes;
  shm_study_control control; ...;
} shm_critical_options;
typedef struct {
  shm_critical_question question; size_t param; double lo, hi; size_t n_scan;
  int has_sweep; size_t n_values; size_t *first; size_t n_crossings; shm_crossing *crossing;
  shm_status *status; char **message; size_t n_failed;
  size_t require_param; double require_lo, require_hi; size_t grid_nodes;
  size_t n_intervals; shm_stable_interval *interval; ...;
} shm_critical_result;
shm_critical_options shm_critical_options_default(void);
shm_status shm_critical_run(const shm_params *ps, const shm_critical_options *o,
                            shm_critical_result **out, shm_error *err);
void shm_critical_free(shm_critical_result *r);
int shm_boundary_clip_axis(const shm_model *m, size_t param, double *lo, double *hi);
void shm_critical_default_range(const shm_params *ps, size_t param, double *lo, double *hi);
const char *shm_crossing_change(const shm_crossing *c);

typedef int... shm_settle_outcome;
const char *shm_settle_outcome_name(shm_settle_outcome o);
typedef int... shm_cycles_starts;
#define SHM_CYCLES_START_SMALL ...
#define SHM_CYCLES_START_LARGE ...
#define SHM_CYCLES_START_BOTH ...
#define SHM_CYCLES_MAX_SWEEPS ...
const char *shm_cycles_start_name(shm_cycles_starts start);
typedef struct shm_cycles_result shm_cycles_result;
typedef struct {
  size_t n_sweeps; shm_sweep sweep[...]; int starts; const double *small; const double *large;
  int warm; int polish; double t_max; double settle_tol; size_t n_agree; double decay_tol;
  long section_state; long amp_output; const shm_ode_method *method; shm_ode_options ode;
  const shm_ode_method *shoot_method; double shoot_tol; shm_study_control control; ...;
} shm_cycles_options;
struct shm_cycles_result {
  size_t n_sweeps; size_t n_points, n_starts, n_rows, n_states; double *axis;
  size_t section_state; long amp_output;
  shm_cycles_starts *start; shm_status *status; char **message; shm_settle_outcome *outcome;
  double *section_amp; double *output_amp; double *omega; double *period; double *t_end;
  size_t *cycles; double *rel_change; double *growth_rate; int *refined; double *max_mult;
  int *bistable; double *x_final; size_t n_failed; ...;
};
shm_cycles_options shm_cycles_options_default(void);
shm_status shm_cycles_run(const shm_params *ps, const shm_cycles_options *o,
                          shm_cycles_result **out, shm_error *err);
void shm_cycles_free(shm_cycles_result *r);
"""

SOURCE = r"""
#include <shimmy/shimmy.h>
/* Whether the model gives Taylor coefficients (the command line's default
 * integrator is then taylor), without exposing its callbacks to cdef. */
static int shimmy_py_has_taylor(const shm_model *m) { return m->taylor != NULL; }
"""


def builder(include_dirs, lib_dir, rpaths):
    ffi = cffi.FFI()
    ffi.cdef(CDEF)
    ffi.set_source("shimmy._shimmy", SOURCE, include_dirs=list(include_dirs), library_dirs=[lib_dir],
                   libraries=["shimmy"], runtime_library_dirs=list(rpaths),
                   extra_compile_args=["-O2", "-std=c17"])
    return ffi


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--include", action="append", required=True)
    ap.add_argument("--lib", required=True)
    ap.add_argument("--rpath", action="append", default=[])
    a = ap.parse_args()
    builder(a.include, a.lib, a.rpath).compile(tmpdir=a.out, verbose=False)
