// The public header compiles as C++ (also with -Wall -Wextra -pedantic) and
// its functions link with C linkage.
#include "ccsmooth.h"
#include <cstdio>
#include <cstring>

int main() {
    static_assert(CCSMOOTH_VERSION == ((CCSMOOTH_VERSION_MAJOR << 16) | (CCSMOOTH_VERSION_MINOR << 8) | CCSMOOTH_VERSION_PATCH),
                  "numeric version");
    ccs_scheme s = ccs_scheme();  // all zero = plain Catmull-Clark
    ccs_error err = ccs_error();
    ccs_outputs out = ccs_outputs();
    (void)err; (void)out;
    double g[3 * 16] = {0};
    double o[18];
    ccs_status st = ccs_patch_evaluate(&s, 4, g, 0.5, 0.5, o);
    if (st != ccs_status_ok) { std::fprintf(stderr, "patch evaluate: %s\n", ccs_status_string(st)); return 1; }
    if (std::strcmp(ccs_status_string(ccs_status_ok_corner), "unknown") == 0) return 1;
    if (ccs_default_delta(4) != 1.0) return 1;
    std::printf("C++ OK: %s, max static valence %d\n", ccs_status_string(st), ccs_max_static_valence());
    return 0;
}
