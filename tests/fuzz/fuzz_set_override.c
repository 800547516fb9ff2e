/*
 * fuzz_set_override.c — libFuzzer target: the --set parser and its application to a valid case
 * (cases/small-system.yaml; run from the top directory).  The input is split at newlines into at
 * most 8 overrides "path.to.key=value".  Seeds: tests/fuzz/corpus/set.
 */
#include <stdlib.h>
#include <string.h>

#include "fuzz_input.h"
#include "ttbi.h"

enum { MAX_OVERRIDES = 8 };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_input_string(data, size);
    if (text == NULL) return 0;
    const char *overrides[MAX_OVERRIDES];
    size_t n = 0;
    for (char *line = text; line != NULL && n < MAX_OVERRIDES;) {
        char *nl = strchr(line, '\n');
        if (nl != NULL) *nl = '\0';
        overrides[n++] = line;
        line = nl != NULL ? nl + 1 : NULL;
    }
    ttbi_case *c = NULL;
    ttbi_error err;
    ttbi_case_load("cases/small-system.yaml", overrides, n, &c, &err);
    ttbi_case_free(c);
    free(text);
    return 0;
}
