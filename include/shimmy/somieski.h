/* somieski.h: closed forms of the simple nose-gear model (docs/model.md sections
 * 1-3), used as independent checks of the general numerical routes. */
#ifndef SHIMMY_SOMIESKI_H
#define SHIMMY_SOMIESKI_H

#include <stddef.h>

#include "shimmy/df.h"
#include "shimmy/model.h"
#include "shimmy/model_ext.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The model descriptor (also reachable as shm_model_find("somieski")). */
extern const shm_model shm_model_somieski;

/* Parameter indices into the SI array p[] of shm_model_somieski. */
enum {
  SHM_SOM_V,
  SHM_SOM_A,
  SHM_SOM_E,
  SHM_SOM_IZ,
  SHM_SOM_FZ,
  SHM_SOM_C,
  SHM_SOM_CFA,
  SHM_SOM_CMA,
  SHM_SOM_K,
  SHM_SOM_KAPPA,
  SHM_SOM_SIGMA,
  SHM_SOM_DELTA,   /* rad in p[], deg on the command line */
  SHM_SOM_ALPHA_G, /* rad in p[], deg on the command line */
  SHM_SOM_MD,      /* dry (Coulomb) friction moment of the torsional bearing [N m] */
  SHM_SOM_NPARAMS
};

/* State indices. */
enum { SHM_SOM_PSI, SHM_SOM_PSI_DOT, SHM_SOM_Y1, SHM_SOM_NSTATES };

/* Dry friction (docs/model.md s. 6): the moment M5 = -Md sign(psi_dot) of the
 * torsional bearing, Md >= 0. The model is hybrid, with the discrete modes
 * below (shm_model.mode_at):
 *   FREE   the reference mode (model.h): M5 = -Md sign(psi_dot) of the state
 *          itself, sign(0) = 0. The only mode when Md = 0 (the model is then
 *          exactly the paper's); the mode the linear analyses linearise in,
 *          where M5 has zero derivative: eig reports the Jacobian WITHOUT
 *          friction (with Md > 0 the rest state is a stick set, not a point).
 *   SLIP_POS / SLIP_NEG  slipping with psi_dot > 0 / < 0: M5 = -Md / +Md.
 *   STICK  psi_dot = 0 and psi'' = 0 while |M_other| <= Md, M_other = the sum
 *          of the other moments c psi + Mz - e Fy (psi_dot = 0).
 * Switching functions 4 and 5 (after the four tyre kinks): in slip psi_dot
 * and a constant 1; in stick M_other - Md and M_other + Md; constants 1 when
 * Md = 0. At psi_dot = 0 in slip the gear sticks if |M_other| <= Md (psi_dot
 * projected to exactly 0), else slips in the direction of M_other; in stick
 * it slips again in the direction of M_other once |M_other| reaches Md. */
enum { SHM_SOM_FREE, SHM_SOM_SLIP_POS, SHM_SOM_SLIP_NEG, SHM_SOM_STICK };

/* M_other: the moments on the gear other than friction, at state x [N m]. */
double shm_somieski_moment_other(const double *p, const double *x);

/* Coefficients of the linearised system matrix (eq. 12):
 * c[0..4] = c1..c5, A = [[0,1,0],[c1,c2,c3],[V,c4,c5]]. */
void shm_somieski_coeffs(const double *p, double c[5]);

/* Characteristic polynomial lambda^3 + a[2] lambda^2 + a[1] lambda + a[0]
 * of A (eq. 13). */
void shm_somieski_charpoly(const double *p, double a[3]);

/* The tyre laws per unit Fz: side force Fy/Fz = cFa sat(alpha) [-] and aligning
 * moment Mz/Fz [m] at slip angle alpha [rad] (eqs. 4-6). */
double shm_somieski_side_force(const double *p, double alpha);
double shm_somieski_aligning_moment(const double *p, double alpha);

/* ---- Describing functions of this model (docs/model.md s. 4; src/models/somieski_df.c).
 * Somieski-specific closed forms, an independent route for the general
 * harmonic balance of df.h. The model's nonlinearities (shm_model.nonlin)
 * are [0] Mz/Fz (N1, sine arch) and [1] Fy/Fz (N2, saturation), both of
 * alpha. */

/* The single loop (Fig. 12): L1(s) = 1/(Iz s^2 - (k + kappa/V) s - c) from
 * tyre moment to psi, L2(s) = (V + (e - a) s)/(sigma s + V) from psi to
 * alpha, and 1 - Fz [N1(A) - e N2(A)] L1(i w) L2(i w) = 0. Since the
 * describing functions are real, L1 L2 (i w) must be real: w solves
 * Im[1/(L1 L2)(i w)] = 0, independent of A, and the loop gain must equal
 * G* = 1/(L1 L2)(i w). Into *omega and *gain (N m/rad); SHM_ENOTFOUND if no
 * w > 0 makes L1 L2 real. */
shm_status shm_somieski_loop_balance(const double *p, double *omega, double *gain,
                                     shm_error *err);

/* The loop's limit cycles: every A in [a_min, a_max] (scan of n_scan points,
 * bisection to 1e-13 relative) with Fz [N1(A) - e N2(A)] = G*, N1 and N2
 * exact, or df[0], df[1] where df is non-NULL and their fn non-NULL. stable[i]:
 * the Hurwitz margin a2 a1 - a0 of the quasi-linear cubic (with loop gain G)
 * grows with A through the cycle. Returns the count in *n (at most max). */
shm_status shm_somieski_loop_cycles(const double *p, const shm_df_override *df, double a_min,
                                    double a_max, size_t n_scan, double *A, double *omega,
                                    int *stable, size_t max, size_t *n, shm_error *err);

/* Eq. (39), e = a: w_lim = sqrt((-c sigma - kappa - k V)/(Iz sigma)) [rad/s]. */
double shm_somieski_omega39(const double *p);

/* Eq. (40) in symbolic form, e = a, for the polynomial describing function
 * N1 - e N2 = (cMa - e cFa) + q A^2 per unit Fz (the paper: q = 0.625/delta^2):
 * A^2 = (G* - Fz (cMa - e cFa))/(Fz q), G* = k'(V^2 + sigma^2 w^2)/(sigma V),
 * k' = k + kappa/V. Returns A [rad], or NAN where A^2 < 0 (no cycle). */
double shm_somieski_alpha40(const double *p, double q);

/* ---- Closed-form stability boundaries (docs/model.md s. 3; src/models/somieski_boundary.c).
 * With lambda^3 + a2 lambda^2 + a1 lambda + a0 (shm_somieski_charpoly) the
 * complex-root boundary is a2 a1 = a0 with omega^2 = a1 > 0, the real-root
 * boundary a0 = 0. Multiplied by sigma^2 Iz^2 V these are the quadratics of
 * docs/model.md s. 3, verified symbolically: they are exact as printed. A root
 * with a1 <= 0 satisfies a2 a1 = a0 but is no lambda = i omega point (the
 * roots are -a2 and +-sqrt(-a1): a real pair, one unstable); the large
 * positive root of the k quadratic is of this kind. */

/* A root of a closed-form quadratic: the value (SI), omega = sqrt(a1) and
 * valid = 1 if a1 > 0 (a true boundary point), else omega = 0, valid = 0. */
typedef struct {
  double value, omega;
  int valid;
} shm_somieski_root;

/* Coefficients: b[0] k^2 + b[1] k + b[2] (k-V plane, all but k from p) and
 * A[0] e^2 + A[1] e + A[2] (e-V plane, all but e from p). */
void shm_somieski_kv_coeffs(const double *p, double b[3]);
void shm_somieski_ev_coeffs(const double *p, double A[3]);

/* Real roots of the quadratics at p, ascending, into r[2]; returns how many
 * (0, 1 or 2). validity from a1 at each root. */
int shm_somieski_boundary_k(const double *p, shm_somieski_root r[2]);
int shm_somieski_boundary_e(const double *p, shm_somieski_root r[2]);

/* The real-root boundary in the e-V plane: e = (cMa Fz + c) / (cFa Fz). */
double shm_somieski_real_boundary_e(const double *p);

/* The model's extension table (model_ext.h; shm_model_somieski.ext): the
 * closed forms above in the (V, k) and (V, e) planes. */
extern const struct shm_model_ext shm_somieski_ext;
/* Its describing-function loop in words (Somieski 1997, Fig. 13) for the
 * report, and the statements of the paper it reproduces, checked by the report's
 * validation for the nominal gear (src/models/somieski_paper.c). */
extern const char shm_somieski_df_diagram_html[];
extern const shm_paper_claims shm_somieski_paper;

#ifdef __cplusplus
}
#endif
#endif
