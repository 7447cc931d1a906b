/* Infinitely sharp crease patches against interior ones, in one closed mesh
 * and one run: a 64 x 64 quad torus with four kinds of features, far apart:
 *   line    a crease loop around the tube (regular crease patches),
 *   dart    four crease segments of 6 edges; faces at their 8 dart ends,
 *   ev      a crease loop through 4 valence-5 and 4 valence-3 vertices (edge
 *           rotations); faces at those vertices,
 *   corner  four crossings of two crease segments (4 sharp edges: corners);
 *           faces at the crossings.
 * Random (face, u, v) samples, P + Su + Sv, one thread, on faces touching a
 * feature's vertices, and on as many "interior" faces (3 rings from every
 * crease or extraordinary vertex); through ccs_surface_evaluate and through
 * a prepared sample set. Prints ns per sample, the ratios to interior (the
 * issue's goal: <= 3x) and the surface bytes with and without each kind of
 * crease; then semi-sharp loops (bench_semi); the last line is
 * machine-readable.
 * Run: build/tests/bench/bench_creases [samples] */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "ccsmooth.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define G 64
#define NV (G * G)
#define NF (G * G)
#define MAXC 512

enum { LINE, DART, EV, CORNER, KINDS };
static const char *kind_name[KINDS] = {"line", "dart", "ev", "corner"};

static int vid(int i, int j) { return ((i + G) % G) * G + (j + G) % G; }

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

static int verts[4 * NF], sizes[NF];
static int cv[KINDS][2 * MAXC], nc[KINDS];

static void add_crease(int k, int a, int b) { cv[k][2 * nc[k]] = a; cv[k][2 * nc[k] + 1] = b; nc[k]++; }

/* Rotates the edge shared by quads q0 and q1 (as bench_meshes.h): its ends
 * drop to valence 3, the hexagon's other diagonal's rise to 5. */
static void rotate_edge(int q0, int q1)
{
    int *A = verts + 4 * q0, *B = verts + 4 * q1;
    for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l)
            if (A[k] == B[(l + 1) % 4] && A[(k + 1) % 4] == B[l]) {
                int a[4], b[4];
                for (int i = 0; i < 4; ++i) { a[i] = A[(k + 3 + i) % 4]; b[i] = B[(l + 3 + i) % 4]; }
                int na[4] = {a[0], a[1], b[3], a[3]}, nb[4] = {a[3], b[3], b[0], b[1]};
                memcpy(A, na, sizeof na);
                memcpy(B, nb, sizeof nb);
                return;
            }
}

static ccs_surface *build(const ccs_mesh *m, void **mem)
{
    size_t bytes;
    ccs_error err;
    ccs_surface *s;
    if (ccs_surface_memory_bound(m, NULL, &bytes) != ccs_status_ok) exit(1);
    *mem = malloc(bytes);
    if (ccs_surface_build(m, NULL, *mem, bytes, &s, &err) != ccs_status_ok) {
        fprintf(stderr, "build: %s\n", err.message);
        exit(1);
    }
    return s;
}

/* A kind's faces (k = 1) against as many interior ones (k = 0): per
 * sample, best of 5, direct and through a prepared set; the two sets'
 * repetitions alternate, so both see the same load (the machine is shared). */
static void bench_pair(const ccs_surface *s, const int *const faces[2], int nfaces, size_t n, ccs_sample *q,
                       double *out, double t[2][2])
{
    ccs_outputs o;
    memset(&o, 0, sizeof o);
    o.P = out; o.Su = out + 3 * n; o.Sv = out + 6 * n;
    size_t sb = ccs_sample_set_bytes(s, n);
    void *smem[2];
    ccs_sample_set *set[2];
    for (int k = 0; k < 2; ++k) {
        ccs_sample *qk = q + k * n;
        for (size_t i = 0; i < n; ++i) {
            qk[i].face = faces[k][(size_t)(uniform() * nfaces) % (size_t)nfaces];
            qk[i].u = uniform();
            qk[i].v = uniform();
        }
        smem[k] = malloc(sb);
        if (ccs_sample_set_build(s, qk, n, smem[k], sb, &set[k], NULL) != ccs_status_ok) exit(1);
        t[k][0] = t[k][1] = 1e30;
    }
    for (int rep = 0; rep < 10; ++rep) {
        int k = rep & 1;
        double t0 = now();
        if (!CCS_SUCCEEDED(ccs_surface_evaluate(s, q + k * n, n, &o, NULL))) exit(1);
        double t1 = now();
        if (!CCS_SUCCEEDED(ccs_sample_set_evaluate(s, set[k], &o, NULL))) exit(1);
        double t2 = now();
        if (t1 - t0 < t[k][0]) t[k][0] = t1 - t0;
        if (t2 - t1 < t[k][1]) t[k][1] = t2 - t1;
    }
    for (int k = 0; k < 2; ++k) {
        t[k][0] /= (double)n;
        t[k][1] /= (double)n;
        free(smem[k]);
    }
}

/* Semi-sharp creases: the whole mesh is refined ceil(s) steps first
 * (docs/creases.md), so they are measured on a smaller torus (S x S quads)
 * with one crease loop of sharpness s: samples on the loop's faces against
 * faces 3 rings away, in the same surface, and the interior against the
 * same mesh without the crease; surface and topology bytes. */
#define S 16
#define SEMI_RUNS 3
static const double semi_s[SEMI_RUNS] = {1.0, 2.5, 5.0};

static int sid(int i, int j) { return ((i + S) % S) * S + (j + S) % S; }

static void bench_semi(size_t n, double ratio[SEMI_RUNS][2])
{
    static double pos[3 * S * S];
    static int sv[4 * S * S], ssz[S * S], loop[2 * S], line_f[2 * S], far_f[S * S];
    int nline = 0, nfar = 0;
    for (int i = 0; i < S; ++i)
        for (int j = 0; j < S; ++j) {
            double a = 6.283185307179586 * i / S, b = 6.283185307179586 * j / S, *p = pos + 3 * sid(i, j);
            p[0] = (4 + cos(b)) * cos(a); p[1] = (4 + cos(b)) * sin(a); p[2] = sin(b);
            int *q = sv + 4 * sid(i, j);
            q[0] = sid(i, j); q[1] = sid(i + 1, j); q[2] = sid(i + 1, j + 1); q[3] = sid(i, j + 1);
            ssz[sid(i, j)] = 4;
            if (j == 3 || j == 4) line_f[nline++] = sid(i, j);  /* faces with a corner on j = 4 */
            if (j >= 8) far_f[nfar++] = sid(i, j);  /* 4 rings or more from it */
        }
    for (int i = 0; i < S; ++i) { loop[2 * i] = sid(i, 4); loop[2 * i + 1] = sid(i + 1, 4); }
    ccs_mesh m = {.vertex_count = S * S, .positions = pos, .face_count = S * S, .face_sizes = ssz, .face_vertices = sv};
    void *mem0;
    ccs_surface *s0 = build(&m, &mem0);
    ccs_sample *q = malloc(sizeof *q * 2 * n);
    double *out = malloc(sizeof(double) * 9 * n);
    double t0[2][2];
    const int *plain_faces[2] = {far_f, far_f};
    bench_pair(s0, plain_faces, nfar, n, q, out, t0);
    printf("semi-sharp: torus %dx%d quads, one crease loop of sharpness s (%d faces touch it), default scheme\n", S, S,
           nline);
    printf("  s    steps  surface bytes  topology bytes  ns/sample loop  interior  (ratio)   set: loop  interior  (ratio)"
           "  interior vs no crease  bytes per face touching\n");
    printf("  none  %d     %10zu                     %7.1f   %7.1f             %7.1f   %7.1f\n",
           ccs_surface_isolation_level(s0), ccs_surface_bytes(s0), 1e9 * t0[0][0], 1e9 * t0[0][0], 1e9 * t0[0][1],
           1e9 * t0[0][1]);
    for (int r = 0; r < SEMI_RUNS; ++r) {
        double sh[S];
        for (int i = 0; i < S; ++i) sh[i] = semi_s[r];
        ccs_mesh ms = m;
        ms.crease_count = S; ms.crease_vertices = loop; ms.crease_sharpness = sh;
        void *mem;
        ccs_surface *s = build(&ms, &mem);
        size_t tb = 0, sb = 0, scratch = ccs_topology_scratch_bytes(&ms);
        void *sc = malloc(scratch);
        if (ccs_topology_measure(&ms, NULL, sc, scratch, &tb, &sb, NULL) != ccs_status_ok) tb = 0;
        free(sc);
        const int *faces[2] = {far_f, line_f};
        double t[2][2];
        bench_pair(s, faces, nline, n, q, out, t);
        ratio[r][0] = t[1][0] / t[0][0];
        ratio[r][1] = t[1][1] / t[0][1];
        /* The region refines the faces touching the crease and their ring:
         * what it adds, per face touching it (docs/creases.md, "Cost"). */
        double per = ((double)ccs_surface_bytes(s) - (double)ccs_surface_bytes(s0)) / nline;
        printf("  %-4g  %d     %10zu  %14zu  %7.1f        %7.1f  (%5.2fx)   %7.1f    %7.1f  (%5.2fx)  %5.2fx / %5.2fx  %10.0f\n",
               semi_s[r], ccs_surface_isolation_level(s), ccs_surface_bytes(s), tb, 1e9 * t[1][0], 1e9 * t[0][0],
               ratio[r][0], 1e9 * t[1][1], 1e9 * t[0][1], ratio[r][1], t[0][0] / t0[0][0], t[0][1] / t0[0][1], per);
        free(mem);
    }
    free(mem0); free(q); free(out);
}

int main(int argc, char **argv)
{
    size_t n = argc > 1 ? (size_t)atof(argv[1]) : 1000000;
    static double pos[3 * NV];
    for (int i = 0; i < G; ++i)
        for (int j = 0; j < G; ++j) {
            double a = 6.283185307179586 * i / G, b = 6.283185307179586 * j / G, *p = pos + 3 * vid(i, j);
            p[0] = (4 + cos(b)) * cos(a); p[1] = (4 + cos(b)) * sin(a); p[2] = sin(b);
        }
    for (int i = 0; i < G; ++i)
        for (int j = 0; j < G; ++j) {
            int *q = verts + 4 * vid(i, j);
            q[0] = vid(i, j); q[1] = vid(i + 1, j); q[2] = vid(i + 1, j + 1); q[3] = vid(i, j + 1);
            sizes[vid(i, j)] = 4;
        }
    /* Feature vertices by kind (faces touching them are that kind's set);
     * ext marks every crease or extraordinary vertex. */
    static unsigned char at[KINDS][NV], ext[NV];
    for (int i = 0; i < G; ++i) add_crease(LINE, vid(i, 8), vid(i + 1, 8));
    for (int s = 0; s < 4; ++s) {
        int i0 = 4 + 16 * s;
        for (int i = i0; i < i0 + 6; ++i) add_crease(DART, vid(i, 24), vid(i + 1, 24));
        at[DART][vid(i0, 24)] = at[DART][vid(i0 + 6, 24)] = 1;
    }
    /* Rotating the edge between faces (i, 40) and (i + 1, 40) makes (i, 41)
     * valence 5 and (i + 1, 41) valence 3; the j = 41 line stays edges. */
    for (int s = 0; s < 4; ++s) {
        int i = 8 + 16 * s;
        rotate_edge(vid(i, 40), vid(i + 1, 40));
        at[EV][vid(i, 41)] = at[EV][vid(i + 1, 41)] = 1;
    }
    static int val[NV];
    for (int c = 0; c < 4 * NF; ++c) val[verts[c]]++;
    for (int v = 0; v < NV; ++v) {
        if (val[v] != 4) ext[v] = 1;
        if (at[EV][v] && val[v] != 5 && val[v] != 3) { fprintf(stderr, "vertex %d: valence %d\n", v, val[v]); return 1; }
    }
    for (int i = 0; i < G; ++i) add_crease(EV, vid(i, 41), vid(i + 1, 41));
    for (int s = 0; s < 4; ++s) {
        int x = 8 + 16 * s, y = 56;
        for (int d = -3; d < 3; ++d) {
            add_crease(CORNER, vid(x + d, y), vid(x + d + 1, y));
            add_crease(CORNER, vid(x, y + d), vid(x, y + d + 1));
        }
        at[CORNER][vid(x, y)] = 1;
    }
    for (int k = 0; k < KINDS; ++k)
        for (int c = 0; c < 2 * nc[k]; ++c) ext[cv[k][c]] = 1;
    /* The line's kind set is every face along it. */
    for (int c = 0; c < 2 * nc[LINE]; ++c) at[LINE][cv[LINE][c]] = 1;
    /* Interior: 3 face rings away from ext. */
    static unsigned char near[NV];
    memcpy(near, ext, sizeof near);
    for (int ring = 0; ring < 3; ++ring) {
        static unsigned char nx[NV];
        memcpy(nx, near, sizeof nx);
        for (int f = 0; f < NF; ++f) {
            int hit = 0;
            for (int c = 0; c < 4; ++c) hit |= near[verts[4 * f + c]];
            if (hit)
                for (int c = 0; c < 4; ++c) nx[verts[4 * f + c]] = 1;
        }
        memcpy(near, nx, sizeof near);
    }
    static int set[KINDS + 1][NF];
    int ns[KINDS + 1] = {0};
    for (int f = 0; f < NF; ++f) {
        int far = 1;
        for (int c = 0; c < 4; ++c) far &= !near[verts[4 * f + c]];
        if (far) set[KINDS][ns[KINDS]++] = f;
        for (int k = 0; k < KINDS; ++k) {
            int hit = 0;
            for (int c = 0; c < 4; ++c) hit |= at[k][verts[4 * f + c]];
            if (hit) set[k][ns[k]++] = f;
        }
    }

    /* All creases in one mesh; and the bytes of each kind alone. */
    static int all_v[2 * KINDS * MAXC];
    static double sharp[KINDS * MAXC];
    int na = 0;
    for (int k = 0; k < KINDS; ++k)
        for (int c = 0; c < nc[k]; ++c) {
            all_v[2 * na] = cv[k][2 * c]; all_v[2 * na + 1] = cv[k][2 * c + 1];
            sharp[na++] = CCS_SHARPNESS_INFINITE;
        }
    ccs_mesh m = {.vertex_count = NV, .positions = pos, .face_count = NF, .face_sizes = sizes, .face_vertices = verts};
    void *mem0, *mem;
    ccs_surface *s0 = build(&m, &mem0);
    size_t bytes0 = ccs_surface_bytes(s0);
    size_t kbytes[KINDS];
    for (int k = 0; k < KINDS; ++k) {
        ccs_mesh mk = m;
        void *mm;
        mk.crease_count = nc[k]; mk.crease_vertices = cv[k]; mk.crease_sharpness = sharp;
        kbytes[k] = ccs_surface_bytes(build(&mk, &mm));
        free(mm);
    }
    m.crease_count = na; m.crease_vertices = all_v; m.crease_sharpness = sharp;
    ccs_surface *s = build(&m, &mem);
    size_t bytes = ccs_surface_bytes(s);

    ccs_sample *q = malloc(sizeof *q * 2 * n);
    double *out = malloc(sizeof(double) * 9 * n);
    /* Each kind against interior faces as many as its own (the patches a
     * set touches decide how much of the surface stays in cache), taken
     * evenly from a shuffled interior list; and against all interior faces. */
    for (int i = ns[KINDS] - 1; i > 0; --i) {
        int j = (int)(uniform() * (i + 1)) % (i + 1), x = set[KINDS][i];
        set[KINDS][i] = set[KINDS][j]; set[KINDS][j] = x;
    }
    /* That the creases are there: the line's faces move. */
    double moved = 0;
    for (int i = 0; i < 64; ++i) {
        ccs_sample one = {set[LINE][i % ns[LINE]], 0.5, (i & 1) ? 0.0 : 1.0};
        double pa[3], pb[3];
        ccs_outputs oa = {pa, 0, 0, 0, 0, 0, 0, 0}, ob = {pb, 0, 0, 0, 0, 0, 0, 0};
        ccs_surface_evaluate(s0, &one, 1, &oa, NULL);
        ccs_surface_evaluate(s, &one, 1, &ob, NULL);
        for (int c = 0; c < 3; ++c) moved = fmax(moved, fabs(pa[c] - pb[c]));
    }
    double t[KINDS + 1][2], ti[KINDS][2], pair[2][2];
    for (int k = 0; k <= KINDS; ++k) {
        const int *faces[2] = {set[KINDS], set[k]};
        bench_pair(s, faces, ns[k], n, q, out, pair);
        memcpy(t[k], pair[1], sizeof pair[1]);
        if (k < KINDS) memcpy(ti[k], pair[0], sizeof pair[0]);
    }
    printf("torus %dx%d quads, %d infinitely sharp crease edges, default scheme, %zu samples per set, P+Su+Sv, 1 thread\n",
           G, G, na, n);
    printf("  ns per sample (ratio to interior faces as many)  evaluate            sample set\n");
    printf("  interior, all %5d faces                   %7.1f             %7.1f\n", ns[KINDS], 1e9 * t[KINDS][0],
           1e9 * t[KINDS][1]);
    for (int k = 0; k < KINDS; ++k) {
        printf("  interior, %5d faces                       %7.1f             %7.1f\n", ns[k], 1e9 * ti[k][0],
               1e9 * ti[k][1]);
        printf("  %-8s  %5d faces                       %7.1f (%5.2fx)     %7.1f (%5.2fx)\n", kind_name[k], ns[k],
               1e9 * t[k][0], t[k][0] / ti[k][0], 1e9 * t[k][1], t[k][1] / ti[k][1]);
    }
    static const int features[KINDS] = {1, 4, 4, 4};  /* loops, segments, loops, crossings */
    printf("surface bytes: %zu without creases, %zu with all (%+lld)\n", bytes0, bytes,
           (long long)bytes - (long long)bytes0);
    for (int k = 0; k < KINDS; ++k) {
        long long d = (long long)kbytes[k] - (long long)bytes0;
        printf("  %-8s alone: %+lld bytes (%d features: %+.0f each; %d edges)\n", kind_name[k], d, features[k],
               (double)d / features[k], nc[k]);
    }
    printf("the line crease moves its faces' edges by up to %.3g (tube radius 1)\n", moved);
    double semi_ratio[SEMI_RUNS][2];
    bench_semi(n, semi_ratio);
    for (int w = 0; w < 2; ++w) {
        for (int k = 0; k < KINDS; ++k) printf("%s%s=%.3f ", w ? "set_" : "", kind_name[k], t[k][w] / ti[k][w]);
        for (int r = 0; r < SEMI_RUNS; ++r)
            printf("%ssemi%g=%.3f%s", w ? "set_" : "", semi_s[r], semi_ratio[r][w], w && r == SEMI_RUNS - 1 ? "\n" : " ");
    }
    free(mem0); free(mem); free(q); free(out);
    return 0;
}
