/* cmd_simulate.c: `shimmy simulate`, a time history of the nonlinear model. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "plots.h"

typedef struct {
  size_t nx, ny;
  size_t n, cap;
  double *rows; /* [cap * (1 + nx + ny)]: t, states, outputs */
  shm_csv *csv; /* if set, samples go straight to it instead of rows */
} history;

static int keep_sample(double t, const double *x, const double *y, void *user) {
  history *h = user;
  if (h->csv) {
    shm_csv_num(h->csv, t);
    shm_csv_nums(h->csv, x, h->nx);
    shm_csv_nums(h->csv, y, h->ny);
    shm_csv_end_row(h->csv);
    h->n++;
    return 0;
  }
  const size_t w = 1 + h->nx + h->ny;
  if (h->n == h->cap) {
    const size_t cap = h->cap ? 2 * h->cap : 1024;
    double *r = realloc(h->rows, cap * w * sizeof *r);
    if (!r)
      return 1;
    h->rows = r;
    h->cap = cap;
  }
  double *row = h->rows + h->n * w;
  row[0] = t;
  memcpy(row + 1, x, h->nx * sizeof *x);
  memcpy(row + 1 + h->nx, y, h->ny * sizeof *y);
  h->n++;
  return 0;
}

/* The start: the model's scenario (--start initial, the default: the origin
 * for models without one) or its equilibrium (--start equilibrium), then
 * --init NAME=VALUE[,NAME=VALUE...] (repeatable, SI) for the named states. */
static int parse_init(const shm_model *m, const double *p, const cli_args *args, double *x0) {
  const char *start = cli_get(args, "start");
  int rc;
  if (!start || strcmp(start, "initial") == 0)
    rc = shm_model_initial_state(m, p, x0);
  else if (strcmp(start, "equilibrium") == 0)
    rc = shm_model_equilibrium(m, p, x0);
  else
    return cli_error(CLI_USAGE, "--start %s: expected initial or equilibrium", start);
  if (rc != 0)
    return cli_error(CLI_FAIL, "--start %s: model '%s' found no %s state", start ? start : "initial",
                     m->name, start ? start : "initial");
  for (size_t a = 0; a < args->n; a++) {
    if (strcmp(args->name[a], "init") != 0)
      continue;
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", args->value[a]);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
      char *eq = strchr(tok, '=');
      if (!eq)
        return cli_error(CLI_USAGE, "--init %s: expected STATE=VALUE[,STATE=VALUE...]",
                         args->value[a]);
      *eq = '\0';
      const long k = shm_model_state_index(m, tok);
      if (k < 0) {
        fprintf(stderr, "shimmy: --init %s: model '%s' has no state '%s' (states:",
                args->value[a], m->name, tok);
        for (size_t i = 0; i < m->n_states; i++)
          fprintf(stderr, " %s", m->states[i].name);
        fprintf(stderr, ")\n");
        return CLI_USAGE;
      }
      if (shm_parse_double(eq + 1, &x0[k]) != 0)
        return cli_error(CLI_USAGE, "--init %s: '%s' is not a number (%s in %s)", args->value[a],
                         eq + 1, tok, m->states[k].unit);
    }
  }
  return CLI_OK;
}

#define MAX_PLOT_VARS 16

/* --plot-vars NAME,... into CSV column indices (1 + state, or 1 + n_states +
 * output); *n = 0 without the option. */
static int parse_plot_vars(const shm_model *m, const cli_args *args, size_t *col, size_t *n) {
  *n = 0;
  const char *text = cli_get(args, "plot-vars");
  if (!text)
    return CLI_OK;
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", text);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    if (*n == MAX_PLOT_VARS)
      return cli_error(CLI_USAGE, "--plot-vars %s: at most %d variables", text, MAX_PLOT_VARS);
    const long ks = shm_model_state_index(m, tok), ko = shm_model_output_index(m, tok);
    if (ks < 0 && ko < 0)
      return cli_error(CLI_USAGE, "--plot-vars %s: model '%s' has no state or output '%s'", text,
                       m->name, tok);
    col[(*n)++] = ks >= 0 ? 1 + (size_t)ks : 1 + m->n_states + (size_t)ko;
  }
  if (*n == 0)
    return cli_error(CLI_USAGE, "--plot-vars %s: expected NAME[,NAME...]", text);
  return CLI_OK;
}

/* The CSV up to its header row: provenance, units, column names. */
static void write_csv_head(shm_csv *csv, const shm_params *ps, const char *settings) {
  const shm_model *m = ps->model;
  shm_csv_provenance(csv, "simulate", ps, settings);
  char units[512] = "units: t s";
  for (size_t i = 0; i < m->n_states; i++)
    snprintf(units + strlen(units), sizeof units - strlen(units), ", %s %s", m->states[i].name,
             m->states[i].unit);
  for (size_t i = 0; i < m->n_outputs; i++)
    snprintf(units + strlen(units), sizeof units - strlen(units), ", %s %s", m->outputs[i].name,
             m->outputs[i].unit);
  shm_csv_comment(csv, "%s", units);
  shm_csv_str(csv, "t");
  for (size_t i = 0; i < m->n_states; i++)
    shm_csv_str(csv, m->states[i].name);
  for (size_t i = 0; i < m->n_outputs; i++)
    shm_csv_str(csv, m->outputs[i].name);
  shm_csv_end_row(csv);
}

static int write_csv(const cli_common *common, const shm_params *ps, const char *settings,
                     const history *h) {
  shm_error err;
  shm_csv *csv = shm_csv_open(common->out, &err);
  if (!csv)
    return cli_report(&err);
  write_csv_head(csv, ps, settings);
  const size_t w = 1 + h->nx + h->ny;
  for (size_t r = 0; r < h->n; r++) {
    shm_csv_nums(csv, h->rows + r * w, w);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, &err) == SHM_OK ? CLI_OK : cli_report(&err);
}

static int run_simulate(const cli_common *common, const cli_args *args) {
  shm_params *ps;
  int rc = cli_load_params(common, &ps);
  if (rc != CLI_OK)
    return rc;
  const shm_model *m = ps->model;
  double x0[64], t_end, dt;
  const shm_ode_method *method;
  shm_ode_options opt;
  char settings[256];
  size_t plot_col[MAX_PLOT_VARS], n_plot_vars = 0;
  rc = parse_init(m, ps->value, args, x0);
  if (rc == CLI_OK)
    rc = parse_plot_vars(m, args, plot_col, &n_plot_vars);
  if (rc == CLI_OK && n_plot_vars && !common->plot)
    rc = cli_error(CLI_USAGE, "--plot-vars needs --plot FILE");
  if (rc == CLI_OK)
    rc = cli_get_double(args, "t-end", 4.0, 1e-12, 1e9, &t_end);
  if (rc == CLI_OK)
    rc = cli_get_double(args, "dt", 1e-3, 1e-12, 1e9, &dt);
  if (rc == CLI_OK && t_end / dt > 5e7)
    rc = cli_error(CLI_USAGE, "--t-end %g --dt %g: more than 5e7 output samples", t_end, dt);
  if (rc == CLI_OK)
    rc = cli_ode_settings(args, m, NULL, &method, &opt, settings, sizeof settings);
  long max_steps = 0;
  if (rc == CLI_OK)
    rc = cli_get_long(args, "max-steps", opt.max_steps, 1, 1000000000L, &max_steps);
  opt.max_steps = max_steps;
  if (rc != CLI_OK) {
    shm_params_destroy(ps);
    return rc;
  }
  char init_text[512] = "";
  for (size_t i = 0; i < m->n_states; i++)
    snprintf(init_text + strlen(init_text), sizeof init_text - strlen(init_text), "%s%s=%.17g",
             i ? "," : "", m->states[i].name, x0[i]);
  snprintf(settings + strlen(settings), sizeof settings - strlen(settings),
           " t_end=%g dt=%g init=%s", t_end, dt, init_text);

  history h = {m->n_states, m->n_outputs, 0, 0, NULL, NULL};
  shm_error err;
  shm_error_clear(&err);
  /* Into a file and without a figure, rows are written as they come: the
   * samples are then never stored (storing them touched ~80 fresh pages, as
   * costly here as formatting them; a failure still leaves no file, as the
   * temporary one is discarded). Standard output gets nothing on a failure,
   * and a figure needs the samples, so they are kept for those. */
  const int stream = !common->plot && common->out && strcmp(common->out, "-") != 0;
  if (stream) {
    h.csv = shm_csv_open(common->out, &err);
    if (!h.csv) {
      shm_params_destroy(ps);
      return cli_report(&err);
    }
    write_csv_head(h.csv, ps, settings);
  }
  shm_ode_stats stats;
  const shm_status st =
      shm_simulate(m, ps->value, method, &opt, x0, t_end, dt, keep_sample, &h, &stats, &err);
  if (st != SHM_OK)
    rc = cli_error(CLI_FAIL, "%s", err.msg[0] ? err.msg : shm_strerror(st));
  if (rc == CLI_OK && common->plot)
    rc = n_plot_vars ? plot_simulation_vars(common->plot, m, h.n, h.rows, n_plot_vars, plot_col)
                     : plot_simulation(common->plot, m, h.n, h.rows);
  if (stream && rc != CLI_OK)
    shm_csv_abort(h.csv);
  else if (stream)
    rc = shm_csv_close(h.csv, &err) == SHM_OK ? CLI_OK : cli_report(&err);
  else if (rc == CLI_OK)
    rc = write_csv(common, ps, settings, &h);
  free(h.rows);
  shm_params_destroy(ps);
  return rc;
}

static const cli_option simulate_options[] = {
    {"init", 1, "STATE=VALUE,...",
     "initial state (SI units); missing states start from --start", 1},
    {"start", 1, "initial|equilibrium",
     "where unnamed states start: the model's scenario (default; the origin for most "
     "models, touchdown for landing) or its equilibrium", 0},
    {"t-end", 1, "T", "end time [s] (default 4)", 0},
    {"dt", 1, "DT", "output spacing [s] (default 0.001); samples come from dense output", 0},
    {"plot-vars", 1, "NAME,...",
     "draw only these states or outputs against t, a panel each (with --plot)", 0},
    {"max-steps", 1, "N", "give up after N steps between two output samples (default 1000000)", 0},
    CLI_ODE_OPTIONS,
    {NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_simulate = {
    .name = "simulate",
    .summary = "time history of the nonlinear model",
    .usage = "[--init psi=0.01,psi_dot=0,y1=0] [--t-end T] [--dt DT] [--method NAME] [--set ...] "
             "[--out FILE] [--plot FILE]",
    .details = "Integrates the nonlinear model from t = 0, stopping at every switching surface\n"
               "of the tyre laws so that no step straddles a kink. CSV columns: t [s], each\n"
               "state, each output (units in the '# units:' line). --plot draws the time\n"
               "history and the phase portrait (psi against psi_dot). Example (Fig. 8):\n"
               "  shimmy simulate --set k=-10 --init psi=0.01 --plot fig8.svg\n"
               "Models with a scenario start there (landing: touchdown); --start equilibrium\n"
               "starts from the equilibrium instead. Fig. 17 (landing, selected outputs):\n"
               "  shimmy simulate --model landing --set k=-10 --set kappa=0 --set psi0=0.15 \\\n"
               "    --t-end 1 --plot fig17.svg --plot-vars psi,y1_L,s,Fz_L,Fz_R",
    .options = simulate_options,
    .run = run_simulate,
    .uses_plot = 1,
};
