/* interrupt.c: SIGINT, SIGTERM and SIGHUP during a command. The handler
 * removes every temporary output (shm_temp_cleanup: the atomic files and a
 * report's folder being filled, none of them renamed into place yet, so an
 * older output of the name stays as it was), says how far the command got,
 * and ends the process by the same signal (exit status 128 + signal to the
 * shell: 130, 143, 129). It uses only async-signal-safe calls: write, the
 * system calls of shm_temp_cleanup, sigaction, raise. Ending at once rather
 * than cancelling the study through its progress callback: an integration
 * between two callbacks can run for seconds, and the outputs are what must
 * not be left, not the work. */
#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static _Atomic size_t note_done, note_total;
static const char *_Atomic note_unit;
static const char *_Atomic note_stage;

void cli_note_stage(const char *stage) {
  atomic_store_explicit(&note_stage, stage, memory_order_relaxed);
}

void cli_note_progress(size_t done, size_t total, const char *unit) {
  atomic_store_explicit(&note_unit, unit, memory_order_relaxed);
  atomic_store_explicit(&note_total, total, memory_order_relaxed);
  atomic_store_explicit(&note_done, done, memory_order_relaxed);
}

int cli_progress_note(void *user, size_t done, size_t total) {
  (void)user;
  cli_note_progress(done, total, "points");
  return 0;
}

/* Append s to buf at *len (bounded). */
static void put_text(char *buf, size_t *len, size_t cap, const char *s) {
  for (; *s && *len + 1 < cap; s++)
    buf[(*len)++] = *s;
}

static void put_count(char *buf, size_t *len, size_t cap, size_t v) {
  char digits[24];
  size_t n = 0;
  do {
    digits[n++] = (char)('0' + v % 10);
    v /= 10;
  } while (v && n < sizeof digits);
  while (n && *len + 1 < cap)
    buf[(*len)++] = digits[--n];
}

static void on_signal(int sig) {
  shm_temp_cleanup();
  char msg[640];
  size_t len = 0;
  put_text(msg, &len, sizeof msg, "\nshimmy: interrupted by ");
  put_text(msg, &len, sizeof msg,
           sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP"
                                                                                 : "a signal");
  const size_t total = atomic_load_explicit(&note_total, memory_order_relaxed);
  const char *unit = atomic_load_explicit(&note_unit, memory_order_relaxed);
  const char *stage = atomic_load_explicit(&note_stage, memory_order_relaxed);
  if (stage) {
    put_text(msg, &len, sizeof msg, " in ");
    put_text(msg, &len, sizeof msg, stage);
  }
  if (unit) {
    put_text(msg, &len, sizeof msg, " after ");
    put_count(msg, &len, sizeof msg, atomic_load_explicit(&note_done, memory_order_relaxed));
    if (total) {
      put_text(msg, &len, sizeof msg, " of ");
      put_count(msg, &len, sizeof msg, total);
    }
    put_text(msg, &len, sizeof msg, " ");
    put_text(msg, &len, sizeof msg, unit);
  }
  put_text(msg, &len, sizeof msg, "; no output file was written (temporaries removed)\n");
  (void)!write(STDERR_FILENO, msg, len);
  struct sigaction dfl;
  memset(&dfl, 0, sizeof dfl);
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, NULL);
  raise(sig); /* delivered on return: the process ends by sig */
}

void cli_interrupt_install(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT); /* one handler at a time */
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaddset(&sa.sa_mask, SIGHUP);
  const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction old;
    /* a signal ignored by the caller (nohup, a background job) stays so */
    if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    sigaction(sigs[i], &sa, NULL);
  }
}
