/*
 * file_check.h — checks on the files a command is handed: reading an input
 * only when it is a regular file (a FIFO or a device would block or never
 * end), and whether two names denote one file (an output must never be
 * one of the inputs; two outputs must not be one file).
 *
 * Library code: nothing is printed; messages name the path and the cause.
 */
#ifndef F16D_FILE_CHECK_H
#define F16D_FILE_CHECK_H

#include <stddef.h>
#include <stdint.h>

#include "f16damage.h"

/* The identity of a file: device and inode (what stat() reports). */
typedef struct f16d_file_id {
    uint64_t dev, ino;
} f16d_file_id;

/* stat() (following links) into *id; 0, or -1 with errno set. */
int f16di_file_id_of(const char *path, f16d_file_id *id);

/* 1 when a and b name the same file: for existing files the same device
 * and inode, otherwise the same final name in the same directory (by the
 * directory's identity). 0 otherwise. */
int f16di_same_file(const char *a, const char *b);

/* "a FIFO", "a directory", ... for a stat() mode that is not a regular
 * file ("a regular file" for one). */
const char *f16di_file_kind(unsigned mode);

/* Reads a whole regular file (at most max_bytes) into a NUL-terminated
 * buffer the caller frees. Anything else is refused before a byte is read
 * ("PATH: not a regular file (a FIFO)"), without blocking: F16D_E_IO. */
f16d_status f16di_read_regular_file(const char *path, size_t max_bytes, char **text_out,
                                    size_t *len_out, char *err, size_t err_len);

#endif
