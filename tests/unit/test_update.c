/* The deforming-mesh API (ccsmooth.h "Deforming meshes"), tested from the
 * header's contract only:
 *
 *  1. every mesh of tests/data/meshes, examples/cage.obj, examples/ev_cage.obj
 *     and a generated 32x32 torus, every rule, both boundary modes, with and
 *     without corner vertices: a surface made by ccs_surface_update() from a
 *     topology (exact measured bytes, exact scratch, positions NULL) evaluates
 *     bit-identically to ccs_surface_build() of the same positions (all
 *     outputs, curvature, grids, error reports, ptex map); meshes the build
 *     rejects are rejected by ccs_topology_measure()/_build() with the same
 *     status and element;
 *  2. 100 successive updates into one block (double, float, shared) against
 *     fresh builds;
 *  3. float positions and interleaved strides (padding holds NaN);
 *  4. NaN / Inf rejection naming the vertex, memory unchanged, for update,
 *     updatef, update_begin, update_beginf;
 *  5. memory: exact sizes (guard bytes after every block), too small,
 *     misaligned, NULL arguments;
 *  6. relocation of the topology and of an updated surface;
 *  7. ccs_surface_update_part() from 1, 2, 3, 7 threads and in any order;
 *     double buffering with concurrent evaluation;
 *  8. persistent bytes report; (topology + surface) / built <= 1.5 on
 *     regular closed meshes.
 * With CCS_TEST_THREADS_ONLY set (the ThreadSanitizer stage of
 * tools/ci-hardening.sh) only section 7 runs. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <pthread.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ccsmooth.h"
#include "obj_reader.h"
#include "testutil.h"

enum { SMAX = 400, NG = 3, GRES = 8, GPTS = (GRES + 1) * (GRES + 1), GUARD = 64 };
#define GUARD_BYTE 0xC3

/* Under AddressSanitizer blocks are allocated with their exact sizes (ASan
 * then catches reads past them too); elsewhere guard bytes follow them. */
#if defined(__SANITIZE_ADDRESS__)
#define TU_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TU_ASAN 1
#endif
#endif
#ifdef TU_ASAN
enum { GUARD_ALLOC = 0 };
#else
enum { GUARD_ALLOC = GUARD + 16 };
#endif

static const char *const out_names[7] = {"P", "Su", "Sv", "Suu", "Suv", "Svv", "N"};

/* ---- meshes -------------------------------------------------------------- */

typedef struct tmesh {
    char name[128];
    int nv, nf, nidx;
    const double *pos;
    const int *fs, *fv;
    ccs_obj obj;
    int has_obj;
    double *gen_pos;
    int *gen_fs, *gen_fv;
    unsigned char *used;   /* nv: vertex in some face */
    double extent;
} tmesh;

static void finish_mesh(tmesh *m) {
    int i, k;
    double lo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, hi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX};
    m->nidx = 0;
    for (i = 0; i < m->nf; ++i) m->nidx += m->fs[i];
    m->used = (unsigned char *)calloc((size_t)m->nv + 1, 1);
    for (i = 0; i < m->nidx; ++i)
        if (m->fv[i] >= 0 && m->fv[i] < m->nv) m->used[m->fv[i]] = 1;
    for (i = 0; i < m->nv; ++i)
        for (k = 0; k < 3; ++k) {
            if (m->pos[3 * i + k] < lo[k]) lo[k] = m->pos[3 * i + k];
            if (m->pos[3 * i + k] > hi[k]) hi[k] = m->pos[3 * i + k];
        }
    m->extent = 0;
    for (k = 0; k < 3; ++k) if (m->nv && hi[k] - lo[k] > m->extent) m->extent = hi[k] - lo[k];
    if (!(m->extent > 0)) m->extent = 1;
}

static int load_mesh(const char *path, const char *name, tmesh *m) {
    char msg[256];
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "%s", name);
    if (ccs_obj_load(path, &m->obj, msg, sizeof msg)) {
        fprintf(stderr, "%s\n", msg);
        return -1;
    }
    m->has_obj = 1;
    m->nv = m->obj.vertex_count;
    m->nf = m->obj.face_count;
    m->pos = m->obj.positions;
    m->fs = m->obj.face_sizes;
    m->fv = m->obj.face_vertices;
    finish_mesh(m);
    return 0;
}

/* A regular torus of g x g quads (every vertex of valence 4, closed). */
static void gen_torus(tmesh *m, int g) {
    int i, j, f = 0;
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "generated_torus_%dx%d", g, g);
    m->nv = g * g;
    m->nf = g * g;
    m->gen_pos = (double *)malloc(sizeof(double) * 3 * (size_t)m->nv);
    m->gen_fs = (int *)malloc(sizeof(int) * (size_t)m->nf);
    m->gen_fv = (int *)malloc(sizeof(int) * 4 * (size_t)m->nf);
    for (i = 0; i < g; ++i)
        for (j = 0; j < g; ++j) {
            double a = 2 * 3.14159265358979323846 * i / g, b = 2 * 3.14159265358979323846 * j / g;
            double *p = m->gen_pos + 3 * (i * g + j);
            p[0] = (2 + 0.7 * cos(b)) * cos(a);
            p[1] = (2 + 0.7 * cos(b)) * sin(a);
            p[2] = 0.7 * sin(b);
        }
    for (i = 0; i < g; ++i)
        for (j = 0; j < g; ++j) {
            int i1 = (i + 1) % g, j1 = (j + 1) % g;
            m->gen_fs[f] = 4;
            m->gen_fv[4 * f + 0] = i * g + j;
            m->gen_fv[4 * f + 1] = i1 * g + j;
            m->gen_fv[4 * f + 2] = i1 * g + j1;
            m->gen_fv[4 * f + 3] = i * g + j1;
            ++f;
        }
    m->pos = m->gen_pos;
    m->fs = m->gen_fs;
    m->fv = m->gen_fv;
    finish_mesh(m);
}

/* A closed "spinning top": two poles of valence n (triangle fans, so one
 * isolation step) and `rings` rings of n vertices joined by quads. n above
 * the static tables' range needs run-time tables. */
static void gen_pole(tmesh *m, int n, int rings) {
    int r, j, f = 0, k = 0;
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "generated_pole%d", n);
    m->nv = 2 + rings * n;
    m->nf = 2 * n + (rings - 1) * n;
    m->gen_pos = (double *)malloc(sizeof(double) * 3 * (size_t)m->nv);
    m->gen_fs = (int *)malloc(sizeof(int) * (size_t)m->nf);
    m->gen_fv = (int *)malloc(sizeof(int) * 4 * (size_t)m->nf);
#define RV(r_, j_) (1 + ((r_) - 1) * n + ((j_) % n))
    m->gen_pos[0] = 0; m->gen_pos[1] = 0; m->gen_pos[2] = 1.2;
    for (r = 1; r <= rings; ++r)
        for (j = 0; j < n; ++j) {
            double th = 3.14159265358979323846 * r / (rings + 1), ph = 2 * 3.14159265358979323846 * j / n;
            double *p = m->gen_pos + 3 * RV(r, j);
            p[0] = sin(th) * cos(ph) * (1 + 0.1 * (j % 3));
            p[1] = sin(th) * sin(ph);
            p[2] = cos(th);
        }
    m->gen_pos[3 * (m->nv - 1)] = 0; m->gen_pos[3 * (m->nv - 1) + 1] = 0.1; m->gen_pos[3 * (m->nv - 1) + 2] = -0.9;
    for (j = 0; j < n; ++j) {
        m->gen_fs[f++] = 3;
        m->gen_fv[k++] = 0; m->gen_fv[k++] = RV(1, j); m->gen_fv[k++] = RV(1, j + 1);
    }
    for (r = 1; r < rings; ++r)
        for (j = 0; j < n; ++j) {
            m->gen_fs[f++] = 4;
            m->gen_fv[k++] = RV(r, j + 1); m->gen_fv[k++] = RV(r, j);
            m->gen_fv[k++] = RV(r + 1, j); m->gen_fv[k++] = RV(r + 1, j + 1);
        }
    for (j = 0; j < n; ++j) {
        m->gen_fs[f++] = 3;
        m->gen_fv[k++] = m->nv - 1; m->gen_fv[k++] = RV(rings, j + 1); m->gen_fv[k++] = RV(rings, j);
    }
#undef RV
    m->pos = m->gen_pos;
    m->fs = m->gen_fs;
    m->fv = m->gen_fv;
    finish_mesh(m);
}

/* An open half disc: boundary vertex 0 with k faces (triangles), two rings
 * of quads around it. k = CCS_FAN_CAP is the largest fan a build accepts. */
static void gen_fan(tmesh *m, int k) {
    int r, j, f = 0, c = 0, rings = 2, w = k + 1;
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "generated_fan%d", k);
    m->nv = 1 + rings * w;
    m->nf = k * rings;
    m->gen_pos = (double *)malloc(sizeof(double) * 3 * (size_t)m->nv);
    m->gen_fs = (int *)malloc(sizeof(int) * (size_t)m->nf);
    m->gen_fv = (int *)malloc(sizeof(int) * 4 * (size_t)m->nf);
#define FV(r_, j_) (1 + ((r_) - 1) * w + (j_))
    m->gen_pos[0] = m->gen_pos[1] = m->gen_pos[2] = 0;
    for (r = 1; r <= rings; ++r)
        for (j = 0; j <= k; ++j) {
            double a = 3.14159265358979323846 * j / k;
            double *p = m->gen_pos + 3 * FV(r, j);
            p[0] = r * cos(a);
            p[1] = r * sin(a);
            p[2] = 0.3 * r * sin(3 * a);
        }
    for (j = 0; j < k; ++j) {
        m->gen_fs[f++] = 3;
        m->gen_fv[c++] = 0; m->gen_fv[c++] = FV(1, j); m->gen_fv[c++] = FV(1, j + 1);
    }
    for (r = 1; r < rings; ++r)
        for (j = 0; j < k; ++j) {
            m->gen_fs[f++] = 4;
            m->gen_fv[c++] = FV(r, j + 1); m->gen_fv[c++] = FV(r, j);
            m->gen_fv[c++] = FV(r + 1, j); m->gen_fv[c++] = FV(r + 1, j + 1);
        }
#undef FV
    m->nf = f;
    m->pos = m->gen_pos;
    m->fs = m->gen_fs;
    m->fv = m->gen_fv;
    finish_mesh(m);
}

static void free_mesh(tmesh *m) {
    if (m->has_obj) ccs_obj_free(&m->obj);
    free(m->gen_pos);
    free(m->gen_fs);
    free(m->gen_fv);
    free(m->used);
}

/* ---- memory helpers ------------------------------------------------------ */

static void fill_garbage(void *p, size_t n, uint64_t seed) {
    unsigned char *c = (unsigned char *)p;
    size_t i;
    uint64_t s = seed * 6364136223846793005ULL + 1442695040888963407ULL, w;
    for (i = 0; i + 8 <= n; i += 8) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        w = s ^ (s >> 29);
        memcpy(c + i, &w, 8);
    }
    for (; i < n; ++i) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        c[i] = (unsigned char)(s >> 56);
    }
}

static void set_guard(unsigned char *p) {
    if (GUARD_ALLOC) memset(p, GUARD_BYTE, GUARD);
}

static int guard_ok(const unsigned char *p) {
    int i;
    if (!GUARD_ALLOC) return 1;
    for (i = 0; i < GUARD; ++i) if (p[i] != GUARD_BYTE) return 0;
    return 1;
}

/* 16-aligned block of n bytes plus a guard after it. */
static unsigned char *block(size_t n, uint64_t seed) {
    unsigned char *p = (unsigned char *)malloc(n + GUARD_ALLOC + (n + GUARD_ALLOC == 0));
    if (!p) { fprintf(stderr, "out of memory\n"); exit(2); }
    fill_garbage(p, n, seed);
    set_guard(p + n);
    return p;
}

/* ---- samples and evaluation ---------------------------------------------- */

typedef struct sset {
    int n;
    ccs_sample s[SMAX];
    int ng;
    int gf[NG];
} sset;

static int rand_face(tu_rng *r, int nptex) { return (int)(tu_next(r) % (uint64_t)nptex); }

static void make_samples(sset *ss, int nptex, tu_rng *r) {
    int n = 0, i, nc;
    for (i = 0; i < 150; ++i) {  /* random */
        ss->s[n].face = rand_face(r, nptex);
        ss->s[n].u = tu_uniform(r);
        ss->s[n].v = tu_uniform(r);
        ++n;
    }
    nc = nptex < 48 ? nptex : 48;  /* exactly at (0,0) */
    for (i = 0; i < nc; ++i) {
        ss->s[n].face = (int)((long long)i * nptex / nc);
        ss->s[n].u = ss->s[n].v = 0;
        ++n;
    }
    for (i = 0; i < 40; ++i) {  /* within 2^-40 of (0,0) */
        ss->s[n].face = rand_face(r, nptex);
        ss->s[n].u = ldexp(tu_uniform(r), -40);
        ss->s[n].v = ldexp(tu_uniform(r), -40);
        if (i % 5 == 0) ss->s[n].v = 0;
        if (i % 5 == 1) ss->s[n].u = 0;
        ++n;
    }
    for (i = 0; i < 24; ++i) {  /* within 2^-40 of the other corners */
        int c = i % 3 + 1;
        double a = ldexp(tu_uniform(r), -40), b = ldexp(tu_uniform(r), -40);
        ss->s[n].face = rand_face(r, nptex);
        ss->s[n].u = (c == 1 || c == 2) ? 1 - a : a;
        ss->s[n].v = (c >= 2) ? 1 - b : b;
        ++n;
    }
    for (i = 0; i < 12; ++i) {  /* the other exact corners */
        int c = i % 3;
        ss->s[n].face = rand_face(r, nptex);
        ss->s[n].u = c == 2 ? 0 : 1;
        ss->s[n].v = c == 0 ? 0 : 1;
        ++n;
    }
    for (i = 0; i < 50; ++i) {  /* every level towards (0,0) */
        double t = ldexp(1.0, -(i + 1)) * tu_range(r, 0.5, 1), w = t * tu_uniform(r);
        ss->s[n].face = rand_face(r, nptex);
        ss->s[n].u = (i & 1) ? w : t;
        ss->s[n].v = (i & 1) ? t : w;
        ++n;
    }
    for (i = 0; i < 20; ++i) {  /* on the edges */
        double w = tu_uniform(r);
        ss->s[n].face = rand_face(r, nptex);
        switch (i % 4) {
        case 0: ss->s[n].u = w; ss->s[n].v = 0; break;
        case 1: ss->s[n].u = 1; ss->s[n].v = w; break;
        case 2: ss->s[n].u = w; ss->s[n].v = 1; break;
        default: ss->s[n].u = 0; ss->s[n].v = w; break;
        }
        ++n;
    }
    ss->n = n;
    ss->ng = NG;
    ss->gf[0] = 0;
    ss->gf[1] = nptex - 1;
    ss->gf[2] = rand_face(r, nptex);
}

typedef struct ebuf {
    int st_eval, st_curv, st_bad1, st_bad2, ptex, iso;
    long long bad1_sample, bad2_sample;
    int bad1_face;
    double out[7][3 * SMAX];
    unsigned char flags[SMAX];
    double K[SMAX], H[SMAX];
    int st_grid[NG];
    double gout[NG][7][3 * GPTS];
    unsigned char gflags[NG][GPTS];
} ebuf;

static void eval_all(const ccs_surface *s, const sset *ss, ebuf *eb) {
    ccs_outputs o;
    ccs_error err;
    ccs_sample bad[8];
    double badP[3 * 8];
    int g, k, nb;
    memset(eb, 0xA5, sizeof *eb);
    o.P = eb->out[0]; o.Su = eb->out[1]; o.Sv = eb->out[2]; o.Suu = eb->out[3];
    o.Suv = eb->out[4]; o.Svv = eb->out[5]; o.N = eb->out[6]; o.flags = eb->flags;
    eb->st_eval = (int)ccs_surface_evaluate(s, ss->s, (size_t)ss->n, &o, &err);
    eb->st_curv = (int)ccs_surface_curvature(s, ss->s, (size_t)ss->n, eb->K, eb->H, &err);
    for (g = 0; g < ss->ng; ++g) {
        ccs_outputs go;
        go.P = eb->gout[g][0]; go.Su = eb->gout[g][1]; go.Sv = eb->gout[g][2];
        go.Suu = eb->gout[g][3]; go.Suv = eb->gout[g][4]; go.Svv = eb->gout[g][5];
        go.N = eb->gout[g][6]; go.flags = eb->gflags[g];
        eb->st_grid[g] = (int)ccs_surface_evaluate_grid(s, ss->gf[g], GRES, &go, &err);
    }
    /* error reports: a face out of range, a u out of range */
    nb = ss->n < 8 ? ss->n : 8;
    for (k = 0; k < nb; ++k) bad[k] = ss->s[k];
    eb->ptex = ccs_surface_ptex_face_count(s);
    eb->iso = ccs_surface_isolation_level(s);
    bad[nb - 1].face = eb->ptex;
    memset(&err, 0, sizeof err);
    o.P = badP; o.Su = o.Sv = o.Suu = o.Suv = o.Svv = o.N = NULL; o.flags = NULL;
    eb->st_bad1 = (int)ccs_surface_evaluate(s, bad, (size_t)nb, &o, &err);
    eb->bad1_sample = err.sample;
    eb->bad1_face = err.face;
    bad[nb - 1] = ss->s[0];
    bad[0].u = 1.5;
    memset(&err, 0, sizeof err);
    eb->st_bad2 = (int)ccs_surface_evaluate(s, bad, (size_t)nb, &o, &err);
    eb->bad2_sample = err.sample;
}

static void fmt3(char *b, size_t n, const double *p) {
    snprintf(b, n, "(%.17g %.17g %.17g)", p[0], p[1], p[2]);
}

/* Compares two evaluations; one failed check per comparison naming the first
 * difference. Returns the number of differing items. */
static int cmp_ebuf(const ebuf *a, const ebuf *b, const sset *ss, const char *ctx) {
    int nd = 0, i, k, g;
    char first[600] = "", x[120], y[120];
#define NOTE(...) do { if (!nd++) snprintf(first, sizeof first, __VA_ARGS__); } while (0)
    if (a->st_eval != b->st_eval) NOTE("evaluate status %d vs %d", a->st_eval, b->st_eval);
    if (a->st_curv != b->st_curv) NOTE("curvature status %d vs %d", a->st_curv, b->st_curv);
    if (a->ptex != b->ptex) NOTE("ptex face count %d vs %d", a->ptex, b->ptex);
    if (a->iso != b->iso) NOTE("isolation level %d vs %d", a->iso, b->iso);
    if (a->st_bad1 != b->st_bad1 || a->bad1_sample != b->bad1_sample || a->bad1_face != b->bad1_face)
        NOTE("face-out-of-range report: status %d sample %lld face %d vs status %d sample %lld face %d",
             a->st_bad1, a->bad1_sample, a->bad1_face, b->st_bad1, b->bad1_sample, b->bad1_face);
    if (a->st_bad2 != b->st_bad2 || a->bad2_sample != b->bad2_sample)
        NOTE("uv-out-of-range report: status %d sample %lld vs status %d sample %lld",
             a->st_bad2, a->bad2_sample, b->st_bad2, b->bad2_sample);
    for (i = 0; i < ss->n; ++i) {
        const ccs_sample *q = &ss->s[i];
        for (k = 0; k < 7; ++k)
            if (memcmp(a->out[k] + 3 * i, b->out[k] + 3 * i, 3 * sizeof(double))) {
                fmt3(x, sizeof x, a->out[k] + 3 * i);
                fmt3(y, sizeof y, b->out[k] + 3 * i);
                NOTE("%s at sample %d (face %d, u %.17g, v %.17g): %s vs %s", out_names[k], i, q->face,
                     q->u, q->v, x, y);
            }
        if (a->flags[i] != b->flags[i])
            NOTE("flags at sample %d (face %d, u %.17g, v %.17g): %u vs %u", i, q->face, q->u, q->v,
                 a->flags[i], b->flags[i]);
        if (memcmp(&a->K[i], &b->K[i], sizeof(double)) || memcmp(&a->H[i], &b->H[i], sizeof(double)))
            NOTE("curvature at sample %d (face %d, u %.17g, v %.17g): K %.17g H %.17g vs K %.17g H %.17g", i,
                 q->face, q->u, q->v, a->K[i], a->H[i], b->K[i], b->H[i]);
    }
    for (g = 0; g < ss->ng; ++g) {
        if (a->st_grid[g] != b->st_grid[g]) NOTE("grid of face %d: status %d vs %d", ss->gf[g], a->st_grid[g], b->st_grid[g]);
        for (i = 0; i < GPTS; ++i) {
            for (k = 0; k < 7; ++k)
                if (memcmp(a->gout[g][k] + 3 * i, b->gout[g][k] + 3 * i, 3 * sizeof(double))) {
                    fmt3(x, sizeof x, a->gout[g][k] + 3 * i);
                    fmt3(y, sizeof y, b->gout[g][k] + 3 * i);
                    NOTE("grid face %d point %d (u %d/%d, v %d/%d): %s %s vs %s", ss->gf[g], i, i % (GRES + 1),
                         GRES, i / (GRES + 1), GRES, out_names[k], x, y);
                }
            if (a->gflags[g][i] != b->gflags[g][i])
                NOTE("grid face %d point %d flags %u vs %u", ss->gf[g], i, a->gflags[g][i], b->gflags[g][i]);
        }
    }
#undef NOTE
    CHECK_MSG(nd == 0, "%s: %d difference(s); first: %s", ctx, nd, first);
    return nd;
}

/* The ptex map of two surfaces. */
static void cmp_meta(const ccs_surface *a, const ccs_surface *b, int nf, const char *ctx) {
    int n = ccs_surface_ptex_face_count(a), p, bad = 0;
    if (n != ccs_surface_ptex_face_count(b)) { CHECK_MSG(0, "%s: ptex counts differ", ctx); return; }
    for (p = -1; p <= n; ++p)
        if (ccs_surface_ptex_base_face(a, p) != ccs_surface_ptex_base_face(b, p)) ++bad;
    for (p = -1; p <= nf; ++p)
        if (ccs_surface_ptex_first(a, p) != ccs_surface_ptex_first(b, p)) ++bad;
    CHECK_MSG(bad == 0, "%s: %d ptex map entries differ (ccs_surface_ptex_base_face/_first)", ctx, bad);
}

/* ---- topology and surfaces ----------------------------------------------- */

typedef struct topo {
    unsigned char *mem;
    size_t tbytes, sbytes, scratch;
    ccs_topology *t;
} topo;

/* Measures and builds a topology from copies of the mesh arrays (scribbled
 * and freed afterwards: the mesh is read during the build only), positions
 * NULL, exact scratch and exact bytes, guard bytes after both. */
static ccs_status make_topology(const ccs_mesh *m, const ccs_scheme *sc, topo *out, ccs_error *err,
                                const char *ctx) {
    ccs_mesh mc = *m;
    int nidx = 0, i;
    int *fs, *fv, *cv = NULL;
    unsigned char *scr;
    size_t sb, tb = 0, ssb = 0;
    ccs_status st;
    memset(out, 0, sizeof *out);
    for (i = 0; i < m->face_count; ++i) nidx += m->face_sizes[i];
    fs = (int *)malloc(sizeof(int) * (size_t)(m->face_count + 1));
    fv = (int *)malloc(sizeof(int) * (size_t)(nidx + 1));
    memcpy(fs, m->face_sizes, sizeof(int) * (size_t)m->face_count);
    memcpy(fv, m->face_vertices, sizeof(int) * (size_t)nidx);
    if (m->corner_count > 0) {
        cv = (int *)malloc(sizeof(int) * (size_t)m->corner_count);
        memcpy(cv, m->corner_vertices, sizeof(int) * (size_t)m->corner_count);
    }
    mc.face_sizes = fs;
    mc.face_vertices = fv;
    mc.corner_vertices = cv;
    mc.positions = NULL;
    mc.position_stride = 0;
    sb = ccs_topology_scratch_bytes(&mc);
    CHECK_MSG(sb > 0, "%s: ccs_topology_scratch_bytes = 0 for valid counts", ctx);
    out->scratch = sb;
    scr = block(sb, 11);
    st = ccs_topology_measure(&mc, sc, scr, sb, &tb, &ssb, err);
    CHECK_MSG(guard_ok(scr + sb), "%s: ccs_topology_measure wrote past the %zu scratch bytes", ctx, sb);
    if (st == ccs_status_ok) {
        CHECK_MSG(tb > 0 && ssb > 0, "%s: measured topology %zu surface %zu bytes", ctx, tb, ssb);
        out->tbytes = tb;
        out->sbytes = ssb;
        out->mem = block(tb, 12);
        fill_garbage(scr, sb, 13);
        st = ccs_topology_build(&mc, sc, out->mem, tb, scr, sb, &out->t, err);
        CHECK_MSG(st == ccs_status_ok, "%s: ccs_topology_build into the measured %zu bytes: %s (%s)", ctx, tb,
                  ccs_status_string(st), err->message);
        CHECK_MSG(guard_ok(out->mem + tb), "%s: ccs_topology_build wrote past the %zu measured bytes", ctx, tb);
        CHECK_MSG(guard_ok(scr + sb), "%s: ccs_topology_build wrote past the %zu scratch bytes", ctx, sb);
        if (st == ccs_status_ok) {
            CHECK_MSG((void *)out->t == (void *)out->mem, "%s: topology does not start at memory", ctx);
            CHECK_MSG(ccs_topology_bytes(out->t) == tb, "%s: ccs_topology_bytes %zu != measured %zu", ctx,
                      ccs_topology_bytes(out->t), tb);
            CHECK_MSG(ccs_topology_vertex_count(out->t) == m->vertex_count,
                      "%s: ccs_topology_vertex_count %d != mesh vertex_count %d", ctx,
                      ccs_topology_vertex_count(out->t), m->vertex_count);
            CHECK_MSG(ccs_topology_at(out->mem) == out->t, "%s: ccs_topology_at(memory) != topology", ctx);
        } else {
            out->t = NULL;
        }
    }
    fill_garbage(scr, sb, 14);
    free(scr);
    fill_garbage(fs, sizeof(int) * (size_t)m->face_count, 15);
    fill_garbage(fv, sizeof(int) * (size_t)nidx, 16);
    if (cv) fill_garbage(cv, sizeof(int) * (size_t)m->corner_count, 17);
    free(fs);
    free(fv);
    free(cv);
    return st;
}

static void free_topology(topo *t) { free(t->mem); t->mem = NULL; t->t = NULL; }

typedef struct built { void *mem; ccs_surface *s; ccs_status st; ccs_error err; } built;

static void build_surface(const ccs_mesh *m, const ccs_scheme *sc, built *b) {
    size_t bytes = 0;
    memset(b, 0, sizeof *b);
    b->st = ccs_surface_memory_bound(m, sc, &bytes);
    if (b->st != ccs_status_ok) { b->err.status = b->st; return; }
    b->mem = malloc(bytes ? bytes : 8);
    b->st = ccs_surface_build(m, sc, b->mem, bytes, &b->s, &b->err);
    if (b->st != ccs_status_ok) b->s = NULL;
}

static void free_built(built *b) { free(b->mem); b->mem = NULL; b->s = NULL; }

enum { K_UPD = 0, K_UPDF = 1, K_BEG = 2, K_BEGF = 3 };

/* One update of any kind; begin kinds then run `parts` parts from the last
 * one to the first (parts = 0: none). */
static ccs_status call_update(int kind, const ccs_topology *t, const void *pos, size_t stride, void *mem,
                              size_t bytes, ccs_surface **s, ccs_error *err, int parts) {
    ccs_status st;
    int p;
    switch (kind) {
    case K_UPD: return ccs_surface_update(t, (const double *)pos, stride, mem, bytes, s, err);
    case K_UPDF: return ccs_surface_updatef(t, (const float *)pos, stride, mem, bytes, s, err);
    case K_BEG: st = ccs_surface_update_begin(t, (const double *)pos, stride, mem, bytes, s, err); break;
    default: st = ccs_surface_update_beginf(t, (const float *)pos, stride, mem, bytes, s, err); break;
    }
    if (st == ccs_status_ok)
        for (p = parts - 1; p >= 0; --p) ccs_surface_update_part(t, *s, p, parts);
    return st;
}

static const char *kind_name(int kind) {
    static const char *const n[4] = {"ccs_surface_update", "ccs_surface_updatef", "ccs_surface_update_begin",
                                     "ccs_surface_update_beginf"};
    return n[kind];
}

/* An update into `mem` (sbytes + guard) that must succeed; checks the
 * guard, *out_surface == mem and ccs_surface_at. */
static ccs_surface *good_update(int kind, const topo *tp, const void *pos, size_t stride, unsigned char *mem,
                                int parts, const char *ctx) {
    ccs_surface *s = NULL;
    ccs_error err;
    ccs_status st;
    memset(&err, 0, sizeof err);
    set_guard(mem + tp->sbytes);
    st = call_update(kind, tp->t, pos, stride, mem, tp->sbytes, &s, &err, parts);
    CHECK_MSG(st == ccs_status_ok, "%s: %s (stride %zu, parts %d) into the measured %zu bytes: %s (%s)", ctx,
              kind_name(kind), stride, parts, tp->sbytes, ccs_status_string(st), err.message);
    CHECK_MSG(guard_ok(mem + tp->sbytes), "%s: %s wrote past the measured %zu surface bytes", ctx,
              kind_name(kind), tp->sbytes);
    if (st != ccs_status_ok) return NULL;
    CHECK_MSG((void *)s == (void *)mem, "%s: %s: *out_surface != memory", ctx, kind_name(kind));
    if ((kind == K_BEG || kind == K_BEGF) && parts == 0) return s;  /* not usable yet */
    CHECK_MSG(ccs_surface_at(mem) == s, "%s: ccs_surface_at(memory) != updated surface", ctx);
    CHECK_MSG(ccs_surface_bytes(s) > 0 && ccs_surface_bytes(s) <= tp->sbytes,
              "%s: ccs_surface_bytes %zu of an updated surface, measured %zu", ctx, ccs_surface_bytes(s),
              tp->sbytes);
    CHECK_MSG(ccs_surface_ptex_face_count(s) == ccs_topology_ptex_face_count(tp->t),
              "%s: ccs_surface_ptex_face_count %d != ccs_topology_ptex_face_count %d", ctx,
              ccs_surface_ptex_face_count(s), ccs_topology_ptex_face_count(tp->t));
    return s;
}

/* ---- threads ------------------------------------------------------------- */

typedef struct gate { pthread_mutex_t mu; pthread_cond_t cv; int open; } gate;

static void gate_init(gate *g) {
    pthread_mutex_init(&g->mu, NULL);
    pthread_cond_init(&g->cv, NULL);
    g->open = 0;
}
static void gate_wait(gate *g) {
    pthread_mutex_lock(&g->mu);
    while (!g->open) pthread_cond_wait(&g->cv, &g->mu);
    pthread_mutex_unlock(&g->mu);
}
static void gate_open(gate *g) {
    pthread_mutex_lock(&g->mu);
    g->open = 1;
    pthread_cond_broadcast(&g->cv);
    pthread_mutex_unlock(&g->mu);
}
static void gate_destroy(gate *g) {
    pthread_mutex_destroy(&g->mu);
    pthread_cond_destroy(&g->cv);
}

typedef struct part_job {
    const ccs_topology *t;
    ccs_surface *s;
    int first, step, parts;
    gate *g;
} part_job;

static void *part_main(void *arg) {
    part_job *j = (part_job *)arg;
    int k;
    gate_wait(j->g);
    /* descending, so that threads do not run in part order */
    for (k = j->first + ((j->parts - 1 - j->first) / j->step) * j->step; k >= j->first; k -= j->step)
        ccs_surface_update_part(j->t, j->s, k, j->parts);
    return NULL;
}

/* Parts 0..parts-1 of a begun update run by `nthreads` threads at once
 * (thread i: parts i, i + nthreads, ...). Returns 0 on success. */
static int run_parts_threads(const ccs_topology *t, ccs_surface *s, int nthreads, int parts) {
    pthread_t th[16];
    part_job jobs[16];
    gate g;
    int i, made = 0, rc = 0;
    gate_init(&g);
    for (i = 0; i < nthreads; ++i) {
        jobs[i].t = t; jobs[i].s = s; jobs[i].first = i; jobs[i].step = nthreads;
        jobs[i].parts = parts; jobs[i].g = &g;
        if (pthread_create(&th[i], NULL, part_main, &jobs[i]) != 0) { rc = 1; break; }
        ++made;
    }
    gate_open(&g);
    for (i = 0; i < made; ++i) pthread_join(th[i], NULL);
    gate_destroy(&g);
    return rc;
}

/* ---- per-mesh statistics ------------------------------------------------- */

typedef struct mstats {
    int configs_ok, configs_rejected;
    ccs_status reject_status;
    size_t tbytes, sbytes, built_bytes;  /* paper rule, edge_and_corner, no corners */
    int have_bytes, ptex;
    int failures;
} mstats;

static const ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 1}, {ccs_rule_paper, CCS_DELTA_DEFAULT},
                                      {ccs_rule_tuned, 0}};
static const char *const scheme_names[3] = {"cc", "paper", "tuned"};
static const char *const bnames[2] = {"edge_and_corner", "edge_only"};

static void perturb(const tmesh *tm, tu_rng *r, double amp, double *out) {
    int i;
    for (i = 0; i < 3 * tm->nv; ++i) out[i] = tm->pos[i] + amp * tm->extent * tu_range(r, -1, 1);
}

/* Random used vertex (or -1). */
static int pick_used(const tmesh *tm, tu_rng *r) {
    int tries;
    for (tries = 0; tries < 1000; ++tries) {
        int v = (int)(tu_next(r) % (uint64_t)tm->nv);
        if (tm->used[v]) return v;
    }
    return -1;
}

/* Same element in two error reports. */
static int same_element(const ccs_error *a, const ccs_error *b) {
    return a->face == b->face && a->vertex == b->vertex && a->edge_v0 == b->edge_v0 && a->edge_v1 == b->edge_v1;
}

/* ---- part 4 and 5 for one configuration --------------------------------- */

static void check_rejections(const tmesh *tm, const topo *tp, const double *pos, const ebuf *ref,
                             const sset *ss, tu_rng *r, const char *ctx) {
    unsigned char *mem = block(tp->sbytes, 21), *snap, *blk;
    ccs_surface *s, *dummy;
    ccs_error err;
    ccs_status st;
    double *bad = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    float *badf = (float *)malloc(sizeof(float) * 3 * (size_t)tm->nv);
    static ebuf eb;
    int vx[4], nvx = 0, vi, kind, kindv, i, unused = -1;
    char c2[300];

    s = good_update(K_UPD, tp, pos, 0, mem, 0, ctx);
    if (!s) { free(mem); free(bad); free(badf); return; }
    snap = (unsigned char *)malloc(tp->sbytes);
    memcpy(snap, mem, tp->sbytes);

    vx[nvx++] = pick_used(tm, r);
    vx[nvx++] = 0;
    vx[nvx++] = tm->nv - 1;
    for (i = 0; i < tm->nv; ++i) if (!tm->used[i]) { unused = i; break; }
    if (unused >= 0) vx[nvx++] = unused;
    for (vi = 0; vi < nvx; ++vi) {
        int v = vx[vi];
        if (v < 0) continue;
        for (kindv = 0; kindv < 3; ++kindv) {   /* NaN, +Inf, -Inf */
            int c = (int)(tu_next(r) % 3);
            double val = kindv == 0 ? NAN : kindv == 1 ? INFINITY : -INFINITY;
            memcpy(bad, pos, sizeof(double) * 3 * (size_t)tm->nv);
            bad[3 * v + c] = val;
            for (i = 0; i < 3 * tm->nv; ++i) badf[i] = (float)bad[i];
            for (kind = 0; kind < 4; ++kind) {
                const void *p = (kind & 1) ? (const void *)badf : (const void *)bad;
                memset(&err, 0, sizeof err);
                err.vertex = -7;
                dummy = NULL;
                st = call_update(kind, tp->t, p, 0, mem, tp->sbytes, &dummy, &err, 0);
                snprintf(c2, sizeof c2, "%s: %s with %s at vertex %d coordinate %d%s", ctx, kind_name(kind),
                         kindv == 0 ? "NaN" : kindv == 1 ? "+Inf" : "-Inf", v, c,
                         v == unused ? " (a vertex in no face)" : "");
                CHECK_MSG(st == ccs_status_non_finite_coordinate, "%s: status %s", c2, ccs_status_string(st));
                CHECK_MSG(err.status == st, "%s: err.status %d != returned %d", c2, (int)err.status, (int)st);
                CHECK_MSG(err.vertex == v, "%s: err.vertex %d", c2, err.vertex);
                CHECK_MSG(memcmp(mem, snap, tp->sbytes) == 0, "%s: memory holding a surface changed", c2);
                if (memcmp(mem, snap, tp->sbytes)) memcpy(mem, snap, tp->sbytes);
            }
        }
    }
    /* err NULL */
    memcpy(bad, pos, sizeof(double) * 3 * (size_t)tm->nv);
    bad[3 * vx[1] + 1] = NAN;
    st = ccs_surface_update(tp->t, bad, 0, mem, tp->sbytes, &dummy, NULL);
    CHECK_MSG(st == ccs_status_non_finite_coordinate, "%s: NaN update with err NULL: %s", ctx, ccs_status_string(st));
    CHECK_MSG(memcmp(mem, snap, tp->sbytes) == 0, "%s: NaN update with err NULL changed memory", ctx);
    /* NaN in a strided array, whose padding also holds NaN */
    {
        typedef struct dvert { double w; double xyz[3]; double pad; } dvert;
        dvert *dv = (dvert *)malloc(sizeof(dvert) * (size_t)tm->nv);
        int v = vx[0] >= 0 ? vx[0] : 0;
        for (i = 0; i < tm->nv; ++i) {
            dv[i].w = NAN; dv[i].pad = NAN;
            memcpy(dv[i].xyz, pos + 3 * i, sizeof dv[i].xyz);
        }
        dv[v].xyz[2] = INFINITY;
        memset(&err, 0, sizeof err);
        st = ccs_surface_update(tp->t, dv[0].xyz, sizeof(dvert), mem, tp->sbytes, &dummy, &err);
        CHECK_MSG(st == ccs_status_non_finite_coordinate && err.vertex == v,
                  "%s: Inf at vertex %d, stride %zu: status %s vertex %d", ctx, v, sizeof(dvert),
                  ccs_status_string(st), err.vertex);
        CHECK_MSG(memcmp(mem, snap, tp->sbytes) == 0, "%s: strided Inf update changed memory", ctx);
        free(dv);
    }
    /* a NaN into memory holding no surface: memory unchanged too (begin) */
    blk = block(tp->sbytes, 22);
    {
        unsigned char *snap2 = (unsigned char *)malloc(tp->sbytes);
        memcpy(snap2, blk, tp->sbytes);
        memcpy(bad, pos, sizeof(double) * 3 * (size_t)tm->nv);
        bad[3 * (tm->nv - 1)] = NAN;
        st = ccs_surface_update_begin(tp->t, bad, 0, blk, tp->sbytes, &dummy, &err);
        CHECK_MSG(st == ccs_status_non_finite_coordinate, "%s: begin with NaN into fresh memory: %s", ctx,
                  ccs_status_string(st));
        CHECK_MSG(memcmp(blk, snap2, tp->sbytes) == 0, "%s: failed begin changed fresh memory", ctx);
        free(snap2);
    }
    free(blk);

    /* the old surface still evaluates as before */
    eval_all(s, ss, &eb);
    snprintf(c2, sizeof c2, "%s: surface after rejected NaN/Inf updates vs fresh build", ctx);
    cmp_ebuf(ref, &eb, ss, c2);

    /* part 5: too small, misaligned, NULL */
    for (kind = 0; kind < 4; ++kind) {
        const void *p = (kind & 1) ? (const void *)badf : (const void *)pos;
        size_t sizes[3];
        int si;
        for (i = 0; i < 3 * tm->nv; ++i) badf[i] = (float)pos[i];
        sizes[0] = tp->sbytes - 1;
        sizes[1] = tp->sbytes - 8;
        sizes[2] = ccs_surface_bytes(s) < tp->sbytes ? ccs_surface_bytes(s) : 0;
        for (si = 0; si < 3; ++si) {
            memset(&err, 0, sizeof err);
            st = call_update(kind, tp->t, p, 0, mem, sizes[si], &dummy, &err, 0);
            snprintf(c2, sizeof c2, "%s: %s into %zu bytes (measured %zu)", ctx, kind_name(kind), sizes[si],
                     tp->sbytes);
            CHECK_MSG(st == ccs_status_workspace_too_small, "%s: %s", c2, ccs_status_string(st));
            CHECK_MSG(err.bytes_needed == tp->sbytes, "%s: err.bytes_needed %zu", c2, err.bytes_needed);
            CHECK_MSG(memcmp(mem, snap, tp->sbytes) == 0, "%s: memory changed", c2);
            if (memcmp(mem, snap, tp->sbytes)) memcpy(mem, snap, tp->sbytes);
        }
        /* misaligned */
        blk = block(tp->sbytes + 8, 23);
        st = call_update(kind, tp->t, p, 0, blk + 4, tp->sbytes, &dummy, &err, 0);
        CHECK_MSG(st == ccs_status_invalid_argument, "%s: %s into memory at 4 mod 8: %s", ctx, kind_name(kind),
                  ccs_status_string(st));
        free(blk);
        /* NULL arguments */
        st = call_update(kind, NULL, p, 0, mem, tp->sbytes, &dummy, &err, 0);
        CHECK_MSG(st == ccs_status_invalid_argument, "%s: %s with topology NULL: %s", ctx, kind_name(kind),
                  ccs_status_string(st));
        st = call_update(kind, tp->t, NULL, 0, mem, tp->sbytes, &dummy, &err, 0);
        CHECK_MSG(st == ccs_status_invalid_argument, "%s: %s with positions NULL: %s", ctx, kind_name(kind),
                  ccs_status_string(st));
        st = call_update(kind, tp->t, p, 0, NULL, tp->sbytes, &dummy, &err, 0);
        CHECK_MSG(st == ccs_status_invalid_argument, "%s: %s with memory NULL: %s", ctx, kind_name(kind),
                  ccs_status_string(st));
        CHECK_MSG(memcmp(mem, snap, tp->sbytes) == 0, "%s: %s: rejected calls changed memory", ctx, kind_name(kind));
    }
    /* a topology that is not one; a surface that is not a topology */
    {
        unsigned char *g = block(tp->tbytes, 24);
        CHECK_MSG(ccs_topology_at(g) == NULL, "%s: ccs_topology_at(garbage) != NULL", ctx);
        CHECK_MSG(ccs_topology_at(mem) == NULL, "%s: ccs_topology_at(a surface) != NULL", ctx);
        CHECK_MSG(ccs_surface_at(tp->mem) == NULL, "%s: ccs_surface_at(a topology) != NULL", ctx);
        free(g);
    }
    free(snap);
    free(mem);
    free(bad);
    free(badf);
}

/* Topology build with too little memory or scratch, misaligned memory. */
static void check_topology_memory(const ccs_mesh *m, const ccs_scheme *sc, const topo *tp, const sset *ss,
                                  const double *pos, const ebuf *ref, const char *ctx) {
    ccs_mesh mc = *m;
    unsigned char *scr = block(tp->scratch, 31), *mem = block(tp->tbytes + 256, 32), *smem;
    ccs_topology *t = NULL;
    ccs_error err;
    ccs_status st;
    size_t tb = 0, sb = 0, sizes[2];
    int i;
    static ebuf eb;
    char c2[300];
    mc.positions = NULL;
    sizes[0] = tp->tbytes - 1;
    sizes[1] = tp->tbytes - 8;
    for (i = 0; i < 2; ++i) {
        memset(&err, 0, sizeof err);
        st = ccs_topology_build(&mc, sc, mem, sizes[i], scr, tp->scratch, &t, &err);
        snprintf(c2, sizeof c2, "%s: ccs_topology_build into %zu bytes (measured %zu)", ctx, sizes[i], tp->tbytes);
        CHECK_MSG(st == ccs_status_workspace_too_small, "%s: %s", c2, ccs_status_string(st));
        CHECK_MSG(err.bytes_needed == tp->tbytes, "%s: err.bytes_needed %zu", c2, err.bytes_needed);
    }
    {
        double smallbuf[(16 + GUARD) / 8];
        unsigned char *small = (unsigned char *)smallbuf;
        set_guard(small + 16);
        st = ccs_topology_build(&mc, sc, mem, tp->tbytes, small, 16, &t, &err);
        CHECK_MSG(st == ccs_status_workspace_too_small, "%s: ccs_topology_build with 16 scratch bytes: %s", ctx,
                  ccs_status_string(st));
        st = ccs_topology_measure(&mc, sc, small, 16, &tb, &sb, &err);
        CHECK_MSG(st == ccs_status_workspace_too_small, "%s: ccs_topology_measure with 16 scratch bytes: %s", ctx,
                  ccs_status_string(st));
        CHECK_MSG(guard_ok(small + 16), "%s: 16 scratch bytes overrun", ctx);
    }
    {
        /* The scratch a measure names from ccs_surface_analysis_bytes
         * (its level 0 then exists) is enough for it and the build, and no
         * more than ccs_topology_scratch_bytes. */
        size_t a = ccs_surface_analysis_bytes(&mc);
        memset(&err, 0, sizeof err);
        st = ccs_topology_measure(&mc, sc, scr, a, &tb, &sb, &err);
        if (st == ccs_status_workspace_too_small) {
            size_t need = err.bytes_needed;
            CHECK_MSG(need > a && need <= tp->scratch, "%s: measure in %zu scratch bytes names %zu (bound %zu)", ctx, a,
                      need, tp->scratch);
            if (need <= tp->scratch) {
                set_guard(scr + need);
                st = ccs_topology_measure(&mc, sc, scr, need, &tb, &sb, &err);
                CHECK_MSG(st == ccs_status_ok && tb == tp->tbytes, "%s: measure in the %zu named bytes: %s", ctx, need,
                          err.message);
                st = ccs_topology_build(&mc, sc, mem, tp->tbytes, scr, need, &t, &err);
                CHECK_MSG(st == ccs_status_ok, "%s: build in the %zu named scratch bytes: %s", ctx, need, err.message);
                CHECK_MSG(guard_ok(scr + need), "%s: the %zu named scratch bytes overrun", ctx, need);
                set_guard(scr + tp->scratch);
            }
        } else {
            CHECK_MSG(st == ccs_status_ok, "%s: measure in %zu scratch bytes: %s", ctx, a, ccs_status_string(st));
        }
    }
    st = ccs_topology_build(&mc, sc, mem + 4, tp->tbytes, scr, tp->scratch, &t, &err);
    CHECK_MSG(st == ccs_status_invalid_argument, "%s: ccs_topology_build into memory at 4 mod 8: %s", ctx,
              ccs_status_string(st));
    st = ccs_topology_measure(NULL, sc, scr, tp->scratch, &tb, &sb, &err);
    CHECK_MSG(st == ccs_status_invalid_argument, "%s: ccs_topology_measure(NULL mesh): %s", ctx,
              ccs_status_string(st));
    st = ccs_topology_build(&mc, sc, NULL, tp->tbytes, scr, tp->scratch, &t, &err);
    CHECK_MSG(st == ccs_status_invalid_argument, "%s: ccs_topology_build(memory NULL): %s", ctx,
              ccs_status_string(st));
    /* positions are not read: NaN everywhere is no error */
    {
        double *nanpos = (double *)malloc(sizeof(double) * 3 * (size_t)(m->vertex_count + 1));
        for (i = 0; i < 3 * m->vertex_count; ++i) nanpos[i] = NAN;
        mc.positions = nanpos;
        st = ccs_topology_measure(&mc, sc, scr, tp->scratch, &tb, &sb, &err);
        CHECK_MSG(st == ccs_status_ok && tb == tp->tbytes && sb == tp->sbytes,
                  "%s: measure with NaN positions (not to be read): %s", ctx, ccs_status_string(st));
        st = ccs_topology_build(&mc, sc, mem, tp->tbytes, scr, tp->scratch, &t, &err);
        CHECK_MSG(st == ccs_status_ok, "%s: topology build with NaN positions (not to be read): %s", ctx,
                  ccs_status_string(st));
        free(nanpos);
    }
    /* more memory than needed, at 8 mod 16; measure with positions given */
    mc.positions = pos;
    st = ccs_topology_measure(&mc, sc, scr, tp->scratch, &tb, &sb, &err);
    CHECK_MSG(st == ccs_status_ok && tb == tp->tbytes && sb == tp->sbytes,
              "%s: measure with positions: %s, %zu/%zu bytes vs %zu/%zu with positions NULL", ctx,
              ccs_status_string(st), tb, sb, tp->tbytes, tp->sbytes);
    st = ccs_topology_build(&mc, sc, mem + 8, tp->tbytes + 200, scr, tp->scratch, &t, &err);
    CHECK_MSG(st == ccs_status_ok, "%s: ccs_topology_build into more bytes: %s", ctx, ccs_status_string(st));
    if (st == ccs_status_ok) {
        topo t2 = *tp;
        ccs_surface *s;
        CHECK_MSG(ccs_topology_bytes(t) == tp->tbytes, "%s: ccs_topology_bytes %zu after a build into %zu bytes, measured %zu",
                  ctx, ccs_topology_bytes(t), tp->tbytes + 200, tp->tbytes);
        t2.t = t;
        t2.mem = mem + 8;
        smem = block(tp->sbytes, 33);
        s = good_update(K_UPD, &t2, pos, 0, smem, 0, ctx);
        if (s) {
            eval_all(s, ss, &eb);
            snprintf(c2, sizeof c2, "%s: update from a topology built with positions into a larger block", ctx);
            cmp_ebuf(ref, &eb, ss, c2);
        }
        free(smem);
    }
    free(scr);
    free(mem);
}

/* ---- part 1 (+3, 4, 5, 6 and parts in one thread) for one configuration -- */

static void run_config(const tmesh *tm, int mi, int ri, int bmode, int cset, mstats *ms) {
    const ccs_scheme *sc = &schemes[ri];
    tu_rng r;
    int corners[4], ncorners = 0, i, k;
    double *pos = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    double *pos2 = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    ccs_mesh m;
    built b, b2;
    topo tp;
    ccs_error err, err_b;
    ccs_status st;
    size_t tb = 0, sb = 0;
    char ctx[300], c2[400];
    static sset ss;
    static ebuf eb_ref, eb, eb2;
    unsigned char *smem, *tcopy, *tsnap;
    ccs_surface *s;

    r.s = 0x9E3779B97F4A7C15ULL ^ ((uint64_t)(mi + 1) * 1000003u + (uint64_t)ri * 101 + (uint64_t)bmode * 11 + (uint64_t)cset);
    if (cset) {
        int want = 1 + (int)(tu_next(&r) % 3);
        int tries;
        for (tries = 0; tries < 100 && ncorners < want; ++tries) {
            int v = pick_used(tm, &r), dup = 0;
            if (v < 0) break;
            for (k = 0; k < ncorners; ++k) if (corners[k] == v) dup = 1;
            if (!dup) corners[ncorners++] = v;
        }
    }
    snprintf(ctx, sizeof ctx, "%s [%s, %s, corners", tm->name, scheme_names[ri], bnames[bmode]);
    if (!ncorners) snprintf(ctx + strlen(ctx), sizeof ctx - strlen(ctx), " none]");
    for (k = 0; k < ncorners; ++k)
        snprintf(ctx + strlen(ctx), sizeof ctx - strlen(ctx), " %d%s", corners[k], k + 1 == ncorners ? "]" : "");

    perturb(tm, &r, 0.05, pos);
    memset(&m, 0, sizeof m);
    m.vertex_count = tm->nv;
    m.positions = pos;
    m.face_count = tm->nf;
    m.face_sizes = tm->fs;
    m.face_vertices = tm->fv;
    m.boundary = bmode;
    m.corner_count = ncorners;
    m.corner_vertices = ncorners ? corners : NULL;

    build_surface(&m, sc, &b);
    err_b = b.err;

    /* measure with positions NULL: same verdict as the build */
    {
        ccs_mesh mn = m;
        size_t scr_bytes;
        unsigned char *scr;
        mn.positions = NULL;
        scr_bytes = ccs_topology_scratch_bytes(&mn);
        scr = block(scr_bytes ? scr_bytes : 16, 41);
        memset(&err, 0, sizeof err);
        st = ccs_topology_measure(&mn, sc, scr, scr_bytes, &tb, &sb, &err);
        CHECK_MSG(st == b.st, "%s: ccs_topology_measure %s, ccs_surface_build %s (%s)", ctx, ccs_status_string(st),
                  ccs_status_string(b.st), b.err.message);
        if (b.st != ccs_status_ok && st == b.st)
            CHECK_MSG(same_element(&err, &err_b),
                      "%s: measure names face %d vertex %d edge %d-%d, build face %d vertex %d edge %d-%d", ctx,
                      err.face, err.vertex, err.edge_v0, err.edge_v1, err_b.face, err_b.vertex, err_b.edge_v0,
                      err_b.edge_v1);
        if (b.st != ccs_status_ok) {
            /* topology build of a rejected mesh, with plenty of memory */
            size_t big = (size_t)1 << 22;
            unsigned char *tm2 = block(big, 42);
            ccs_topology *t = NULL;
            ccs_status st2;
            memset(&err, 0, sizeof err);
            st2 = ccs_topology_build(&mn, sc, tm2, big, scr, scr_bytes, &t, &err);
            CHECK_MSG(st2 == b.st, "%s: ccs_topology_build %s, ccs_surface_build %s", ctx, ccs_status_string(st2),
                      ccs_status_string(b.st));
            if (st2 == b.st)
                CHECK_MSG(same_element(&err, &err_b), "%s: topology build names face %d vertex %d, build face %d vertex %d",
                          ctx, err.face, err.vertex, err_b.face, err_b.vertex);
            free(tm2);
            free(scr);
            ms->configs_rejected++;
            ms->reject_status = b.st;
            free_built(&b);
            free(pos);
            free(pos2);
            return;
        }
        free(scr);
    }

    st = make_topology(&m, sc, &tp, &err, ctx);
    if (st != ccs_status_ok || !tp.t || (unsigned long long)tp.tbytes > (1ull << 40) ||
        (unsigned long long)tp.sbytes > (1ull << 40)) {
        CHECK_MSG(0, "%s: topology failed: %s", ctx, ccs_status_string(st));
        free_topology(&tp);
        free_built(&b);
        free(pos);
        free(pos2);
        return;
    }
    CHECK_MSG(tp.tbytes == tb && tp.sbytes == sb, "%s: two measures differ", ctx);
    CHECK_MSG(ccs_topology_ptex_face_count(tp.t) == ccs_surface_ptex_face_count(b.s),
              "%s: ccs_topology_ptex_face_count %d, built surface %d", ctx, ccs_topology_ptex_face_count(tp.t),
              ccs_surface_ptex_face_count(b.s));
    tsnap = (unsigned char *)malloc(tp.tbytes);
    memcpy(tsnap, tp.mem, tp.tbytes);

    make_samples(&ss, ccs_surface_ptex_face_count(b.s), &r);
    eval_all(b.s, &ss, &eb_ref);

    /* 1. update into exactly the measured bytes (memory full of garbage) */
    smem = block(tp.sbytes, 43);
    s = good_update(K_UPD, &tp, pos, 0, smem, 0, ctx);
    if (s) {
        eval_all(s, &ss, &eb);
        snprintf(c2, sizeof c2, "%s: update vs build", ctx);
        cmp_ebuf(&eb_ref, &eb, &ss, c2);
        cmp_meta(b.s, s, tm->nf, c2);
    }

    /* a second update into the same memory with other positions, then back */
    perturb(tm, &r, 0.2, pos2);
    m.positions = pos2;
    build_surface(&m, sc, &b2);
    m.positions = pos;
    CHECK_MSG(b2.st == ccs_status_ok, "%s: build of other positions: %s", ctx, ccs_status_string(b2.st));
    if (b2.st == ccs_status_ok) {
        s = good_update(K_UPD, &tp, pos2, 0, smem, 0, ctx);
        if (s) {
            eval_all(b2.s, &ss, &eb2);
            eval_all(s, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: second update (other positions) into the same memory vs build", ctx);
            cmp_ebuf(&eb2, &eb, &ss, c2);
        }
    }
    free_built(&b2);
    s = good_update(K_UPD, &tp, pos, 0, smem, 0, ctx);
    if (s) {
        eval_all(s, &ss, &eb);
        snprintf(c2, sizeof c2, "%s: third update (first positions again) vs build", ctx);
        cmp_ebuf(&eb_ref, &eb, &ss, c2);
    }
    CHECK_MSG(memcmp(tsnap, tp.mem, tp.tbytes) == 0, "%s: the topology changed during updates", ctx);

    /* 6. relocation: the topology to another block, the original scribbled and freed */
    {
        size_t tn = tp.tbytes;
        tcopy = block(tn + 8, 44);
        if ((unsigned long long)tn <= (1ull << 40)) memcpy(tcopy + 8, tp.mem, tn); /* a bound for gcc's -Wstringop-overflow; 32-bit safe */
    }
    fill_garbage(tp.mem, tp.tbytes, 45);
    free(tp.mem);
    tp.mem = tcopy + 8;   /* (tcopy itself is freed at the end) */
    tp.t = ccs_topology_at(tp.mem);
    CHECK_MSG(tp.t == (ccs_topology *)(void *)tp.mem, "%s: ccs_topology_at(copy) = %p, copy at %p", ctx,
              (void *)tp.t, (void *)tp.mem);
    if (!tp.t) {
        free(tcopy);
        free(smem);
        free(tsnap);
        free_built(&b);
        free(pos);
        free(pos2);
        return;
    }
    CHECK_MSG(ccs_topology_bytes(tp.t) == tp.tbytes, "%s: ccs_topology_bytes of the copy", ctx);
    {
        unsigned char *smem2 = block(tp.sbytes, 46), *sdst;
        size_t n;
        ccs_surface *s2;
        s = good_update(K_UPD, &tp, pos, 0, smem2, 0, ctx);
        if (s) {
            eval_all(s, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: update from a relocated topology vs build", ctx);
            cmp_ebuf(&eb_ref, &eb, &ss, c2);
            /* the surface: its ccs_surface_bytes() to another block */
            n = ccs_surface_bytes(s);
            sdst = block(tp.sbytes + 8, 47);
            memcpy(sdst + 8, smem2, n);
            fill_garbage(smem2, tp.sbytes, 48);
            s2 = ccs_surface_at(sdst + 8);
            CHECK_MSG(s2 == (ccs_surface *)(void *)(sdst + 8), "%s: ccs_surface_at(copy of an updated surface)", ctx);
            if (s2) {
                eval_all(s2, &ss, &eb);
                snprintf(c2, sizeof c2, "%s: updated surface memcpy'd (%zu bytes) elsewhere vs build", ctx, n);
                cmp_ebuf(&eb_ref, &eb, &ss, c2);
            }
            free(sdst);
        }
        free(smem2);
    }

    /* 3. float positions, and strides */
    {
        float *pf = (float *)malloc(sizeof(float) * 3 * (size_t)tm->nv);
        double *pd = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
        typedef struct dvert { double w; double xyz[3]; double pad; } dvert;        /* 40 bytes */
        typedef struct fvert { float n[2]; float xyz[3]; float pad[3]; } fvert;     /* 32 bytes */
        dvert *dv = (dvert *)malloc(sizeof(dvert) * (size_t)tm->nv);
        fvert *fv = (fvert *)malloc(sizeof(fvert) * (size_t)tm->nv);
        unsigned char *smf = block(tp.sbytes, 49);
        static ebuf eb_d;
        ccs_surface *sd, *sf;
        built bd;
        for (i = 0; i < 3 * tm->nv; ++i) { pf[i] = (float)pos[i]; pd[i] = (double)pf[i]; }
        for (i = 0; i < tm->nv; ++i) {
            dv[i].w = NAN; dv[i].pad = NAN;
            memcpy(dv[i].xyz, pos + 3 * i, sizeof dv[i].xyz);
            fv[i].n[0] = fv[i].n[1] = NAN;
            fv[i].pad[0] = fv[i].pad[1] = fv[i].pad[2] = NAN;
            memcpy(fv[i].xyz, pf + 3 * i, sizeof fv[i].xyz);
        }
        sd = good_update(K_UPD, &tp, pd, 0, smem, 0, ctx);
        sf = good_update(K_UPDF, &tp, pf, 0, smf, 0, ctx);
        if (sd && sf) {
            eval_all(sd, &ss, &eb_d);
            eval_all(sf, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: updatef vs update of the same numbers in double", ctx);
            cmp_ebuf(&eb_d, &eb, &ss, c2);
            m.positions = pd;
            build_surface(&m, sc, &bd);
            m.positions = pos;
            if (bd.s) {
                eval_all(bd.s, &ss, &eb);
                snprintf(c2, sizeof c2, "%s: update of float-rounded positions vs build", ctx);
                cmp_ebuf(&eb, &eb_d, &ss, c2);
            }
            free_built(&bd);
        }
        sf = good_update(K_UPDF, &tp, fv[0].xyz, sizeof(fvert), smf, 0, ctx);
        if (sf && sd) {
            eval_all(sf, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: updatef stride %zu (NaN padding) vs update of the same numbers", ctx, sizeof(fvert));
            cmp_ebuf(&eb_d, &eb, &ss, c2);
        }
        sf = good_update(K_BEGF, &tp, fv[0].xyz, sizeof(fvert), smf, 5, ctx);
        if (sf && sd) {
            eval_all(sf, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: update_beginf stride %zu + 5 parts reversed vs update", ctx, sizeof(fvert));
            cmp_ebuf(&eb_d, &eb, &ss, c2);
        }
        s = good_update(K_UPD, &tp, dv[0].xyz, sizeof(dvert), smem, 0, ctx);
        if (s) {
            double *saved = (double *)malloc(sizeof(dvert) * (size_t)tm->nv);
            /* the surface must not read the caller's positions later */
            memcpy(saved, dv, sizeof(dvert) * (size_t)tm->nv);
            fill_garbage(dv, sizeof(dvert) * (size_t)tm->nv, 50);
            eval_all(s, &ss, &eb);
            memcpy(dv, saved, sizeof(dvert) * (size_t)tm->nv);
            free(saved);
            snprintf(c2, sizeof c2, "%s: update stride %zu (NaN padding) vs build", ctx, sizeof(dvert));
            cmp_ebuf(&eb_ref, &eb, &ss, c2);
        }
        s = good_update(K_BEG, &tp, dv[0].xyz, sizeof(dvert), smem, 3, ctx);
        if (s) {
            eval_all(s, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: update_begin stride %zu + 3 parts reversed vs build", ctx, sizeof(dvert));
            cmp_ebuf(&eb_ref, &eb, &ss, c2);
        }
        s = good_update(K_UPD, &tp, pos, 3 * sizeof(double), smem, 0, ctx);
        if (s) {
            eval_all(s, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: update with explicit stride 24 vs build", ctx);
            cmp_ebuf(&eb_ref, &eb, &ss, c2);
        }
        free(pf); free(pd); free(dv); free(fv); free(smf);
    }

    /* 7 (one thread): begin, then the parts in reverse order */
    {
        static const int pcounts[6] = {1, 2, 3, 7, 50, 1000};
        int pi;
        for (pi = 0; pi < 6; ++pi) {
            /* other positions, complete, first: a skipped part would leave them */
            s = good_update(pi & 1 ? K_UPD : K_BEG, &tp, pos2, 0, smem, pi & 1 ? 0 : 2, ctx);
            s = good_update(K_BEG, &tp, pos, 0, smem, pcounts[pi], ctx);
            if (s) {
                eval_all(s, &ss, &eb);
                snprintf(c2, sizeof c2, "%s: update_begin + %d parts in reverse order vs build", ctx, pcounts[pi]);
                cmp_ebuf(&eb_ref, &eb, &ss, c2);
            }
        }
    }

    /* 4, 5 */
    check_rejections(tm, &tp, pos, &eb_ref, &ss, &r, ctx);
    if (cset == 0 && bmode == 0) check_topology_memory(&m, sc, &tp, &ss, pos, &eb_ref, ctx);
    CHECK_MSG(memcmp(tsnap, tp.mem, tp.tbytes) == 0, "%s: the topology changed", ctx);

    if (ri == 1 && bmode == 0 && cset == 0) {
        ms->tbytes = tp.tbytes;
        ms->sbytes = tp.sbytes;
        ms->built_bytes = ccs_surface_bytes(b.s);
        ms->have_bytes = 1;
    }
    /* a surface holds no pointer into its topology: scribble the topology,
     * then evaluate; and an update into more than the measured bytes */
    {
        unsigned char *big = block(tp.sbytes + 1000, 52);
        ccs_surface *sbig = NULL;
        memset(&err, 0, sizeof err);
        st = ccs_surface_update(tp.t, pos, 0, big, tp.sbytes + 1000, &sbig, &err);
        CHECK_MSG(st == ccs_status_ok && guard_ok(big + tp.sbytes + 1000),
                  "%s: update into %zu bytes (measured %zu): %s", ctx, tp.sbytes + 1000, tp.sbytes, ccs_status_string(st));
        s = good_update(K_UPD, &tp, pos, 0, smem, 0, ctx);
        memcpy(tsnap, tp.mem, tp.tbytes);
        fill_garbage(tp.mem, tp.tbytes, 53);
        if (s) {
            eval_all(s, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: updated surface evaluated after its topology was overwritten", ctx);
            cmp_ebuf(&eb_ref, &eb, &ss, c2);
        }
        if (st == ccs_status_ok) {
            CHECK_MSG(ccs_surface_bytes(sbig) <= tp.sbytes, "%s: ccs_surface_bytes %zu after an update into %zu bytes, measured %zu",
                      ctx, ccs_surface_bytes(sbig), tp.sbytes + 1000, tp.sbytes);
            eval_all(sbig, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: update into more than the measured bytes vs build", ctx);
            cmp_ebuf(&eb_ref, &eb, &ss, c2);
        }
        memcpy(tp.mem, tsnap, tp.tbytes);
        free(big);
    }

    ms->ptex = ccs_surface_ptex_face_count(b.s);
    ms->configs_ok++;
    /* 8. regular closed meshes: persistent bytes within 1.5 x a build's */
    if (cset == 0 && (strcmp(tm->name, "catmark_torus.obj") == 0 || strncmp(tm->name, "generated_torus", 15) == 0)) {
        double ratio = (double)(tp.tbytes + tp.sbytes) / (double)ccs_surface_bytes(b.s);
        CHECK_MSG(ratio <= 1.5, "%s: (topology %zu + surface %zu) / built %zu = %.3f > 1.5", ctx, tp.tbytes,
                  tp.sbytes, ccs_surface_bytes(b.s), ratio);
    }

    free(tcopy);
    free(smem);
    free(tsnap);
    free_built(&b);
    free(pos);
    free(pos2);
}

/* ---- part 2: 100 successive updates into one block ----------------------- */

static void successive(const tmesh *tm, int ri) {
    const ccs_scheme *sc = &schemes[ri];
    tu_rng r = {0x51D0ULL + (uint64_t)ri};
    double *pos = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    float *pf = (float *)malloc(sizeof(float) * 3 * (size_t)tm->nv);
    ccs_mesh m;
    topo tp;
    ccs_error err;
    unsigned char *smem;
    static sset ss;
    static ebuf ea, eb;
    char ctx[200], c2[300];
    int step, i, ok = 1, compared = 0;
    memset(&m, 0, sizeof m);
    m.vertex_count = tm->nv;
    m.face_count = tm->nf;
    m.face_sizes = tm->fs;
    m.face_vertices = tm->fv;
    snprintf(ctx, sizeof ctx, "%.100s [%s] successive updates", tm->name, scheme_names[ri]);
    if (make_topology(&m, sc, &tp, &err, ctx) != ccs_status_ok || !tp.t) {
        CHECK_MSG(0, "%s: no topology", ctx);
        free_topology(&tp); free(pos); free(pf);
        return;
    }
    make_samples(&ss, ccs_topology_ptex_face_count(tp.t), &r);
    smem = block(tp.sbytes, 51);
    for (step = 0; step < 100; ++step) {
        int kind = step % 3, cmp;
        ccs_surface *s = NULL;
        ccs_status st;
        double scale = (step == 50) ? 1000.0 : (step == 51 ? 1e-3 : 1.0), shift = (step == 50) ? 1e4 : 0.0;
        perturb(tm, &r, 0.02 + 0.3 * tu_uniform(&r), pos);
        for (i = 0; i < 3 * tm->nv; ++i) {
            pos[i] = pos[i] * scale + shift;
            if (kind == 1) { pf[i] = (float)pos[i]; pos[i] = (double)pf[i]; }
        }
        set_guard(smem + tp.sbytes);
        if (kind == 0) st = ccs_surface_update(tp.t, pos, 0, smem, tp.sbytes, &s, &err);
        else if (kind == 1) st = ccs_surface_updatef(tp.t, pf, 0, smem, tp.sbytes, &s, &err);
        else {
            st = ccs_surface_update_begin(tp.t, pos, 0, smem, tp.sbytes, &s, &err);
            if (st == ccs_status_ok) for (i = 3; i >= 0; --i) ccs_surface_update_part(tp.t, s, i, 4);
        }
        if (st != ccs_status_ok || !guard_ok(smem + tp.sbytes)) {
            CHECK_MSG(0, "%s: step %d (%s): %s, guard %s", ctx, step, kind_name(kind == 2 ? K_BEG : kind),
                      ccs_status_string(st), guard_ok(smem + tp.sbytes) ? "intact" : "overwritten");
            ok = 0;
            break;
        }
        cmp = step == 0 || step == 1 || step == 2 || step == 17 || step == 50 || step == 51 || step == 98 ||
              step == 99;
        if (cmp) {
            built b;
            m.positions = pos;
            build_surface(&m, sc, &b);
            CHECK_MSG(b.st == ccs_status_ok, "%s: build at step %d: %s", ctx, step, ccs_status_string(b.st));
            if (b.s) {
                eval_all(b.s, &ss, &ea);
                eval_all(s, &ss, &eb);
                snprintf(c2, sizeof c2, "%s: step %d (%s) vs fresh build", ctx, step,
                         kind_name(kind == 2 ? K_BEG : kind));
                if (cmp_ebuf(&ea, &eb, &ss, c2)) ok = 0;
                ++compared;
            }
            free_built(&b);
        }
    }
    printf("  %s: 100 updates into one block, %d compared with fresh builds: %s\n", ctx, compared, ok ? "identical" : "FAILED");
    free(smem);
    free_topology(&tp);
    free(pos);
    free(pf);
}

/* ---- part 7: threads ------------------------------------------------------ */

static void thread_parts(const tmesh *tm, int ri) {
    const ccs_scheme *sc = &schemes[ri];
    tu_rng r = {0x7EADULL + (uint64_t)ri};
    double *pos = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    double *pos2 = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    ccs_mesh m;
    topo tp;
    ccs_error err;
    unsigned char *sref, *smem;
    ccs_surface *s0, *s;
    static sset ss;
    static ebuf ea, eb;
    char ctx[200], c2[300];
    static const int cfg[7][2] = {{1, 1}, {2, 2}, {3, 3}, {7, 7}, {3, 10}, {2, 64}, {7, 1000}};
    int c, rep, bad = 0;
    memset(&m, 0, sizeof m);
    m.vertex_count = tm->nv;
    m.face_count = tm->nf;
    m.face_sizes = tm->fs;
    m.face_vertices = tm->fv;
    snprintf(ctx, sizeof ctx, "%.100s [%s] threaded parts", tm->name, scheme_names[ri]);
    if (make_topology(&m, sc, &tp, &err, ctx) != ccs_status_ok || !tp.t) {
        CHECK_MSG(0, "%s: no topology", ctx);
        free_topology(&tp); free(pos); free(pos2);
        return;
    }
    perturb(tm, &r, 0.1, pos);
    perturb(tm, &r, 0.1, pos2);
    make_samples(&ss, ccs_topology_ptex_face_count(tp.t), &r);
    sref = block(tp.sbytes, 61);
    smem = block(tp.sbytes, 62);
    s0 = good_update(K_UPD, &tp, pos, 0, sref, 0, ctx);
    if (!s0) { free(sref); free(smem); free_topology(&tp); free(pos); free(pos2); return; }
    eval_all(s0, &ss, &ea);
    for (c = 0; c < 7; ++c)
        for (rep = 0; rep < 3; ++rep) {
            /* other positions, complete, first: a skipped part would leave them */
            s = good_update(rep & 1 ? K_UPD : K_BEG, &tp, pos2, 0, smem, rep & 1 ? 0 : 3, ctx);
            if (rep == 2) s = good_update(K_BEG, &tp, pos, 0, smem, 0, ctx);  /* and an unfinished begin */
            set_guard(smem + tp.sbytes);
            if (ccs_surface_update_begin(tp.t, pos, 0, smem, tp.sbytes, &s, &err) != ccs_status_ok) {
                CHECK_MSG(0, "%s: begin failed", ctx);
                continue;
            }
            CHECK_MSG(run_parts_threads(tp.t, s, cfg[c][0], cfg[c][1]) == 0, "%s: pthread_create", ctx);
            CHECK_MSG(guard_ok(smem + tp.sbytes), "%s: %d threads x %d parts wrote past the surface bytes", ctx,
                      cfg[c][0], cfg[c][1]);
            eval_all(s, &ss, &eb);
            snprintf(c2, sizeof c2, "%s: %d threads running %d parts (round %d) vs ccs_surface_update", ctx,
                     cfg[c][0], cfg[c][1], rep);
            if (cmp_ebuf(&ea, &eb, &ss, c2)) ++bad;
        }
    printf("  %s: 1/2/3/7 threads, 1..1000 parts, 3 rounds each: %s\n", ctx, bad ? "FAILED" : "identical");
    free(sref);
    free(smem);
    free_topology(&tp);
    free(pos);
    free(pos2);
}

typedef struct eval_job {
    const ccs_surface *s;
    const sset *ss;
    const ebuf *ref;
    ebuf *eb;
    gate *g;
    pthread_mutex_t *mu;
    const int *done;
    int rounds, mismatches;
} eval_job;

static int ebuf_equal(const ebuf *a, const ebuf *b) { return memcmp(a, b, sizeof *a) == 0; }

static void *eval_main(void *arg) {
    eval_job *j = (eval_job *)arg;
    int stop = 0;
    gate_wait(j->g);
    while (!stop || j->rounds < 4) {
        eval_all(j->s, j->ss, j->eb);
        if (!ebuf_equal(j->eb, j->ref)) ++j->mismatches;
        ++j->rounds;
        pthread_mutex_lock(j->mu);
        stop = *j->done;
        pthread_mutex_unlock(j->mu);
    }
    return NULL;
}

typedef struct upd_job {
    const topo *tp;
    const tmesh *tm;
    unsigned char *mem;
    double *last;   /* positions of the last update */
    gate *g;
    pthread_mutex_t *mu;
    int *done;
    int updates, failures;
} upd_job;

static void *upd_main(void *arg) {
    upd_job *j = (upd_job *)arg;
    tu_rng r = {0xB0FFEEULL};
    int k, p;
    gate_wait(j->g);
    for (k = 0; k < j->updates; ++k) {
        ccs_surface *s;
        ccs_error err;
        ccs_status st;
        perturb(j->tm, &r, 0.2, j->last);
        if (k % 2) st = ccs_surface_update(j->tp->t, j->last, 0, j->mem, j->tp->sbytes, &s, &err);
        else {
            st = ccs_surface_update_begin(j->tp->t, j->last, 0, j->mem, j->tp->sbytes, &s, &err);
            if (st == ccs_status_ok) for (p = 0; p < 3; ++p) ccs_surface_update_part(j->tp->t, s, p, 3);
        }
        if (st != ccs_status_ok) ++j->failures;
    }
    pthread_mutex_lock(j->mu);
    *j->done = 1;
    pthread_mutex_unlock(j->mu);
    return NULL;
}

/* Two threads evaluate block A while a third updates block B. */
static void double_buffer(const tmesh *tm, int ri) {
    const ccs_scheme *sc = &schemes[ri];
    tu_rng r = {0xDBDBULL};
    double *pos = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    double *last = (double *)malloc(sizeof(double) * 3 * (size_t)tm->nv);
    ccs_mesh m;
    topo tp;
    ccs_error err;
    unsigned char *ma, *mb;
    ccs_surface *sa;
    static sset ss;
    ebuf *ref = (ebuf *)malloc(sizeof(ebuf)), *e1 = (ebuf *)malloc(sizeof(ebuf)), *e2 = (ebuf *)malloc(sizeof(ebuf));
    eval_job ej[2];
    upd_job uj;
    pthread_t th[3];
    pthread_mutex_t mu;
    gate g;
    int done = 0, i, made = 0;
    char ctx[200];
    memset(&m, 0, sizeof m);
    m.vertex_count = tm->nv;
    m.face_count = tm->nf;
    m.face_sizes = tm->fs;
    m.face_vertices = tm->fv;
    snprintf(ctx, sizeof ctx, "%.100s [%s] double buffering", tm->name, scheme_names[ri]);
    if (make_topology(&m, sc, &tp, &err, ctx) != ccs_status_ok || !tp.t) {
        CHECK_MSG(0, "%s: no topology", ctx);
        free_topology(&tp); free(pos); free(last); free(ref); free(e1); free(e2);
        return;
    }
    perturb(tm, &r, 0.1, pos);
    make_samples(&ss, ccs_topology_ptex_face_count(tp.t), &r);
    ma = block(tp.sbytes, 71);
    mb = block(tp.sbytes, 72);
    sa = good_update(K_UPD, &tp, pos, 0, ma, 0, ctx);
    if (!sa) { free(ma); free(mb); free_topology(&tp); free(pos); free(last); free(ref); free(e1); free(e2); return; }
    {   /* reference from a fresh build */
        built b;
        static ebuf eu;
        m.positions = pos;
        build_surface(&m, sc, &b);
        eval_all(sa, &ss, ref);
        if (b.s) {
            eval_all(b.s, &ss, &eu);
            cmp_ebuf(&eu, ref, &ss, ctx);
        }
        free_built(&b);
    }
    pthread_mutex_init(&mu, NULL);
    gate_init(&g);
    for (i = 0; i < 2; ++i) {
        ej[i].s = sa; ej[i].ss = &ss; ej[i].ref = ref; ej[i].eb = i ? e2 : e1; ej[i].g = &g;
        ej[i].mu = &mu; ej[i].done = &done; ej[i].rounds = 0; ej[i].mismatches = 0;
    }
    uj.tp = &tp; uj.tm = tm; uj.mem = mb; uj.last = last; uj.g = &g; uj.mu = &mu; uj.done = &done;
    uj.updates = 60; uj.failures = 0;
    for (i = 0; i < 2; ++i) if (pthread_create(&th[made], NULL, eval_main, &ej[i]) == 0) ++made;
    if (pthread_create(&th[made], NULL, upd_main, &uj) == 0) ++made;
    CHECK_MSG(made == 3, "%s: pthread_create", ctx);
    if (made < 3) {  /* let the evaluators finish */
        pthread_mutex_lock(&mu); done = 1; pthread_mutex_unlock(&mu);
    }
    gate_open(&g);
    for (i = 0; i < made; ++i) pthread_join(th[i], NULL);
    CHECK_MSG(uj.failures == 0, "%s: %d updates of block B failed", ctx, uj.failures);
    for (i = 0; i < 2; ++i)
        CHECK_MSG(ej[i].mismatches == 0, "%s: evaluator %d: %d of %d rounds on block A differed while B was updated",
                  ctx, i, ej[i].mismatches, ej[i].rounds);
    {   /* block B holds the last positions */
        built b;
        ccs_surface *sb = ccs_surface_at(mb);
        m.positions = last;
        build_surface(&m, sc, &b);
        CHECK_MSG(sb != NULL, "%s: block B is no surface", ctx);
        if (b.s && sb) {
            char c2[300];
            eval_all(b.s, &ss, e1);
            eval_all(sb, &ss, e2);
            snprintf(c2, sizeof c2, "%s: block B after %d concurrent updates vs build of the last positions", ctx,
                     uj.updates);
            cmp_ebuf(e1, e2, &ss, c2);
        }
        free_built(&b);
    }
    printf("  %s: 2 evaluators (%d, %d rounds) on A, %d updates of B: %s\n", ctx, ej[0].rounds, ej[1].rounds,
           uj.updates, (ej[0].mismatches || ej[1].mismatches || uj.failures) ? "FAILED" : "no interference");
    gate_destroy(&g);
    pthread_mutex_destroy(&mu);
    free(ma); free(mb); free_topology(&tp); free(pos); free(last); free(ref); free(e1); free(e2);
}

/* ---- main ------------------------------------------------------------------ */

static int cmp_names(const void *a, const void *b) {
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

enum { MAXMESH = 200 };

int main(void) {
    static tmesh meshes[MAXMESH];
    static mstats stats[MAXMESH];
    char *names[MAXMESH];
    int nnames = 0, nm = 0, i, ri, bm, cs;
    DIR *d = opendir(CCS_DATA_DIR "/meshes");
    CHECK_MSG(d != NULL, "cannot open %s", CCS_DATA_DIR "/meshes");
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) != NULL && nnames < MAXMESH - 3) {
            size_t l = strlen(e->d_name);
            if (l > 4 && strcmp(e->d_name + l - 4, ".obj") == 0) {
                names[nnames] = (char *)malloc(l + 1);
                memcpy(names[nnames], e->d_name, l + 1);
                ++nnames;
            }
        }
        closedir(d);
    }
    qsort(names, (size_t)nnames, sizeof names[0], cmp_names);
    CHECK_MSG(nnames >= 40, "only %d meshes in %s", nnames, CCS_DATA_DIR "/meshes");
    for (i = 0; i < nnames; ++i) {
        char path[512];
        snprintf(path, sizeof path, "%s/meshes/%s", CCS_DATA_DIR, names[i]);
        if (load_mesh(path, names[i], &meshes[nm]) == 0) ++nm;
        else CHECK_MSG(0, "cannot load %s", path);
        free(names[i]);
    }
    if (load_mesh(CCS_SOURCE_DIR "/examples/cage.obj", "cage.obj", &meshes[nm]) == 0) ++nm;
    else CHECK_MSG(0, "cannot load examples/cage.obj");
    if (load_mesh(CCS_SOURCE_DIR "/examples/ev_cage.obj", "ev_cage.obj", &meshes[nm]) == 0) ++nm;
    else CHECK_MSG(0, "cannot load examples/ev_cage.obj");
    gen_torus(&meshes[nm++], 32);
    gen_pole(&meshes[nm++], 40, 3);
    gen_fan(&meshes[nm++], CCS_FAN_CAP);
    gen_fan(&meshes[nm++], CCS_FAN_CAP + 1);

    int threads_only = getenv("CCS_TEST_THREADS_ONLY") != NULL;
    if (!threads_only) printf("1. update vs build, %d meshes x 3 rules x 2 boundary modes x 2 corner sets\n", nm);
    for (i = 0; i < nm && !threads_only; ++i) {
        int before = tu_failures;
        memset(&stats[i], 0, sizeof stats[i]);
        for (ri = 0; ri < 3; ++ri)
            for (bm = 0; bm < 2; ++bm)
                for (cs = 0; cs < 2; ++cs) run_config(&meshes[i], i, ri, bm, cs, &stats[i]);
        stats[i].failures = tu_failures - before;
        if (stats[i].configs_ok)
            printf("  %-32s V %4d F %4d ptex %4d: %2d configs updated, %2d rejected%s%s%s: %s\n", meshes[i].name,
                   meshes[i].nv, meshes[i].nf, stats[i].ptex, stats[i].configs_ok, stats[i].configs_rejected,
                   stats[i].configs_rejected ? " (" : "",
                   stats[i].configs_rejected ? ccs_status_string(stats[i].reject_status) : "",
                   stats[i].configs_rejected ? ")" : "", stats[i].failures ? "FAILED" : "ok");
        else
            printf("  %-32s V %4d F %4d: rejected by the build (%s) in all %d configs, topology agrees: %s\n",
                   meshes[i].name, meshes[i].nv, meshes[i].nf, ccs_status_string(stats[i].reject_status),
                   stats[i].configs_rejected, stats[i].failures ? "FAILED" : "ok");
        fflush(stdout);
    }

    if (!threads_only) printf("2. successive updates\n");
    for (i = 0; i < nm && !threads_only; ++i) {
        const char *n = meshes[i].name;
        if (!strcmp(n, "ev_cage.obj") || !strcmp(n, "catmark_gregory_test6.obj") ||
            !strcmp(n, "catmark_nonquads.obj") || !strcmp(n, "catmark_xord_boundary.obj") ||
            !strcmp(n, "generated_pole40") || !strcmp(n, "generated_fan32"))
            for (ri = 0; ri < 3; ++ri) successive(&meshes[i], ri);
    }

    printf("7. threads\n");
    for (i = 0; i < nm; ++i) {
        const char *n = meshes[i].name;
        if (!strcmp(n, "ev_cage.obj")) { thread_parts(&meshes[i], 1); thread_parts(&meshes[i], 2); double_buffer(&meshes[i], 2); }
        if (!strcmp(n, "catmark_xord_boundary.obj")) thread_parts(&meshes[i], 0);
        if (!strcmp(n, "catmark_quadstrips.obj")) thread_parts(&meshes[i], 1);
        if (!strcmp(n, "generated_pole40")) thread_parts(&meshes[i], 1);
        if (!strcmp(n, "generated_fan32")) { thread_parts(&meshes[i], 2); double_buffer(&meshes[i], 0); }
        if (!strcmp(n, "catmark_nonquads.obj")) thread_parts(&meshes[i], 2);
        if (!strcmp(n, "catmark_righthanded.obj")) thread_parts(&meshes[i], 1);
        if (!strncmp(n, "generated_torus", 15)) thread_parts(&meshes[i], 0);
    }

    printf("8. persistent bytes (paper rule, edge_and_corner, no corners)\n");
    printf("  %-32s %10s %10s %10s %7s\n", "mesh", "topology", "surface", "built", "ratio");
    for (i = 0; i < nm && !threads_only; ++i)
        if (stats[i].have_bytes)
            printf("  %-32s %10zu %10zu %10zu %7.3f\n", meshes[i].name, stats[i].tbytes, stats[i].sbytes,
                   stats[i].built_bytes, (double)(stats[i].tbytes + stats[i].sbytes) / (double)stats[i].built_bytes);

    for (i = 0; i < nm; ++i) free_mesh(&meshes[i]);
    return TEST_RESULT();
}
