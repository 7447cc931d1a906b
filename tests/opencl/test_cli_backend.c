#define _POSIX_C_SOURCE 200809L
/* `ccsmooth eval --backend cl` against `--backend cpu` on the same samples:
 * same line count, P within 1e-5 of the bounding-box diagonal, the device
 * named on stderr. Exit 77 (skip) only where no OpenCL device exists. */
#include "ccsmooth_cl.h"
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int run(const char *cmd, double *vals, int max, char *err_line, size_t errlen)
{
    FILE *p = popen(cmd, "r");
    if (!p) return -1;
    int n = 0;
    while (n < max && fscanf(p, "%lf", &vals[n]) == 1) ++n;
    int rc = pclose(p);
    FILE *e = fopen("/tmp/ccs_cli_backend.err", "r");
    err_line[0] = 0;
    if (e) { if (!fgets(err_line, (int)errlen, e)) err_line[0] = 0; fclose(e); }
    return rc == 0 ? n : -1;
}

int main(int argc, char **argv)
{
    if (argc != 2) { fprintf(stderr, "usage: %s CCSMOOTH\n", argv[0]); return 2; }
    ccs_cl_context *ctx;
    ccs_cl_error ce;
    ccs_cl_status st = ccs_cl_context_create(NULL, &ctx, &ce);
    if (st == ccs_cl_status_no_platform || st == ccs_cl_status_no_device) {
        printf("skipped: no OpenCL device (%s)\n", ce.message);
        return 77;
    }
    CHECK(st == ccs_cl_status_ok);
    if (st == ccs_cl_status_ok) ccs_cl_context_destroy(ctx);

    const char *mesh = CCS_SOURCE_DIR "/examples/ev_cage.obj";
    FILE *f = fopen("/tmp/ccs_cli_backend.txt", "w");
    tu_rng r = {5};
    enum { N = 2000 };
    for (int i = 0; i < N; ++i) fprintf(f, "%d %.17g %.17g\n", (int)(tu_next(&r) % 480), tu_uniform(&r), tu_uniform(&r));
    fprintf(f, "0 0 0\n");
    fclose(f);
    static double a[9 * (N + 1)], b[9 * (N + 1)];
    char cmd[1024], ea[256], eb[256];
    snprintf(cmd, sizeof cmd, "'%s' eval '%s' --backend cpu < /tmp/ccs_cli_backend.txt 2>/tmp/ccs_cli_backend.err", argv[1], mesh);
    int na = run(cmd, a, 9 * (N + 1), ea, sizeof ea);
    snprintf(cmd, sizeof cmd, "'%s' eval '%s' --backend cl < /tmp/ccs_cli_backend.txt 2>/tmp/ccs_cli_backend.err", argv[1], mesh);
    int nb = run(cmd, b, 9 * (N + 1), eb, sizeof eb);
    CHECK_MSG(na == 9 * (N + 1) && nb == na, "outputs: cpu %d, cl %d values", na, nb);
    CHECK_MSG(strstr(ea, "backend cpu") != NULL, "cpu stderr: %s", ea);
    CHECK_MSG(strstr(eb, "backend cl (") != NULL, "cl stderr: %s", eb);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, worst = 0;
    for (int i = 0; i < na / 9; ++i)
        for (int x = 0; x < 3; ++x) { lo[x] = fmin(lo[x], a[9 * i + x]); hi[x] = fmax(hi[x], a[9 * i + x]); }
    double diag = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    for (int i = 0; i < na / 9 && nb == na; ++i)
        for (int x = 0; x < 3; ++x) worst = fmax(worst, fabs(a[9 * i + x] - b[9 * i + x]));
    printf("cli --backend cl vs cpu: %d samples, max |dP| / diagonal %.2e (%s)\n", na / 9, worst / diag, eb);
    CHECK(worst <= 1e-5 * diag);
    return TEST_RESULT();
}
