/* Packaging consumer of libccsmooth (tests/packaging). */
#include "cube_check.h"

int main(int argc, char **argv)
{
    if (ccs_real_bytes() != 8 && ccs_real_bytes() != 4) {
        fprintf(stderr, "ccs_real_bytes() = %d\n", ccs_real_bytes());
        return 1;
    }
    return cube_check(argc > 0 && argv[0] ? argv[0] : "consumer");
}
