/*
 * fuzz_input.h — the fuzz input as a file or as a string, for targets whose code under test reads
 * a path (the case loader, the profile reader) or a C string (the --set parser).
 */
#ifndef TTBI_FUZZ_INPUT_H
#define TTBI_FUZZ_INPUT_H

#include <stddef.h>
#include <stdint.h>

/* Write data to a file of this process under /dev/shm (or /tmp); its path, NULL on failure. */
const char *fuzz_input_file(const uint8_t *data, size_t size, const char *suffix);
/* data as a NUL-terminated string (malloc'ed; NUL bytes of data end it early). */
char *fuzz_input_string(const uint8_t *data, size_t size);

#endif
