/* somieski_paper.c: what the somieski model says of itself beyond its
 * equations, for the report through the extension table (model_ext.h): the
 * block diagram of its describing-function loop (Somieski 1997, Fig. 13) and
 * the paper whose statements its nominal gear is checked against. */
#include "shimmy/somieski.h"

const char shm_somieski_df_diagram_html[] =
    "<p>Block diagram (Fig. 13): the torsion L<sub>1</sub>(s) = 1/(I<sub>z</sub>s\u00b2 "
    "\u2212 (k + \u03ba/V)s \u2212 c) from tyre moment to \u03c8, the tyre "
    "L<sub>2</sub>(s) = (V + (e \u2212 a)s)/(\u03c3s + V) from \u03c8 to \u03b1, closed "
    "by F<sub>z</sub>[N<sub>1</sub>(A) \u2212 e N<sub>2</sub>(A)] with N<sub>1</sub>, "
    "N<sub>2</sub> the describing functions of the aligning moment and the side force "
    "(exact: closed form with the Bessel function J<sub>1</sub>; fitted: degree 2 over "
    "0\u20130.2 rad).</p>\n";

const char shm_somieski_paper_reference[] =
    "G. Somieski, Shimmy analysis of a simple aircraft nose landing gear model using "
    "different mathematical methods, Aerospace Science and Technology 1 (1997) 545\u2013555";
