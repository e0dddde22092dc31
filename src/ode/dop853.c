/* dop853.c: Hairer's DOP853, the explicit Runge-Kutta method of order 8(5,3)
 * of Dormand & Prince with its 7th-order dense output.
 *
 * Method: 12 stages per step (the 12th at t + h), advancing with the
 * 8th-order solution; the error estimate combines the embedded 5th- and
 * 3rd-order ones as in Hairer's code, err = |h| E5^2 / sqrt(n (E5^2 + 0.01
 * E3^2)) with E5, E3 the weighted sums of squares, so that it behaves like
 * an O(h^8) local error for small steps. The derivative at the new point is
 * evaluated only when a step is accepted and reused as the next first stage
 * (FSAL): 12 evaluations per accepted step, 11 per rejected one. Step-size
 * control as in DOP853 (safety 0.9, step ratio in [1/3, 6], exponent 1/8, no
 * PI term (beta = 0), no increase right after a rejection) and Hairer's
 * initial-step heuristic for order 8.
 * Dense output: Hairer's CONTD8, 7th-order, from the step's stages plus
 * three more evaluations, made lazily on the first interpolation within a
 * step (steps the driver never samples cost nothing extra). If one of those
 * three evaluations fails or is non-finite, the step's interpolant falls
 * back to the cubic Hermite one (the first four coefficients), which is
 * still exact at both ends and O(h^4) inside.
 * Accuracy: local error O(h^9) per step controlled in the RMS norm with
 * weights atol + rtol max(|x_old|, |x_new|); observed global order 8 with
 * fixed steps (tests/test_ode.c).
 * Special cases as in dopri5.c: a step within 1% of t_limit lands on it;
 * a clipped step does not shrink the next proposal; rhs > 0 halves the step;
 * a non-finite error estimate cuts it tenfold (SHM_ENONFINITE after
 * SHM_DP8_MAX_NONFINITE in a row); a rejected step that crosses a switching
 * surface is retried just past the surface (the driver then retakes it onto
 * the surface).
 * Reference: E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary
 * Differential Equations I, 2nd ed., Springer 1993, II.5 (Table 5.4 and the
 * method of Dormand & Prince 1980 with the error estimate of II.10) and the
 * code DOP853 listed there; the coefficients as published with that code
 * (the same tables as scipy.integrate's dop853_coefficients). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ode/method.h"

#define SHM_DP8_SAFE 0.9          /* safety factor on the optimal step */
#define SHM_DP8_FAC_MIN (1.0 / 3) /* smallest step ratio h_new / h (Hairer: 0.333) */
#define SHM_DP8_FAC_MAX 6.0       /* largest step ratio h_new / h */
#define SHM_DP8_EXPO (1.0 / 8)    /* step-size exponent: err is O(h^8) (Hairer: 1/8 - beta/5) */
#define SHM_DP8_MAX_NONFINITE 8   /* consecutive non-finite trials before failing */
#define SHM_DP8_KINK_MARGIN 1e-4  /* aim a retry this fraction past a surface */
#define SHM_DP8_NSTAGES 16        /* 12 stages, the FSAL derivative, 3 dense stages */

typedef struct {
  const shm_system *sys;
  size_t n;
  double rtol, atol, h_init, h_max;
  double t, t_prev, h_last; /* last step [t_prev, t] of size h_last */
  double h_prop;            /* proposal for the next step */
  int rejected_last;
  int nonfinite_last;                 /* the last rejection was for a non-finite value */
  int kink_last;                      /* the last rejection was aimed past a switching surface */
  int fsal;                           /* k[12] = f(t, x) of the accepted step, not yet in k[0] */
  int dense;                          /* 0: interpolant is x itself (after reset), 1: to be
                                         built from the stages, 2: rc[] built */
  double *g0, *g1, *gs; /* switching functions at the step start, trial end, scratch */
  double *x, *y, *z;                  /* state, trial state (x_old after a step), scratch */
  double *k[SHM_DP8_NSTAGES], *rc[8]; /* stages, dense coefficients */
  double *mem;
  long steps, rejected, nfev;
} dp8_ws;

/* Nodes: stage s (0-based) is evaluated at t + c[s] h; stages 11 and 12 at
 * t + h, 13-15 are the dense-output stages. */
static const double c_[16] = {
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
};
/* a_ij, 0-based (row s computes stage s from stages j < s); row 12 holds the
 * 8th-order weights b_j. Only the nonzero entries. */
static const double a1_0 = 5.26001519587677318785587544488e-2;
static const double a2_0 = 1.97250569845378994544595329183e-2,
                    a2_1 = 5.91751709536136983633785987549e-2;
static const double a3_0 = 2.95875854768068491816892993775e-2,
                    a3_2 = 8.87627564304205475450678981324e-2;
static const double a4_0 = 2.41365134159266685502369798665e-1,
                    a4_2 = -8.84549479328286085344864962717e-1,
                    a4_3 = 9.24834003261792003115737966543e-1;
static const double a5_0 = 3.7037037037037037037037037037e-2,
                    a5_3 = 1.70828608729473871279604482173e-1,
                    a5_4 = 1.25467687566822425016691814123e-1;
static const double a6_0 = 3.7109375e-2, a6_3 = 1.70252211019544039314978060272e-1,
                    a6_4 = 6.02165389804559606850219397283e-2, a6_5 = -1.7578125e-2;
static const double a7_0 = 3.70920001185047927108779319836e-2,
                    a7_3 = 1.70383925712239993810214054705e-1,
                    a7_4 = 1.07262030446373284651809199168e-1,
                    a7_5 = -1.53194377486244017527936158236e-2,
                    a7_6 = 8.27378916381402288758473766002e-3;
static const double a8_0 = 6.24110958716075717114429577812e-1,
                    a8_3 = -3.36089262944694129406857109825,
                    a8_4 = -8.68219346841726006818189891453e-1,
                    a8_5 = 2.75920996994467083049415600797e1,
                    a8_6 = 2.01540675504778934086186788979e1,
                    a8_7 = -4.34898841810699588477366255144e1;
static const double a9_0 = 4.77662536438264365890433908527e-1,
                    a9_3 = -2.48811461997166764192642586468,
                    a9_4 = -5.90290826836842996371446475743e-1,
                    a9_5 = 2.12300514481811942347288949897e1,
                    a9_6 = 1.52792336328824235832596922938e1,
                    a9_7 = -3.32882109689848629194453265587e1,
                    a9_8 = -2.03312017085086261358222928593e-2;
static const double a10_0 = -9.3714243008598732571704021658e-1,
                    a10_3 = 5.18637242884406370830023853209,
                    a10_4 = 1.09143734899672957818500254654,
                    a10_5 = -8.14978701074692612513997267357,
                    a10_6 = -1.85200656599969598641566180701e1,
                    a10_7 = 2.27394870993505042818970056734e1,
                    a10_8 = 2.49360555267965238987089396762,
                    a10_9 = -3.0467644718982195003823669022;
static const double a11_0 = 2.27331014751653820792359768449,
                    a11_3 = -1.05344954667372501984066689879e1,
                    a11_4 = -2.00087205822486249909675718444,
                    a11_5 = -1.79589318631187989172765950534e1,
                    a11_6 = 2.79488845294199600508499808837e1,
                    a11_7 = -2.85899827713502369474065508674,
                    a11_8 = -8.87285693353062954433549289258,
                    a11_9 = 1.23605671757943030647266201528e1,
                    a11_10 = 6.43392746015763530355970484046e-1;
static const double a12_0 = 5.42937341165687622380535766363e-2,
                    a12_5 = 4.45031289275240888144113950566,
                    a12_6 = 1.89151789931450038304281599044,
                    a12_7 = -5.8012039600105847814672114227,
                    a12_8 = 3.1116436695781989440891606237e-1,
                    a12_9 = -1.52160949662516078556178806805e-1,
                    a12_10 = 2.01365400804030348374776537501e-1,
                    a12_11 = 4.47106157277725905176885569043e-2;
static const double a13_0 = 5.61675022830479523392909219681e-2,
                    a13_6 = 2.53500210216624811088794765333e-1,
                    a13_7 = -2.46239037470802489917441475441e-1,
                    a13_8 = -1.24191423263816360469010140626e-1,
                    a13_9 = 1.5329179827876569731206322685e-1,
                    a13_10 = 8.20105229563468988491666602057e-3,
                    a13_11 = 7.56789766054569976138603589584e-3, a13_12 = -8.298e-3;
static const double a14_0 = 3.18346481635021405060768473261e-2,
                    a14_5 = 2.83009096723667755288322961402e-2,
                    a14_6 = 5.35419883074385676223797384372e-2,
                    a14_7 = -5.49237485713909884646569340306e-2,
                    a14_10 = -1.08347328697249322858509316994e-4,
                    a14_11 = 3.82571090835658412954920192323e-4,
                    a14_12 = -3.40465008687404560802977114492e-4,
                    a14_13 = 1.41312443674632500278074618366e-1;
static const double a15_0 = -4.28896301583791923408573538692e-1,
                    a15_5 = -4.69762141536116384314449447206,
                    a15_6 = 7.68342119606259904184240953878,
                    a15_7 = 4.06898981839711007970213554331,
                    a15_8 = 3.56727187455281109270669543021e-1,
                    a15_12 = -1.39902416515901462129418009734e-3,
                    a15_13 = 2.9475147891527723389556272149,
                    a15_14 = -9.15095847217987001081870187138;
/* The 3rd-order embedded weights bhh_j (j = 0, 8, 11). */
static const double bhh0 = 0.244094488188976377952755905512,
                    bhh8 = 0.733846688281611857341361741547,
                    bhh11 = 0.220588235294117647058823529412e-1;
/* 5th-order error weights er_j (j = 0, 5..11). */
static const double er0 = 0.1312004499419488073250102996e-1,
                    er5 = -0.1225156446376204440720569753e1, er6 = -0.4957589496572501915214079952,
                    er7 = 0.1664377182454986536961530415e1, er8 = -0.3503288487499736816886487290,
                    er9 = 0.3341791187130174790297318841, er10 = 0.8192320648511571246570742613e-1,
                    er11 = -0.2235530786388629525884427845e-1;
/* Dense output: Hairer's d4..d7 rows of CONTD8 (columns 0, 5..15). */
static const double d4_0 = -0.84289382761090128651353491142e1,
                    d4_5 = 0.56671495351937776962531783590,
                    d4_6 = -0.30689499459498916912797304727e1,
                    d4_7 = 0.23846676565120698287728149680e1,
                    d4_8 = 0.21170345824450282767155149946e1,
                    d4_9 = -0.87139158377797299206789907490,
                    d4_10 = 0.22404374302607882758541771650e1,
                    d4_11 = 0.63157877876946881815570249290,
                    d4_12 = -0.88990336451333310820698117400e-1,
                    d4_13 = 0.18148505520854727256656404962e2,
                    d4_14 = -0.91946323924783554000451984436e1,
                    d4_15 = -0.44360363875948939664310572000e1;
static const double d5_0 = 0.10427508642579134603413151009e2,
                    d5_5 = 0.24228349177525818288430175319e3,
                    d5_6 = 0.16520045171727028198505394887e3,
                    d5_7 = -0.37454675472269020279518312152e3,
                    d5_8 = -0.22113666853125306036270938578e2,
                    d5_9 = 0.77334326684722638389603898808e1,
                    d5_10 = -0.30674084731089398182061213626e2,
                    d5_11 = -0.93321305264302278729567221706e1,
                    d5_12 = 0.15697238121770843886131091075e2,
                    d5_13 = -0.31139403219565177677282850411e2,
                    d5_14 = -0.93529243588444783865713862664e1,
                    d5_15 = 0.35816841486394083752465898540e2;
static const double d6_0 = 0.19985053242002433820987653617e2,
                    d6_5 = -0.38703730874935176555105901742e3,
                    d6_6 = -0.18917813819516756882830838328e3,
                    d6_7 = 0.52780815920542364900561016686e3,
                    d6_8 = -0.11573902539959630126141871134e2,
                    d6_9 = 0.68812326946963000169666922661e1,
                    d6_10 = -0.10006050966910838403183860980e1,
                    d6_11 = 0.77771377980534432092869265740,
                    d6_12 = -0.27782057523535084065932004339e1,
                    d6_13 = -0.60196695231264120758267380846e2,
                    d6_14 = 0.84320405506677161018159903784e2,
                    d6_15 = 0.11992291136182789328035130030e2;
static const double d7_0 = -0.25693933462703749003312586129e2,
                    d7_5 = -0.15418974869023643374053993627e3,
                    d7_6 = -0.23152937917604549567536039109e3,
                    d7_7 = 0.35763911791061412378285349910e3,
                    d7_8 = 0.93405324183624310003907691704e2,
                    d7_9 = -0.37458323136451633156875139351e2,
                    d7_10 = 0.10409964950896230045147246184e3,
                    d7_11 = 0.29840293426660503123344363579e2,
                    d7_12 = -0.43533456590011143754432175058e2,
                    d7_13 = 0.96324553959188282948394950600e2,
                    d7_14 = -0.39177261675615439165231486172e2,
                    d7_15 = -0.14972683625798562581422125276e3;

static void *dp8_create(const shm_system *sys, const shm_ode_options *opt) {
  dp8_ws *w = calloc(1, sizeof *w);
  const size_t n = sys->n ? sys->n : 1;
  if (!w)
    return NULL;
  w->mem = calloc((3 + SHM_DP8_NSTAGES + 8) * n + 3 * sys->n_switch, sizeof(double));
  if (!w->mem) {
    free(w);
    return NULL;
  }
  w->sys = sys;
  w->n = sys->n;
  w->rtol = opt->rtol;
  w->atol = opt->atol;
  w->h_init = opt->h_init;
  w->h_max = opt->h_max > 0 ? opt->h_max : HUGE_VAL;
  w->x = w->mem;
  w->y = w->mem + n;
  w->z = w->mem + 2 * n;
  for (size_t i = 0; i < SHM_DP8_NSTAGES; i++)
    w->k[i] = w->mem + (3 + i) * n;
  for (size_t i = 0; i < 8; i++)
    w->rc[i] = w->mem + (3 + SHM_DP8_NSTAGES + i) * n;
  w->g0 = w->mem + (3 + SHM_DP8_NSTAGES + 8) * n;
  w->g1 = w->g0 + sys->n_switch;
  w->gs = w->g1 + sys->n_switch;
  return w;
}

static void dp8_destroy(void *ws) {
  dp8_ws *w = ws;
  if (!w)
    return;
  free(w->mem);
  free(w);
}

static int dp8_f(dp8_ws *w, double t, const double *x, double *dx) {
  w->nfev++;
  return w->sys->rhs(t, x, dx, w->sys->user);
}

/* Initial step: shm_rk_first_step (first_step.c) for order 8. Uses k[0] =
 * f(t, x) and k[1], y as scratch. */
static int dp8_first_step(dp8_ws *w, double *h_out) {
  return shm_rk_first_step(w->sys, w->t, w->x, w->k[0], w->rtol, w->atol, w->h_max, 8, w->y,
                           w->k[1], &w->nfev, h_out);
}

static shm_status dp8_reset(void *ws, double t, const double *x, int keep_h, char *msg,
                            size_t len) {
  dp8_ws *w = ws;
  for (size_t i = 0; i < w->n; i++)
    w->x[i] = x[i];
  w->t = w->t_prev = t;
  if (keep_h && w->h_last > w->h_prop) /* a retake: the step just accepted fits */
    w->h_prop = w->h_last;
  w->h_last = 0;
  w->rejected_last = w->nonfinite_last = w->kink_last = 0;
  w->fsal = 0;
  w->dense = 0;
  int rc = dp8_f(w, t, w->x, w->k[0]);
  if (rc != 0) {
    snprintf(msg, len, "right-hand side failed (status %d) at the start t = %.17g", rc, t);
    return SHM_ERHS;
  }
  if (!shm_ode_all_finite(w->k[0], w->n)) {
    snprintf(msg, len, "non-finite derivative at the start t = %.17g", t);
    return SHM_ENONFINITE;
  }
  if (!keep_h || !(w->h_prop > 0)) {
    double h = w->h_init;
    if (!(h > 0) && (rc = dp8_first_step(w, &h)) < 0) {
      snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, t);
      return SHM_ERHS;
    }
    w->h_prop = fmin(h, w->h_max);
  }
  return SHM_OK;
}

/* The eleven new stages of a step of size h from (t, x) with k[0] = f(t, x),
 * then z = sum b_j k_j and y = x + h z, the 8th-order solution. Returns the
 * rhs status. */
static int dp8_stages(dp8_ws *w, double h) {
  const size_t n = w->n;
  const double t = w->t, *restrict x = w->x;
  double *restrict y = w->y, *restrict z = w->z;
  const double *restrict k0 = w->k[0];
  double *restrict k1 = w->k[1], *restrict k2 = w->k[2], *restrict k3 = w->k[3],
                   *restrict k4 = w->k[4], *restrict k5 = w->k[5];
  double *restrict k6 = w->k[6], *restrict k7 = w->k[7], *restrict k8 = w->k[8],
                   *restrict k9 = w->k[9], *restrict k10 = w->k[10], *restrict k11 = w->k[11];
  int rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a1_0 * k0[i]);
  if ((rc = dp8_f(w, t + c_[1] * h, y, k1)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a2_0 * k0[i] + a2_1 * k1[i]);
  if ((rc = dp8_f(w, t + c_[2] * h, y, k2)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a3_0 * k0[i] + a3_2 * k2[i]);
  if ((rc = dp8_f(w, t + c_[3] * h, y, k3)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a4_0 * k0[i] + a4_2 * k2[i] + a4_3 * k3[i]);
  if ((rc = dp8_f(w, t + c_[4] * h, y, k4)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a5_0 * k0[i] + a5_3 * k3[i] + a5_4 * k4[i]);
  if ((rc = dp8_f(w, t + c_[5] * h, y, k5)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a6_0 * k0[i] + a6_3 * k3[i] + a6_4 * k4[i] + a6_5 * k5[i]);
  if ((rc = dp8_f(w, t + c_[6] * h, y, k6)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a7_0 * k0[i] + a7_3 * k3[i] + a7_4 * k4[i] + a7_5 * k5[i] + a7_6 * k6[i]);
  if ((rc = dp8_f(w, t + c_[7] * h, y, k7)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a8_0 * k0[i] + a8_3 * k3[i] + a8_4 * k4[i] + a8_5 * k5[i] + a8_6 * k6[i] +
                       a8_7 * k7[i]);
  if ((rc = dp8_f(w, t + c_[8] * h, y, k8)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a9_0 * k0[i] + a9_3 * k3[i] + a9_4 * k4[i] + a9_5 * k5[i] + a9_6 * k6[i] +
                       a9_7 * k7[i] + a9_8 * k8[i]);
  if ((rc = dp8_f(w, t + c_[9] * h, y, k9)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a10_0 * k0[i] + a10_3 * k3[i] + a10_4 * k4[i] + a10_5 * k5[i] +
                       a10_6 * k6[i] + a10_7 * k7[i] + a10_8 * k8[i] + a10_9 * k9[i]);
  if ((rc = dp8_f(w, t + c_[10] * h, y, k10)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] =
        x[i] + h * (a11_0 * k0[i] + a11_3 * k3[i] + a11_4 * k4[i] + a11_5 * k5[i] + a11_6 * k6[i] +
                    a11_7 * k7[i] + a11_8 * k8[i] + a11_9 * k9[i] + a11_10 * k10[i]);
  if ((rc = dp8_f(w, t + c_[11] * h, y, k11)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++) {
    z[i] = a12_0 * k0[i] + a12_5 * k5[i] + a12_6 * k6[i] + a12_7 * k7[i] + a12_8 * k8[i] +
           a12_9 * k9[i] + a12_10 * k10[i] + a12_11 * k11[i];
    y[i] = x[i] + h * z[i];
  }
  return 0;
}

/* Hairer's combined error estimate of the trial step (see the top). */
static double dp8_error(const dp8_ws *w, double h) {
  const double *restrict x = w->x, *restrict y = w->y, *restrict z = w->z;
  double *const *k = w->k;
  const double *restrict k0 = k[0], *restrict k5 = k[5], *restrict k6 = k[6];
  const double *restrict k7 = k[7], *restrict k8 = k[8], *restrict k9 = k[9];
  const double *restrict k10 = k[10], *restrict k11 = k[11];
  double e5 = 0, e3 = 0;
  for (size_t i = 0; i < w->n; i++) {
    const double sk = w->atol + w->rtol * fmax(fabs(x[i]), fabs(y[i]));
    /* the 8th-order minus the 3rd-order increment, over h */
    const double d3 = z[i] - bhh0 * k0[i] - bhh8 * k8[i] - bhh11 * k11[i];
    const double d5 = er0 * k0[i] + er5 * k5[i] + er6 * k6[i] + er7 * k7[i] + er8 * k8[i] +
                      er9 * k9[i] + er10 * k10[i] + er11 * k11[i];
    e3 += (d3 / sk) * (d3 / sk);
    e5 += (d5 / sk) * (d5 / sk);
  }
  double deno = e5 + 0.01 * e3;
  if (!(deno > 0))
    deno = 1.0;
  return fabs(h) * e5 * sqrt(1.0 / ((double)(w->n ? w->n : 1) * deno));
}

/* The step's 7th-order interpolant (CONTD8): rc[0..3] from the ends, rc[4..7]
 * from the stages and three more evaluations. Called on the first
 * interpolation of an accepted step [t_prev, t]: x_old in y, x_new in x,
 * f_old in k[0], f_new in k[12]. Returns 0, or the rhs status / -1 for a
 * non-finite stage (rc[4..7] then zero: cubic Hermite). */
static int dp8_dense(dp8_ws *w) {
  const size_t n = w->n;
  const double h = w->h_last, *restrict x = w->y, *restrict xn = w->x;
  double *restrict z = w->z;
  const double *restrict k0 = w->k[0];
  const double *restrict k5 = w->k[5], *restrict k6 = w->k[6], *restrict k7 = w->k[7],
                         *restrict k8 = w->k[8], *restrict k9 = w->k[9], *restrict k10 = w->k[10],
                         *restrict k11 = w->k[11], *restrict k12 = w->k[12];
  double *restrict k13 = w->k[13], *restrict k14 = w->k[14], *restrict k15 = w->k[15];
  double *const *c = w->rc;
  int rc;
  for (size_t i = 0; i < n; i++) {
    const double dy = xn[i] - x[i], bspl = h * k0[i] - dy;
    c[0][i] = x[i];
    c[1][i] = dy;
    c[2][i] = bspl;
    c[3][i] = dy - h * k12[i] - bspl;
    c[4][i] = c[5][i] = c[6][i] = c[7][i] = 0.0;
  }
  w->dense = 2;
  for (size_t i = 0; i < n; i++)
    z[i] = x[i] + h * (a13_0 * k0[i] + a13_6 * k6[i] + a13_7 * k7[i] + a13_8 * k8[i] +
                       a13_9 * k9[i] + a13_10 * k10[i] + a13_11 * k11[i] + a13_12 * k12[i]);
  if ((rc = dp8_f(w, w->t_prev + c_[13] * h, z, k13)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    z[i] = x[i] + h * (a14_0 * k0[i] + a14_5 * k5[i] + a14_6 * k6[i] + a14_7 * k7[i] +
                       a14_10 * k10[i] + a14_11 * k11[i] + a14_12 * k12[i] + a14_13 * k13[i]);
  if ((rc = dp8_f(w, w->t_prev + c_[14] * h, z, k14)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    z[i] = x[i] + h * (a15_0 * k0[i] + a15_5 * k5[i] + a15_6 * k6[i] + a15_7 * k7[i] +
                       a15_8 * k8[i] + a15_12 * k12[i] + a15_13 * k13[i] + a15_14 * k14[i]);
  if ((rc = dp8_f(w, w->t_prev + c_[15] * h, z, k15)) != 0)
    return rc;
  if (!shm_ode_all_finite(k13, n) || !shm_ode_all_finite(k14, n) || !shm_ode_all_finite(k15, n))
    return -1;
  for (size_t i = 0; i < n; i++) {
    c[4][i] = h * (d4_0 * k0[i] + d4_5 * k5[i] + d4_6 * k6[i] + d4_7 * k7[i] + d4_8 * k8[i] +
                   d4_9 * k9[i] + d4_10 * k10[i] + d4_11 * k11[i] + d4_12 * k12[i] +
                   d4_13 * k13[i] + d4_14 * k14[i] + d4_15 * k15[i]);
    c[5][i] = h * (d5_0 * k0[i] + d5_5 * k5[i] + d5_6 * k6[i] + d5_7 * k7[i] + d5_8 * k8[i] +
                   d5_9 * k9[i] + d5_10 * k10[i] + d5_11 * k11[i] + d5_12 * k12[i] +
                   d5_13 * k13[i] + d5_14 * k14[i] + d5_15 * k15[i]);
    c[6][i] = h * (d6_0 * k0[i] + d6_5 * k5[i] + d6_6 * k6[i] + d6_7 * k7[i] + d6_8 * k8[i] +
                   d6_9 * k9[i] + d6_10 * k10[i] + d6_11 * k11[i] + d6_12 * k12[i] +
                   d6_13 * k13[i] + d6_14 * k14[i] + d6_15 * k15[i]);
    c[7][i] = h * (d7_0 * k0[i] + d7_5 * k5[i] + d7_6 * k6[i] + d7_7 * k7[i] + d7_8 * k8[i] +
                   d7_9 * k9[i] + d7_10 * k10[i] + d7_11 * k11[i] + d7_12 * k12[i] +
                   d7_13 * k13[i] + d7_14 * k14[i] + d7_15 * k15[i]);
  }
  return 0;
}

/* Accept the trial step: x_old <-> y, then f(t_new, x_new) into k[12]
 * (FSAL; moved to k[0] when the next step starts). Returns the rhs status. */
static int dp8_accept(dp8_ws *w, double h, double t_new) {
  double *tmp = w->x;
  w->x = w->y;
  w->y = tmp;
  w->t_prev = w->t;
  w->t = t_new;
  w->h_last = h;
  w->fsal = 1;
  w->dense = 1;
  w->steps++;
  return dp8_f(w, t_new, w->x, w->k[12]);
}

/* The fraction of h at which to retry a rejected trial that crosses a
 * switching surface: just past the first crossing (method.h), located on the
 * trial's cubic Hermite interpolant with k[11] = f at t + h of the 12th
 * stage's state; 1 if no surface was crossed. */
static double dp8_surface_fraction(dp8_ws *w, double h) {
  const double theta = shm_ode_surface_fraction(w->sys, w->t, h, w->x, w->k[0], w->y, w->k[11],
                                                w->z, w->g0, w->g1, w->gs);
  if (theta >= 1.0)
    return 1.0;
  return fmin(0.999, fmax(SHM_DP8_FAC_MIN * 0.1, theta * (1 + SHM_DP8_KINK_MARGIN)));
}

static shm_status dp8_step(void *ws, double t_limit, char *msg, size_t len) {
  dp8_ws *w = ws;
  int nonfinite = 0;
  if (!(t_limit > w->t)) {
    snprintf(msg, len, "step limit %.17g is not past t = %.17g", t_limit, w->t);
    return SHM_EINVAL;
  }
  if (w->fsal) { /* the last step's end derivative becomes the first stage */
    double *tmp = w->k[0];
    w->k[0] = w->k[12];
    w->k[12] = tmp;
    w->fsal = 0;
  }
  w->dense = 0;
  for (;;) {
    double h = fmin(w->h_prop, w->h_max);
    const int clipped = w->t + 1.01 * h >= t_limit;
    if (clipped)
      h = t_limit - w->t;
    if (!(h > 16 * DBL_EPSILON * fabs(w->t)) || h < DBL_MIN) {
      snprintf(msg, len, "%sstep size %.3g underflow at t = %.17g",
               w->nonfinite_last ? "non-finite derivative: " : "", h, w->t);
      return w->nonfinite_last ? SHM_ENONFINITE : SHM_ESTEPSIZE;
    }
    int rc = dp8_stages(w, h);
    if (rc < 0) {
      snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, w->t);
      return SHM_ERHS;
    }
    const double err = rc > 0 ? HUGE_VAL : dp8_error(w, h);
    if (rc > 0 || !isfinite(err)) { /* retry with a much smaller step */
      w->rejected++;
      w->rejected_last = 1;
      w->nonfinite_last = rc == 0;
      if (rc == 0 && ++nonfinite > SHM_DP8_MAX_NONFINITE) {
        snprintf(msg, len, "non-finite state or derivative at t = %.17g (step %.3g)", w->t, h);
        return SHM_ENONFINITE;
      }
      w->h_prop = h * (rc > 0 ? 0.5 : 0.1);
      continue;
    }
    const double fac11 = pow(fmax(err, 1e-300), SHM_DP8_EXPO);
    if (err <= 1.0) {
      const double fac =
          fmax(1.0 / SHM_DP8_FAC_MAX, fmin(1.0 / SHM_DP8_FAC_MIN, fac11 / SHM_DP8_SAFE));
      double h_new = h / fac;
      if (w->rejected_last)
        h_new = fmin(h_new, h);
      const double t_new = clipped ? t_limit : w->t + h;
      if ((rc = dp8_accept(w, h, t_new)) < 0) {
        snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, t_new);
        return SHM_ERHS;
      }
      if (rc > 0 || !shm_ode_all_finite(w->k[12], w->n)) { /* undo: retry shorter */
        double *tmp = w->x;
        w->x = w->y;
        w->y = tmp;
        w->t = w->t_prev;
        w->fsal = 0;
        w->dense = 0;
        w->steps--;
        w->rejected++;
        w->rejected_last = 1;
        w->h_prop = h * 0.5;
        continue;
      }
      w->rejected_last = 0;
      w->kink_last = 0;
      w->nonfinite_last = 0;
      w->h_prop = clipped ? fmax(h_new, w->h_prop) : h_new;
      return SHM_OK;
    }
    const double theta = w->kink_last ? 1.0 : dp8_surface_fraction(w, h);
    w->kink_last = theta < 1.0;
    w->h_prop = w->kink_last ? theta * h : h / fmin(1.0 / SHM_DP8_FAC_MIN, fac11 / SHM_DP8_SAFE);
    w->nonfinite_last = 0;
    w->rejected++;
    w->rejected_last = 1;
  }
}

static const double *dp8_state(const void *ws, double *t) {
  const dp8_ws *w = ws;
  *t = w->t;
  return w->x;
}

/* x(t) = rc0 + s (rc1 + s1 (rc2 + s (rc3 + s1 (rc4 + s (rc5 + s1 (rc6 + s rc7)))))),
 * s = (t - t_prev) / h, s1 = 1 - s (Hairer's CONTD8). */
static void dp8_interpolate(void *ws, double t, double *x) {
  dp8_ws *w = ws;
  if (w->dense == 0 || !(w->h_last > 0)) { /* at a restart: x itself */
    for (size_t i = 0; i < w->n; i++)
      x[i] = w->x[i];
    return;
  }
  if (w->dense == 1)
    (void)dp8_dense(w); /* on failure: the cubic Hermite part only */
  double *const *rc = w->rc;
  const double s = (t - w->t_prev) / w->h_last, s1 = 1.0 - s;
  for (size_t i = 0; i < w->n; i++)
    x[i] = rc[0][i] +
           s * (rc[1][i] +
                s1 * (rc[2][i] +
                      s * (rc[3][i] +
                           s1 * (rc[4][i] + s * (rc[5][i] + s1 * (rc[6][i] + s * rc[7][i]))))));
}

static void dp8_stats(const void *ws, shm_ode_stats *st) {
  const dp8_ws *w = ws;
  st->steps = w->steps;
  st->rejected = w->rejected;
  st->rhs_evals = w->nfev;
}

const shm_ode_method shm_ode_dop853 = {
    .name = "dop853",
    .description = "Dormand-Prince 8(5,3), FSAL, 7th-order dense output (Hairer's DOP853); "
                   "small non-stiff systems at tight tolerances",
    .create = dp8_create,
    .destroy = dp8_destroy,
    .reset = dp8_reset,
    .step = dp8_step,
    .state = dp8_state,
    .interpolate = dp8_interpolate,
    .stats = dp8_stats,
};
