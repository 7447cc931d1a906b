/* Packaging consumer of libccsmooth_cl (tests/packaging): the core through
 * the same link line, then calls that need no OpenCL device, so it passes
 * on machines without one ("no platform" is accepted). */
#include <ccsmooth_cl.h>

#include "cube_check.h"

int main(int argc, char **argv)
{
    const char *who = argc > 0 && argv[0] ? argv[0] : "consumer_cl";
    char list[4096];
    long len;

    if (cube_check(who) != 0) return 1;
    if (strcmp(ccs_cl_status_string(ccs_cl_status_no_device), "no_device") != 0) {
        fprintf(stderr, "ccs_cl_status_string: wrong name\n");
        return 1;
    }
    /* Argument checks come before any OpenCL call. */
    if (ccs_cl_context_create(NULL, NULL, NULL) != ccs_cl_status_invalid_argument) {
        fprintf(stderr, "ccs_cl_context_create(NULL out): not invalid_argument\n");
        return 1;
    }
    ccs_cl_context_destroy(NULL);
    len = ccs_cl_list_devices(list, sizeof list);
    if (len < 0) printf("%s: no OpenCL platform (accepted)\n", who);
    else printf("%s: OpenCL devices:\n%s", who, list);
    return 0;
}
