/* fuzz_cli.c: libFuzzer target for parse-and-run of the cheap commands
 * (models, params, eig): the input's first byte picks the command, the rest,
 * split at newlines, are its arguments (at most 32). Output goes to
 * /dev/null: any --out, --plot or --params the input names is dropped, so a
 * run writes no file; sweeps of more than 1000 points are skipped (the work,
 * not the parsing, would dominate). The exit status must be 0, 1 or 2. The CLI's sources
 * are compiled in with its main() renamed shimmy_main. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int shimmy_main(int argc, char **argv);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static const char *const commands[] = {"models", "params", "eig"};
  if (size == 0 || size > 2048)
    return 0;
  char text[2049];
  memcpy(text, data + 1, size - 1);
  text[size - 1] = '\0';
  char *argv[40];
  int argc = 0;
  argv[argc++] = "shimmy";
  argv[argc++] = (char *)commands[data[0] % 3];
  for (char *tok = text, *next; tok && argc < 34; tok = next) {
    next = strchr(tok, '\n');
    if (next)
      *next++ = '\0';
    if (strstr(tok, "out") || strstr(tok, "plot") || strstr(tok, "params") ||
        strstr(tok, "help"))
      continue; /* no files named by the input; no help text */
    const char *colon = strrchr(tok, ':');
    if (colon && strtod(colon + 1, NULL) > 1000)
      return 0; /* a sweep of more than 1000 points: slow work, not a parser's case */
    argv[argc++] = tok;
  }
  argv[argc++] = "--out";
  argv[argc++] = "/dev/null";
  argv[argc] = NULL;
  const int rc = shimmy_main(argc, argv);
  if (rc < 0 || rc > 2)
    abort();
  return 0;
}
