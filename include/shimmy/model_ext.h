/* model_ext.h: the optional extension table of a model descriptor.
 *
 * Some models know more about themselves than the general analyses can
 * compute: closed forms of their stability boundaries, for instance, which
 * are an independent check of the numerical route. A model offers them
 * through shm_model.ext (model.h), a pointer to a constant table of this
 * type, or NULL when it has none. Analyses ask the table instead of testing
 * the model's name, so that a model added later with the same knowledge is
 * used the same way.
 *
 * Every member is optional: NULL (or a count of 0) means the model does not
 * give it, and every user of the table must treat it so.
 *
 * Thread safety: the table is constant and its functions are pure (no
 * state, no allocation); call them from any thread. */
#ifndef SHIMMY_MODEL_EXT_H
#define SHIMMY_MODEL_EXT_H

#include <stddef.h>

#include "shimmy/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* --- Closed-form stability boundaries ------------------------------------ *
 * A boundary in the plane of two parameters (x, y) is where the linearised
 * model has an eigenvalue lambda = i omega (a complex pair crosses the
 * imaginary axis) or lambda = 0 (a real root crosses), as in boundary.h. A
 * closed form gives, at one value of x (and every other parameter), the
 * values of y on the boundary. */

/* One point of a closed-form boundary at the x of the parameter array. */
typedef struct {
  double y;         /* the y parameter on the boundary, SI */
  double omega;     /* crossing frequency [rad/s]; 0 on a real-root curve
                       and where valid = 0 */
  int real_root;    /* 1: a lambda = 0 curve; 0: a lambda = i omega curve */
  int branch;       /* which curve of the plane (1, 2, ...): the same curve
                       has the same number at every x */
  int valid;        /* 1: a boundary point; 0: a root of the closed form
                       that is no boundary point (note says why) */
  const char *note; /* what the point is, a static sentence */
} shm_closed_boundary_point;

/* The closed form in one plane. */
typedef struct {
  shm_role x, y;           /* the plane's parameters, by role (model.h) */
  const char *formula;     /* the equations solved, for the output's
                              provenance, e.g. "closed form: b1 k^2 + b2 k +
                              b3 = 0" */
  size_t max_points;       /* the most points `points` gives at one x */
  /* The boundary points at the parameters p (SI, every parameter set, x
   * among them), in increasing branch order, into out[max_points]; returns
   * how many (0: the boundary does not cross this x). */
  size_t (*points)(const double *p, shm_closed_boundary_point *out);
} shm_closed_boundary_plane;

/* --- Published statements ------------------------------------------------ *
 * A model reproducing a publication can list its quantitative statements,
 * so that a report can check them for the model at its defaults (the
 * publication's gear). Each claim names a quantity in generic terms (by
 * role, with the values it is taken at) that the report computes with the
 * library's studies, the values v[0], v[1], ... it yields, and the checks
 * on them that decide agreement. Parameter values are the model's own, in
 * display units (a damping parameter with a negative role sign is given as
 * the model stores it). Where the list below says "the report's" sweep,
 * plane or family, the report chooses the grid (its speed range). */

typedef enum {
  /* The report's eigenvalue sweep over the speed, at speeds <= at[0]: v0 the
   * number of speeds whose eigenvalues are one complex pair and one real root
   * < 0, v1 the number of speeds (3-state models only). */
  SHM_CLAIM_EIG_PAIR_AND_REAL = 1,
  /* The first critical speed in the report's range at the gear's
   * parameters: v0 the speed, v1 its omega [rad/s]. */
  SHM_CLAIM_CRITICAL_SPEED,
  /* The same with parameter `role` set to at[0]: v0 the speed. */
  SHM_CLAIM_CRITICAL_SPEED_WITH,
  /* With the speed set to at[0], `role` swept over at[1] .. at[2] in at[3]
   * points: v0, v1 the first and the last unstable value. */
  SHM_CLAIM_UNSTABLE_INTERVAL,
  /* The report's (speed, `role`) eigenvalue plane, role values in (at[0],
   * at[1]): v0 the lowest unstable speed, v1 the role's value there. */
  SHM_CLAIM_LOWEST_UNSTABLE_SPEED,
  /* The complex boundary of the report's (speed, `role`) plane for the
   * family value at[0] of `role2`, at points with role <= at[1]: v0 the
   * lowest speed. */
  SHM_CLAIM_BOUNDARY_LOWEST_SPEED,
  /* The same boundary's `role` value (the largest crossing) at the speeds
   * at[0 .. n_at) for the family values fam[0 .. n_fam): v[j n_fam + i] at
   * speed j, family value i. */
  SHM_CLAIM_BOUNDARY_GRID,
  /* At the first of the speeds at[0 .. n_at) where every family value
   * fam[0 .. n_fam) has a boundary value: v[i] the value of family value i,
   * v[n_fam] the speed (NAN if none has them all). */
  SHM_CLAIM_BOUNDARY_FIRST_COMPLETE,
  /* The real-root boundary of the report's (speed, `role`) plane (family
   * `role2`) against `reference`, the model's closed form of its `role`
   * value, at each point's parameters: v0 the number of points, v1 the
   * largest |difference|. */
  SHM_CLAIM_REAL_BOUNDARY_REFERENCE,
  /* The describing-function cycles of the report's (speed, damping) grid,
   * exact describing functions: v0, v1 the least and largest omega at
   * damping at[0]; v2, v3 over the whole grid; v4 = (v3 - v2)/v2, v5 = 100 v4. */
  SHM_CLAIM_DF_OMEGA_RANGE,
  /* Its first cycle at speed at[0], damping at[1]: v0 omega; v1 the model's
   * reference formula at those values (absent without a row there). */
  SHM_CLAIM_DF_OMEGA_AT,
  /* The polynomial describing functions at damping at[0]: v0 the lowest
   * speed with a cycle, v1 the largest amplitude, v2 the critical speed with
   * the damping at at[0] (SHM_CLAIM_CRITICAL_SPEED_WITH, if computed). */
  SHM_CLAIM_DF_POLY_ONSET,
  /* The polynomial cycles' amplitude: v0, v1 steps in speed where it grows
   * and all such steps; v2, v3 pairs where more damping lowers it and all. */
  SHM_CLAIM_DF_POLY_MONOTONE,
  /* Polynomial against exact-with-simulation (settled small starts): v0 the
   * largest relative difference [%] for damping in [at[0], at[1]], v1 their
   * number, v2 and v3 the same for damping > at[1]; v4, v5 as fractions. */
  SHM_CLAIM_DF_POLY_VS_SIM,
  /* The report's simulations of the gear from the small and the large
   * start: v0, v1 the largest |torsion angle| over their ends. */
  SHM_CLAIM_SIM_SAME_CYCLE,
  /* The report's simulation with stronger damping: v0 the same. */
  SHM_CLAIM_SIM_DAMPED_DECAYS,
  /* The report's limit cycles from simulation at speed at[0], damping at[1]:
   * v0 omega, v1 the model's reference formula there. */
  SHM_CLAIM_CYCLE_OMEGA_AT
} shm_claim_quantity;

typedef enum {
  SHM_CHECK_IN = 1,        /* a <= v[i] <= b */
  SHM_CHECK_NEAR,          /* |v[i] - a| <= b */
  SHM_CHECK_NEAR_REL,      /* |v[i] - a| <= b |a|, v[i] finite */
  SHM_CHECK_NOT_NEAR_REL,  /* not SHM_CHECK_NEAR_REL */
  SHM_CHECK_NEAR_REL_TO,   /* |v[i] - v[j]| <= a |v[j]|, both finite */
  SHM_CHECK_GT,            /* v[i] > a */
  SHM_CHECK_LT,            /* v[i] < a */
  SHM_CHECK_LT_VALUE,      /* v[i] < v[j] */
  SHM_CHECK_GT_VALUE,      /* v[i] > v[j] */
  SHM_CHECK_EQ_VALUE,      /* v[i] == v[j] */
  SHM_CHECK_DECREASING     /* v[i] > v[i+1] > ... > v[j] */
} shm_check_kind;

typedef struct {
  shm_check_kind kind; /* 0 ends the list */
  size_t i, j;
  double a, b;
} shm_claim_check;

#define SHM_CLAIM_MAX_AT 8
#define SHM_CLAIM_MAX_CHECKS 4

typedef struct {
  const char *statement; /* the claim, as the publication states it */
  const char *paper;     /* the publication's value, as text */
  const char *tolerance; /* what counts as agreement, as text */
  /* The computed values as text: "{I:F}" is v[I] printed with printf
   * conversion %F (a double: e.g. .4f, g, .0f for counts), "{vlo}" and
   * "{vhi}" the report's speed range, "{family}" its damping values. */
  const char *computed;
  shm_claim_quantity quantity;
  shm_role role, role2;
  size_t n_at;
  double at[SHM_CLAIM_MAX_AT];
  size_t n_fam;
  double fam[SHM_CLAIM_MAX_AT];
  /* The model's closed-form value the quantity is compared to, at the
   * parameters p (SI, every parameter set); NULL: none. */
  double (*reference)(const double *p);
  shm_claim_check check[SHM_CLAIM_MAX_CHECKS];
} shm_paper_claim;

typedef struct {
  const char *reference; /* the publication, as a citation */
  size_t n_claims;
  const shm_paper_claim *claim;
} shm_paper_claims;

/* The extension table. Members are added here as analyses come to need
 * more model-specific knowledge (e.g. the model's block-diagram text for
 * the report, the published statements its validation table compares
 * against); descriptors written with designated initialisers leave the
 * members they do not name NULL or 0, i.e. absent. */
struct shm_model_ext {
  /* Closed-form stability boundaries, one entry per plane; 0 and NULL:
   * none. */
  size_t n_closed_boundaries;
  const shm_closed_boundary_plane *closed_boundaries;

  /* The report's text of the model's describing-function loop (its block
   * diagram in words), an HTML paragraph; NULL: none. */
  const char *df_block_diagram_html;

  /* The report's run of the model's scenario (models with an `initial`
   * start): the variables drawn (a --plot-vars list), what they are (for the
   * caption), and the published case as NAME=VALUE assignments separated by
   * spaces (display units); NULL: the report's defaults. */
  const char *scenario_plot_vars;
  const char *scenario_vars_text;
  const char *scenario_paper_case;

  /* The publication whose statements the report's validation checks for
   * the model at its defaults (its nominal gear); NULL: none (the validation
   * then compares the methods only). */
  const shm_paper_claims *paper;

  /* The motion each state belongs to, by which the eigenvalue study names
   * the modes (study_eig.h): n_states short labels in the states' order,
   * e.g. "torsion" for the torsion angle and for its rate; states with the
   * same label are one motion, their participations added. NULL: each
   * state is a motion of its own, named by the state's name. */
  const char *const *state_motion;
};

/* The model's closed form in the plane of parameters (x, y) (indices), or
 * NULL if it has none there (or no extension table). */
const shm_closed_boundary_plane *shm_model_closed_boundary(const shm_model *m, size_t x,
                                                           size_t y);

#ifdef __cplusplus
}
#endif
#endif
