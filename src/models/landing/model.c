/* model.c: the landing model's descriptor, states and outputs. */
#include "internal.h"
#include "shimmy/model_ext.h"

const shm_var_info lnd_states[SHM_LND_NSTATES] = {
    [SHM_LND_PSI] = {"psi", "rad", "yaw (torsion) angle of the lower gear"},
    [SHM_LND_PSI_DOT] = {"psi_dot", "rad/s", "yaw rate"},
    [SHM_LND_PHI] = {"phi", "rad", "lateral bending of the leg about its root"},
    [SHM_LND_PHI_DOT] = {"phi_dot", "rad/s", "lateral bending rate"},
    [SHM_LND_GAM] = {"gam", "rad", "roll of the axle (leg bending plus axle bending)"},
    [SHM_LND_GAM_DOT] = {"gam_dot", "rad/s", "roll rate of the axle"},
    [SHM_LND_THETA] = {"theta", "rad", "fore-aft bending of the leg (axle aft positive)"},
    [SHM_LND_THETA_DOT] = {"theta_dot", "rad/s", "fore-aft bending rate"},
    [SHM_LND_ZB] = {"zb", "m", "height of the sprung mass above its touchdown position"},
    [SHM_LND_VB] = {"vb", "m/s", "vertical velocity of the sprung mass"},
    [SHM_LND_S] = {"s", "m", "shock-absorber stroke (compression positive)"},
    [SHM_LND_S_DOT] = {"s_dot", "m/s", "stroke rate"},
    [SHM_LND_Y1_L] = {"y1_L", "m", "lateral deflection of the left tyre's leading contact point"},
    [SHM_LND_Y1_R] = {"y1_R", "m", "lateral deflection of the right tyre's leading contact point"},
    [SHM_LND_U1_L] = {"u1_L", "m", "longitudinal deflection of the left tyre (slip u1/sigma_x)"},
    [SHM_LND_U1_R] = {"u1_R", "m", "longitudinal deflection of the right tyre"},
    [SHM_LND_OMEGA_L] = {"omega_L", "rad/s", "spin of the left wheel"},
    [SHM_LND_OMEGA_R] = {"omega_R", "rad/s", "spin of the right wheel"},
};

const shm_var_info lnd_outputs[SHM_LND_NOUTPUTS] = {
    [SHM_LND_OUT_V] = {"V", "m/s", "aircraft speed V(t)"},
    [SHM_LND_OUT_FZ_L] = {"Fz_L", "N", "vertical force on the left tyre"},
    [SHM_LND_OUT_FZ_R] = {"Fz_R", "N", "vertical force on the right tyre"},
    [SHM_LND_OUT_FY_L] = {"Fy_L", "N", "side force of the left tyre"},
    [SHM_LND_OUT_FY_R] = {"Fy_R", "N", "side force of the right tyre"},
    [SHM_LND_OUT_MZ_L] = {"Mz_L", "N m", "aligning moment of the left tyre"},
    [SHM_LND_OUT_MZ_R] = {"Mz_R", "N m", "aligning moment of the right tyre"},
    [SHM_LND_OUT_FX_L] = {"Fx_L", "N", "longitudinal force of the left tyre (drag < 0)"},
    [SHM_LND_OUT_FX_R] = {"Fx_R", "N", "longitudinal force of the right tyre"},
    [SHM_LND_OUT_ALPHA_L] = {"alpha_L", "rad", "slip angle of the left tyre"},
    [SHM_LND_OUT_ALPHA_R] = {"alpha_R", "rad", "slip angle of the right tyre"},
    [SHM_LND_OUT_ALPHA] = {"alpha", "rad", "mean slip angle of the two tyres"},
    [SHM_LND_OUT_SLIP_L] = {"slip_L", "1", "longitudinal slip of the left tyre"},
    [SHM_LND_OUT_SLIP_R] = {"slip_R", "1", "longitudinal slip of the right tyre"},
    [SHM_LND_OUT_DELTA_L] = {"delta_L", "m", "vertical deflection of the left tyre"},
    [SHM_LND_OUT_DELTA_R] = {"delta_R", "m", "vertical deflection of the right tyre"},
    [SHM_LND_OUT_F_STRUT] = {"F_strut", "N", "shock-absorber force"},
    [SHM_LND_OUT_P_GAS] = {"p_gas", "Pa", "gas pressure"},
    [SHM_LND_OUT_Y_AXLE] = {"y_axle", "m", "lateral displacement of the axle, L phi"},
    [SHM_LND_OUT_X_AXLE] = {"x_axle", "m", "aft displacement of the axle, L theta"},
    [SHM_LND_OUT_ENERGY] = {"E_mech", "J", "mechanical energy of the conservative parts"},
};

/* What the analyses need to know of this model's names (model.h, shm_role):
 * the Somieski sign convention (c, k, kappa negative: sign -1); the tyre
 * roles name the mean of the two tyres, or the left one. */
static const shm_role_binding lnd_roles[] = {
    {SHM_ROLE_SPEED, "V", 1},
    {SHM_ROLE_TORSION_DAMPING, "k", -1},
    {SHM_ROLE_TORSION_STIFFNESS, "c", -1},
    {SHM_ROLE_CASTER, "e", 1},
    {SHM_ROLE_RELAXATION_LENGTH, "sigma", 1},
    {SHM_ROLE_TREAD_DAMPING, "kappa", -1},
    {SHM_ROLE_INITIAL_TORSION, "psi0", 1},
    {SHM_ROLE_TORSION_ANGLE, "psi", 1},
    {SHM_ROLE_TORSION_RATE, "psi_dot", 1},
    {SHM_ROLE_TYRE_DEFLECTION, "y1_L", 1},
    {SHM_ROLE_SLIP_ANGLE, "alpha", 1},
    {SHM_ROLE_SIDE_FORCE, "Fy_L", 1},
    {SHM_ROLE_SATURATION_SLIP, "delta", 1},
    {SHM_ROLE_SPEED_RATE, "a_brake", 1},
};

/* The report's landing run (Somieski 1997, Fig. 17): yaw, the left tyre's
 * lateral deflection, the stroke and the tyre loads; the paper's case. */
/* The motions of the states, for the names of the modes. */
static const char *const lnd_motion[SHM_LND_NSTATES] = {
    [SHM_LND_PSI] = "torsion",
    [SHM_LND_PSI_DOT] = "torsion",
    [SHM_LND_PHI] = "lateral bending",
    [SHM_LND_PHI_DOT] = "lateral bending",
    [SHM_LND_GAM] = "axle roll",
    [SHM_LND_GAM_DOT] = "axle roll",
    [SHM_LND_THETA] = "fore-aft bending",
    [SHM_LND_THETA_DOT] = "fore-aft bending",
    [SHM_LND_ZB] = "heave",
    [SHM_LND_VB] = "heave",
    [SHM_LND_S] = "stroke",
    [SHM_LND_S_DOT] = "stroke",
    [SHM_LND_Y1_L] = "left tyre lag",
    [SHM_LND_Y1_R] = "right tyre lag",
    [SHM_LND_U1_L] = "left tyre longitudinal",
    [SHM_LND_U1_R] = "right tyre longitudinal",
    [SHM_LND_OMEGA_L] = "left wheel spin",
    [SHM_LND_OMEGA_R] = "right wheel spin",
};

static const struct shm_model_ext lnd_ext = {
    .scenario_plot_vars = "psi,y1_L,s,Fz_L,Fz_R",
    .scenario_vars_text = "yaw \u03c8, the left tyre's lateral deflection y1_L, the stroke s and "
                          "the tyre loads",
    .scenario_paper_case = "k=-10 kappa=0 psi0=0.01",
    .state_motion = lnd_motion,
};

const shm_model shm_model_landing = {
    .name = "landing",
    .description = "whole nose gear in a landing (Somieski Fig. 17): torsion, leg bending, "
                   "axle roll, oleo-pneumatic strut, twin (co-rotating or free) or single wheels "
                   "with spin and string tyres, "
                   "lift-off, braking (18 states)",
    .n_states = SHM_LND_NSTATES,
    .states = lnd_states,
    .n_params = SHM_LND_NPARAMS,
    .params = lnd_params,
    .n_outputs = SHM_LND_NOUTPUTS,
    .outputs = lnd_outputs,
    .derive = lnd_derive,
    .check = lnd_check,
    .rhs = lnd_rhs,
    .jacobian = NULL,
    .output = lnd_output,
    .n_switch = LND_NSWITCH,
    .switch_names = lnd_switch_names,
    .switching = lnd_switching,
    .mode_at = NULL,
    .equilibrium = lnd_equilibrium,
    .initial = lnd_initial,
    .n_nonlin = LND_NNONLIN,
    .nonlin = lnd_nonlin,
    .rhs_quasi = lnd_rhs_quasi,
    .n_roles = sizeof lnd_roles / sizeof lnd_roles[0],
    .roles = lnd_roles,
    .ext = &lnd_ext,
};
