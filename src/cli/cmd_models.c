/* cmd_models.c: `shimmy models`, the list of the built-in models, or with
 * --model the description of one (built in or a plugin). */
#include "cli.h"

static int run_models(const cli_common *common, const cli_args *args) {
  (void)args;
  shm_error err;
  if (common->model_given) {
    const shm_model *m;
    const int rc = cli_find_model(common->model_name, &m);
    if (rc != CLI_OK)
      return rc;
    return shm_model_write_csv(m, common->out, &err) == SHM_OK ? CLI_OK : cli_report(&err);
  }
  shm_csv *csv = shm_csv_open(common->out, &err);
  if (!csv)
    return cli_report(&err);
  const char *hdr[] = {"name", "states", "params", "description"};
  shm_csv_header(csv, 4, hdr);
  for (size_t i = 0; i < shm_model_count(); i++) {
    const shm_model *m = shm_model_at(i);
    shm_csv_str(csv, m->name);
    shm_csv_int(csv, (long)m->n_states);
    shm_csv_int(csv, (long)m->n_params);
    shm_csv_str(csv, m->description);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, &err) == SHM_OK ? CLI_OK : cli_report(&err);
}

static const cli_option models_options[] = {{NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_models = {
    .name = "models",
    .summary = "list the gear models, or describe one",
    .usage = "[--model NAME|FILE.so] [--out FILE]",
    .details = "Without --model, the built-in models; CSV columns: name, states (number of "
               "states), params (number of parameters), description.\n"
               "With --model, that model (a built-in one or a plugin): a row per state, "
               "parameter, output, switching surface and nonlinearity; CSV columns: kind, name, "
               "unit, default, range, role, description.",
    .options = models_options,
    .run = run_models,
};
