/* illinois.h: the bracket of the Illinois method (regula falsi that halves
 * the value kept for an end that stays twice in a row), shared by the
 * integrators' root and extremum searches (src/ode) and the continuation's
 * event location (src/continuation/pal.c). Each caller chooses its trial
 * points (clamped, or bisecting when it must) and its stopping rule. */
#ifndef SHIMMY_CORE_ILLINOIS_H
#define SHIMMY_CORE_ILLINOIS_H

typedef struct {
  double sa, fa, sb, fb; /* the ends and the values kept for them */
  int side;              /* the end replaced last: 1 for b, -1 for a, 0 none yet */
} shm_illinois;

/* The zero of the line through the ends and their kept values. */
static inline double shm_illinois_secant(const shm_illinois *il) {
  return il->sb - il->fb * (il->sb - il->sa) / (il->fb - il->fa);
}

/* The bracket after the value f at s, which replaces the end b if `past`
 * (s is on b's side of the zero: f has b's sign, or is a zero the caller
 * counts so), else the end a. */
static inline void shm_illinois_update(shm_illinois *il, double s, double f, int past) {
  if (past) {
    il->sb = s;
    il->fb = f;
    if (il->side == 1)
      il->fa *= 0.5;
    il->side = 1;
  } else {
    il->sa = s;
    il->fa = f;
    if (il->side == -1)
      il->fb *= 0.5;
    il->side = -1;
  }
}

#endif
