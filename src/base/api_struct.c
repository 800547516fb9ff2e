/*
 * api_struct.c — the checks and copies of ttbi.h's growable structs and its NULL and index rules
 * (ttbi.h, the contract at its top; README "Embedding").
 */
#include "base/api_struct.h"

#include <string.h>

#include "base/error.h"

ttbi_status api_require(const void *p, const char *function, const char *name, ttbi_error *err)
{
    if (p != NULL) return TTBI_OK;
    error_set(err, NULL, 0, 0, "%s: %s is NULL", function, name);
    return TTBI_ERR_INPUT;
}

ttbi_status api_struct_check(const void *p, size_t min, size_t max, const char *function,
                             const char *name, const char *type, ttbi_error *err)
{
    TRY(api_require(p, function, name, err));
    size_t size;
    memcpy(&size, p, sizeof size);
    if (size >= min && size <= max) return TTBI_OK;
    error_set(err, NULL, 0, 0, "%s: %s.size is %zu; this library expects %zu..%zu (built "
              "against another ttbi.h?)", function, type, size, min, max);
    return TTBI_ERR_INPUT;
}

void api_struct_copy_out(void *out, const void *local, size_t caller_size)
{
    memcpy((char *)out + sizeof(size_t), (const char *)local + sizeof(size_t),
           caller_size - sizeof(size_t));
}

void api_struct_copy_in(void *local, size_t local_size, const void *in)
{
    size_t size;
    memcpy(&size, in, sizeof size);
    memset(local, 0, local_size);
    memcpy(local, in, size < local_size ? size : local_size);
    memcpy(local, &local_size, sizeof local_size);
}

ttbi_status api_item_check(const void *handle, size_t i, size_t n, const void *out, size_t min,
                           size_t max, const char *function, const char *handle_name,
                           const char *type, const char *what, ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(handle, function, handle_name, err));
    TRY(api_struct_check(out, min, max, function, "out", type, err));
    if (i < n) return TTBI_OK;
    error_set(err, NULL, 0, 0, "%s: i is %zu; %s has %zu %s", function, i, handle_name, n, what);
    return TTBI_ERR_INPUT;
}

/* In 0.3.0 each minimum is the whole struct (but its tail padding): a member appended in 0.3.0
 * must be named in api_struct.h. */
#if TTBI_VERSION_MAJOR == 0 && TTBI_VERSION_MINOR == 3
#define API_WHOLE_AT_0_3_0(T)                                                 \
    _Static_assert(sizeof(T) - API_MIN_##T < _Alignof(T),                     \
                   "api_struct.h: API_MIN_" #T " must name the last member of " #T)
API_WHOLE_AT_0_3_0(ttbi_estimate);
API_WHOLE_AT_0_3_0(ttbi_limits);
API_WHOLE_AT_0_3_0(ttbi_stats);
API_WHOLE_AT_0_3_0(ttbi_probe_result);
API_WHOLE_AT_0_3_0(ttbi_reference_result);
API_WHOLE_AT_0_3_0(ttbi_check_result);
API_WHOLE_AT_0_3_0(ttbi_span_result);
API_WHOLE_AT_0_3_0(ttbi_deck_filter);
API_WHOLE_AT_0_3_0(ttbi_calibration_spec);
API_WHOLE_AT_0_3_0(ttbi_calibration_result);
API_WHOLE_AT_0_3_0(ttbi_fatigue_result);
#endif
