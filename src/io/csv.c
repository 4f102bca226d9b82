/*
 * csv.c — buffered, decimating CSV writer on top of atomic_file.c.
 * The stream gets a large buffer so a step loop costs one snprintf per
 * value and almost no system calls.
 */
#define _POSIX_C_SOURCE 200809L
#include "io/csv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/atomic_file.h"

#define CSV_BUFFER_BYTES (1u << 16)

struct f16d_csv {
    f16d_atomic_file file;
    size_t n_columns;
    unsigned decimation;
    uint64_t offered, written;
    double *pending;   /* the last row offered, if decimation skipped it */
    int has_pending;
    int failed;
    char *buffer;
    char err[320];
};

void f16d_csv_format_number(char *buf, size_t len, double v)
{
    if (isnan(v))
        snprintf(buf, len, "nan");
    else if (isinf(v))
        snprintf(buf, len, v > 0 ? "inf" : "-inf");
    else if (v == 0.0)
        snprintf(buf, len, "0"); /* also folds -0 */
    else
        snprintf(buf, len, "%.12g", v);
}

/* Writes a header cell, quoted when it holds a comma, quote or newline. */
static void put_name(FILE *fp, const char *name)
{
    if (strpbrk(name, ",\"\r\n") == NULL) {
        fputs(name, fp);
        return;
    }
    fputc('"', fp);
    for (const char *p = name; *p; p++) {
        if (*p == '"')
            fputc('"', fp);
        fputc(*p, fp);
    }
    fputc('"', fp);
}

static void write_row(f16d_csv *csv, const double *values)
{
    char num[40];
    for (size_t i = 0; i < csv->n_columns; i++) {
        if (i)
            fputc(',', csv->file.fp);
        f16d_csv_format_number(num, sizeof num, values[i]);
        fputs(num, csv->file.fp);
    }
    if (fputc('\n', csv->file.fp) == EOF || ferror(csv->file.fp)) {
        csv->failed = 1;
        snprintf(csv->err, sizeof csv->err, "%s: write failed: %s", csv->file.final_path,
                 strerror(errno ? errno : EIO));
    }
    csv->written++;
}

f16d_status f16d_csv_open(f16d_csv **out, const char *path, const char *const *columns,
                          size_t n_columns, unsigned decimation, char *err, size_t err_len)
{
    if (!out || !path || !columns || n_columns == 0) {
        if (err && err_len)
            snprintf(err, err_len, "csv: invalid arguments (path, columns)");
        return F16D_E_INVALID_ARG;
    }
    for (size_t i = 0; i < n_columns; i++) {
        if (!columns[i] || !*columns[i]) {
            if (err && err_len)
                snprintf(err, err_len, "%s: column %zu has no name", path, i + 1);
            return F16D_E_INVALID_ARG;
        }
    }
    f16d_csv *csv = calloc(1, sizeof *csv);
    double *pending = calloc(n_columns, sizeof *pending);
    char *buffer = malloc(CSV_BUFFER_BYTES);
    if (!csv || !pending || !buffer) {
        free(csv);
        free(pending);
        free(buffer);
        if (err && err_len)
            snprintf(err, err_len, "%s: out of memory", path);
        return F16D_E_NOMEM;
    }
    f16d_status st = f16d_atomic_open(&csv->file, path, err, err_len);
    if (st != F16D_OK) {
        free(csv);
        free(pending);
        free(buffer);
        return st;
    }
    setvbuf(csv->file.fp, buffer, _IOFBF, CSV_BUFFER_BYTES);
    csv->buffer = buffer;
    csv->pending = pending;
    csv->n_columns = n_columns;
    csv->decimation = decimation ? decimation : 1;
    for (size_t i = 0; i < n_columns; i++) {
        if (i)
            fputc(',', csv->file.fp);
        put_name(csv->file.fp, columns[i]);
    }
    fputc('\n', csv->file.fp);
    *out = csv;
    return F16D_OK;
}

f16d_status f16d_csv_row(f16d_csv *csv, const double *values, size_t n)
{
    if (!csv || !values)
        return F16D_E_INVALID_ARG;
    if (n != csv->n_columns) {
        snprintf(csv->err, sizeof csv->err, "%s: row has %zu values, header has %zu columns",
                 csv->file.final_path, n, csv->n_columns);
        return F16D_E_INVALID_ARG;
    }
    if (csv->failed)
        return F16D_E_IO;
    if (csv->offered % csv->decimation == 0) {
        write_row(csv, values);
        csv->has_pending = 0;
    } else {
        memcpy(csv->pending, values, n * sizeof *values);
        csv->has_pending = 1;
    }
    csv->offered++;
    return csv->failed ? F16D_E_IO : F16D_OK;
}

uint64_t f16d_csv_rows_written(const f16d_csv *csv)
{
    return csv ? csv->written : 0;
}

const char *f16d_csv_errmsg(const f16d_csv *csv)
{
    return csv ? csv->err : "";
}

static void csv_release(f16d_csv *csv)
{
    free(csv->pending);
    free(csv->buffer); /* after the stream is closed */
    free(csv);
}

f16d_status f16d_csv_commit(f16d_csv *csv, char *err, size_t err_len)
{
    if (!csv)
        return F16D_E_INVALID_ARG;
    if (!csv->failed && csv->has_pending)
        write_row(csv, csv->pending);
    if (csv->failed) {
        if (err && err_len)
            snprintf(err, err_len, "%s", csv->err);
        f16d_atomic_abort(&csv->file);
        csv_release(csv);
        return F16D_E_IO;
    }
    f16d_status st = f16d_atomic_commit(&csv->file, err, err_len);
    csv_release(csv);
    return st;
}

void f16d_csv_abort(f16d_csv *csv)
{
    if (!csv)
        return;
    f16d_atomic_abort(&csv->file);
    csv_release(csv);
}
