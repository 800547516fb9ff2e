/*
 * header_cxx.cpp — ttbi.h from C++: the header compiles as C++ (extern "C", no C-only syntax),
 * the library links, and its version, error reporting and growable structs (size first) work
 * from a C++ host.
 *
 * Build:  c++ -std=c++11 header_cxx.cpp $(pkg-config --cflags --libs ttbi) -o header_cxx
 */
#include <cstdio>
#include <cstring>

#include <ttbi.h>

int main()
{
    if (std::strcmp(ttbi_version(), TTBI_VERSION) != 0) {
        std::fprintf(stderr, "header_cxx: header %s, library %s\n", TTBI_VERSION, ttbi_version());
        return 1;
    }
    static const char broken[] = "name: [unclosed\n";
    ttbi_case *c = nullptr;
    ttbi_error err;
    ttbi_status st =
        ttbi_case_load_buffer(broken, sizeof broken - 1, "from-cxx", nullptr, 0, &c, &err);
    char text[2048];
    ttbi_error_format(&err, text, sizeof text);
    std::printf("ttbi %s from C++: %s: %s\n", ttbi_version(), ttbi_status_name(st), text);
    ttbi_limits limits = ttbi_limits();
    limits.size = sizeof limits;
    ttbi_status st_limits = ttbi_limits_default(&limits, &err);
    return st == TTBI_ERR_INPUT && c == nullptr && st_limits == TTBI_OK &&
                   limits.max_dof_steps > 0
               ? 0
               : 1;
}
