/* main.c: `shimmy COMMAND [OPTIONS]`, dispatch to the commands. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const cli_command *const commands[] = {
    &cli_cmd_models, &cli_cmd_params, &cli_cmd_simulate, &cli_cmd_eig, &cli_cmd_limit_cycle,
    &cli_cmd_boundary, &cli_cmd_critical, &cli_cmd_df, &cli_cmd_batch,
    &cli_cmd_continue,
    &cli_cmd_report,
};
static const size_t n_commands = sizeof commands / sizeof commands[0];

static void usage(FILE *f) {
  fprintf(f, "usage: shimmy COMMAND [OPTIONS]\n\n"
             "Shimmy analysis of aircraft landing gears (Somieski 1997 and beyond).\n\n"
             "commands:\n");
  for (size_t i = 0; i < n_commands; i++)
    fprintf(f, "  %-12s %s\n", commands[i]->name, commands[i]->summary);
  fprintf(f, "\n'shimmy COMMAND --help' describes a command's options.\n"
             "'shimmy --version' prints the version.\n");
}

static int run_main(int argc, char **argv);

/* Under mpirun, join the job around the command (shimmy/distribute.h). */
int main(int argc, char **argv) {
  shm_mpi_init(&argc, &argv);
  const int rc = run_main(argc, argv);
  shm_mpi_finalize();
  return rc;
}

static int run_main(int argc, char **argv) {
  if (argc < 2) {
    usage(stderr);
    return CLI_USAGE;
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
      strcmp(argv[1], "help") == 0) {
    usage(stdout);
    return CLI_OK;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("shimmy %s\n", shm_version());
    return CLI_OK;
  }
  for (size_t i = 0; i < n_commands; i++) {
    const cli_command *cmd = commands[i];
    if (strcmp(argv[1], cmd->name) != 0)
      continue;
    cli_common common;
    cli_args args;
    int help = 0;
    int rc = cli_parse(cmd, argc - 2, argv + 2, &common, &args, &help);
    if (rc != CLI_OK)
      return rc;
    if (help) {
      cli_print_help(cmd);
      return CLI_OK;
    }
    rc = cli_check_out_path(common.out);
    if (rc == CLI_OK)
      rc = cli_check_plot_path(common.plot);
    if (rc != CLI_OK)
      return rc;
    cli_apply_threads(&common);
    rc = cmd->run(&common, &args);
    /* Bad input with a plugin: the messages name the model, say its file. */
    const shm_model *plugin = cli_loaded_plugin(common.model_name);
    if (rc == CLI_USAGE && plugin)
      cli_error(rc, "(model '%s' is the plugin %s)", plugin->name, common.model_name);
    return rc;
  }
  fprintf(stderr, "shimmy: unknown command '%s'\n\n", argv[1]);
  usage(stderr);
  return CLI_USAGE;
}
