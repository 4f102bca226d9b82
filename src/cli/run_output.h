/*
 * run_output.h — after `f16damage run`: reads back the CSV log and the
 * JSON summary the engine wrote, prints the human summary and writes the
 * SVG plot of the main quantities (run_output.c).
 */
#ifndef F16D_CLI_RUN_OUTPUT_H
#define F16D_CLI_RUN_OUTPUT_H

#include <stddef.h>

typedef struct run_log {
    char **columns;
    size_t n_columns;
    double *rows; /* n_rows x n_columns, row-major */
    size_t n_rows;
} run_log;

/* Reads a CSV written by the engine (header of property paths, numbers).
 * Returns 0, or -1 with err naming the file and line. */
int run_log_read(const char *path, run_log *log, char *err, size_t err_len);
void run_log_free(run_log *log);
/* Column index of a property path, or -1. */
long run_log_column(const run_log *log, const char *name);

/* Writes the SVG plot of `log` with event markers from the summary JSON
 * text (may be NULL). Returns 0, or -1 with err. */
int run_write_plot(const char *svg_path, const char *title, const run_log *log,
                   const char *summary_json, char *err, size_t err_len);

/* Prints events, final state and extremes from the summary JSON. */
void run_print_summary(const char *summary_json, const run_log *log);

#endif
