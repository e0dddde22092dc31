/* model.h: a gear model is a constant descriptor.
 *
 * A model names its states, parameters and outputs, and gives its right-hand
 * side x' = f(t, x; p), optionally an analytic Jacobian, the switching
 * surfaces g(t, x; p) = 0 of its non-smooth terms (where f has a kink or a
 * jump, so that integrators stop there instead of stepping across), and, for
 * hybrid models such as dry friction, a discrete mode that changes at those
 * surfaces.
 *
 * Parameters reach the model as a flat array p[] in SI units (angles in rad),
 * in the order of `params`.  Display units (the units a user types, e.g. the
 * tyre-law angles in degrees) are converted by the params module with the
 * factor `to_si`.  A model is either built in (one file in src/models/ and
 * one line in the registry, src/models/registry.c) or a plugin: a shared
 * object of the user's own, built against this header alone and loaded at
 * run time (shm_model_load, below; docs/writing-a-model.md). Every analysis
 * works on either. */
#ifndef SHIMMY_MODEL_H
#define SHIMMY_MODEL_H

#include <stddef.h>

#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A state or an output: name as typed on the command line, SI unit, meaning. */
typedef struct {
  const char *name;
  const char *unit;
  const char *description;
} shm_var_info;

/* Parameter flags. */
enum {
  SHM_PARAM_LO_OPEN = 1u << 0, /* lower bound excluded (value must be > lo) */
  SHM_PARAM_HI_OPEN = 1u << 1, /* upper bound excluded (value must be < hi) */
  SHM_PARAM_DERIVED = 1u << 2, /* computed by derive() unless the user sets it */
  SHM_PARAM_INTEGER = 1u << 3  /* must be a whole number */
};

/* A parameter: everything in display units except to_si. */
typedef struct {
  const char *name;        /* identifier, e.g. "cFa" */
  const char *symbol;      /* symbol in the paper, e.g. "cFα" */
  const char *unit;        /* display unit, e.g. "deg", "N m/rad" */
  double to_si;            /* SI value = display value * to_si */
  double def;              /* default (display units) */
  double lo, hi;           /* valid range (display units); +-HUGE_VAL: unbounded */
  unsigned flags;          /* SHM_PARAM_* */
  const char *description; /* meaning, and for derived values the formula */
} shm_param_info;

/* Callback conventions (SUNDIALS): return 0 on success, > 0 for a recoverable
 * failure (the integrator retries with a smaller step), < 0 for a fatal one.
 * x, p are inputs; `mode` is the discrete state (0 for smooth or kinked
 * models). Jacobians are row-major n x n: J[i*n + j] = df_i/dx_j.
 *
 * Every callback gets, as its last argument, the descriptor's `user`
 * pointer (shm_model.user; NULL for the built-in models): the model's own
 * data, e.g. the object of a model written in another language behind a
 * C trampoline. The analyses call the callbacks from many threads at once
 * (sweeps run their points in parallel), so what `user` points to must be
 * safe to read concurrently (or the model must lock it).
 *
 * Mode 0 is a hybrid model's REFERENCE mode: its rhs must be defined at every
 * state, with the non-smooth terms evaluated from the state itself (for dry
 * friction -Md sign(psi_dot), sign(0) = 0). The linear analyses (eigenvalues,
 * Hopf points, equilibrium continuation, harmonic balance) linearise in mode
 * 0, so a term that is piecewise constant there (Coulomb friction) does not
 * enter them; simulation and the flow of orbit.h run in the modes mode_at
 * gives, and f at a state in its own mode is shm_model_rhs_at. */
typedef int (*shm_rhs_fn)(double t, const double *x, double *dx, const double *p, unsigned mode,
                          void *user);
typedef int (*shm_jac_fn)(double t, const double *x, double *jac, const double *p, unsigned mode,
                          void *user);
typedef int (*shm_taylor_fn)(double t, const double *x, const double *p, unsigned mode,
                             size_t order, double *c, double *gc, void *user);

/* The most kinks a static law may list (shm_nonlinearity.kinks). */
#define SHM_NL_MAX_KINKS 8

/* A static nonlinearity of a model, y = f(u), of one input signal u = u(x; p)
 * (e.g. the side force Fy/Fz of the slip angle alpha = atan(y1/sigma)). The
 * describing-function analyses (df.h) replace f by a gain N(A) at the
 * amplitude A of u; they need f odd in u (f(-u) = -f(u)) and the input zero
 * at the model's equilibrium. */
typedef struct {
  const char *name;       /* e.g. "Fy"; unique within the model */
  const char *input;      /* name of the input signal, e.g. "alpha": laws
                             with the same input share its amplitude */
  const char *input_unit; /* e.g. "rad" */
  const char *description;
  /* The input signal u(x; p), p in SI. (`user`: shm_model.user, as for
   * every callback.) */
  double (*signal)(const double *x, const double *p, void *user);
  /* The static law f(u; p) in the units the quasi-linear rhs multiplies. */
  double (*law)(double u, const double *p, void *user);
  /* The points u > 0 where f has a kink or a jump, into u[SHM_NL_MAX_KINKS];
   * returns their number. NULL: f is smooth. */
  size_t (*kinks)(const double *p, double *u, void *user);
  /* Closed-form describing function N(A; p), A >= 0. NULL: numerical
   * projection of `law` split at its kinks. */
  double (*describing)(double A, const double *p, void *user);
  /* The largest input amplitude at which a limit cycle is looked for by
   * default (input units), e.g. 1.5 rad for a slip angle (< pi/2). */
  double amp_max;
  /* The default upper end of the range polynomial approximations of the
   * describing function are fitted over (from 0): the amplitudes of
   * interest, e.g. 0.2 rad for Somieski's tyre (his largest cycle). */
  double amp_fit;
} shm_nonlinearity;

/* The quasi-linear right-hand side: f of the model with each nonlinearity j
 * replaced by gain[j] * u_j(x) (gain[n_nonlin], in the law's units per input
 * unit). Same return convention as shm_rhs_fn. */
typedef int (*shm_quasi_rhs_fn)(double t, const double *x, double *dx, const double *p,
                                const double *gain, void *user);

/* Roles: what a parameter, a state or an output means to the analyses, so
 * that no analysis, command or report section has to know a model's names.
 * A model declares the roles it has (shm_model.roles); an analysis asks for
 * a role (shm_model_role) and, where the model has none, does without or
 * says which role the model lacks. The first block names parameters, the
 * second states, the third outputs (shm_role_kind). */
typedef enum {
  SHM_ROLE_NONE = 0,
  /* parameters */
  SHM_ROLE_SPEED,              /* forward (rolling) speed, m/s */
  SHM_ROLE_TORSION_DAMPING,    /* torsional damping of the strut, N m s/rad */
  SHM_ROLE_TORSION_STIFFNESS,  /* torsional stiffness of the strut, N m/rad */
  SHM_ROLE_CASTER,             /* caster (trail) length, m */
  SHM_ROLE_RELAXATION_LENGTH,  /* tyre relaxation length, m */
  SHM_ROLE_VERTICAL_LOAD,      /* vertical load on the tyre, N */
  SHM_ROLE_TREAD_DAMPING,      /* the tyre's tread-width moment coefficient kappa, N m^2/rad */
  SHM_ROLE_FRICTION_MOMENT,    /* dry (Coulomb) friction moment of the torsional bearing, N m */
  SHM_ROLE_INITIAL_TORSION,    /* initial torsion angle of a scenario start, rad */
  SHM_ROLE_SATURATION_SLIP,    /* slip angle at which the tyre's side force saturates, deg */
  SHM_ROLE_SPEED_RATE,         /* rate at which the speed falls with time (braking), m/s^2;
                                  the model is autonomous only where it is 0, and limit-cycle
                                  studies hold it at 0 (study_cycles.h) */
  SHM_ROLE_PARAM_END_,
  /* states */
  SHM_ROLE_TORSION_ANGLE = SHM_ROLE_PARAM_END_ + 1, /* torsion (yaw) angle of the wheel, rad */
  SHM_ROLE_TORSION_RATE,       /* its rate, rad/s */
  SHM_ROLE_TYRE_DEFLECTION,    /* lateral deflection of the tyre's contact point, m */
  SHM_ROLE_STATE_END_,
  /* outputs */
  SHM_ROLE_SLIP_ANGLE = SHM_ROLE_STATE_END_ + 1, /* tyre slip angle, rad */
  SHM_ROLE_SIDE_FORCE,         /* tyre side force, N */
  SHM_ROLE_OUTPUT_END_
} shm_role;

typedef enum {
  SHM_ROLE_KIND_NONE,
  SHM_ROLE_KIND_PARAM,
  SHM_ROLE_KIND_STATE,
  SHM_ROLE_KIND_OUTPUT
} shm_role_kind;

/* A role of the model: the name of the parameter, state or output that
 * plays it, and the sign that relates the model's value to the physical
 * quantity the role names (+1: the same; -1: the model stores its negative,
 * e.g. Somieski's restoring stiffness c < 0 and damping k < 0). */
typedef struct {
  shm_role role;
  const char *name;
  int sign;
} shm_role_binding;

struct shm_model_ext; /* model-specific extras (shimmy/model_ext.h) */

typedef struct shm_model {
  const char *name;
  const char *description;

  size_t n_states;
  const shm_var_info *states;
  size_t n_params;
  const shm_param_info *params;
  size_t n_outputs;
  const shm_var_info *outputs;

  /* Fill derived parameters (flag SHM_PARAM_DERIVED) whose given[i] is 0,
   * from the others; p in SI. NULL if the model has none. */
  void (*derive)(double *p, const unsigned char *given, void *user);

  /* Physical consistency beyond per-parameter ranges (p in SI, derived values
   * filled). Return 0 if consistent, else nonzero with a message naming the
   * parameters at fault. NULL: no extra checks. */
  int (*check)(const double *p, char *msg, size_t msg_len, void *user);

  /* Time: rhs, output and switching receive t, so a model may make its
   * operating point depend on time (e.g. `landing`: the speed V(t) falling
   * with braking, each tyre's Fz from the state). The linear analyses (eig,
   * boundary, df) linearise at t = 0, i.e. with the time-dependent values
   * frozen at their initial ones; the equilibrium is an equilibrium of
   * f(0, x). */
  shm_rhs_fn rhs;      /* required */
  shm_jac_fn jacobian; /* NULL: finite differences */

  /* Named outputs y[n_outputs] at a state (e.g. alpha, Fy, Mz). */
  void (*output)(double t, const double *x, const double *p, unsigned mode, double *y, void *user);

  /* Switching surfaces g[n_switch] (zero on the surface), with names. */
  size_t n_switch;
  const char *const *switch_names;
  void (*switching)(double t, const double *x, const double *p, unsigned mode, double *g,
                    void *user);

  /* Hybrid models: the mode to continue in after reaching surface `which`
   * (or at the start, which == (size_t)-1), given the state there. It may
   * project x onto the new mode's constraint (e.g. psi_dot = 0 when sticking).
   * NULL: the mode is always 0. */
  unsigned (*mode_at)(double t, double *x, const double *p, unsigned mode, size_t which,
                      void *user);

  /* The equilibrium whose stability the linear analyses study (x in SI):
   * f(0, x) = 0, e.g. the static stroke and tyre deflections under load.
   * Return 0 on success. NULL: the origin. */
  int (*equilibrium)(const double *p, double *x, void *user);

  /* The start of a simulation when the user names no state (x in SI): a
   * scenario the parameters describe, e.g. `landing`'s touchdown (tyres
   * just touching, sink rate, wheels not spinning). States the user names
   * (simulate --init) override it. Return 0 on success. NULL: the origin.
   * Analyses that study the equilibrium (limit-cycle, df --compare-sim)
   * start from the equilibrium plus offsets instead. */
  int (*initial)(const double *p, double *x, void *user);

  /* Static nonlinearities, for describing-function analyses (df.h): the
   * list, and the right-hand side with each replaced by a gain. n_nonlin = 0
   * (and rhs_quasi NULL): the model does not support them. */
  size_t n_nonlin;
  const shm_nonlinearity *nonlin;
  shm_quasi_rhs_fn rhs_quasi;

  /* Optional: the Taylor coefficients of the solution through (t, x) in
   * `mode`, to `order` (<= SHM_TAYLOR_MAX_ORDER of taylor.h):
   * c[k n_states + i] = x_i^(k)(t) / k!, c[0..n_states-1] = x. The law of
   * each non-smooth term is the one on the side of its switching surface
   * where x is (on a surface: the side it is moving to), continued
   * analytically past the surface; gc: see taylor_switching. Enables the
   * "taylor" integrator. NULL:
   * the model does not give them. */
  shm_taylor_fn taylor;
  /* 1 if taylor also gives, when gc is not NULL, the series along the
   * solution of the switching functions, or of functions with the same
   * signs and zeros (e.g. y1 - sigma tan(delta) for atan(y1/sigma) - delta),
   * gc[k (order + 1) + j]: the integrator finds crossings on these
   * polynomials and confirms them on `switching`; 0: it ignores gc. */
  int taylor_switching;

  /* The roles the model has (see shm_role), n_roles entries; 0 and NULL:
   * none, and the analyses that need a role refuse the model, naming it. */
  size_t n_roles;
  const shm_role_binding *roles;

  /* Optional extras only this model has (closed forms, its block diagram,
   * published statements to validate against): NULL for none. */
  const struct shm_model_ext *ext;

  /* Passed as the last argument of every callback above (see "Callback
   * conventions"); NULL for the built-in models. */
  void *user;
} shm_model;

/* ---- Plugin models ------------------------------------------------------
 * A plugin is a shared object that exports two symbols:
 *
 *   SHM_PLUGIN_EXPORT const int shm_plugin_abi = SHM_MODEL_ABI;
 *   SHM_PLUGIN_EXPORT const shm_model *shm_plugin_model(void);
 *
 * shm_plugin_abi is the version of this header's descriptor and callback
 * layout the plugin was compiled against; shimmy loads only its own.
 * shm_plugin_model returns the descriptor, which (with everything it points
 * to) must stay valid while the plugin is loaded. Built with e.g.
 *   cc -shared -fPIC $(pkg-config --cflags shimmy) mygear.c -o mygear.so
 * the plugin needs no shimmy library at link time: a model is its own
 * equations (libm at most). */
#define SHM_MODEL_ABI 1

#define SHM_PLUGIN_ABI_SYMBOL "shm_plugin_abi"
#define SHM_PLUGIN_MODEL_SYMBOL "shm_plugin_model"
typedef const shm_model *(*shm_plugin_model_fn)(void);

#if defined(__GNUC__)
#define SHM_PLUGIN_EXPORT_ __attribute__((visibility("default")))
#else
#define SHM_PLUGIN_EXPORT_
#endif
#ifdef __cplusplus
#define SHM_PLUGIN_EXPORT extern "C" SHM_PLUGIN_EXPORT_
#else
#define SHM_PLUGIN_EXPORT SHM_PLUGIN_EXPORT_
#endif

/* Is a --model value a plugin's path rather than a built-in model's name:
 * it contains a '/' or ends in ".so". */
int shm_model_is_plugin_path(const char *name);

/* Load the plugin at `path` (dlopen; a path without '/' is taken relative to
 * the working folder, not searched for), check its ABI version and validate
 * its descriptor (shm_model_validate). On success *model is the descriptor
 * and *handle the loaded object, to pass to shm_model_unload once nothing
 * uses the model any more. On failure SHM_EINVAL with a message naming the
 * file: not a loadable shared object, no shm_plugin_abi or shm_plugin_model,
 * another ABI version, or the validation's message. */
shm_status shm_model_load(const char *path, const shm_model **model, void **handle,
                          shm_error *err);
void shm_model_unload(void *handle); /* NULL-safe */

/* The checks every model passes before any analysis uses it (the built-in
 * ones too): a name, at least one state, rhs; names of states, outputs and
 * parameters present and unique (states and outputs share the CSV columns);
 * parameters with a unit, a positive finite to_si, lo <= hi and the default
 * in its range, derive() where a parameter is derived; the functions behind
 * every count (output, switching and switch_names, nonlin and rhs_quasi,
 * each nonlinearity's signal and law); taylor where taylor_switching is
 * set; each role once, of a known kind, naming a variable of that kind,
 * with sign +1 or -1. SHM_EINVAL with a message naming the model and the
 * fault. Roles a command needs are checked by the command (it names the
 * missing role). */
shm_status shm_model_validate(const shm_model *m, shm_error *err);

/* The registry. */
size_t shm_model_count(void);
const shm_model *shm_model_at(size_t i);
const shm_model *shm_model_find(const char *name); /* NULL if unknown */
/* As shm_model_find, and for a name that is not a built-in model's: NULL
 * with SHM_EINVAL in err, the message listing the known names (and saying
 * that a plugin is given by its file, e.g. ./mygear.so). */
const shm_model *shm_model_named(const char *name, shm_error *err);

/* Index of a state / parameter / output by name, or -1. */
long shm_model_state_index(const shm_model *m, const char *name);
long shm_model_param_index(const shm_model *m, const char *name);
long shm_model_output_index(const shm_model *m, const char *name);

/* The index (into params, states or outputs, by the role's kind) of the
 * variable that plays `role` in m, or -1 if m has no such role. */
long shm_model_role(const shm_model *m, shm_role role);
/* The binding of `role` in m (name and sign), or NULL. */
const shm_role_binding *shm_model_role_binding(const shm_model *m, shm_role role);
/* What kind of variable a role names. */
shm_role_kind shm_role_kind_of(shm_role role);
/* A short name for messages and CSV notes, e.g. "forward speed". */
const char *shm_role_label(shm_role role);

/* The equilibrium (model's or the origin) into x[n_states]. */
int shm_model_equilibrium(const shm_model *m, const double *p, double *x);

/* The model's scenario start (model->initial, or the origin) into
 * x[n_states]. */
int shm_model_initial_state(const shm_model *m, const double *p, double *x);

/* The mode at the start from state x (0 if the model is not hybrid). */
unsigned shm_model_initial_mode(const shm_model *m, double t, double *x, const double *p);

/* The most states shm_model_rhs_at supports. */
#define SHM_MODEL_RHS_AT_MAX 64

/* dx = f(t, x) in the mode the model assigns to x at a start
 * (shm_model_initial_mode on a copy of x, which it may project; x itself is
 * not changed): the velocity of a trajectory through x, e.g. for the phase
 * condition and the bordering of shooting. The rhs status, or -1 for more
 * than SHM_MODEL_RHS_AT_MAX states. */
int shm_model_rhs_at(const shm_model *m, double t, const double *x, const double *p,
                     double *dx);

#ifdef __cplusplus
}
#endif
#endif
