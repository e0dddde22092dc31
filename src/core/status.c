/* status.c: status messages and error reports. */
#include "shimmy/status.h"
#include "shimmy/version.h"

#include <stdarg.h>
#include <stdio.h>

const char *shm_strerror(int status) {
  switch (status) {
#define SHM_STATUS_CASE(name, code, msg)                                       \
  case code:                                                                   \
    return msg;
    SHM_STATUS_LIST(SHM_STATUS_CASE)
#undef SHM_STATUS_CASE
  default:
    return "unknown status";
  }
}

shm_status shm_error_set(shm_error *err, shm_status status, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    err->status = status;
  }
  return status;
}

void shm_error_clear(shm_error *err) {
  if (err) {
    err->status = SHM_OK;
    err->msg[0] = '\0';
  }
}

const char *shm_version(void) { return SHM_VERSION_STRING; }
