/* boundary.h: stability boundaries by the parameter-space method, for any
 * model, and the critical values an engineer asks for.
 *
 * A boundary is a curve in the plane of two parameters (x, y) where the
 * Jacobian J(p) of the model at its equilibrium has an eigenvalue on the
 * imaginary axis: lambda = i omega, omega > 0 (complex-root boundary, a pair
 * crosses) or lambda = 0 (real-root boundary, det J = 0).
 *
 * Method (src/boundary/):
 *  - scan.c     a coarse grid over the box; sign changes of the test
 *               functions det J = prod lambda_i (real) and
 *               prod_{i<j} (lambda_i + lambda_j) (complex; the bialternate
 *               product determinant) along grid edges give seeds, located by
 *               bisection. A seed of the second kind where the vanishing pair
 *               is real (a neutral saddle, lambda = +-mu) is no boundary and is
 *               discarded (counted in the statistics).
 *  - bordered.c the defining equation, well conditioned: with
 *               M = J(p) - i omega I and bordering vectors b, c (the current
 *               left and right null vectors), solve
 *                   [ M   b ] [v]   [0]
 *                   [ c^H 0 ] [g] = [1]
 *               g(p, omega) is complex and vanishes exactly where M is
 *               singular (Govaerts, Numerical Methods for Bifurcations of
 *               Dynamical Equilibria, SIAM 2000, ch. 3-4). Derivatives
 *               dg/dtheta = -w^H (dM/dtheta) v with the adjoint solution w;
 *               dJ/dp by central differences of the model's Jacobian.
 *  - trace.c    pseudo-arclength continuation (Keller 1977) of g = 0 in the
 *               box-scaled unknowns (X, Y, Omega) (complex: 2 equations, 3
 *               unknowns) or (X, Y) (real: 1 equation), with step control by
 *               Newton iterations and the angle between tangents, so turning
 *               points are passed; a branch stops exactly on the box edges,
 *               at omega = 0 (a complex-root boundary meeting a real-root one,
 *               a Bogdanov-Takens point), or when it returns to its start
 *               (a closed curve).
 *  - boundary.c the driver: every seed not already on a traced branch is
 *               refined and traced both ways; each point gets the unit normal
 *               to the side with more unstable eigenvalues and the counts on
 *               both sides (eigenvalues at two offset points); regions of the
 *               scan grid with their number of unstable eigenvalues.
 *
 * Thread safety: no global state; distinct calls may run in parallel.
 * Limits: a closed curve smaller than a scan cell, or two crossings of one
 * grid edge, can be missed: refine the scan (scan_nx, scan_ny). */
#ifndef SHIMMY_BOUNDARY_H
#define SHIMMY_BOUNDARY_H

#include <stddef.h>

#include "shimmy/model.h"
#include "shimmy/params.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { SHM_BOUNDARY_COMPLEX = 0, SHM_BOUNDARY_REAL = 1 } shm_boundary_kind;

/* "complex" / "real". */
const char *shm_boundary_kind_name(shm_boundary_kind kind);

/* Why a branch ends. */
#define SHM_BOUNDARY_END_LIST(X)                                                    \
  X(SHM_END_EDGE, "edge", "reached the edge of the box")                           \
  X(SHM_END_CLOSED, "closed", "closed curve: returned to its start")               \
  X(SHM_END_OMEGA_ZERO, "omega0",                                                  \
    "omega reached 0: the complex-root boundary meets a real-root one")            \
  X(SHM_END_NEWTON, "newton", "Newton's method failed at the smallest step")       \
  X(SHM_END_SINGULAR, "singular", "singular system (the curve degenerates)")       \
  X(SHM_END_EVAL, "eval", "the model could not be evaluated")                      \
  X(SHM_END_MAX_POINTS, "max_points", "the branch reached the point limit")

typedef enum {
#define SHM_END_ENUM(name, word, msg) name,
  SHM_BOUNDARY_END_LIST(SHM_END_ENUM)
#undef SHM_END_ENUM
} shm_boundary_end;

const char *shm_boundary_end_name(shm_boundary_end end);    /* e.g. "edge" */
const char *shm_boundary_end_message(shm_boundary_end end); /* a sentence */

/* The problem: the plane (x, y) of two parameters of ps's model over a box
 * (SI values), other parameters from ps with `n_fixed` of them replaced
 * (e.g. the family parameter). Derived parameters follow (shm_params_eval):
 * with Fz in x, y or fixed, kappa = -0.15 a^2 cFa Fz follows Fz unless the
 * user set kappa. The box must satisfy lo < hi and lie in the parameters'
 * valid ranges. */
#define SHM_BOUNDARY_MAX_FIXED 8
typedef struct {
  const shm_params *ps; /* finished parameter set */
  size_t x, y;          /* parameter indices, distinct */
  double x_lo, x_hi, y_lo, y_hi;
  size_t n_fixed;
  size_t fixed[SHM_BOUNDARY_MAX_FIXED];
  double fixed_si[SHM_BOUNDARY_MAX_FIXED];
} shm_boundary_problem;

/* Settings. Lengths are in box-scaled units (the box is the unit square;
 * omega is scaled by its value at the branch's seed). */
typedef struct {
  size_t scan_nx, scan_ny; /* seeding grid nodes per axis, default 41 x 41 */
  double step_init;        /* first step, default 0.002 */
  double step_max;         /* largest step, default 0.005 */
  double step_min;         /* smallest step before giving up, default 1e-7 */
  double max_angle;        /* largest angle between tangents per step [rad], 0.1 */
  double newton_tol;       /* Newton converged when the update < this, 1e-12 */
  int newton_max_iter;     /* per solve, default 8 */
  size_t max_points;       /* per branch, default 200000 */
  double side_offset;      /* offset for the unstable side, default 1e-4 */
  double merge_tol;        /* a refined seed this close to a traced branch of
                              its kind is a duplicate, default 1e-3 */
  int want_complex;        /* trace complex-root boundaries, default 1 */
  int want_real;           /* trace real-root boundaries, default 1 */
} shm_boundary_options;

void shm_boundary_options_default(shm_boundary_options *opt);

/* A point of a boundary curve: parameters in SI, omega [rad/s] (0 for real
 * boundaries). (nx, ny): unit normal, in box-scaled coordinates, pointing to
 * the side with more unstable eigenvalues ((0, 0) if both sides have the
 * same number); n_unstable_lo/hi: the numbers of eigenvalues with Re > 0 on
 * the less and the more unstable side. */
typedef struct {
  double x, y, omega;
  double nx, ny;
  int n_unstable_lo, n_unstable_hi;
} shm_boundary_point;

typedef struct {
  shm_boundary_kind kind;
  size_t n;
  shm_boundary_point *pt;    /* [n], in order along the curve */
  int closed;                /* 1: pt[n-1] == pt[0] */
  shm_boundary_end end[2];   /* at pt[0] and at pt[n-1] */
  char end_msg[2][200];      /* the reason with the place, for failures */
} shm_boundary_branch;

/* A connected region of the scan grid with the same number of unstable
 * eigenvalues: a grid node inside it near its centre, the count, its size. */
typedef struct {
  double x, y;
  int n_unstable;
  size_t nodes;
} shm_boundary_region;

/* A place where a boundary could not be followed (or a seed not refined). */
typedef struct {
  shm_boundary_kind kind;
  double x, y, omega;
  char reason[600];
} shm_boundary_failure;

typedef struct {
  size_t n_branches;
  shm_boundary_branch *branch;
  size_t n_regions;
  shm_boundary_region *region;
  size_t n_failures;
  shm_boundary_failure *failure;
  /* The scan grid: x[nx], y[ny] (SI), n_unstable and max Re lambda at node
   * (i, j) in [j * nx + i]. */
  size_t scan_nx, scan_ny;
  double *scan_x, *scan_y;
  int *scan_n_unstable;
  double *scan_max_re;
  /* Statistics. */
  size_t seeds, seeds_duplicate, seeds_neutral_saddle;
  long evaluations; /* Jacobian evaluations */
} shm_boundary_result;

/* Compute every boundary curve in the box. res is filled (free it with
 * shm_boundary_result_free, also after an error). Returns SHM_OK even when
 * some branch could not be followed (see res->failure and the branch ends);
 * SHM_EINVAL / SHM_ERANGE for a bad problem (message names it), SHM_ENOMEM,
 * or the model's failure at a scan node. */
shm_status shm_boundary_compute(const shm_boundary_problem *pb, const shm_boundary_options *opt,
                                shm_boundary_result *res, shm_error *err);

void shm_boundary_result_free(shm_boundary_result *res); /* NULL-safe */

/* Check a problem (distinct parameters, lo < hi, finite, inside the valid
 * ranges; fixed parameters not x or y). */
shm_status shm_boundary_check(const shm_boundary_problem *pb, shm_error *err);

/* --- Critical values along one parameter --------------------------------- */

/* A value of a parameter where an eigenvalue crosses the imaginary axis. */
typedef struct {
  double value;               /* SI */
  double omega;               /* rad/s, 0 for a real crossing */
  shm_boundary_kind kind;
  int n_unstable_below;       /* at value - offset */
  int n_unstable_above;       /* at value + offset */
} shm_crossing;

/* Every crossing of parameter `param` in [lo, hi] (other parameters from ps
 * with n_fixed replaced), sorted by value. The scan uses `n_scan` points
 * (>= 2; 0: 401); crossings closer than a scan interval can be missed.
 * *out is allocated (release it with shm_free), *n_out set; both NULL/0
 * when none. Failures to refine a crossing come back as SHM_ENOCONV with
 * the place. */
shm_status shm_crossings_find(const shm_params *ps, size_t param, double lo, double hi,
                              size_t n_fixed, const size_t *fixed, const double *fixed_si,
                              size_t n_scan, shm_crossing **out, size_t *n_out,
                              shm_error *err);

/* One end of an interval of the solved parameter q that keeps the
 * equilibrium stable at every value of p in its range. */
typedef struct {
  double q;            /* SI */
  int critical;        /* 1: a boundary touches here; 0: end of q's range */
  double p;            /* where it touches (the critical p), if critical */
  double omega;        /* rad/s */
  shm_boundary_kind kind;
} shm_stable_end;

typedef struct {
  shm_stable_end lo, hi;
} shm_stable_interval;

/* The values of q in [q_lo, q_hi] for which the equilibrium is stable for
 * every p in [p_lo, p_hi] (e.g. p = V, q = k: the damping needed up to
 * V_max), as disjoint intervals in increasing order (*out allocated,
 * shm_free); none: *n_out = 0. Method: the boundary curves in the (p, q) box;
 * the ends are the extrema of q along the curves (refined by golden-section
 * search on q(p) solved at fixed p) and the curves' ends on the edges
 * p = p_lo, p_hi; each interval between them is checked by eigenvalues at
 * opt->scan_nx points of p. */
shm_status shm_require_stable(const shm_params *ps, size_t p_param, double p_lo, double p_hi,
                              size_t q_param, double q_lo, double q_hi, size_t n_fixed,
                              const size_t *fixed, const double *fixed_si,
                              const shm_boundary_options *opt, shm_stable_interval **out,
                              size_t *n_out, shm_error *err);

/* Number of eigenvalues with Re > 0 at the equilibrium for p (SI). */
shm_status shm_unstable_count(const shm_model *model, const double *p, int *n_unstable,
                              double *max_re, shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
