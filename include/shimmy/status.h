/* status.h: status codes and error messages shared by every module.
 *
 * Every library function that can fail returns an shm_status.  Functions that
 * take a `shm_error *err` fill it (when non-NULL) with a message naming the
 * offending input; the library never prints and never exits. */
#ifndef SHIMMY_STATUS_H
#define SHIMMY_STATUS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* X-macro list: one line per status, generating the enum and its messages. */
#define SHM_STATUS_LIST(X)                                                     \
  X(SHM_OK, 0, "success")                                                      \
  X(SHM_EINVAL, 1, "invalid argument")                                         \
  X(SHM_ERANGE, 2, "value out of range")                                       \
  X(SHM_EPARSE, 3, "malformed input")                                          \
  X(SHM_EUNKNOWN, 4, "unknown name")                                           \
  X(SHM_ENOMEM, 5, "out of memory")                                            \
  X(SHM_EIO, 6, "input/output error")                                          \
  X(SHM_ERHS, 7, "model right-hand side failed")                               \
  X(SHM_EMAXSTEPS, 8, "integrator: too many steps")                            \
  X(SHM_ESTEPSIZE, 9, "integrator: step size underflow")                       \
  X(SHM_ENONFINITE, 10, "integrator: non-finite state")                        \
  X(SHM_ESOLVER, 11, "solver failure")                                         \
  X(SHM_ENOCONV, 12, "iteration did not converge")                             \
  X(SHM_ELAPACK, 13, "LAPACK failure")                                         \
  X(SHM_EEVENT, 14, "event reached")                                           \
  X(SHM_ENOTFOUND, 15, "nothing found")                                       \
  X(SHM_ECANCELED, 16, "cancelled by the caller")

typedef enum {
#define SHM_STATUS_ENUM(name, code, msg) name = code,
  SHM_STATUS_LIST(SHM_STATUS_ENUM)
#undef SHM_STATUS_ENUM
} shm_status;

/* The message of a status code ("unknown status" for codes not in the list). */
const char *shm_strerror(int status);

/* An error report: the status and a message naming the input at fault. */
typedef struct {
  shm_status status;
  char msg[512];
} shm_error;

/* Fill err (if non-NULL) with status and a printf-style message; returns status. */
shm_status shm_error_set(shm_error *err, shm_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Reset err (if non-NULL) to SHM_OK with an empty message. */
void shm_error_clear(shm_error *err);

/* Release a plain buffer that a library function allocated for the caller
 * (the arrays of shm_crossings_find and shm_require_stable); NULL-safe. A
 * program, or a binding in another language, frees through the library
 * rather than its own C runtime's free(). Objects with their own
 * destructor (shm_params_destroy, the studies' *_free, ...) are released by
 * it, never by shm_free. */
void shm_free(void *p);

/* The library version, e.g. "0.1.0"; <shimmy/version.h>'s SHM_VERSION_STRING
 * for the headers the program was compiled with. */
const char *shm_version(void);

#ifdef __cplusplus
}
#endif
#endif
