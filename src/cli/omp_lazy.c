/* omp_lazy.c: the OpenMP runtime (libgomp) loaded on first use, not at start.
 *
 * Linked as a shared library, libgomp is mapped, relocated and initialised
 * (environment, CPU affinity, /sys/devices/system/cpu) by every process,
 * ~0.4 ms and ~16 page faults on the reference machine: a tenth of a short
 * `shimmy simulate`, for commands that never start a thread. The tool is
 * compiled with -fopenmp but not linked with libgomp; these definitions of
 * the entry points its parallel loops call open libgomp.so.1 at the first of
 * them and pass every call on. The list is what GCC emits for the pragmas in
 * src/cli (a construct needing another entry point fails to link, loudly);
 * the symbol versions are libgomp's ABI, stable since GCC 4.x/6. */
#define _GNU_SOURCE /* dlvsym */
#include <dlfcn.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef SHIMMY_GOMP_SONAME
#define SHIMMY_GOMP_SONAME "libgomp.so.1"
#endif

static struct {
  void (*parallel)(void (*)(void *), void *, unsigned, unsigned);
  void (*barrier)(void);
  bool (*dynamic_start)(long, long, long, long, long *, long *);
  bool (*dynamic_next)(long *, long *);
  bool (*ordered_dynamic_start)(long, long, long, long, long *, long *);
  bool (*ordered_dynamic_next)(long *, long *);
  void (*loop_end_nowait)(void);
  void (*ordered_start)(void);
  void (*ordered_end)(void);
  int (*get_max_threads)(void);
  int (*get_num_threads)(void);
  int (*get_thread_num)(void);
  void (*set_num_threads)(int);
} gomp;

static pthread_once_t gomp_once = PTHREAD_ONCE_INIT;

static void need(void *lib, const char *name, const char *version, void *fn, size_t size) {
  void *f = dlvsym(lib, name, version);
  if (!f || size != sizeof f) {
    fprintf(stderr, "shimmy: %s has no %s@%s\n", SHIMMY_GOMP_SONAME, name, version);
    exit(1);
  }
  memcpy(fn, &f, sizeof f); /* object to function pointer: as POSIX has it */
}

#define NEED(field, name, version) need(lib, name, version, &gomp.field, sizeof gomp.field)

static void gomp_open(void) {
  void *lib = dlopen(SHIMMY_GOMP_SONAME, RTLD_NOW | RTLD_GLOBAL);
  if (!lib) {
    fprintf(stderr, "shimmy: cannot load the OpenMP runtime (%s)\n", dlerror());
    exit(1);
  }
  NEED(parallel, "GOMP_parallel", "GOMP_4.0");
  NEED(barrier, "GOMP_barrier", "GOMP_1.0");
  NEED(dynamic_start, "GOMP_loop_nonmonotonic_dynamic_start", "GOMP_4.5");
  NEED(dynamic_next, "GOMP_loop_nonmonotonic_dynamic_next", "GOMP_4.5");
  NEED(ordered_dynamic_start, "GOMP_loop_ordered_dynamic_start", "GOMP_1.0");
  NEED(ordered_dynamic_next, "GOMP_loop_ordered_dynamic_next", "GOMP_1.0");
  NEED(loop_end_nowait, "GOMP_loop_end_nowait", "GOMP_1.0");
  NEED(ordered_start, "GOMP_ordered_start", "GOMP_1.0");
  NEED(ordered_end, "GOMP_ordered_end", "GOMP_1.0");
  NEED(get_max_threads, "omp_get_max_threads", "OMP_1.0");
  NEED(get_num_threads, "omp_get_num_threads", "OMP_1.0");
  NEED(get_thread_num, "omp_get_thread_num", "OMP_1.0");
  NEED(set_num_threads, "omp_set_num_threads", "OMP_1.0");
}

static void gomp_load(void) { pthread_once(&gomp_once, gomp_open); }

/* GCC's calls (libgomp_g.h); no header declares them for users. */
void GOMP_parallel(void (*fn)(void *), void *data, unsigned num_threads, unsigned flags);
void GOMP_barrier(void);
bool GOMP_loop_nonmonotonic_dynamic_start(long start, long end, long incr, long chunk,
                                          long *istart, long *iend);
bool GOMP_loop_nonmonotonic_dynamic_next(long *istart, long *iend);
bool GOMP_loop_ordered_dynamic_start(long start, long end, long incr, long chunk, long *istart,
                                     long *iend);
bool GOMP_loop_ordered_dynamic_next(long *istart, long *iend);
void GOMP_loop_end_nowait(void);
void GOMP_ordered_start(void);
void GOMP_ordered_end(void);
int omp_get_max_threads(void);
int omp_get_num_threads(void);
int omp_get_thread_num(void);
void omp_set_num_threads(int n);

void GOMP_parallel(void (*fn)(void *), void *data, unsigned num_threads, unsigned flags) {
  gomp_load();
  gomp.parallel(fn, data, num_threads, flags);
}

/* The rest run inside a parallel region (libgomp is loaded by then) or, for
 * the omp_ queries, possibly before any: those load it too. */
void GOMP_barrier(void) { gomp.barrier(); }

bool GOMP_loop_nonmonotonic_dynamic_start(long start, long end, long incr, long chunk,
                                          long *istart, long *iend) {
  return gomp.dynamic_start(start, end, incr, chunk, istart, iend);
}

bool GOMP_loop_nonmonotonic_dynamic_next(long *istart, long *iend) {
  return gomp.dynamic_next(istart, iend);
}

bool GOMP_loop_ordered_dynamic_start(long start, long end, long incr, long chunk, long *istart,
                                     long *iend) {
  return gomp.ordered_dynamic_start(start, end, incr, chunk, istart, iend);
}

bool GOMP_loop_ordered_dynamic_next(long *istart, long *iend) {
  return gomp.ordered_dynamic_next(istart, iend);
}

void GOMP_loop_end_nowait(void) { gomp.loop_end_nowait(); }
void GOMP_ordered_start(void) { gomp.ordered_start(); }
void GOMP_ordered_end(void) { gomp.ordered_end(); }

int omp_get_max_threads(void) {
  gomp_load();
  return gomp.get_max_threads();
}

int omp_get_num_threads(void) {
  gomp_load();
  return gomp.get_num_threads();
}

int omp_get_thread_num(void) {
  gomp_load();
  return gomp.get_thread_num();
}

void omp_set_num_threads(int n) {
  gomp_load();
  gomp.set_num_threads(n);
}
