/* Host-side reference of the on-target test (test_target.c): fixed control
 * nets of valences 3, 4, 5 and 8 and fixed (u,v) samples, evaluated on the
 * build machine in double, written as a C header.
 *
 * The reference is independent of the build under test: extraordinary
 * patches go through tables computed here at run time (ccs_table_compute,
 * always double, whatever the build's `real` and static_rules), the
 * regular patch through the textbook bicubic B-spline of docs/scheme.md §2 written
 * out below, and normals are Su x Sv of the reference normalised (at the
 * corner: at u = v = 1e-300, where it has converged to the limit normal in
 * double). Nets and (u,v) are exactly representable in float, so that a
 * float build evaluates the very same input.
 * Usage: gen_expected OUT.h */
#include "ccsmooth.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NV 4
static const int valences[NV] = {3, 4, 5, 8};
#define NETS_PER_VALENCE 2
#define NNETS (NV * NETS_PER_VALENCE)
#define KMAX (2 * 8 + 8)

/* (u,v): the corner, patch corners and edges, docs/scheme.md §3 levels 1, 2, 3, 6,
 * 11, 19 and 66 (float's deep end). */
static const double uv_list[][2] = {
    {0, 0}, {1, 1}, {1, 0}, {0, 1}, {0.5, 0.5}, {0.75, 0.25}, {0.3, 0.9}, {0.4, 0.1}, {0.2, 0.15},
    {0.01, 0.03}, {1e-3, 4e-4}, {3e-6, 1e-6}, {2e-20, 5e-21}, {0, 0.37},
};
#define NUV ((int)(sizeof uv_list / sizeof uv_list[0]))

static double f32(double x) { return (double)(float)x; }

/* xorshift64*, fixed seed: the nets are part of the test. */
static uint64_t rng_state = 0x2545f4914f6cdd1dull;
static double uniform(double lo, double hi)
{
    rng_state ^= rng_state >> 12; rng_state ^= rng_state << 25; rng_state ^= rng_state >> 27;
    uint64_t x = rng_state * 2685821657736338717ull;
    return lo + (hi - lo) * (double)(x >> 11) * (1.0 / 9007199254740992.0);
}

/* Net k of valence n (docs/scheme.md §2 order): k = 0 a smooth saddle-ish net on
 * rays (E_j, F_j around V, I points on sector 0's grid) with jitter, off
 * the origin; k = 1 every coordinate random in [-1,1]. */
static void make_net(int n, int k, double *g)
{
    int K = 2 * n + 8;
    if (k == 1) {
        for (int i = 0; i < 3 * K; ++i) g[i] = f32(uniform(-1.0, 1.0));
        return;
    }
    const double pi = 3.14159265358979323846, th = 2.0 * pi / n;
    static const int ij[7][2] = {{2, -1}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {-1, 2}};
    double xy[KMAX][2];
    xy[0][0] = xy[0][1] = 0.0;
    for (int p = 0; p < n; ++p) {
        xy[1 + p][0] = cos(th * p); xy[1 + p][1] = sin(th * p);
        xy[1 + n + p][0] = 1.4 * cos(th * (p + 0.5)); xy[1 + n + p][1] = 1.4 * sin(th * (p + 0.5));
    }
    for (int p = 0; p < 7; ++p) {
        /* Regular grid for n = 4 (E2 = (0,1)); sector 0's frame otherwise. */
        xy[2 * n + 1 + p][0] = ij[p][0] + ij[p][1] * cos(th);
        xy[2 * n + 1 + p][1] = ij[p][1] * sin(th);
    }
    for (int p = 0; p < K; ++p) {
        double x = xy[p][0], y = xy[p][1];
        g[3 * p] = f32(0.3 + x + 0.05 * uniform(-1.0, 1.0));
        g[3 * p + 1] = f32(-0.2 + y + 0.05 * uniform(-1.0, 1.0));
        g[3 * p + 2] = f32(0.1 + 0.2 * (x * x - 0.5 * y * y) + 0.1 * x + 0.05 * uniform(-1.0, 1.0));
    }
}

/* docs/scheme.md §2 order of a valence-4 net -> (i, j) in the grid (-1..2)^2. */
static const int reg_ij[16][2] = {{0, 0}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1}, {-1, 1}, {-1, -1},
                                  {1, -1}, {2, -1}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {-1, 2}};

/* Cubic B-spline basis of docs/scheme.md §2 and its derivatives (textbook form). */
static void basis(double t, double N[4], double D[4], double DD[4])
{
    double s = 1.0 - t;
    N[0] = s * s * s / 6.0;
    N[1] = (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0;
    N[2] = (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0;
    N[3] = t * t * t / 6.0;
    D[0] = -0.5 * s * s;
    D[1] = 1.5 * t * t - 2.0 * t;
    D[2] = -1.5 * t * t + t + 0.5;
    D[3] = 0.5 * t * t;
    DD[0] = s;
    DD[1] = 3.0 * t - 2.0;
    DD[2] = 1.0 - 3.0 * t;
    DD[3] = t;
}

static void regular_patch(const double *g, double u, double v, double *out)
{
    double Nu[4], Du[4], DDu[4], Nv[4], Dv[4], DDv[4];
    basis(u, Nu, Du, DDu);
    basis(v, Nv, Dv, DDv);
    memset(out, 0, sizeof(double) * 18);
    for (int k = 0; k < 16; ++k) {
        int a = reg_ij[k][0] + 1, b = reg_ij[k][1] + 1;
        double w[6] = {Nu[a] * Nv[b], Du[a] * Nv[b], Nu[a] * Dv[b], DDu[a] * Nv[b], Du[a] * Dv[b], Nu[a] * DDv[b]};
        for (int d = 0; d < 6; ++d)
            for (int x = 0; x < 3; ++x) out[3 * d + x] += w[d] * g[3 * k + x];
    }
}

static void unit_cross(const double *a0, const double *b0, double *n)
{
    /* Scaled first: near the vertex |Su| |Sv| can overflow. */
    double la = fmax(fabs(a0[0]), fmax(fabs(a0[1]), fabs(a0[2])));
    double lb = fmax(fabs(b0[0]), fmax(fabs(b0[1]), fabs(b0[2])));
    double a[3] = {a0[0] / la, a0[1] / la, a0[2] / la}, b[3] = {b0[0] / lb, b0[1] / lb, b0[2] / lb};
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int x = 0; x < 3; ++x) n[x] /= l;
}

static int eval_ref(const ccs_table *t, int n, const double *g, double u, double v, double *out)
{
    if (n == 4) { regular_patch(g, u, v, out); return ccs_status_ok; }
    return ccs_patch_evaluate_table(t, g, u, v, out);
}

int main(int argc, char **argv)
{
    if (argc != 2) { fprintf(stderr, "usage: %s OUT.h\n", argv[0]); return 2; }
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 1; }
    static double nets[NNETS][3 * KMAX];
    double size[NNETS];
    int netn[NNETS];
    for (int i = 0; i < NNETS; ++i) {
        int n = valences[i / NETS_PER_VALENCE], K = 2 * n + 8;
        netn[i] = n;
        make_net(n, i % NETS_PER_VALENCE, nets[i]);
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (int p = 0; p < K; ++p)
            for (int x = 0; x < 3; ++x) {
                lo[x] = fmin(lo[x], nets[i][3 * p + x]);
                hi[x] = fmax(hi[x], nets[i][3 * p + x]);
            }
        size[i] = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1])
                       + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    }
    fprintf(f, "/* Generated by gen_expected (embedded/gen_expected.c) on the build machine, in double.\n"
               " * Do not edit. */\n#define EXP_NNETS %d\n#define EXP_NUV %d\n#define EXP_KMAX %d\n\n",
            NNETS, NUV, KMAX);
    fprintf(f, "static const int exp_valence[EXP_NNETS] = {");
    for (int i = 0; i < NNETS; ++i) fprintf(f, "%d%s", netn[i], i + 1 < NNETS ? ", " : "};\n");
    fprintf(f, "/* Bounding-box diagonal of each net. */\nstatic const double exp_size[EXP_NNETS] = {");
    for (int i = 0; i < NNETS; ++i) fprintf(f, "%a%s", size[i], i + 1 < NNETS ? ", " : "};\n");
    fprintf(f, "/* docs/scheme.md §2 order, xyz; every value exact in float. */\n"
               "static const double exp_ctrl[EXP_NNETS][3 * EXP_KMAX] = {\n");
    for (int i = 0; i < NNETS; ++i) {
        fprintf(f, "  {");
        for (int k = 0; k < 3 * (2 * netn[i] + 8); ++k) fprintf(f, "%a,%s", nets[i][k], k % 6 == 5 ? "\n   " : " ");
        fprintf(f, "},\n");
    }
    fprintf(f, "};\nstatic const double exp_uv[EXP_NUV][2] = {\n");
    for (int s = 0; s < NUV; ++s) fprintf(f, "  {%a, %a},\n", f32(uv_list[s][0]), f32(uv_list[s][1]));
    fprintf(f, "};\n/* [rule][net][sample]: status (0 ok, 1 ok_corner), then P Su Sv Suu Suv Svv N. */\n"
               "static const signed char exp_status[3][EXP_NNETS][EXP_NUV] = {\n");
    static double ref[3][NNETS][NUV][21];
    static int status[3][NNETS][NUV];
    for (int r = 0; r < 3; ++r)
        for (int i = 0; i < NNETS; ++i) {
            int n = netn[i];
            ccs_scheme sc = {(ccs_rule)r, CCS_DELTA_DEFAULT};
            const ccs_table *t = NULL;
            void *mem = NULL;
            if (n != 4) {
                size_t bytes = ccs_table_bytes(n);
                mem = malloc(bytes);
                ccs_status st = mem ? ccs_table_compute(&sc, n, mem, bytes, &t) : ccs_status_invalid_argument;
                if (st != ccs_status_ok) { fprintf(stderr, "table r%d n%d: %s\n", r, n, ccs_status_string(st)); return 1; }
            }
            for (int s = 0; s < NUV; ++s) {
                double u = f32(uv_list[s][0]), v = f32(uv_list[s][1]), *o = ref[r][i][s];
                ccs_status st = eval_ref(t, n, nets[i], u, v, o);
                if (!CCS_SUCCEEDED(st)) { fprintf(stderr, "eval: %s\n", ccs_status_string(st)); return 1; }
                status[r][i][s] = st;
                double d[18];
                if (st == ccs_status_ok_corner) {
                    if (eval_ref(t, n, nets[i], 1e-300, 1e-300, d) != ccs_status_ok) return 1;
                } else {
                    memcpy(d, o, sizeof d);
                }
                unit_cross(d + 3, d + 6, o + 18);
            }
            free(mem);
        }
    for (int r = 0; r < 3; ++r) {
        fprintf(f, "  {\n");
        for (int i = 0; i < NNETS; ++i) {
            fprintf(f, "    {");
            for (int s = 0; s < NUV; ++s) fprintf(f, "%d%s", status[r][i][s], s + 1 < NUV ? ", " : "},\n");
        }
        fprintf(f, "  },\n");
    }
    fprintf(f, "};\nstatic const double exp_out[3][EXP_NNETS][EXP_NUV][21] = {\n");
    for (int r = 0; r < 3; ++r) {
        fprintf(f, "  {\n");
        for (int i = 0; i < NNETS; ++i) {
            fprintf(f, "    {\n");
            for (int s = 0; s < NUV; ++s) {
                fprintf(f, "      {");
                for (int k = 0; k < 21; ++k) fprintf(f, "%a%s", ref[r][i][s][k], k < 20 ? ", " : "},\n");
            }
            fprintf(f, "    },\n");
        }
        fprintf(f, "  },\n");
    }
    fprintf(f, "};\n");
    if (fclose(f)) { perror(argv[1]); return 1; }
    return 0;
}
