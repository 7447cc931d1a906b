/* Boundary patches against interior ones, in one open mesh and one run:
 * a 100 x 100 quad grid on a wavy height field with 40 square holes of
 * 2 x 2 faces (their corners are boundary vertices of 3 faces) and its
 * outer corners (one face: regular corners under edge-and-corner, fans
 * under edge-only). 4M random samples, P + Su + Sv, one thread, in three
 * sets: faces with no boundary vertex ("interior"), faces with one
 * ("boundary": phantom-point B-splines and fans), and faces at a boundary
 * vertex of other than two faces ("fan" only). Prints per-sample times and
 * the ratios to the interior set; the last line is machine-readable:
 *   boundary_over_interior=<x> fan_over_interior=<y>
 * Run: build/tests/bench/bench_boundary [samples] [edge-only] */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "ccsmooth.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define G 100

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double uniform(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

static int hole(int i, int j)
{
    /* 40 holes: 2 x 2 faces at (10a + 3, 12b + 4), a < 8, b < 5, clear of
     * each other and of the outer boundary. */
    int a = (i - 3) / 10, b = (j - 4) / 12;
    if (i < 3 || j < 4 || a >= 8 || b >= 5) return 0;
    return (i - 3) % 10 < 2 && (j - 4) % 12 < 2;
}

static double bench_set(const ccs_surface *s, const int *faces, int nfaces, size_t n, ccs_sample *q,
                        double *out)
{
    for (size_t i = 0; i < n; ++i) {
        q[i].face = faces[(size_t)(uniform() * nfaces) % (size_t)nfaces];
        q[i].u = uniform();
        q[i].v = uniform();
    }
    ccs_outputs o;
    memset(&o, 0, sizeof o);
    o.P = out; o.Su = out + 3 * n; o.Sv = out + 6 * n;
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
        double t0 = now();
        if (!CCS_SUCCEEDED(ccs_surface_evaluate(s, q, n, &o, NULL))) { fprintf(stderr, "evaluate failed\n"); exit(1); }
        double t = now() - t0;
        if (t < best) best = t;
    }
    return best / (double)n;
}

int main(int argc, char **argv)
{
    size_t n = argc > 1 ? (size_t)atof(argv[1]) : 4000000;
    int edge_only = argc > 2 && strcmp(argv[2], "edge-only") == 0;
    double *pos = malloc(sizeof(double) * 3 * (G + 1) * (G + 1));
    int *sizes = malloc(sizeof(int) * G * G), *verts = malloc(sizeof(int) * 4 * G * G);
    int *face_at = malloc(sizeof(int) * G * G);
    for (int j = 0; j <= G; ++j)
        for (int i = 0; i <= G; ++i) {
            double *p = pos + 3 * (j * (G + 1) + i);
            p[0] = i; p[1] = j; p[2] = 3.0 * sin(0.21 * i) * cos(0.17 * j);
        }
    int nf = 0;
    for (int j = 0; j < G; ++j)
        for (int i = 0; i < G; ++i) {
            face_at[j * G + i] = -1;
            if (hole(i, j)) continue;
            int v = j * (G + 1) + i;
            sizes[nf] = 4;
            verts[4 * nf] = v; verts[4 * nf + 1] = v + 1; verts[4 * nf + 2] = v + G + 2; verts[4 * nf + 3] = v + G + 1;
            face_at[j * G + i] = nf++;
        }
    /* Faces per vertex, and boundary vertices (an edge of one face). */
    int *vf = calloc((G + 1) * (G + 1), sizeof(int));
    for (int k = 0; k < 4 * nf; ++k) vf[verts[k]]++;
    ccs_mesh m = {.vertex_count = (G + 1) * (G + 1), .positions = pos, .face_count = nf, .face_sizes = sizes,
                  .face_vertices = verts, .boundary = edge_only ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner};
    size_t bytes;
    ccs_scheme sch = {ccs_rule_paper, CCS_DELTA_DEFAULT};
    if (ccs_surface_memory_bound(&m, &sch, &bytes) != ccs_status_ok) return 1;
    void *mem = malloc(bytes);
    ccs_surface *s;
    ccs_error err;
    if (ccs_surface_build(&m, &sch, mem, bytes, &s, &err) != ccs_status_ok) { fprintf(stderr, "%s\n", err.message); return 1; }
    int *inner = malloc(sizeof(int) * nf), *bnd = malloc(sizeof(int) * nf), *fan = malloc(sizeof(int) * nf);
    int ni = 0, nb = 0, nfan = 0;
    for (int j = 0; j < G; ++j)
        for (int i = 0; i < G; ++i) {
            int f = face_at[j * G + i];
            if (f < 0) continue;
            int on = 0, special = 0;
            for (int c = 0; c < 4; ++c) {
                int v = verts[4 * f + c], x = v % (G + 1), y = v / (G + 1);
                int interior = x > 0 && y > 0 && x < G && y < G && vf[v] == 4;
                if (!interior) {
                    on = 1;
                    /* 3 faces: a hole's corner; 1 face: an outer corner (a
                     * fan under edge-only). */
                    if (vf[v] == 3 || (vf[v] == 1 && edge_only)) special = 1;
                }
            }
            if (!on) inner[ni++] = f;
            else bnd[nb++] = f;
            if (special) fan[nfan++] = f;
        }
    ccs_sample *q = malloc(sizeof *q * n);
    double *out = malloc(sizeof(double) * 9 * n);
    double ti = bench_set(s, inner, ni, n, q, out);
    double tb = bench_set(s, bnd, nb, n, q, out);
    double tf = bench_set(s, fan, nfan, n, q, out);
    printf("open grid %dx%d, %d faces (%s), paper rule at delta*(n), %zu samples per set, P+Su+Sv, 1 thread\n", G, G,
           nf, edge_only ? "edge-only" : "edge-and-corner", n);
    printf("  interior faces  %6d: %6.1f ns/sample\n", ni, 1e9 * ti);
    printf("  boundary faces  %6d: %6.1f ns/sample (%.2fx interior)\n", nb, 1e9 * tb, tb / ti);
    printf("  fan faces       %6d: %6.1f ns/sample (%.2fx interior)\n", nfan, 1e9 * tf, tf / ti);
    printf("boundary_over_interior=%.3f fan_over_interior=%.3f\n", tb / ti, tf / ti);
    free(pos); free(sizes); free(verts); free(face_at); free(vf); free(mem);
    free(inner); free(bnd); free(fan); free(q); free(out);
    return 0;
}
