/* cmd_params.c: `shimmy params`, the parameter table of a model. */
#include "cli.h"

static int run_params(const cli_common *common, const cli_args *args) {
  (void)args;
  shm_params *ps;
  int rc = cli_load_params(common, &ps);
  if (rc != CLI_OK)
    return rc;
  shm_error err;
  if (shm_params_write_csv(ps, common->out, &err) != SHM_OK)
    rc = cli_report(&err);
  shm_params_destroy(ps);
  return rc;
}

static const cli_option params_options[] = {{NULL, 0, NULL, NULL, 0}};

const cli_command cli_cmd_params = {
    .name = "params",
    .summary = "the parameter table of a model (values after --params and --set)",
    .usage = "[--model NAME] [--params FILE] [--set NAME=VALUE ...] [--out FILE]",
    .details = "CSV columns: name, value (in unit), unit, source (default, derived, FILE:LINE "
               "or --set), range (valid values), symbol, description.",
    .options = params_options,
    .run = run_params,
};
