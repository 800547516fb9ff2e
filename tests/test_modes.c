/*
 * test_modes.c — natural frequencies of a simply supported beam: the first
 * three vertical modes of the FE bridge within 0.1 % of (jπ/L)²√(EI/m).
 */
#include <math.h>

#include "assert_close.h"
#include "case_builders.h"
#include "assemble/modes.h"
#include "reference_beam.h"

static void test_simply_supported_frequencies(void **state)
{
    (void)state;
    const double L = 25.0, E = 2.87e9, I = 2.9, m = 2303.0;
    ttbi_case c;
    tc_defaults(&c);
    tc_continuous_beam(&c, &L, 1, E, I, m, 1.0);
    bridge_mesh mesh;
    bridge_modes modes;
    ttbi_error err;
    assert_int_equal(bridge_mesh_build(&c.bridge, &mesh, &err), TTBI_OK);
    assert_int_equal(bridge_modes_compute(&mesh, 0, &modes, &err), TTBI_OK);
    int j = 0;
    for (long k = 0; k < modes.n_modes && j < 3; k++) {
        if (!modes.vertical[k]) continue;
        j++;
        double exact_Hz = ref_ss_beam_frequency_rad_s(j, L, E * I, m) / (2 * M_PI);
        print_message("mode %d: %.6f Hz, exact %.6f Hz\n", j, modes.freq_Hz[k], exact_Hz);
        assert_close(modes.freq_Hz[k], exact_Hz, 1e-3, 0);
    }
    assert_int_equal(j, 3);
    bridge_modes_free(&modes);
    bridge_mesh_free(&mesh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_simply_supported_frequencies),
    };
    return cmocka_run_group_tests_name("modes", tests, NULL, NULL);
}
