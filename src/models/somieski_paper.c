/* somieski_paper.c: what the somieski model says of itself beyond its
 * equations, for the report through the extension table (model_ext.h): the
 * block diagram of its describing-function loop (Somieski 1997, Fig. 13) and
 * the paper's quantitative statements (docs/model.md) that the report's
 * validation checks for the nominal gear (Table 1), each with the quantity
 * it is about, the paper's value, the tolerance and the accepted values.
 * "About" is read as +-10 % unless the paper's figure gives a range. The two
 * closed forms the claims compare with: eq. (39), the frequency of the
 * polynomial harmonic balance for e = a, omega^2 = (-c sigma - kappa - k V) /
 * (Iz sigma); and the real-root boundary of s. 3, e = (cMa Fz + c)/(cFa Fz). */
#include <math.h>

#include "shimmy/somieski.h"

const char shm_somieski_df_diagram_html[] =
    "<p>Block diagram (Fig. 13): the torsion L<sub>1</sub>(s) = 1/(I<sub>z</sub>s\u00b2 "
    "\u2212 (k + \u03ba/V)s \u2212 c) from tyre moment to \u03c8, the tyre "
    "L<sub>2</sub>(s) = (V + (e \u2212 a)s)/(\u03c3s + V) from \u03c8 to \u03b1, closed "
    "by F<sub>z</sub>[N<sub>1</sub>(A) \u2212 e N<sub>2</sub>(A)] with N<sub>1</sub>, "
    "N<sub>2</sub> the describing functions of the aligning moment and the side force "
    "(exact: closed form with the Bessel function J<sub>1</sub>; fitted: degree 2 over "
    "0\u20130.2 rad).</p>\n";

/* eq. (39) [rad/s] at p (SI). */
static double omega39(const double *p) {
  const double c = p[SHM_SOM_C], kappa = p[SHM_SOM_KAPPA], sigma = p[SHM_SOM_SIGMA];
  const double Iz = p[SHM_SOM_IZ], k = p[SHM_SOM_K], V = p[SHM_SOM_V];
  return sqrt((-c * sigma - kappa - k * V) / (Iz * sigma));
}

/* The real-root boundary's caster length [m] at p (SI). */
static double real_root_e(const double *p) {
  const double Fz = p[SHM_SOM_FZ], cFa = p[SHM_SOM_CFA], cMa = p[SHM_SOM_CMA];
  return (cMa * Fz + p[SHM_SOM_C]) / (cFa * Fz);
}

#define CHK(kind, i, j, a, b) {SHM_CHECK_##kind, i, j, a, b}

static const shm_paper_claim claims[] = {
    {"Eigenvalues at k = \u221210, V = 5\u202685 m/s: one complex pair and one stable real "
     "root (s. 2)",
     "1 pair + 1 real root < 0", "every speed", "so at {0:.0f} of {1:.0f} speeds",
     SHM_CLAIM_EIG_PAIR_AND_REAL, SHM_ROLE_NONE, SHM_ROLE_NONE, 1, {85}, 0, {0}, NULL,
     {CHK(GT, 1, 0, 0, 0), CHK(EQ_VALUE, 0, 1, 0, 0)}},
    {"Critical speed at k = \u221210 N m s/rad (Figs. 3, 5)", "16\u201325 m/s",
     "inside 16\u201325 m/s", "{0:.4f} m/s (\u03c9 = {1:.2f} rad/s)", SHM_CLAIM_CRITICAL_SPEED,
     SHM_ROLE_NONE, SHM_ROLE_NONE, 0, {0}, 0, {0}, NULL, {CHK(IN, 0, 0, 16, 25)}},
    {"Without damping (k = 0) unstable above about 15 m/s (s. 4: \u03b1_lim starts at V "
     "\u2248 15)",
     "\u2248 15 m/s", "\u00b110 %", "{0:.4f} m/s", SHM_CLAIM_CRITICAL_SPEED_WITH,
     SHM_ROLE_TORSION_DAMPING, SHM_ROLE_NONE, 1, {0}, 0, {0}, NULL,
     {CHK(NEAR, 0, 0, 15, 1.5)}},
    {"At V = 85 m/s, k = \u221210 the gear is unstable for caster lengths e between about "
     "\u22120.1 and 0.35 m (Fig. 3)",
     "\u22120.1 \u2026 0.35 m", "ends within 0.05 m, inside (\u22120.1, 0.36)",
     "{0:.3f} \u2026 {1:.3f} m (grid 0.001 m)", SHM_CLAIM_UNSTABLE_INTERVAL, SHM_ROLE_CASTER,
     SHM_ROLE_NONE, 4, {85, -0.5, 0.5, 1001}, 0, {0}, NULL,
     {CHK(NEAR, 0, 0, -0.1, 0.05), CHK(NEAR, 1, 0, 0.35, 0.05), CHK(GT, 0, 0, -0.1, 0),
      CHK(LT, 1, 0, 0.36, 0)}},
    {"\u2026 once V is above about 25 m/s (Fig. 3): the lowest unstable speed for e in that "
     "range",
     "\u2248 25 m/s", "\u00b120 %", "{0:.4g} m/s (at e = {1:.2f} m; grid 1 m/s)",
     SHM_CLAIM_LOWEST_UNSTABLE_SPEED, SHM_ROLE_CASTER, SHM_ROLE_NONE, 2, {-0.1, 0.35}, 0, {0},
     NULL, {CHK(IN, 0, 0, 20, 30)}},
    {"Below about 16 m/s the gear is stable for every k \u2264 0 (Figs. 5\u20136)",
     "\u2248 16 m/s", "\u00b110 %", "boundary reaches k \u2264 0 from V = {0:.4f} m/s up",
     SHM_CLAIM_BOUNDARY_LOWEST_SPEED, SHM_ROLE_TORSION_DAMPING, SHM_ROLE_RELAXATION_LENGTH, 2,
     {0.3, 0}, 0, {0}, NULL, {CHK(IN, 0, 0, 14.4, 17.6)}},
    {"Small \u03c3 (< 0.1 m): more instability at low speed, more stability at high speed; "
     "large \u03c3 the reverse (Fig. 5)",
     "k_b(small \u03c3) < k_b(large \u03c3) at low V, > at high V", "the order of the boundaries",
     "boundary k at V = 20: {0:.2f} (\u03c3 = 0.05) vs {1:.2f} (\u03c3 = 0.4); at V = 80: "
     "{2:.2f} vs {3:.2f}",
     SHM_CLAIM_BOUNDARY_GRID, SHM_ROLE_TORSION_DAMPING, SHM_ROLE_RELAXATION_LENGTH, 2, {20, 80},
     2, {0.05, 0.4}, NULL, {CHK(LT_VALUE, 0, 1, 0, 0), CHK(GT_VALUE, 2, 3, 0, 0)}},
    {"Larger V needs more negative k (Fig. 5, \u03c3 = 0.3 m)", "k_b falls with V",
     "strictly decreasing",
     "k_b = {0:.2f}, {1:.2f}, {2:.2f}, {3:.2f}, {4:.2f} at V = 30, 45, 60, 75, 90",
     SHM_CLAIM_BOUNDARY_GRID, SHM_ROLE_TORSION_DAMPING, SHM_ROLE_RELAXATION_LENGTH, 5,
     {30, 45, 60, 75, 90}, 1, {0.3}, NULL, {CHK(DECREASING, 0, 4, 0, 0)}},
    {"Larger Fz needs more negative k (Fig. 6)", "k_b falls with Fz", "strictly decreasing",
     "k_b = {0:.2f}, {1:.2f}, {2:.2f}, {3:.2f} at Fz = 4500, 9000, 13500, 18000 N (V = {4:g} "
     "m/s: the highest of 60, 45, 30 ... m/s where every curve is in the plane)",
     SHM_CLAIM_BOUNDARY_FIRST_COMPLETE, SHM_ROLE_TORSION_DAMPING, SHM_ROLE_VERTICAL_LOAD, 5,
     {60, 45, 30, 25, 20}, 4, {4500, 9000, 13500, 18000}, NULL,
     {CHK(DECREASING, 0, 3, 0, 0)}},
    {"Real-root boundary in the (V, e) plane: e = (cM\u03b1 Fz + c)/(cF\u03b1 Fz), independent "
     "of V (s. 3)",
     "e = \u22120.378 m at c = \u22125e4", "< 1e-6 m",
     "{0:.0f} points, largest |e \u2212 formula| = {1:.2g} m", SHM_CLAIM_REAL_BOUNDARY_REFERENCE,
     SHM_ROLE_CASTER, SHM_ROLE_TORSION_STIFFNESS, 0, {0}, 0, {0}, real_root_e,
     {CHK(GT, 0, 0, 0, 0), CHK(LT, 1, 0, 1e-6, 0)}},
    {"Limit-cycle frequency \u03c9 \u2248 318 rad/s at k = 0 (s. 4, eq. 39)", "\u2248 318 rad/s",
     "\u00b11 %", "{0:.2f} \u2026 {1:.2f} rad/s over V", SHM_CLAIM_DF_OMEGA_RANGE,
     SHM_ROLE_NONE, SHM_ROLE_NONE, 1, {0}, 0, {0}, NULL,
     {CHK(NEAR_REL, 0, 0, 318, 0.01), CHK(NEAR_REL, 1, 0, 318, 0.01)}},
    {"\u2026 weakly dependent on V and k (s. 4)", "weak", "spread < 10 %",
     "{2:.1f} \u2026 {3:.1f} rad/s over V = {vlo}\u2026{vhi} m/s, k = {family} (spread {5:.1f} "
     "%)",
     SHM_CLAIM_DF_OMEGA_RANGE, SHM_ROLE_NONE, SHM_ROLE_NONE, 1, {0}, 0, {0}, NULL,
     {CHK(LT, 4, 0, 0.1, 0)}},
    {"At k = \u221240, V = 100 m/s eq. (39) gives 338 rad/s; the OCR's \u201c328 rad/s\u201d "
     "contradicts it (s. 4)",
     "338 (eq. 39); not 328", "\u00b10.5 % of (39)", "{0:.2f} rad/s (eq. 39 here: {1:.2f})",
     SHM_CLAIM_DF_OMEGA_AT, SHM_ROLE_NONE, SHM_ROLE_NONE, 2, {100, -40}, 0, {0}, omega39,
     {CHK(NEAR_REL_TO, 0, 1, 0.005, 0), CHK(NOT_NEAR_REL, 0, 0, 328, 0.01)}},
    {"Polynomial describing functions: \u03b1_lim at k = 0 starts at V \u2248 15 m/s (Fig. 16)",
     "\u2248 15 m/s", "\u00b11.5 m/s",
     "first cycle at V = {0:g} m/s (grid 1 m/s; onset from eigenvalues {2:.2f})",
     SHM_CLAIM_DF_POLY_ONSET, SHM_ROLE_NONE, SHM_ROLE_NONE, 1, {0}, 0, {0}, NULL,
     {CHK(NEAR, 0, 0, 15, 1.5)}},
    {"\u2026 and reaches about 0.21 rad, staying below \u2248 0.22 rad (Fig. 16)",
     "\u2248 0.21\u20130.22 rad", "0.19\u20130.23 rad", "largest {1:.4f} rad (V \u2264 {vhi} m/s)",
     SHM_CLAIM_DF_POLY_ONSET, SHM_ROLE_NONE, SHM_ROLE_NONE, 1, {0}, 0, {0}, NULL,
     {CHK(IN, 1, 0, 0.19, 0.23)}},
    {"\u03b1_lim grows with V and falls with more damping (s. 4)", "monotone", "all",
     "grows with V in {0:.0f} of {1:.0f} steps; falls with damping in {2:.0f} of {3:.0f} pairs",
     SHM_CLAIM_DF_POLY_MONOTONE, SHM_ROLE_NONE, SHM_ROLE_NONE, 0, {0}, 0, {0}, NULL,
     {CHK(GT, 1, 0, 0, 0), CHK(GT, 3, 0, 0, 0), CHK(EQ_VALUE, 0, 1, 0, 0),
      CHK(EQ_VALUE, 2, 3, 0, 0)}},
    {"Polynomial describing functions against simulation: good for k = \u221220\u2026\u221240, "
     "worse for weak damping (large \u03b1) (s. 4)",
     "good vs worse", "strong damping closer",
     "largest relative difference of \u03b1: {0:.1f} % (k = \u221220\u2026\u221240, {1:.0f} "
     "points), {2:.1f} % (k > \u221220, {3:.0f} points)",
     SHM_CLAIM_DF_POLY_VS_SIM, SHM_ROLE_NONE, SHM_ROLE_NONE, 2, {-40, -20}, 0, {0}, NULL,
     {CHK(GT, 1, 0, 0, 0), CHK(GT, 3, 0, 0, 0), CHK(LT_VALUE, 4, 5, 0, 0)}},
    {"k = \u221210, V = 50 m/s: the same stable limit cycle from inside (\u03c8\u2080 = 0.01 "
     "rad) and from outside (\u03c8\u2080 = 1 rad) (Figs. 8\u20139)",
     "one cycle", "\u00b11 %", "max |\u03c8| over the last 0.5 s: {0:.6f} and {1:.6f} rad",
     SHM_CLAIM_SIM_SAME_CYCLE, SHM_ROLE_NONE, SHM_ROLE_NONE, 0, {0}, 0, {0}, NULL,
     {CHK(NEAR_REL_TO, 0, 1, 0.01, 0), CHK(GT, 0, 0, 0.01, 0)}},
    {"k = \u2212100, V = 50 m/s: the disturbance decays (Fig. 7)", "decays",
     "< 1e-3 of \u03c8\u2080", "max |\u03c8| over 0.4\u20130.5 s: {0:.2g} rad (from 0.01)",
     SHM_CLAIM_SIM_DAMPED_DECAYS, SHM_ROLE_NONE, SHM_ROLE_NONE, 0, {0}, 0, {0}, NULL,
     {CHK(LT, 0, 0, 1e-5, 0)}},
    {"The paper's simulated frequency \u201c314.2 rad/s\u201d is 100\u03c0, a sampling "
     "artefact; the cycle's frequency is near eq. (39) (s. 5)",
     "not 314.2; \u2248 (39)", "\u00b10.5 % of (39), > 1 % from 100\u03c0",
     "{0:.2f} rad/s at k = \u221210, V = 50 (eq. 39: {1:.2f})", SHM_CLAIM_CYCLE_OMEGA_AT,
     SHM_ROLE_NONE, SHM_ROLE_NONE, 2, {50, -10}, 0, {0}, omega39,
     {CHK(NEAR_REL_TO, 0, 1, 0.005, 0), CHK(NOT_NEAR_REL, 0, 0, 100 * M_PI, 0.01)}},
};

const shm_paper_claims shm_somieski_paper = {
    "G. Somieski, Shimmy analysis of a simple aircraft nose landing gear model using "
    "different mathematical methods, Aerospace Science and Technology 1 (1997) 545\u2013555",
    sizeof claims / sizeof claims[0], claims};
