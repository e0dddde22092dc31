/* bad_plugin.c: a one-state plugin model (x' = -r x) and, by the macro it is
 * compiled with, one fault of the kind shm_model_load must refuse:
 *   -DFAULT_ABI        another ABI version
 *   -DFAULT_NO_ENTRY   no shm_plugin_model function
 *   -DFAULT_NO_ABI     no shm_plugin_abi symbol
 *   -DFAULT_NULL       shm_plugin_model() returns NULL
 *   -DFAULT_NO_STATES  a descriptor without states
 *   -DFAULT_NO_RHS     a descriptor without rhs
 *   -DFAULT_DUP_PARAM  two parameters of one name
 *   -DFAULT_DUP_STATE  a state and an output of one name
 *   -DFAULT_RANGE      a parameter default outside its range
 *   -DFAULT_ROLE       a role naming a parameter the model does not have
 *   -DNO_ROLES         valid, but without roles (commands that need the
 *                      forward speed's role refuse it)
 * Without any: a valid model, which the tests load and run. */
#include <math.h>
#include <shimmy/model.h>

static const shm_var_info states[] = {{"x", "m", "the state"}};
#ifdef FAULT_DUP_STATE
static const shm_var_info outputs[] = {{"x", "m", "the state again"}};
#else
static const shm_var_info outputs[] = {{"x2", "m^2", "its square"}};
#endif

static const shm_param_info params[] = {
    {"r", "r", "1/s", 1, 2, 0, HUGE_VAL, SHM_PARAM_LO_OPEN, "decay rate"},
#ifdef FAULT_DUP_PARAM
    {"r", "r", "1/s", 1, 3, 0, HUGE_VAL, 0, "decay rate again"},
#elif defined(FAULT_RANGE)
    {"V", "V", "m/s", 1, -5, 0, HUGE_VAL, SHM_PARAM_LO_OPEN, "speed, default below its range"},
#else
    {"V", "V", "m/s", 1, 10, 0, HUGE_VAL, SHM_PARAM_LO_OPEN, "speed"},
#endif
};

static int rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
               void *user) {
  (void)t;
  (void)mode;
  (void)user;
  dx[0] = -p[0] * x[0];
  return 0;
}

static void output(double t, const double *x, const double *p, unsigned mode, double *y,
                   void *user) {
  (void)t;
  (void)p;
  (void)mode;
  (void)user;
  y[0] = x[0] * x[0];
}

#ifdef FAULT_ROLE
static const shm_role_binding roles[] = {{SHM_ROLE_SPEED, "U", 1}};
#else
static const shm_role_binding roles[] = {{SHM_ROLE_SPEED, "V", 1}};
#endif

static const shm_model model = {
    .name = "decay",
    .description = "x' = -r x, a test plugin",
#ifndef FAULT_NO_STATES
    .n_states = 1,
    .states = states,
#endif
    .n_params = 2,
    .params = params,
    .n_outputs = 1,
    .outputs = outputs,
#ifndef FAULT_NO_RHS
    .rhs = rhs,
#endif
    .output = output,
#ifndef NO_ROLES
    .n_roles = 1,
    .roles = roles,
#endif
};

#ifndef FAULT_NO_ABI
#ifdef FAULT_ABI
SHM_PLUGIN_EXPORT const int shm_plugin_abi = SHM_MODEL_ABI + 1;
#else
SHM_PLUGIN_EXPORT const int shm_plugin_abi = SHM_MODEL_ABI;
#endif
#endif

#ifndef FAULT_NO_ENTRY
SHM_PLUGIN_EXPORT const shm_model *shm_plugin_model(void) {
#ifdef FAULT_NULL
  return NULL;
#else
  return &model;
#endif
}
#endif
