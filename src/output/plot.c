/* plot.c: figures on PLplot (see include/shimmy/plot.h).
 *
 * The handle only collects copies of the panels and series; all PLplot
 * calls happen in shm_plot_finish, on a stream of its own, under a lock.
 * Everything PLplot would warn about (empty or inverted windows, viewports
 * outside the subpage, unknown devices, unopenable files) is checked here
 * first, because PLplot reports those on standard error or by prompting.
 */
#include "shimmy/plot.h"
#include "shimmy/csv.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include <plplot.h>

_Static_assert(sizeof(PLFLT) == sizeof(double), "PLplot must be built with PLFLT = double");

/* ---------------------------------------------------------------- constants */

enum { MAX_PANELS = 100, MAX_BANDS = 256, DEFAULT_BANDS = 16 };

#define DEFAULT_LINE_WIDTH 2.0
#define DEFAULT_REF_WIDTH 1.0     /* hline, vline */
#define RANGE_MARGIN 0.04         /* auto ranges: fraction of the span added each side */
#define TEXT_HEIGHT_MM 4.6        /* character height (PLplot mm: 72 units per inch) */
#define MIN_SIZE 100
#define MAX_SIZE 10000

/* cmap0: background, axes, grid, frame, then the qualitative palette. */
enum { COL_WHITE = 0, COL_BLACK = 1, COL_GRID = 2, COL_GREY = 3, COL_PALETTE = 4 };
static const PLINT cmap0_rgb[COL_PALETTE + SHM_PLOT_N_COLOURS][3] = {
    {255, 255, 255}, {0, 0, 0},       {221, 221, 221}, {128, 128, 128},
    {31, 119, 180},  {255, 127, 14},  {44, 160, 44},   {214, 39, 40},
    {148, 103, 189}, {140, 86, 75},   {227, 119, 194}, {127, 127, 127},
    {188, 189, 34},  {23, 190, 207}};

/* Marker glyphs (UTF-8), indexed by shm_plot_marker. */
static const char *const marker_glyph[] = {
    "",
    "\xe2\x97\x8f", /* U+25CF black circle */
    "\xe2\x96\xa0", /* U+25A0 black square */
    "\xe2\x96\xb2", /* U+25B2 black up-pointing triangle */
    "\xe2\x97\x86", /* U+25C6 black diamond */
    "+",
    "\xc3\x97",     /* U+00D7 multiplication sign */
    "\xe2\x97\x8b", /* U+25CB white circle */
};
#define N_MARKERS (sizeof marker_glyph / sizeof marker_glyph[0])

/* PLplot's predefined line styles (pllsty), indexed by shm_plot_dash; the
 * legend can only use these, so lines use them too. */
static const PLINT dash_style[] = {1, 3, 2, 5};
#define N_DASHES (sizeof dash_style / sizeof dash_style[0])

/* ------------------------------------------------------------------- types */

typedef enum { IT_LINE, IT_POINTS, IT_HLINE, IT_VLINE, IT_TEXT, IT_MAP, IT_CONTOUR } item_kind;

typedef struct {
  item_kind kind;
  size_t panel;        /* index of its panel */
  size_t n;            /* LINE, POINTS: number of points */
  double *x, *y;       /* LINE, POINTS: n values; MAP, CONTOUR: the grid */
  size_t nx, ny;       /* MAP, CONTOUR */
  double *z;           /* CONTOUR: z[j*nx+i]; MAP: transposed, z[i*ny+j], clamped */
  const double **zrow; /* MAP: nx pointers into z, PLplot's a[i][j] */
  double *levels;      /* MAP: n_bands + 1 band edges */
  size_t n_bands;      /* MAP */
  shm_plot_cmap cmap;  /* MAP */
  double centre;       /* MAP, DIVERGING */
  double value;        /* HLINE, VLINE: position; CONTOUR: level; TEXT: x */
  double value2;       /* TEXT: y */
  shm_plot_style st;   /* resolved: colour is a cmap0 index */
  char *label;         /* legend label, colour bar label or the text; may be NULL */
} item;

typedef struct {
  char *title, *xlabel, *ylabel;
  double xmin, xmax, ymin, ymax; /* NAN: automatic */
  shm_plot_legend_pos legend;
  int no_grid;
  int next_colour; /* automatic colour counter */
  int has_map;
} panel;

struct shm_plot {
  char *path;
  shm_atomic_file out; /* while finishing (reserved): the file PLplot writes, then path */
  int reserved;
  const char *device;
  const char *format; /* "svg", "png", "pdf" */
  size_t rows, cols;
  size_t width, height;
  panel *panels;   /* rows * cols */
  size_t n_panels; /* panels started */
  item *items;
  size_t n_items, cap_items;
  int finished;
  shm_error err; /* first error */
};

/* ----------------------------------------------------------------- helpers */

static shm_status plot_fail(shm_plot *p, shm_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Records the first error of the handle and returns st. */
static shm_status plot_fail(shm_plot *p, shm_status st, const char *fmt, ...) {
  if (p && p->err.status == SHM_OK) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->err.msg, sizeof p->err.msg, fmt, ap);
    va_end(ap);
    p->err.status = st;
  }
  return st;
}

static char *dup_or_null(const char *s, int *failed) {
  if (!s || !*s) return NULL;
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (!d) {
    *failed = 1;
    return NULL;
  }
  memcpy(d, s, n);
  return d;
}

static double *dup_doubles(const double *v, size_t n) {
  if (n == 0) return malloc(1);
  if (n > SIZE_MAX / sizeof(double)) return NULL;
  double *d = malloc(n * sizeof(double));
  if (d) memcpy(d, v, n * sizeof(double));
  return d;
}

static int ends_with(const char *s, const char *suffix) {
  size_t n = strlen(s), m = strlen(suffix);
  return n > m && strcasecmp(s + n - m, suffix) == 0;
}

static void item_free(item *it) {
  free(it->x);
  free(it->y);
  free(it->z);
  free(it->zrow);
  free(it->levels);
  free(it->label);
}

/* The folder part of path ("." when there is none), malloc'ed. */
static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  const char *from = slash ? path : ".";
  size_t n = !slash ? 1 : slash == path ? 1 : (size_t)(slash - path);
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, from, n);
    d[n] = '\0';
  }
  return d;
}

/* ------------------------------------------------------------------ create */

shm_plot *shm_plot_create(const char *path, size_t n_rows, size_t n_cols, shm_error *err) {
  shm_error_clear(err);
  if (!path || !*path) {
    shm_error_set(err, SHM_EINVAL, "shm_plot_create: the path must not be empty");
    return NULL;
  }
  const char *device = NULL, *format = NULL;
  if (ends_with(path, ".svg")) {
    device = "svg";
    format = "svg";
  } else if (ends_with(path, ".png")) {
    device = "pngcairo";
    format = "png";
  } else if (ends_with(path, ".pdf")) {
    device = "pdfcairo";
    format = "pdf";
  } else {
    shm_error_set(err, SHM_EINVAL,
                  "shm_plot_create: %s: unknown figure format (expected a file ending in "
                  ".svg, .png or .pdf)",
                  path);
    return NULL;
  }
  if (n_rows < 1 || n_cols < 1 || n_rows > MAX_PANELS || n_cols > MAX_PANELS ||
      n_rows * n_cols > MAX_PANELS) {
    shm_error_set(err, SHM_EINVAL,
                  "shm_plot_create: %s: a grid of %zu x %zu panels (expected 1 to %d panels)",
                  path, n_rows, n_cols, MAX_PANELS);
    return NULL;
  }
  char *dir = dir_of(path);
  if (!dir) {
    shm_error_set(err, SHM_ENOMEM, "shm_plot_create: out of memory");
    return NULL;
  }
  struct stat sb;
  if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode) || access(dir, W_OK | X_OK) != 0) {
    int e = errno;
    shm_error_set(err, SHM_EIO, "shm_plot_create: %s: cannot write to the folder %s: %s", path,
                  dir, (stat(dir, &sb) == 0 && !S_ISDIR(sb.st_mode)) ? "not a folder" : strerror(e));
    free(dir);
    return NULL;
  }
  free(dir);

  shm_plot *p = calloc(1, sizeof *p);
  int failed = 0;
  if (p) {
    p->path = dup_or_null(path, &failed);
    p->panels = calloc(n_rows * n_cols, sizeof *p->panels);
  }
  if (!p || failed || !p->panels) {
    shm_plot_destroy(p);
    shm_error_set(err, SHM_ENOMEM, "shm_plot_create: out of memory");
    return NULL;
  }
  p->device = device;
  p->format = format;
  p->rows = n_rows;
  p->cols = n_cols;
  if (n_rows * n_cols == 1) {
    p->width = 900;
    p->height = 600;
  } else {
    p->width = n_cols * 560 > 900 ? n_cols * 560 : 900;
    p->height = n_rows * 420 > 600 ? n_rows * 420 : 600;
  }
  shm_error_clear(&p->err);
  return p;
}

shm_status shm_plot_set_size(shm_plot *plot, size_t width, size_t height) {
  if (!plot) return SHM_EINVAL;
  if (width < MIN_SIZE || width > MAX_SIZE || height < MIN_SIZE || height > MAX_SIZE)
    return plot_fail(plot, SHM_ERANGE,
                     "shm_plot_set_size: %zu x %zu (expected each in [%d, %d])", width,
                     height, MIN_SIZE, MAX_SIZE);
  plot->width = width;
  plot->height = height;
  return SHM_OK;
}

const char *shm_plot_errmsg(const shm_plot *plot) { return plot ? plot->err.msg : ""; }

/* ------------------------------------------------------------------ panels */

static void panel_free(panel *pn) {
  free(pn->title);
  free(pn->xlabel);
  free(pn->ylabel);
}

/* A fixed range from the caller: NAN (or equal limits) is automatic. */
static void axis_limits(double lo, double hi, double *out_lo, double *out_hi) {
  *out_lo = isfinite(lo) ? lo : NAN;
  *out_hi = isfinite(hi) ? hi : NAN;
  if (isfinite(lo) && isfinite(hi) && lo == hi) *out_lo = *out_hi = NAN;
}

shm_status shm_plot_panel(shm_plot *plot, const shm_plot_axes *ax) {
  if (!plot) return SHM_EINVAL;
  if (plot->finished)
    return plot_fail(plot, SHM_EINVAL, "shm_plot_panel: the plot is already finished");
  if (plot->n_panels >= plot->rows * plot->cols)
    return plot_fail(plot, SHM_ERANGE, "shm_plot_panel: all %zu panels of %s are used",
                     plot->rows * plot->cols, plot->path);
  panel pn = {0};
  pn.xmin = pn.xmax = pn.ymin = pn.ymax = NAN;
  if (ax) {
    axis_limits(ax->xmin, ax->xmax, &pn.xmin, &pn.xmax);
    axis_limits(ax->ymin, ax->ymax, &pn.ymin, &pn.ymax);
    if (pn.xmin >= pn.xmax)
      return plot_fail(plot, SHM_EINVAL, "shm_plot_panel: xmin = %g must be below xmax = %g",
                       pn.xmin, pn.xmax);
    if (pn.ymin >= pn.ymax)
      return plot_fail(plot, SHM_EINVAL, "shm_plot_panel: ymin = %g must be below ymax = %g",
                       pn.ymin, pn.ymax);
    if ((int)ax->legend < SHM_PLOT_LEGEND_AUTO || ax->legend > SHM_PLOT_LEGEND_NONE)
      return plot_fail(plot, SHM_EINVAL, "shm_plot_panel: unknown legend position %d",
                       (int)ax->legend);
    int failed = 0;
    pn.title = dup_or_null(ax->title, &failed);
    pn.xlabel = dup_or_null(ax->xlabel, &failed);
    pn.ylabel = dup_or_null(ax->ylabel, &failed);
    pn.legend = ax->legend;
    pn.no_grid = ax->no_grid;
    if (failed) {
      panel_free(&pn);
      return plot_fail(plot, SHM_ENOMEM, "shm_plot_panel: out of memory");
    }
  }
  plot->panels[plot->n_panels++] = pn;
  return SHM_OK;
}

/* ------------------------------------------------------------------ series */

/* Checks that a series can be added and returns a zeroed slot for it. */
static item *new_item(shm_plot *plot, const char *fn, shm_status *st) {
  *st = SHM_OK;
  if (plot->finished) {
    *st = plot_fail(plot, SHM_EINVAL, "%s: the plot is already finished", fn);
    return NULL;
  }
  if (plot->n_panels == 0) {
    *st = plot_fail(plot, SHM_EINVAL, "%s: no panel yet (call shm_plot_panel first)", fn);
    return NULL;
  }
  if (plot->n_items == plot->cap_items) {
    size_t cap = plot->cap_items ? 2 * plot->cap_items : 16;
    item *it = realloc(plot->items, cap * sizeof *it);
    if (!it) {
      *st = plot_fail(plot, SHM_ENOMEM, "%s: out of memory", fn);
      return NULL;
    }
    plot->items = it;
    plot->cap_items = cap;
  }
  item *it = &plot->items[plot->n_items];
  memset(it, 0, sizeof *it);
  it->panel = plot->n_panels - 1;
  return it;
}

/* A style with colour resolved to a cmap0 index and defaults filled in. */
static shm_plot_style resolve_style(panel *pn, const shm_plot_style *st, int auto_colour,
                                    double width, shm_plot_marker marker) {
  shm_plot_style r = {SHM_PLOT_COLOUR_AUTO, SHM_PLOT_SOLID, width, marker, 1.0};
  if (st) {
    r = *st;
    if (!(r.width > 0.0) || !isfinite(r.width)) r.width = width;
    if (!(r.marker_size > 0.0) || !isfinite(r.marker_size)) r.marker_size = 1.0;
    if ((unsigned)r.marker >= N_MARKERS) r.marker = SHM_PLOT_MARKER_NONE;
    if ((unsigned)r.dash >= N_DASHES) r.dash = SHM_PLOT_SOLID;
    if (marker != SHM_PLOT_MARKER_NONE && r.marker == SHM_PLOT_MARKER_NONE) r.marker = marker;
  }
  int c = r.colour;
  if (c == SHM_PLOT_COLOUR_AUTO && !auto_colour) c = SHM_PLOT_BLACK;
  if (c == SHM_PLOT_COLOUR_AUTO) c = pn->next_colour++;
  if (c == SHM_PLOT_BLACK)
    r.colour = COL_BLACK;
  else if (c == SHM_PLOT_GREY)
    r.colour = COL_GREY;
  else if (c < 0)
    r.colour = COL_BLACK;
  else
    r.colour = COL_PALETTE + c % SHM_PLOT_N_COLOURS;
  return r;
}

static shm_status add_series(shm_plot *plot, item_kind kind, const char *fn, size_t n,
                             const double *x, const double *y, const shm_plot_style *st,
                             const char *label) {
  if (!plot) return SHM_EINVAL;
  if (n > 0 && (!x || !y))
    return plot_fail(plot, SHM_EINVAL, "%s: x and y must not be NULL (n = %zu)", fn, n);
  if (n > (size_t)INT32_MAX)
    return plot_fail(plot, SHM_ERANGE, "%s: n = %zu points (at most %d)", fn, n, INT32_MAX);
  shm_status s;
  item *it = new_item(plot, fn, &s);
  if (!it) return s;
  int failed = 0;
  it->kind = kind;
  it->n = n;
  it->x = dup_doubles(x, n);
  it->y = dup_doubles(y, n);
  it->label = dup_or_null(label, &failed);
  if (!it->x || !it->y || failed) {
    item_free(it);
    return plot_fail(plot, SHM_ENOMEM, "%s: out of memory (n = %zu)", fn, n);
  }
  panel *pn = &plot->panels[it->panel];
  it->st = resolve_style(pn, st, 1, DEFAULT_LINE_WIDTH,
                         kind == IT_POINTS ? SHM_PLOT_MARKER_CIRCLE : SHM_PLOT_MARKER_NONE);
  plot->n_items++;
  return SHM_OK;
}

shm_status shm_plot_line(shm_plot *plot, size_t n, const double *x, const double *y,
                         const shm_plot_style *st, const char *label) {
  return add_series(plot, IT_LINE, "shm_plot_line", n, x, y, st, label);
}

shm_status shm_plot_points(shm_plot *plot, size_t n, const double *x, const double *y,
                           const shm_plot_style *st, const char *label) {
  return add_series(plot, IT_POINTS, "shm_plot_points", n, x, y, st, label);
}

static shm_status add_ref(shm_plot *plot, item_kind kind, const char *fn, double v,
                          const shm_plot_style *st, const char *label) {
  if (!plot) return SHM_EINVAL;
  if (!isfinite(v)) return plot_fail(plot, SHM_EINVAL, "%s: the position %g is not finite", fn, v);
  shm_status s;
  item *it = new_item(plot, fn, &s);
  if (!it) return s;
  int failed = 0;
  it->kind = kind;
  it->value = v;
  it->label = dup_or_null(label, &failed);
  if (failed) return plot_fail(plot, SHM_ENOMEM, "%s: out of memory", fn);
  it->st = resolve_style(&plot->panels[it->panel], st, 0, DEFAULT_REF_WIDTH,
                         SHM_PLOT_MARKER_NONE);
  it->st.marker = SHM_PLOT_MARKER_NONE;
  plot->n_items++;
  return SHM_OK;
}

shm_status shm_plot_hline(shm_plot *plot, double y, const shm_plot_style *st, const char *label) {
  return add_ref(plot, IT_HLINE, "shm_plot_hline", y, st, label);
}

shm_status shm_plot_vline(shm_plot *plot, double x, const shm_plot_style *st, const char *label) {
  return add_ref(plot, IT_VLINE, "shm_plot_vline", x, st, label);
}

shm_status shm_plot_text(shm_plot *plot, double x, double y, const char *text) {
  if (!plot) return SHM_EINVAL;
  if (!text) return plot_fail(plot, SHM_EINVAL, "shm_plot_text: the text must not be NULL");
  if (!isfinite(x) || !isfinite(y))
    return plot_fail(plot, SHM_EINVAL, "shm_plot_text: \"%s\" at (%g, %g): not a finite point",
                     text, x, y);
  shm_status s;
  item *it = new_item(plot, "shm_plot_text", &s);
  if (!it) return s;
  int failed = 0;
  it->kind = IT_TEXT;
  it->value = x;
  it->value2 = y;
  it->label = dup_or_null(text, &failed);
  if (failed) return plot_fail(plot, SHM_ENOMEM, "shm_plot_text: out of memory");
  it->st = resolve_style(&plot->panels[it->panel], NULL, 0, 1.0, SHM_PLOT_MARKER_NONE);
  plot->n_items++;
  return SHM_OK;
}

/* Checks a grid (x[nx], y[ny] finite, strictly increasing, z[nx*ny]). */
static shm_status check_grid(shm_plot *plot, const char *fn, size_t nx, size_t ny,
                             const double *x, const double *y, const double *z) {
  if (nx < 2 || ny < 2)
    return plot_fail(plot, SHM_EINVAL, "%s: a grid of %zu x %zu points (expected at least 2 x 2)",
                     fn, nx, ny);
  if (!x || !y || !z) return plot_fail(plot, SHM_EINVAL, "%s: x, y and z must not be NULL", fn);
  if (nx > (size_t)INT32_MAX || ny > (size_t)INT32_MAX || nx > SIZE_MAX / sizeof(double) / ny)
    return plot_fail(plot, SHM_ERANGE, "%s: a grid of %zu x %zu points is too large", fn, nx, ny);
  for (size_t i = 0; i < nx; i++)
    if (!isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
      return plot_fail(plot, SHM_EINVAL,
                       "%s: x[%zu] = %g: the grid must be finite and strictly increasing", fn, i,
                       x[i]);
  for (size_t j = 0; j < ny; j++)
    if (!isfinite(y[j]) || (j > 0 && !(y[j] > y[j - 1])))
      return plot_fail(plot, SHM_EINVAL,
                       "%s: y[%zu] = %g: the grid must be finite and strictly increasing", fn, j,
                       y[j]);
  return SHM_OK;
}

/* Band edges of a map: given, or n_bands equal bands over [zmin, zmax]
 * (from the finite data where not fixed). Returns malloc'ed n_bands+1 values. */
static shm_status map_levels(shm_plot *plot, const shm_plot_map_style *ms, size_t n, const double *z,
                             double **out, size_t *n_bands) {
  size_t nb = ms && ms->n_bands ? ms->n_bands : DEFAULT_BANDS;
  if (nb < 2 || nb > MAX_BANDS)
    return plot_fail(plot, SHM_ERANGE, "shm_plot_map: n_bands = %zu (expected 2 to %d)", nb,
                     MAX_BANDS);
  double *lev = malloc((nb + 1) * sizeof *lev);
  if (!lev) return plot_fail(plot, SHM_ENOMEM, "shm_plot_map: out of memory");
  if (ms && ms->levels) {
    for (size_t k = 0; k <= nb; k++) {
      lev[k] = ms->levels[k];
      if (!isfinite(lev[k]) || (k > 0 && !(lev[k] > lev[k - 1]))) {
        free(lev);
        return plot_fail(plot, SHM_EINVAL,
                         "shm_plot_map: levels[%zu] = %g: the %zu band edges must be finite and "
                         "strictly increasing",
                         k, ms->levels[k], nb + 1);
      }
    }
  } else {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < n; k++)
      if (isfinite(z[k])) {
        if (z[k] < lo) lo = z[k];
        if (z[k] > hi) hi = z[k];
      }
    double flo = NAN, fhi = NAN;
    if (ms) axis_limits(ms->zmin, ms->zmax, &flo, &fhi);
    if (isfinite(flo)) lo = flo;
    if (isfinite(fhi)) hi = fhi;
    if (!isfinite(lo) || !isfinite(hi)) {
      free(lev);
      return plot_fail(plot, SHM_EINVAL,
                       "shm_plot_map: z holds no finite value to take the colour range from");
    }
    if (lo > hi) {
      free(lev);
      return plot_fail(plot, SHM_EINVAL, "shm_plot_map: zmin = %g must be below zmax = %g", lo,
                       hi);
    }
    if (lo == hi) {
      double d = fabs(lo) > 0.0 ? 0.05 * fabs(lo) : 0.5;
      lo -= d;
      hi += d;
    }
    for (size_t k = 0; k <= nb; k++) lev[k] = lo + (hi - lo) * (double)k / (double)nb;
    lev[nb] = hi;
  }
  *out = lev;
  *n_bands = nb;
  return SHM_OK;
}

shm_status shm_plot_map(shm_plot *plot, size_t nx, size_t ny, const double *x, const double *y,
                        const double *z, const shm_plot_map_style *ms, const char *label) {
  if (!plot) return SHM_EINVAL;
  shm_status s = check_grid(plot, "shm_plot_map", nx, ny, x, y, z);
  if (s != SHM_OK) return s;
  if (ms && (unsigned)ms->cmap > SHM_PLOT_CMAP_DIVERGING)
    return plot_fail(plot, SHM_EINVAL, "shm_plot_map: unknown colour map %d", (int)ms->cmap);
  if (plot->n_panels > 0 && plot->panels[plot->n_panels - 1].has_map)
    return plot_fail(plot, SHM_EINVAL, "shm_plot_map: the panel already holds a map");
  item *it = new_item(plot, "shm_plot_map", &s);
  if (!it) return s;
  it->kind = IT_MAP;
  it->nx = nx;
  it->ny = ny;
  s = map_levels(plot, ms, nx * ny, z, &it->levels, &it->n_bands);
  if (s != SHM_OK) return s;
  int failed = 0;
  it->x = dup_doubles(x, nx);
  it->y = dup_doubles(y, ny);
  it->z = malloc(nx * ny * sizeof *it->z);
  it->zrow = malloc(nx * sizeof *it->zrow);
  it->label = dup_or_null(label, &failed);
  if (!it->x || !it->y || !it->z || !it->zrow || failed) {
    item_free(it);
    return plot_fail(plot, SHM_ENOMEM, "shm_plot_map: out of memory (%zu x %zu)", nx, ny);
  }
  /* PLplot's layout a[i][j] (x index first), clamped to the band edges so that
   * values outside take the end colours; NaN stays NaN (PLplot leaves it blank). */
  double lo = it->levels[0], hi = it->levels[it->n_bands];
  for (size_t i = 0; i < nx; i++) {
    it->zrow[i] = it->z + i * ny;
    for (size_t j = 0; j < ny; j++) {
      double v = z[j * nx + i];
      it->z[i * ny + j] = v < lo ? lo : v > hi ? hi : v;
    }
  }
  it->cmap = ms ? ms->cmap : SHM_PLOT_CMAP_SEQUENTIAL;
  it->centre = ms && isfinite(ms->centre) ? ms->centre : 0.0;
  plot->panels[it->panel].has_map = 1;
  plot->n_items++;
  return SHM_OK;
}

shm_status shm_plot_contour(shm_plot *plot, size_t nx, size_t ny, const double *x,
                            const double *y, const double *z, double level,
                            const shm_plot_style *st, const char *label) {
  if (!plot) return SHM_EINVAL;
  shm_status s = check_grid(plot, "shm_plot_contour", nx, ny, x, y, z);
  if (s != SHM_OK) return s;
  if (!isfinite(level))
    return plot_fail(plot, SHM_EINVAL, "shm_plot_contour: the level %g is not finite", level);
  item *it = new_item(plot, "shm_plot_contour", &s);
  if (!it) return s;
  int failed = 0;
  it->kind = IT_CONTOUR;
  it->nx = nx;
  it->ny = ny;
  it->value = level;
  it->x = dup_doubles(x, nx);
  it->y = dup_doubles(y, ny);
  it->z = dup_doubles(z, nx * ny);
  it->label = dup_or_null(label, &failed);
  if (!it->x || !it->y || !it->z || failed) {
    item_free(it);
    return plot_fail(plot, SHM_ENOMEM, "shm_plot_contour: out of memory (%zu x %zu)", nx, ny);
  }
  it->st = resolve_style(&plot->panels[it->panel], st, 0, DEFAULT_LINE_WIDTH,
                         SHM_PLOT_MARKER_NONE);
  it->st.marker = SHM_PLOT_MARKER_NONE;
  plot->n_items++;
  return SHM_OK;
}

/* --------------------------------------------------------------- rendering */

typedef struct {
  double x0, x1, y0, y1;
} box;

/* Scratch space for one rendering, allocated before PLplot starts. */
typedef struct {
  PLFLT *xs, *ys; /* polyline or marker buffer */
  size_t n_out;
  size_t leg_cap; /* legend arrays */
  PLINT *opt, *tcol, *lcol, *lsty, *scol, *snum;
  PLFLT *lwid, *sscale;
  const char **text, **sym;
  double h; /* text height [PLplot mm] of the current panel */
} render_ctx;

static void ctx_free(render_ctx *c) {
  free(c->xs);
  free(c->ys);
  free(c->opt);
  free(c->tcol);
  free(c->lcol);
  free(c->lsty);
  free(c->scol);
  free(c->snum);
  free(c->lwid);
  free(c->sscale);
  free((void *)c->text);
  free((void *)c->sym);
}

static int ctx_alloc(render_ctx *c, const shm_plot *p) {
  size_t cap = 2, leg = 1;
  size_t *per_panel = calloc(p->rows * p->cols, sizeof *per_panel);
  if (!per_panel) return 0;
  for (size_t k = 0; k < p->n_items; k++) {
    const item *it = &p->items[k];
    if (it->n > cap) cap = it->n;
    if (it->label && it->kind != IT_TEXT && it->kind != IT_MAP) per_panel[it->panel]++;
  }
  for (size_t k = 0; k < p->rows * p->cols; k++)
    if (per_panel[k] > leg) leg = per_panel[k];
  free(per_panel);
  c->xs = malloc(cap * sizeof *c->xs);
  c->ys = malloc(cap * sizeof *c->ys);
  c->leg_cap = leg;
  c->opt = malloc(leg * sizeof *c->opt);
  c->tcol = malloc(leg * sizeof *c->tcol);
  c->lcol = malloc(leg * sizeof *c->lcol);
  c->lsty = malloc(leg * sizeof *c->lsty);
  c->scol = malloc(leg * sizeof *c->scol);
  c->snum = malloc(leg * sizeof *c->snum);
  c->lwid = malloc(leg * sizeof *c->lwid);
  c->sscale = malloc(leg * sizeof *c->sscale);
  c->text = malloc(leg * sizeof *c->text);
  c->sym = malloc(leg * sizeof *c->sym);
  return c->xs && c->ys && c->opt && c->tcol && c->lcol && c->lsty && c->scol && c->snum &&
         c->lwid && c->sscale && c->text && c->sym;
}

static void span_add(double *lo, double *hi, double v) {
  if (!isfinite(v)) return;
  if (v < *lo) *lo = v;
  if (v > *hi) *hi = v;
}

/* One axis: fixed limits where given; otherwise the union of the map grid
 * and the series (no margin when there is a map), or the series with a
 * margin; never empty, never inverted. */
static void resolve_axis(double flo, double fhi, double slo, double shi, double mlo, double mhi,
                         double *lo, double *hi) {
  double a, b;
  if (mlo <= mhi) {
    a = slo < mlo ? slo : mlo;
    b = shi > mhi ? shi : mhi;
  } else if (slo <= shi) {
    double m = RANGE_MARGIN * (shi - slo);
    a = slo - m;
    b = shi + m;
  } else {
    a = 0.0;
    b = 1.0;
  }
  if (isfinite(flo)) a = flo;
  if (isfinite(fhi)) b = fhi;
  double scale = fmax(fabs(a), fabs(b));
  if (!(b - a > 1e-12 * scale) || !isfinite(b - a)) {
    /* A single value, or one fixed limit beyond the data, or overflow. */
    double d = scale > 0.0 ? 0.05 * scale : 0.5;
    if (!isfinite(d)) d = 1e300;
    if (isfinite(flo) && !isfinite(fhi))
      b = a + 2.0 * d;
    else if (isfinite(fhi) && !isfinite(flo))
      a = b - 2.0 * d;
    else {
      double mid = 0.5 * a + 0.5 * b;
      a = mid - d;
      b = mid + d;
    }
  }
  *lo = a;
  *hi = b;
}

static box panel_window(const shm_plot *p, size_t k) {
  double sx0 = INFINITY, sx1 = -INFINITY, sy0 = INFINITY, sy1 = -INFINITY;
  double mx0 = INFINITY, mx1 = -INFINITY, my0 = INFINITY, my1 = -INFINITY;
  for (size_t i = 0; i < p->n_items; i++) {
    const item *it = &p->items[i];
    if (it->panel != k) continue;
    switch (it->kind) {
    case IT_LINE:
    case IT_POINTS:
      for (size_t j = 0; j < it->n; j++)
        if (isfinite(it->x[j]) && isfinite(it->y[j])) {
          span_add(&sx0, &sx1, it->x[j]);
          span_add(&sy0, &sy1, it->y[j]);
        }
      break;
    case IT_HLINE:
      span_add(&sy0, &sy1, it->value);
      break;
    case IT_VLINE:
      span_add(&sx0, &sx1, it->value);
      break;
    case IT_TEXT:
      span_add(&sx0, &sx1, it->value);
      span_add(&sy0, &sy1, it->value2);
      break;
    case IT_MAP:
    case IT_CONTOUR:
      span_add(&mx0, &mx1, it->x[0]);
      span_add(&mx0, &mx1, it->x[it->nx - 1]);
      span_add(&my0, &my1, it->y[0]);
      span_add(&my0, &my1, it->y[it->ny - 1]);
      break;
    }
  }
  const panel *pn = &p->panels[k];
  box w;
  resolve_axis(pn->xmin, pn->xmax, sx0, sx1, mx0, mx1, &w.x0, &w.x1);
  resolve_axis(pn->ymin, pn->ymax, sy0, sy1, my0, my1, &w.y0, &w.y1);
  return w;
}

/* Liang-Barsky: the part t0 <= t <= t1 of (x0, y0) + t (dx, dy), t in [0, 1],
 * inside the window. Returns 0 when nothing is inside. */
static int clip(const box *w, double x0, double y0, double dx, double dy, double *t0, double *t1) {
  const double pk[4] = {-dx, dx, -dy, dy};
  const double qk[4] = {x0 - w->x0, w->x1 - x0, y0 - w->y0, w->y1 - y0};
  *t0 = 0.0;
  *t1 = 1.0;
  for (int k = 0; k < 4; k++) {
    if (pk[k] == 0.0) {
      if (qk[k] < 0.0) return 0;
      continue;
    }
    double r = qk[k] / pk[k];
    if (pk[k] < 0.0) {
      if (r > *t1) return 0;
      if (r > *t0) *t0 = r;
    } else {
      if (r < *t0) return 0;
      if (r < *t1) *t1 = r;
    }
  }
  return 1;
}

static void flush_line(render_ctx *c) {
  if (c->n_out >= 2) plline((PLINT)c->n_out, c->xs, c->ys);
  c->n_out = 0;
}

/* Draws a polyline clipped to the window (so PLplot only sees coordinates
 * near the page), broken at non-finite points. */
static void draw_polyline(render_ctx *c, const box *w, size_t n, const double *x, const double *y) {
  c->n_out = 0;
  for (size_t i = 0; i + 1 < n; i++) {
    double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i], t0, t1;
    if (!isfinite(x[i]) || !isfinite(y[i]) || !isfinite(dx) || !isfinite(dy) ||
        !clip(w, x[i], y[i], dx, dy, &t0, &t1)) {
      flush_line(c);
      continue;
    }
    if (c->n_out == 0) {
      c->xs[0] = x[i] + t0 * dx;
      c->ys[0] = y[i] + t0 * dy;
      c->n_out = 1;
    }
    c->xs[c->n_out] = t1 == 1.0 ? x[i + 1] : x[i] + t1 * dx;
    c->ys[c->n_out] = t1 == 1.0 ? y[i + 1] : y[i] + t1 * dy;
    c->n_out++;
    if (t1 < 1.0) flush_line(c);
  }
  flush_line(c);
}

static int inside(const box *w, double x, double y) {
  return x >= w->x0 && x <= w->x1 && y >= w->y0 && y <= w->y1;
}

static void set_pen(const shm_plot_style *st) {
  plcol0(st->colour);
  plwidth(st->width);
  pllsty(dash_style[st->dash]);
}

static void draw_markers(render_ctx *c, const box *w, const item *it) {
  size_t m = 0;
  for (size_t i = 0; i < it->n; i++)
    if (isfinite(it->x[i]) && isfinite(it->y[i]) && inside(w, it->x[i], it->y[i])) {
      c->xs[m] = it->x[i];
      c->ys[m] = it->y[i];
      m++;
    }
  if (m == 0) return;
  plcol0(it->st.colour);
  plwidth(1.0);
  pllsty(1);
  plschr(c->h * 0.8 * it->st.marker_size, 1.0);
  plstring((PLINT)m, c->xs, c->ys, marker_glyph[it->st.marker]);
  plschr(c->h, 1.0);
}

/* Marching squares for z = level: one segment per crossing pair of cell
 * edges, the saddle cases decided by the mean of the four corners. */
static void draw_contour(render_ctx *c, const box *w, const item *it) {
  const size_t nx = it->nx, ny = it->ny;
  const double lv = it->value;
  set_pen(&it->st);
  for (size_t j = 0; j + 1 < ny; j++)
    for (size_t i = 0; i + 1 < nx; i++) {
      /* corners counter-clockwise from (i, j); edge e joins corner e and e+1 */
      const double v[4] = {it->z[j * nx + i], it->z[j * nx + i + 1], it->z[(j + 1) * nx + i + 1],
                           it->z[(j + 1) * nx + i]};
      const double cx[4] = {it->x[i], it->x[i + 1], it->x[i + 1], it->x[i]};
      const double cy[4] = {it->y[j], it->y[j], it->y[j + 1], it->y[j + 1]};
      if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2]) || !isfinite(v[3])) continue;
      int b[4], code = 0;
      for (int k = 0; k < 4; k++) {
        b[k] = v[k] >= lv;
        code |= b[k] << k;
      }
      if (code == 0 || code == 15) continue;
      double ex[4], ey[4];
      int crossed[4], nc = 0;
      for (int e = 0; e < 4; e++) {
        int f = (e + 1) % 4;
        crossed[e] = b[e] != b[f];
        if (!crossed[e]) continue;
        double t = (lv - v[e]) / (v[f] - v[e]);
        ex[e] = cx[e] + t * (cx[f] - cx[e]);
        ey[e] = cy[e] + t * (cy[f] - cy[e]);
        nc++;
      }
      int seg[2][2], ns = 0;
      if (nc == 2) {
        int a = -1, d = -1;
        for (int e = 0; e < 4; e++)
          if (crossed[e]) {
            if (a < 0)
              a = e;
            else
              d = e;
          }
        seg[0][0] = a;
        seg[0][1] = d;
        ns = 1;
      } else {
        /* saddle: corners 0 and 2 on one side, 1 and 3 on the other */
        int centre_high = 0.25 * (v[0] + v[1] + v[2] + v[3]) >= lv;
        int cut_13 = (code == 5) == centre_high; /* isolate corners 1 and 3 */
        if (cut_13) {
          seg[0][0] = 0; /* around corner 1: edges 0, 1 */
          seg[0][1] = 1;
          seg[1][0] = 2; /* around corner 3: edges 2, 3 */
          seg[1][1] = 3;
        } else {
          seg[0][0] = 3; /* around corner 0 */
          seg[0][1] = 0;
          seg[1][0] = 1; /* around corner 2 */
          seg[1][1] = 2;
        }
        ns = 2;
      }
      for (int s = 0; s < ns; s++) {
        const double sx[2] = {ex[seg[s][0]], ex[seg[s][1]]};
        const double sy[2] = {ey[seg[s][0]], ey[seg[s][1]]};
        draw_polyline(c, w, 2, sx, sy);
      }
    }
}

/* Colour map 1 for a map: PLplot gives band i the position i / (n_bands-1). */
static void set_cmap1(const item *m) {
  PLFLT pos[5], r[5], g[5], b[5];
  PLINT n;
  if (m->cmap == SHM_PLOT_CMAP_SEQUENTIAL) {
    static const double vir[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98},
                                     {253, 231, 37}};
    n = 5;
    for (int k = 0; k < 5; k++) {
      pos[k] = 0.25 * k;
      r[k] = vir[k][0] / 255.0;
      g[k] = vir[k][1] / 255.0;
      b[k] = vir[k][2] / 255.0;
    }
  } else {
    /* Where the centre value falls, in band positions. */
    size_t nb = m->n_bands;
    double p;
    double c0 = 0.5 * (m->levels[0] + m->levels[1]);
    double cl = 0.5 * (m->levels[nb - 1] + m->levels[nb]);
    if (m->centre <= c0)
      p = 0.0;
    else if (m->centre >= cl)
      p = 1.0;
    else {
      p = 1.0;
      for (size_t k = 0; k + 1 < nb; k++) {
        double a = 0.5 * (m->levels[k] + m->levels[k + 1]);
        double d = 0.5 * (m->levels[k + 1] + m->levels[k + 2]);
        if (m->centre <= d) {
          p = ((double)k + (m->centre - a) / (d - a)) / (double)(nb - 1);
          break;
        }
      }
    }
    static const double rdbu[5][3] = {{33, 102, 172}, {146, 197, 222}, {247, 247, 247},
                                      {244, 165, 130}, {178, 24, 43}};
    int first, last;
    if (p <= 1e-9) {
      first = 2, last = 4;
      p = 0.0;
    } else if (p >= 1.0 - 1e-9) {
      first = 0, last = 2;
      p = 1.0;
    } else {
      first = 0, last = 4;
    }
    n = (PLINT)(last - first + 1);
    for (int k = first; k <= last; k++) {
      int q = k - first;
      r[q] = rdbu[k][0] / 255.0;
      g[q] = rdbu[k][1] / 255.0;
      b[q] = rdbu[k][2] / 255.0;
    }
    if (n == 5) {
      pos[0] = 0.0, pos[1] = 0.5 * p, pos[2] = p, pos[3] = 0.5 * (1.0 + p), pos[4] = 1.0;
    } else {
      pos[0] = 0.0, pos[1] = 0.5, pos[2] = 1.0;
    }
  }
  plscmap1l(1, n, pos, r, g, b, NULL);
}

static void draw_map(const item *m) {
  PLcGrid grid = {m->x, m->y, NULL, (PLINT)m->nx, (PLINT)m->ny, 0};
  set_cmap1(m);
  pllsty(1);
  plshades((PLFLT_MATRIX)m->zrow, (PLINT)m->nx, (PLINT)m->ny, NULL, m->x[0], m->x[m->nx - 1],
           m->y[0], m->y[m->ny - 1], m->levels, (PLINT)(m->n_bands + 1), 1.0, 0, 0.0, plfill, 1,
           pltr1, &grid);
}

/* Tick labels, written here rather than by PLplot, whose separate
 * "(x10^k)" exponent label gets lost outside the box. An axis whose window
 * reaches 1e4 or stays below 1e-2 is labelled in units of 10^k, k a
 * multiple of 3, and shows "x10^k" once at its end (axis_exponent). */
typedef struct {
  double span[2];   /* x, y: window spans (to snap round-off to 0) */
  double amax[2];   /* x, y: largest |end| of the window (label width) */
  double scale[2];  /* x, y: 10^k */
  double step[2];   /* x, y: distance of major ticks */
  int nsub[2];      /* x, y: minor intervals per major one */
  int decimals[2];  /* x, y: of every label, from the step */
  size_t maxlen[2]; /* longest label written, in characters */
} tick_ctx;

/* A round tick step (1, 2, 2.5 or 5 times a power of ten) giving about one
 * major tick per spacing_mm of an axis length_mm long (3 to 8 ticks). */
#define TICK_SPACING_X_MM 28.0 /* room for labels side by side */
#define TICK_SPACING_Y_MM 18.0
static double nice_step(double span, double length_mm, double spacing_mm, int *nsub) {
  double n = length_mm / spacing_mm;
  n = n < 3.0 ? 3.0 : n > 8.0 ? 8.0 : n;
  double raw = span / n;
  double e = pow(10.0, floor(log10(raw)));
  double f = raw / e, m;
  *nsub = 5;
  if (f < 1.5)
    m = 1.0;
  else if (f < 2.25)
    m = 2.0, *nsub = 4;
  else if (f < 3.5)
    m = 2.5;
  else if (f < 7.5)
    m = 5.0;
  else
    m = 10.0;
  return m * e;
}

/* Decimals needed to write multiples of q exactly (at most 12). */
static int step_decimals(double q) {
  int d = 0;
  double v = fabs(q);
  while (d < 12 && fabs(v - round(v)) > 1e-6 * v) {
    v *= 10.0;
    d++;
  }
  return d;
}

static int axis_exponent(double lo, double hi) {
  double m = fmax(fabs(lo), fabs(hi));
  if (!(m > 0.0) || (m >= 1e-2 && m < 1e4)) return 0;
  return 3 * (int)floor(log10(m) / 3.0);
}

static void tick_ctx_init(tick_ctx *t, double x0, double x1, double y0, double y1) {
  t->span[0] = x1 - x0;
  t->span[1] = y1 - y0;
  t->amax[0] = fmax(fabs(x0), fabs(x1));
  t->amax[1] = fmax(fabs(y0), fabs(y1));
  t->scale[0] = pow(10.0, axis_exponent(x0, x1));
  t->scale[1] = pow(10.0, axis_exponent(y0, y1));
  t->maxlen[0] = t->maxlen[1] = 0;
  for (int a = 0; a < 2; a++) {
    t->step[a] = 0.0; /* PLplot's choice until tick_ctx_steps */
    t->nsub[a] = 0;
    t->decimals[a] = -1;
  }
}

/* Chooses the tick steps for axes of the given lengths [mm]; char_mm is the
 * width of a label character. Side by side, x labels need their width plus
 * a gap: the spacing grows until they fit (long labels such as -0.0075). */
static void tick_ctx_steps(tick_ctx *t, double xlen_mm, double ylen_mm, double char_mm) {
  const double len[2] = {xlen_mm, ylen_mm};
  double spacing[2] = {TICK_SPACING_X_MM, TICK_SPACING_Y_MM};
  for (int a = 0; a < 2; a++) {
    for (int tries = 0; tries < 6; tries++) {
      t->step[a] = nice_step(t->span[a], len[a], spacing[a], &t->nsub[a]);
      t->decimals[a] = step_decimals(t->step[a] / t->scale[a]);
      if (a == 1 || !(t->span[a] > 0))
        break;
      char buf[64];
      snprintf(buf, sizeof buf, "-%.*f", t->decimals[a], t->amax[a] / t->scale[a]);
      const double need = ((double)strlen(buf) + 1.5) * char_mm;
      const double have = len[a] * t->step[a] / t->span[a];
      if (have >= need)
        break;
      spacing[a] = fmax(spacing[a] * 1.5, need * 1.2);
    }
  }
}

static void tick_label(PLINT axis, PLFLT value, char *label, PLINT length, PLPointer data) {
  tick_ctx *t = data;
  int a = axis == PL_X_AXIS ? 0 : 1;
  if (length <= 0) return;
  if (fabs(value) < 1e-9 * t->span[a]) value = 0.0;
  char buf[64];
  if (t->decimals[a] >= 0)
    snprintf(buf, sizeof buf, "%.*f", t->decimals[a], value / t->scale[a]);
  else
    snprintf(buf, sizeof buf, "%.6g", value / t->scale[a]);
  char *e = strchr(buf, 'e');
  if (e) { /* not reached with the scaling above, but never print "1e+07" */
    int ex = atoi(e + 1);
    *e = '\0';
    snprintf(label, (size_t)length, "%s\xc3\x97" "10#u%d#d", buf, ex); /* U+00D7 times */
  } else {
    snprintf(label, (size_t)length, "%s", buf);
  }
  size_t n = strlen(buf) + (e ? 5 : 0);
  if (n > t->maxlen[a]) t->maxlen[a] = n;
}

/* "x10^k" for an axis exponent k. */
static void exponent_text(char *buf, size_t n, double scale) {
  snprintf(buf, n, "\xc3\x97" "10#u%d#d", (int)lround(log10(scale)));
}

/* The colour bar, right of the viewport (x1_mm, y0_mm .. y1_mm within the
 * subpage): the bands at their values, numbers and the label on the right.
 * Drawn here rather than with plcolorbar, which misplaces the bar on all
 * but the first column of subpages. */
static void draw_colourbar(const item *m, double x1_mm, double y0_mm, double y1_mm, double h) {
  const size_t nb = m->n_bands;
  plsvpa(x1_mm + 0.8 * h, x1_mm + 2.0 * h, y0_mm, y1_mm);
  plwind(0.0, 1.0, m->levels[0], m->levels[nb]);
  set_cmap1(m);
  for (size_t k = 0; k < nb; k++) {
    PLFLT bx[4] = {0.0, 1.0, 1.0, 0.0};
    PLFLT by[4] = {m->levels[k], m->levels[k], m->levels[k + 1], m->levels[k + 1]};
    plcol1((double)k / (double)(nb - 1));
    plfill(4, bx, by);
  }
  plcol0(COL_BLACK);
  plwidth(1.0);
  pllsty(1);
  tick_ctx t;
  tick_ctx_init(&t, 0.0, 1.0, m->levels[0], m->levels[nb]);
  tick_ctx_steps(&t, 1.2 * h, y1_mm - y0_mm, 0.62 * h);
  plslabelfunc(tick_label, &t);
  plbox("bc", 0.0, 0, "bcmotv", t.step[1], t.nsub[1]);
  plslabelfunc(NULL, NULL);
  if (t.scale[1] != 1.0) {
    char ex[32];
    exponent_text(ex, sizeof ex, t.scale[1]);
    plmtex("t", 0.6, 0.0, 0.0, ex);
  }
  double disp = 1.6 + 0.62 * (double)t.maxlen[1];
  if (m->label) plmtex("r", disp, 0.5, 0.5, m->label);
}

static void corner_count(size_t count[4], const box *w, double x, double y, double xl, double xr,
                         double yb, double yt) {
  if (!isfinite(x) || !isfinite(y) || !inside(w, x, y)) return;
  if (y >= yt && x >= xr) count[0]++;
  if (y >= yt && x <= xl) count[1]++;
  if (y <= yb && x >= xr) count[2]++;
  if (y <= yb && x <= xl) count[3]++;
}

/* The corner (40% x 35% of the window) that the fewest series pass
 * through, sampling lines along their segments; ties in the order TR, TL,
 * BR, BL. */
static shm_plot_legend_pos legend_corner(const shm_plot *p, size_t k, const box *w) {
  size_t count[4] = {0, 0, 0, 0};
  const double fx = 0.40, fy = 0.35;
  double xl = w->x0 + fx * (w->x1 - w->x0), xr = w->x1 - fx * (w->x1 - w->x0);
  double yb = w->y0 + fy * (w->y1 - w->y0), yt = w->y1 - fy * (w->y1 - w->y0);
  for (size_t i = 0; i < p->n_items; i++) {
    const item *it = &p->items[i];
    if (it->panel != k || (it->kind != IT_LINE && it->kind != IT_POINTS)) continue;
    enum { SAMPLES = 8 };
    for (size_t j = 0; j < it->n; j++) {
      corner_count(count, w, it->x[j], it->y[j], xl, xr, yb, yt);
      if (it->kind != IT_LINE || j + 1 == it->n) continue;
      for (int q = 1; q < SAMPLES; q++) {
        double t = (double)q / SAMPLES;
        corner_count(count, w, it->x[j] + t * (it->x[j + 1] - it->x[j]),
                     it->y[j] + t * (it->y[j + 1] - it->y[j]), xl, xr, yb, yt);
      }
    }
  }
  int best = 0;
  for (int q = 1; q < 4; q++)
    if (count[q] < count[best]) best = q;
  return (shm_plot_legend_pos)(SHM_PLOT_LEGEND_TOP_RIGHT + best);
}

static void draw_legend(render_ctx *c, const shm_plot *p, size_t k, const box *w,
                        double vp_width_mm) {
  const panel *pn = &p->panels[k];
  if (pn->legend == SHM_PLOT_LEGEND_NONE) return;
  PLINT n = 0;
  for (size_t i = 0; i < p->n_items && (size_t)n < c->leg_cap; i++) {
    const item *it = &p->items[i];
    if (it->panel != k || !it->label || it->kind == IT_TEXT || it->kind == IT_MAP) continue;
    PLINT o = 0;
    if (it->kind != IT_POINTS) o |= PL_LEGEND_LINE;
    if (it->st.marker != SHM_PLOT_MARKER_NONE) o |= PL_LEGEND_SYMBOL;
    c->opt[n] = o;
    c->text[n] = it->label;
    c->tcol[n] = COL_BLACK;
    c->lcol[n] = it->st.colour;
    c->lsty[n] = dash_style[it->st.dash];
    c->lwid[n] = it->st.width;
    c->scol[n] = it->st.colour;
    c->sscale[n] = 0.8 * it->st.marker_size;
    c->snum[n] = 1;
    c->sym[n] = marker_glyph[it->st.marker];
    n++;
  }
  if (n == 0) return;
  shm_plot_legend_pos where = pn->legend == SHM_PLOT_LEGEND_AUTO ? legend_corner(p, k, w) : pn->legend;
  PLINT pos = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  pos |= (where == SHM_PLOT_LEGEND_TOP_RIGHT || where == SHM_PLOT_LEGEND_TOP_LEFT)
             ? PL_POSITION_TOP
             : PL_POSITION_BOTTOM;
  pos |= (where == SHM_PLOT_LEGEND_TOP_RIGHT || where == SHM_PLOT_LEGEND_BOTTOM_RIGHT)
             ? PL_POSITION_RIGHT
             : PL_POSITION_LEFT;
  double sample = 12.0 / vp_width_mm; /* a 12 mm line sample */
  if (sample > 0.25) sample = 0.25;
  PLFLT lw, lh;
  pllsty(1);
  plwidth(1.0);
  pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, pos, 0.02, 0.03, sample,
           COL_WHITE, COL_GREY, 1, n, 1, n, c->opt, 1.0, 0.85, 2.0, 0.0, c->tcol, c->text, NULL,
           NULL, NULL, NULL, c->lcol, c->lsty, c->lwid, c->scol, c->sscale, c->snum, c->sym);
}

static const item *panel_map(const shm_plot *p, size_t k) {
  for (size_t i = 0; i < p->n_items; i++)
    if (p->items[i].panel == k && p->items[i].kind == IT_MAP) return &p->items[i];
  return NULL;
}

static void render_panel(render_ctx *c, const shm_plot *p, size_t k) {
  const panel *pn = &p->panels[k];
  const item *map = panel_map(p, k);
  box w = panel_window(p, k);

  pladv((PLINT)(k + 1));
  PLFLT sx0, sx1, sy0, sy1;
  plgspa(&sx0, &sx1, &sy0, &sy1);
  double sw = sx1 - sx0, sh = sy1 - sy0;
  /* Margins in text heights: tick labels and axis labels left and below,
   * the title above, the colour bar and its label on the right. */
  tick_ctx ticks;
  tick_ctx_init(&ticks, w.x0, w.x1, w.y0, w.y1);
  double ml = 7.4, mb = 4.6, mt = (pn->title ? 3.0 : 1.4) + (ticks.scale[1] != 1.0 ? 1.2 : 0.0);
  double mr = map ? (map->label ? 11.0 : 8.5) : 2.0;
  double h = TEXT_HEIGHT_MM;
  if ((ml + mr) * h > 0.6 * sw) h = 0.6 * sw / (ml + mr);
  if ((mb + mt) * h > 0.6 * sh) h = 0.6 * sh / (mb + mt);
  c->h = h;
  plschr(h, 1.0);
  plsvpa(ml * h, sw - mr * h, mb * h, sh - mt * h);
  plwind(w.x0, w.x1, w.y0, w.y1);
  tick_ctx_steps(&ticks, sw - (ml + mr) * h, sh - (mb + mt) * h, 0.62 * h);

  if (!pn->no_grid && !map) {
    plcol0(COL_GRID);
    plwidth(1.0);
    pllsty(1);
    plbox("g", ticks.step[0], 0, "g", ticks.step[1], 0);
  }
  if (map) draw_map(map);
  static const item_kind order[] = {IT_CONTOUR, IT_HLINE, IT_VLINE, IT_LINE, IT_POINTS, IT_TEXT};
  for (size_t o = 0; o < sizeof order / sizeof order[0]; o++)
    for (size_t i = 0; i < p->n_items; i++) {
      const item *it = &p->items[i];
      if (it->panel != k || it->kind != order[o]) continue;
      switch (it->kind) {
      case IT_CONTOUR:
        draw_contour(c, &w, it);
        break;
      case IT_HLINE: {
        const double xx[2] = {w.x0, w.x1}, yy[2] = {it->value, it->value};
        set_pen(&it->st);
        draw_polyline(c, &w, 2, xx, yy);
        break;
      }
      case IT_VLINE: {
        const double xx[2] = {it->value, it->value}, yy[2] = {w.y0, w.y1};
        set_pen(&it->st);
        draw_polyline(c, &w, 2, xx, yy);
        break;
      }
      case IT_LINE:
        set_pen(&it->st);
        draw_polyline(c, &w, it->n, it->x, it->y);
        if (it->st.marker != SHM_PLOT_MARKER_NONE) draw_markers(c, &w, it);
        break;
      case IT_POINTS:
        draw_markers(c, &w, it);
        break;
      case IT_TEXT:
        if (inside(&w, it->value, it->value2)) {
          plcol0(COL_BLACK);
          plschr(h * 0.9, 1.0);
          /* half a text height right of and above the point */
          double dx = 0.6 * h * (w.x1 - w.x0) / (sw - (ml + mr) * h);
          double dy = 0.6 * h * (w.y1 - w.y0) / (sh - (mb + mt) * h);
          plptex(it->value + dx, it->value2 + dy, 1.0, 0.0, 0.0, it->label);
          plschr(h, 1.0);
        }
        break;
      case IT_MAP:
        break;
      }
    }

  plcol0(COL_BLACK);
  plwidth(1.0);
  pllsty(1);
  plslabelfunc(tick_label, &ticks);
  plbox("bcnost", ticks.step[0], ticks.nsub[0], "bcnostv", ticks.step[1], ticks.nsub[1]);
  plslabelfunc(NULL, NULL);
  char ex[32];
  if (ticks.scale[0] != 1.0) {
    exponent_text(ex, sizeof ex, ticks.scale[0]);
    plmtex("b", 3.2, 1.0, 1.0, ex);
  }
  if (ticks.scale[1] != 1.0) {
    exponent_text(ex, sizeof ex, ticks.scale[1]);
    plmtex("t", 0.6, 0.0, 0.0, ex);
  }
  /* the y label clear of the widest tick label, inside the margin */
  double ydisp = 2.2 + 0.62 * (double)ticks.maxlen[1];
  if (ydisp < 4.0) ydisp = 4.0;
  if (ydisp > ml - 1.0) ydisp = ml - 1.0;
  if (pn->xlabel) plmtex("b", 3.2, 0.5, 0.5, pn->xlabel);
  if (pn->ylabel) plmtex("l", ydisp, 0.5, 0.5, pn->ylabel);
  if (pn->title) {
    plschr(h * 1.1, 1.0);
    plmtex("t", ticks.scale[1] != 1.0 ? 2.0 : 1.1, 0.5, 0.5, pn->title);
    plschr(h, 1.0);
  }
  draw_legend(c, p, k, &w, sw - (ml + mr) * h);
  if (map) draw_colourbar(map, sw - mr * h, mb * h, sh - mt * h, h);
}

/* Whether PLplot knows the device (it prompts on stdin for unknown ones). */
static int device_available(const char *name) {
  enum { CAP = 256 };
  const char *menu_buf[CAP], *dev_buf[CAP];
  const char **menu = menu_buf, **dev = dev_buf;
  int n = CAP;
  plgDevs(&menu, &dev, &n);
  for (int i = 0; i < n && i < CAP; i++)
    if (dev[i] && strcmp(dev[i], name) == 0) return 1;
  return 0;
}

static void strip(char *s) {
  size_t a = 0, n = strlen(s);
  while (a < n && (s[a] == '\n' || s[a] == ' ' || s[a] == '*')) a++;
  while (n > a && (s[n - 1] == '\n' || s[n - 1] == ' ')) n--;
  memmove(s, s + a, n - a);
  s[n - a] = '\0';
}

/* Renders the figure into its reserved file on a PLplot stream of its own. */
static shm_status render(shm_plot *p, render_ctx *c, shm_error *err) {
  if (!device_available(p->device))
    return shm_error_set(err, SHM_EIO, "shm_plot_finish: %s: the PLplot device \"%s\" is not "
                                       "installed (for PNG and PDF: plplot-driver-cairo)",
                         p->path, p->device);
  PLINT prev = 0, strm = 0;
  plgstrm(&prev);
  plmkstrm(&strm);
  PLINT ec = 0;
  char emsg[1024] = "";
  plsError(&ec, emsg);
  plsdev(p->device);
  plsfnam(shm_atomic_name(&p->out));
  plspage(0.0, 0.0, (PLINT)p->width, (PLINT)p->height, 0, 0);
  plscolbg(255, 255, 255);
  {
    enum { NC = COL_PALETTE + SHM_PLOT_N_COLOURS };
    PLINT r[NC], g[NC], b[NC];
    for (int k = 0; k < NC; k++) {
      r[k] = cmap0_rgb[k][0];
      g[k] = cmap0_rgb[k][1];
      b[k] = cmap0_rgb[k][2];
    }
    plscmap0n(NC);
    plscmap0(r, g, b, NC);
  }
  plssub((PLINT)p->cols, (PLINT)p->rows);
  plinit();
  if (ec == 0) {
    plscmap1n(256);
    for (size_t k = 0; k < p->n_panels && ec == 0; k++) render_panel(c, p, k);
    if (p->n_panels == 0) pladv(0);
  }
  plend1();
  plsstrm(prev);
  if (ec != 0) {
    strip(emsg);
    return shm_error_set(err, SHM_EIO, "shm_plot_finish: %s: PLplot failed: %s", p->path,
                         *emsg ? emsg : "unknown error");
  }
  return SHM_OK;
}

/* Checks that the temporary file holds a complete figure of the format. */
static shm_status check_output(const shm_plot *p, shm_error *err) {
  if (p->out.direct)
    return SHM_OK; /* a device or a pipe (shm_atomic_reserve): nothing to read back */
  const char *name = shm_atomic_name(&p->out);
  FILE *f = fopen(name, "rb");
  if (!f)
    return shm_error_set(err, SHM_EIO, "shm_plot_finish: %s: cannot read back %s: %s", p->path,
                         name, strerror(errno));
  unsigned char head[512], tail[64];
  size_t nh = fread(head, 1, sizeof head, f);
  long size = -1;
  size_t nt = 0;
  if (fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) >= 0) {
    long off = size > (long)sizeof tail ? size - (long)sizeof tail : 0;
    if (fseek(f, off, SEEK_SET) == 0) nt = fread(tail, 1, sizeof tail, f);
  }
  fclose(f);
  int ok = 0;
  if (strcmp(p->format, "png") == 0) {
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    ok = nh >= 8 && memcmp(head, sig, 8) == 0 && nt >= 8 && memcmp(tail + nt - 8, "IEND", 4) == 0;
  } else {
    const char *start = strcmp(p->format, "pdf") == 0 ? "%PDF" : "<svg";
    const char *end = strcmp(p->format, "pdf") == 0 ? "%%EOF" : "</svg>";
    int has_start = 0, has_end = 0;
    size_t ls = strlen(start), le = strlen(end);
    for (size_t i = 0; i + ls <= nh && !has_start; i++) has_start = memcmp(head + i, start, ls) == 0;
    for (size_t i = 0; i + le <= nt && !has_end; i++) has_end = memcmp(tail + i, end, le) == 0;
    ok = has_start && has_end;
  }
  if (!ok)
    return shm_error_set(err, SHM_EIO,
                         "shm_plot_finish: %s: PLplot wrote no complete %s file (%ld bytes)",
                         p->path, p->format, size);
  return SHM_OK;
}

/* PLplot keeps global state: one figure renders at a time. */
static pthread_mutex_t plot_lock = PTHREAD_MUTEX_INITIALIZER;

shm_status shm_plot_finish(shm_plot *plot, shm_error *err) {
  shm_error_clear(err);
  if (!plot) return shm_error_set(err, SHM_EINVAL, "shm_plot_finish: the plot is NULL");
  if (plot->err.status != SHM_OK)
    return shm_error_set(err, plot->err.status, "%s", plot->err.msg);
  if (plot->finished)
    return shm_error_set(err, SHM_EINVAL, "shm_plot_finish: %s: already finished", plot->path);
  plot->finished = 1;

  shm_error e;
  shm_error_clear(&e);
  render_ctx c;
  memset(&c, 0, sizeof c);
  shm_status s = SHM_OK;
  if (!ctx_alloc(&c, plot))
    s = shm_error_set(&e, SHM_ENOMEM, "shm_plot_finish: out of memory");
  if (s == SHM_OK) {
    pthread_mutex_lock(&plot_lock);
    /* an empty temporary next to the target (src/output/csv.c), so that
     * PLplot's own opening of it by name cannot fail */
    if ((s = shm_atomic_reserve(&plot->out, plot->path, &e)) == SHM_OK)
      plot->reserved = 1;
    if (s == SHM_OK) s = render(plot, &c, &e);
    pthread_mutex_unlock(&plot_lock);
  }
  ctx_free(&c);
  if (s == SHM_OK) s = check_output(plot, &e);
  if (s == SHM_OK) s = shm_atomic_commit(&plot->out, &e);
  if (plot->reserved) {
    if (s != SHM_OK) shm_atomic_discard(&plot->out);
    plot->reserved = 0;
  }
  if (s != SHM_OK) {
    plot_fail(plot, s, "%s", e.msg);
    shm_error_set(err, s, "%s", e.msg);
  }
  return s;
}

void shm_plot_destroy(shm_plot *plot) {
  if (!plot) return;
  if (plot->reserved) shm_atomic_discard(&plot->out);
  for (size_t k = 0; k < plot->n_items; k++) item_free(&plot->items[k]);
  free(plot->items);
  if (plot->panels)
    for (size_t k = 0; k < plot->n_panels; k++) panel_free(&plot->panels[k]);
  free(plot->panels);
  free(plot->path);
  free(plot);
}
