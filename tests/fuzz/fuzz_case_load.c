/*
 * fuzz_case_load.c — libFuzzer target: any bytes as a case file.  ttbi_case_load must return a
 * status (never crash, leak or read out of bounds) and, when it accepts the case, the size
 * estimate must be finite or refuse it.  Seeds: cases/ and tests/data (tests/fuzz/corpus/case).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz_input.h"
#include "ttbi.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_input_file(data, size, ".yaml");
    if (path == NULL) return 0;
    ttbi_case *c = NULL;
    ttbi_error err;
    if (ttbi_case_load(path, NULL, 0, &c, &err) == TTBI_OK) {
        ttbi_limits limits = {.size = sizeof limits};
        ttbi_estimate e = {.size = sizeof e};
        ttbi_limits_default(&limits, NULL);
        if (ttbi_case_check_limits(c, &limits, &e, &err) == TTBI_OK && !isfinite(e.memory_bytes))
            abort(); /* an accepted case has a finite estimate */
    }
    ttbi_case_free(c);
    remove(path);
    return 0;
}
