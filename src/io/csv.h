/*
 * csv.h — a buffered CSV time-history writer with decimation, written
 * atomically (see atomic_file.h): nothing appears under the final name
 * until f16d_csv_commit succeeds.
 *
 * Usage:
 *     f16d_csv *csv;
 *     const char *cols[] = {"time-s", "aero/alpha-rad"};
 *     if (f16d_csv_open(&csv, "out/run.csv", cols, 2, 10, err, sizeof err)) ...
 *     for each step: f16d_csv_row(csv, values, 2);   // every 10th row is kept
 *     if (f16d_csv_commit(csv, err, sizeof err)) ... // frees csv in any case
 *     (or f16d_csv_abort(csv) to drop the file)
 *
 * Format: RFC 4180 header line (names quoted only when they need it), then
 * one line per kept row, numbers as %.12g in the C locale style the library
 * uses (decimal point '.'), non-finite values as nan, inf, -inf. The first
 * row is always kept, then every `decimation`-th; the last row offered is
 * also written at commit if decimation skipped it, so the file always ends
 * at the final time. Library code: no printing, status returns.
 */
#ifndef F16D_CSV_H
#define F16D_CSV_H

#include <stddef.h>
#include <stdint.h>

#include "f16damage.h"

typedef struct f16d_csv f16d_csv;

/* Opens `path` (temporary name until commit) and writes the header.
 * decimation 0 or 1 keeps every row. Column names are copied. */
f16d_status f16d_csv_open(f16d_csv **out, const char *path, const char *const *columns,
                          size_t n_columns, unsigned decimation, char *err, size_t err_len);

/* Offers one row of n values (n must equal the column count). A write
 * error is sticky: later rows are ignored and commit reports it. */
f16d_status f16d_csv_row(f16d_csv *csv, const double *values, size_t n);

/* Rows written so far (after decimation). */
uint64_t f16d_csv_rows_written(const f16d_csv *csv);

/* The message of the last failure ("" if none). */
const char *f16d_csv_errmsg(const f16d_csv *csv);

/* Writes the pending last row, flushes, fsyncs, renames into place, frees
 * `csv`. On failure the temporary file is removed and err says why. */
f16d_status f16d_csv_commit(f16d_csv *csv, char *err, size_t err_len);

/* Drops the file and frees `csv` (NULL is fine). */
void f16d_csv_abort(f16d_csv *csv);

/* Formats one number the way the CSV writer does into buf (>= 32 bytes). */
void f16d_csv_format_number(char *buf, size_t len, double v);

#endif
