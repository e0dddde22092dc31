/* simulate.h: time simulation of a model (the model -> shm_system adapter and
 * a driver that samples the solution at fixed output times). */
#ifndef SHIMMY_SIMULATE_H
#define SHIMMY_SIMULATE_H

#include "shimmy/csv.h"
#include "shimmy/model.h"
#include "shimmy/ode.h"
#include "shimmy/params.h"
#include "shimmy/study.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A model bound to a parameter vector (SI), with its current discrete mode.
 * p must outlive the context. */
typedef struct {
  const shm_model *model;
  const double *p;
  unsigned mode;
  int rhs_status; /* last nonzero return of the model's rhs, for messages */
} shm_model_ctx;

/* Fill *sys so that it integrates ctx's model (rhs, jacobian, switching
 * surfaces and mode changes through model->mode_at). */
void shm_model_system(shm_model_ctx *ctx, shm_system *sys);

/* Called for each output sample: t, the state x[n_states] and the outputs
 * y[n_outputs]. Return 0 to go on, nonzero to stop early. */
typedef int (*shm_sample_fn)(double t, const double *x, const double *y, void *user);

/* Simulate from x0 at t = 0 to t_end, calling `sample` at t = 0, dt, 2 dt, ...
 * and at t_end (dt > 0). Samples come from dense output. On integrator
 * failure returns its status with the reason and time in err. */
shm_status shm_simulate(const shm_model *model, const double *p, const shm_ode_method *method,
                        const shm_ode_options *opt, const double *x0, double t_end, double dt,
                        shm_sample_fn sample, void *user, shm_ode_stats *stats, shm_error *err);

/* ---- A stored time history (src/simulate/history.c) ---------------------- */

typedef struct {
  size_t n_states, n_outputs;
  size_t n;      /* samples: t = 0, dt, 2 dt, ... and t_end */
  size_t width;  /* 1 + n_states + n_outputs */
  double *rows;  /* [n * width]: per sample t [s], the states, the outputs (SI) */
  shm_ode_stats stats; /* the integrator's counters */
} shm_history;

/* shm_simulate with every sample kept, into *out (owned by the caller,
 * shm_history_free; NULL on failure, with the reason in err). */
shm_status shm_simulate_history(const shm_model *model, const double *p,
                                const shm_ode_method *method, const shm_ode_options *opt,
                                const double *x0, double t_end, double dt, shm_history **out,
                                shm_error *err);
void shm_history_free(shm_history *h); /* NULL-safe */

/* The same with progress and cancellation (shimmy/study.h's control):
 * control->progress, if set, is called on the calling thread with (user,
 * samples kept, samples of the whole run) at most every 0.05 s of wall-clock
 * time; a non-zero return stops the run: SHM_ECANCELED, *out NULL. The
 * samples do not depend on the calls. control->threads is not used (one
 * integration is sequential). control NULL: shm_simulate_history. */
shm_status shm_simulate_history_ctl(const shm_model *model, const double *p,
                                    const shm_ode_method *method, const shm_ode_options *opt,
                                    const double *x0, double t_end, double dt,
                                    const shm_study_control *control, shm_history **out,
                                    shm_error *err);

/* ---- CSV of a time history (src/output/simulate_csv.c) ---------------------
 * Provenance ('#' lines with `settings`), a units line, the header t, the
 * states, the outputs, then a row per sample. Written atomically (path NULL
 * or "-": standard output). */

/* The settings of the provenance: "method=M rtol=R atol=A t_end=T dt=D
 * init=NAME=V,..." (method NULL: the default integrator). */
void shm_simulation_settings(char *buf, size_t len, const shm_model *model,
                             const shm_ode_method *method, const shm_ode_options *opt,
                             const double *x0, double t_end, double dt);

/* The whole CSV of a stored history. */
shm_status shm_simulation_write_csv(const shm_history *h, const shm_params *ps,
                                    const char *settings, const char *path, shm_error *err);

/* Streaming, without storing the samples: open (the head is written), pass
 * shm_simulation_csv_sample as shm_simulate's sample function with the
 * writer as its user pointer, then close (commit) or abort (nothing left). */
typedef struct shm_simulation_csv shm_simulation_csv;
shm_simulation_csv *shm_simulation_csv_open(const char *path, const shm_params *ps,
                                            const char *settings, shm_error *err);
int shm_simulation_csv_sample(double t, const double *x, const double *y, void *writer);
shm_status shm_simulation_csv_close(shm_simulation_csv *w, shm_error *err);
void shm_simulation_csv_abort(shm_simulation_csv *w); /* NULL-safe */

#ifdef __cplusplus
}
#endif
#endif
