/*
 * pending.c — placeholders for the commands of issue 5 (run, repl, test,
 * report) until their files land, so the tool links and says so plainly.
 */
#include "cli/cli.h"

static int pending(const char *name)
{
    cli_error(name, "not implemented yet in this build");
    return CLI_FAULT;
}

int cli_run(int argc, char **argv) { (void)argc; (void)argv; return pending("run"); }
int cli_repl(int argc, char **argv) { (void)argc; (void)argv; return pending("repl"); }
int cli_test(int argc, char **argv) { (void)argc; (void)argv; return pending("test"); }
int cli_report(int argc, char **argv) { (void)argc; (void)argv; return pending("report"); }
int cli_run_default(void) { return pending("run"); }
