/* Prepared sample sets (ccsmooth.h "Prepared sample sets") against
 * ccs_surface_evaluate(), from the header's contract only:
 *
 *  1. every mesh of tests/data/meshes the build accepts (the others are
 *     counted and skipped), every rule, both boundary modes: random
 *     samples, every ptex corner (the extraordinary vertices among them)
 *     and points within 2^-40 .. 2^-1074 of them, patch and ptex borders;
 *     all outputs, and two partial output sets (no second derivatives;
 *     normals only): bit-identical values and flags;
 *  2. the caller's order: the same samples shuffled give the permuted
 *     outputs;
 *  3. another surface of the same topology (moved positions: a build and
 *     a ccs_surface_update() of the topology) equals ccs_surface_evaluate()
 *     on that surface; a surface of another topology is refused, nothing
 *     written;
 *  4. an empty set, a set of one sample; invalid samples rejected at build
 *     naming the index (nothing built, the memory untouched); a too-small
 *     block (err->bytes_needed), NULL and misaligned arguments;
 *     The float variants (ccs_surface_evaluatef, ccs_sample_set_evaluatef)
 *     on the same surfaces: float (u,v), interleaved and packed float
 *     outputs equal the double evaluation rounded to float, bit for bit.
 *     Grouped outputs (ccs_sample_set_evaluate_grouped[f]): position j
 *     equals the direct evaluation of sample order[j], ccs_sample_set_order
 *     a permutation, in every mask of 1 and in float;
 *  5. one set evaluated from 1..6 threads at once (also run under
 *     ThreadSanitizer: with CCS_TEST_THREADS_ONLY set only this section
 *     runs, tools/ci-hardening.sh). */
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

enum { NOUT = 7 };

typedef struct outs {
    size_t n;
    double *a[NOUT];
    unsigned char *flags;
} outs;

static void outs_alloc(outs *o, size_t n) {
    o->n = n;
    for (int k = 0; k < NOUT; ++k) {
        o->a[k] = (double *)malloc(sizeof(double) * 3 * (n ? n : 1));
        memset(o->a[k], 0xA5, sizeof(double) * 3 * (n ? n : 1));
    }
    o->flags = (unsigned char *)malloc(n ? n : 1);
    memset(o->flags, 0x5A, n ? n : 1);
}
static void outs_free(outs *o) {
    for (int k = 0; k < NOUT; ++k) free(o->a[k]);
    free(o->flags);
}
/* mask: bit k output k (P Su Sv Suu Suv Svv N), bit 7 flags. */
static ccs_outputs outs_view(const outs *o, unsigned mask) {
    ccs_outputs v;
    memset(&v, 0, sizeof v);
    double **f[NOUT] = {&v.P, &v.Su, &v.Sv, &v.Suu, &v.Suv, &v.Svv, &v.N};
    for (int k = 0; k < NOUT; ++k)
        if (mask >> k & 1u) *f[k] = o->a[k];
    if (mask & 128u) v.flags = o->flags;
    return v;
}
/* Sample i of a equals sample perm[i] (perm NULL: i) of b. */
static int outs_equal(const outs *a, const outs *b, const size_t *perm, unsigned mask, const char *ctx) {
    static const char *const names[NOUT] = {"P", "Su", "Sv", "Suu", "Suv", "Svv", "N"};
    for (size_t i = 0; i < a->n; ++i) {
        size_t j = perm ? perm[i] : i;
        for (int k = 0; k < NOUT; ++k)
            if ((mask >> k & 1u) && memcmp(a->a[k] + 3 * i, b->a[k] + 3 * j, sizeof(double) * 3) != 0) {
                CHECK_MSG(0, "%s: sample %zu: %s differs (%.17g %.17g %.17g vs %.17g %.17g %.17g)", ctx, i, names[k],
                          a->a[k][3 * i], a->a[k][3 * i + 1], a->a[k][3 * i + 2], b->a[k][3 * j], b->a[k][3 * j + 1],
                          b->a[k][3 * j + 2]);
                return 0;
            }
        if ((mask & 128u) && a->flags[i] != b->flags[j]) {
            CHECK_MSG(0, "%s: sample %zu: flags %u vs %u", ctx, i, a->flags[i], b->flags[j]);
            return 0;
        }
    }
    return 1;
}

/* ---- meshes and surfaces -------------------------------------------------- */

typedef struct tmesh {
    char name[128];
    ccs_obj obj;
} tmesh;

static ccs_mesh as_mesh(const tmesh *m, const double *pos, int boundary) {
    ccs_mesh c;
    memset(&c, 0, sizeof c);
    c.vertex_count = m->obj.vertex_count;
    c.positions = pos ? pos : m->obj.positions;
    c.face_count = m->obj.face_count;
    c.face_sizes = m->obj.face_sizes;
    c.face_vertices = m->obj.face_vertices;
    c.boundary = boundary;
    c.corner_count = m->obj.corner_count;
    c.corner_vertices = m->obj.corner_vertices;
    return c;
}

static ccs_surface *build(const ccs_mesh *cm, const ccs_scheme *sc, void **mem) {
    size_t bound = 0;
    ccs_surface *s = NULL;
    ccs_error e;
    *mem = NULL;
    if (ccs_surface_memory_bound(cm, sc, &bound) != ccs_status_ok) return NULL;
    *mem = malloc(bound ? bound : 8);
    if (ccs_surface_build(cm, sc, *mem, bound, &s, &e) != ccs_status_ok) {
        free(*mem);
        *mem = NULL;
        return NULL;
    }
    return s;
}

/* Positions moved by a smooth field (another surface, same topology). */
static double *moved(const tmesh *m) {
    size_t n = 3 * (size_t)m->obj.vertex_count;
    double *p = (double *)malloc(sizeof(double) * (n ? n : 1));
    for (size_t i = 0; i < n; i += 3) {
        const double *q = m->obj.positions + i;
        p[i] = q[0] + 0.1 * sin(3.0 * q[1] + 0.5);
        p[i + 1] = q[1] * 1.2 + 0.05 * cos(2.0 * q[2]);
        p[i + 2] = q[2] - 0.07 * q[0] * q[1];
    }
    return p;
}

/* ---- samples -------------------------------------------------------------- */

/* About 60 samples of ptex face f at q[n..] (at most cap in all); the new n. */
static size_t face_samples(int f, tu_rng *r, ccs_sample *q, size_t n, size_t cap) {
    static const double edge[] = {0.0, 1.0, 0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875, 0.0625};
    double tiny[] = {ldexp(1.0, -40), ldexp(1.0, -41), ldexp(3.0, -42), ldexp(1.0, -60), ldexp(1.0, -200),
                     ldexp(1.0, -1022), ldexp(1.0, -1074)};
    int nt = (int)(sizeof tiny / sizeof tiny[0]);
#define ADD(uu, vv) do { if (n < cap) { q[n].face = f; q[n].u = (uu); q[n].v = (vv); ++n; } } while (0)
    /* the four corners (the extraordinary vertices among them), and points
     * within 2^-40 of them */
    for (int c = 0; c < 4; ++c) {
        double cu = (c & 1) ? 1.0 : 0.0, cv = (c & 2) ? 1.0 : 0.0;
        ADD(cu, cv);
        double du = tiny[tu_next(r) % (unsigned)nt], dv = tiny[tu_next(r) % (unsigned)nt];
        ADD(cu ? 1.0 - du : du, cv);
        ADD(cu, cv ? 1.0 - dv : dv);
        ADD(cu ? 1.0 - du : du, cv ? 1.0 - dv : dv);
        ADD(cu ? 1.0 - tu_uniform(r) * 0x1p-40 : tu_uniform(r) * 0x1p-40,
            cv ? 1.0 - tu_uniform(r) * 0x1p-40 : tu_uniform(r) * 0x1p-40);
        ADD(du, dv * 0.5);
    }
    /* patch and ptex borders */
    for (int k = 0; k < 8; ++k) {
        double e = edge[tu_next(r) % 10];
        ADD(e, tu_uniform(r));
        ADD(tu_uniform(r), e);
    }
    /* random */
    for (int k = 0; k < 14; ++k) ADD(tu_uniform(r), tu_uniform(r));
    /* near the corners, every level */
    for (int k = 0; k < 6; ++k) {
        double sc = ldexp(1.0, -(int)(tu_next(r) % 50));
        ADD(tu_uniform(r) * sc, tu_uniform(r) * sc);
    }
#undef ADD
    return n;
}

/* Every face's samples, or those of random faces when more than cap. */
static size_t make_samples(int ptex, tu_rng *r, ccs_sample *q, size_t cap) {
    size_t n = 0;
    if ((size_t)ptex * 60 <= cap)
        for (int f = 0; f < ptex; ++f) n = face_samples(f, r, q, n, cap);
    else
        while (n < cap) n = face_samples((int)(tu_next(r) % (unsigned)ptex), r, q, n, cap);
    return n;
}

static ccs_sample_set *make_set(const ccs_surface *s, const ccs_sample *q, size_t n, void **mem) {
    size_t b = ccs_sample_set_bytes(s, n);
    ccs_sample_set *set = NULL;
    ccs_error e;
    *mem = malloc(b ? b : 8);
    ccs_status st = ccs_sample_set_build(s, q, n, *mem, b, &set, &e);
    CHECK_MSG(st == ccs_status_ok && set, "set build: %s: %s", ccs_status_string(st), e.message);
    return st == ccs_status_ok ? set : NULL;
}

/* Set vs direct evaluation on s for three output masks. */
static int compare(const ccs_surface *s, const ccs_sample_set *set, const ccs_sample *q, size_t n, const char *ctx) {
    static const unsigned masks[3] = {255u, 7u | 128u, 64u};
    int ok = 1;
    /* The evaluation of masks[0] (every output wanted: the scalar kernels
     * for every sample, second derivatives take no SIMD lanes), the
     * reference that the set's values under the other masks (its lanes)
     * must equal bit for bit. */
    outs full;
    for (int mi = 0; mi < 3; ++mi) {
        outs a, b;
        ccs_error e;
        outs_alloc(&a, n);
        outs_alloc(&b, n);
        ccs_outputs va = outs_view(&a, masks[mi]), vb = outs_view(&b, masks[mi]);
        ccs_status st = ccs_surface_evaluate(s, q, n, &va, &e);
        CHECK_MSG(st == ccs_status_ok, "%s: evaluate: %s", ctx, e.message);
        st = ccs_sample_set_evaluate(s, set, &vb, &e);
        CHECK_MSG(st == ccs_status_ok, "%s: set evaluate: %s", ctx, e.message);
        char c2[300];
        snprintf(c2, sizeof c2, "%s mask %#x", ctx, masks[mi]);
        if (!outs_equal(&b, &a, NULL, masks[mi], c2)) ok = 0;
        snprintf(c2, sizeof c2, "%s mask %#x against every output (scalar kernels)", ctx, masks[mi]);
        if (mi > 0 && !outs_equal(&b, &full, NULL, masks[mi], c2)) ok = 0;
        /* Grouped: position j holds the sample the set's order names. */
        outs c;
        outs_alloc(&c, n);
        ccs_outputs vc = outs_view(&c, masks[mi]);
        size_t *perm = (size_t *)malloc(sizeof(size_t) * (n ? n : 1));
        char *seen = (char *)calloc(n ? n : 1, 1);
        st = ccs_sample_set_evaluate_grouped(s, set, &vc, &e);
        CHECK_MSG(st == ccs_status_ok, "%s: grouped evaluate: %s", ctx, e.message);
        CHECK(ccs_sample_set_order(set, perm, &e) == ccs_status_ok);
        int is_perm = 1;
        for (size_t j = 0; j < n; ++j) {
            if (perm[j] >= n || seen[perm[j]]) is_perm = 0;
            else seen[perm[j]] = 1;
        }
        CHECK_MSG(is_perm, "%s: ccs_sample_set_order is not a permutation", ctx);
        snprintf(c2, sizeof c2, "%s grouped mask %#x", ctx, masks[mi]);
        if (is_perm && !outs_equal(&c, &a, perm, masks[mi], c2)) ok = 0;
        free(perm);
        free(seen);
        outs_free(&c);
        if (mi == 0) full = a;
        else outs_free(&a);
        outs_free(&b);
    }
    outs_free(&full);
    return ok;
}

/* Float variants (ccs_surface_evaluatef, ccs_sample_set_evaluatef): float
 * (u,v) q rounded from the samples, outputs interleaved in one buffer
 * (P N Su Sv Suu Suv Svv, stride 88 bytes) and, for P alone, packed; each
 * float must be the double evaluation at (double)u, (double)v rounded to
 * float, bit for bit; the flags equal. */
enum { FSTRIDE = 88 };
static long long compared_f;

static int check_float(const ccs_surface *s, const ccs_sample *q, size_t n, const char *ctx) {
    size_t n1 = n ? n : 1;
    ccs_samplef *qf = (ccs_samplef *)malloc(sizeof *qf * n1);
    ccs_sample *qd = (ccs_sample *)malloc(sizeof *qd * n1);
    for (size_t i = 0; i < n; ++i) {
        /* volatile: GCC 12 at -O2 (SLP) drops the round trip of
         * qd.u = (double)(qf.u = (float)q.u) and stores q.u itself */
        volatile float fu = (float)q[i].u, fv = (float)q[i].v;
        qf[i].face = q[i].face; qf[i].u = fu; qf[i].v = fv;
        qd[i].face = q[i].face; qd[i].u = (double)fu; qd[i].v = (double)fv;
    }
    outs ref;
    outs_alloc(&ref, n);
    ccs_outputs vr = outs_view(&ref, 255u);
    ccs_error e;
    ccs_status st = ccs_surface_evaluate(s, qd, n, &vr, &e);
    CHECK_MSG(st == ccs_status_ok, "%s: evaluate: %s", ctx, e.message);
    void *smem = NULL;
    ccs_sample_set *set = make_set(s, qd, n, &smem);
    int ok = st == ccs_status_ok && set != NULL;
    size_t *perm = (size_t *)malloc(sizeof(size_t) * n1);
    if (ok) CHECK(ccs_sample_set_order(set, perm, &e) == ccs_status_ok);
    for (int way = 0; way < 3 && ok; ++way) {
        float *buf = (float *)malloc(FSTRIDE * n1), *packed = (float *)malloc(12 * n1);
        unsigned char *fl = (unsigned char *)malloc(n1);
        memset(buf, 0xA5, FSTRIDE * n1);
        memset(packed, 0xA5, 12 * n1);
        ccs_outputsf of, op;
        memset(&of, 0, sizeof of);
        memset(&op, 0, sizeof op);
        of.P = buf; of.N = buf + 3; of.Su = buf + 6; of.Sv = buf + 9;
        of.Suu = buf + 12; of.Suv = buf + 15; of.Svv = buf + 18;
        of.stride = FSTRIDE;
        of.flags = fl;
        op.P = packed;  /* stride 0: packed */
        if (way == 0) {
            st = ccs_surface_evaluatef(s, qf, n, &of, &e);
            if (st == ccs_status_ok) st = ccs_surface_evaluatef(s, qf, n, &op, &e);
        } else if (way == 1) {
            st = ccs_sample_set_evaluatef(s, set, &of, &e);
            if (st == ccs_status_ok) st = ccs_sample_set_evaluatef(s, set, &op, &e);
        } else {
            st = ccs_sample_set_evaluate_groupedf(s, set, &of, &e);
            if (st == ccs_status_ok) st = ccs_sample_set_evaluate_groupedf(s, set, &op, &e);
        }
        CHECK_MSG(st == ccs_status_ok, "%s: %s: %s", ctx, way ? "set evaluatef" : "evaluatef", e.message);
        /* output k of ref (P Su Sv Suu Suv Svv N) sits at this float offset */
        static const int at[NOUT] = {0, 6, 9, 12, 15, 18, 3};
        for (size_t i = 0; i < n && st == ccs_status_ok && ok; ++i) {
            size_t j = way == 2 ? perm[i] : i;  /* grouped: the set's order */
            for (int k = 0; k < NOUT && ok; ++k)
                for (int x = 0; x < 3; ++x) {
                    float want = (float)ref.a[k][3 * j + (size_t)x];
                    const float *got = (const float *)(const void *)((const char *)buf + i * FSTRIDE) + at[k] + x;
                    if (memcmp(got, &want, sizeof want) != 0) {
                        CHECK_MSG(0, "%s: %s sample %zu output %d[%d]: %.9g, expected %.9g", ctx,
                                  way ? "set evaluatef" : "evaluatef", i, k, x, (double)*got, (double)want);
                        ok = 0;
                        break;
                    }
                }
            float p0[3] = {(float)ref.a[0][3 * j], (float)ref.a[0][3 * j + 1], (float)ref.a[0][3 * j + 2]};
            if (ok && memcmp(packed + 3 * i, p0, sizeof p0) != 0) {
                CHECK_MSG(0, "%s: packed P of sample %zu differs", ctx, i);
                ok = 0;
            }
            if (ok && fl[i] != ref.flags[j]) {
                CHECK_MSG(0, "%s: flags of sample %zu: %u, expected %u", ctx, i, fl[i], ref.flags[j]);
                ok = 0;
            }
        }
        free(buf);
        free(packed);
        free(fl);
    }
    /* Bad strides and a misaligned pointer: refused, nothing written. */
    if (ok && n) {
        float out[64];
        ccs_outputsf bad;
        memset(&bad, 0, sizeof bad);
        memset(out, 0, sizeof out);
        bad.P = out;
        bad.stride = 8;
        CHECK(ccs_surface_evaluatef(s, qf, 1, &bad, NULL) == ccs_status_invalid_argument);
        bad.stride = 14;
        CHECK(ccs_sample_set_evaluatef(s, set, &bad, NULL) == ccs_status_invalid_argument);
        bad.stride = 0;
        bad.P = (float *)(void *)((char *)out + 2);
        CHECK(ccs_surface_evaluatef(s, qf, 1, &bad, &e) == ccs_status_invalid_argument);
        for (int k = 0; k < 64; ++k) CHECK(out[k] == 0.0f);
    }
    if (ok) compared_f += (long long)n;
    outs_free(&ref);
    free(smem);
    free(perm);
    free(qf);
    free(qd);
    return ok;
}

/* ---- 1-3: meshes ------------------------------------------------------------ */

static long long compared;
static int refused, same_layout;

static void check_mesh(const tmesh *m, const tmesh *other, int *built, int *skipped) {
    static const char *const rnames[3] = {"cc", "paper", "tuned"};
    for (int rule = 0; rule < 3; ++rule)
        for (int bm = 0; bm < 2; ++bm) {
            char ctx[256];
            ccs_scheme sc;
            memset(&sc, 0, sizeof sc);
            sc.rule = (ccs_rule)rule;
            sc.delta = rule == 1 ? CCS_DELTA_DEFAULT : 0.0;
            snprintf(ctx, sizeof ctx, "%.100s %s %s", m->name, rnames[rule], bm ? "edge_only" : "edge_and_corner");
            ccs_mesh cm = as_mesh(m, NULL, bm);
            void *smem;
            ccs_surface *s = build(&cm, &sc, &smem);
            if (!s) { ++*skipped; continue; }
            ++*built;
            tu_rng r = {0x9E3779B97F4A7C15ull ^ (unsigned long long)(rule * 2 + bm + 1) * 0x1234567ull};
            int ptex = ccs_surface_ptex_face_count(s);
            size_t cap = (size_t)ptex * 60;
            if (cap > 6000) cap = 6000;
            ccs_sample *q = (ccs_sample *)malloc(sizeof *q * cap);
            size_t n = make_samples(ptex, &r, q, cap);
            void *qmem;
            ccs_sample_set *set = make_set(s, q, n, &qmem);
            if (set && compare(s, set, q, n, ctx)) compared += (long long)n;
            check_float(s, q, n, ctx);

            /* 2. shuffled */
            if (set && rule == 1) {
                size_t *perm = (size_t *)malloc(sizeof(size_t) * (n ? n : 1));
                ccs_sample *q2 = (ccs_sample *)malloc(sizeof *q2 * (n ? n : 1));
                for (size_t i = 0; i < n; ++i) perm[i] = i;
                for (size_t i = n; i > 1; --i) {
                    size_t j = (size_t)(tu_next(&r) % i), t = perm[i - 1];
                    perm[i - 1] = perm[j]; perm[j] = t;
                }
                for (size_t i = 0; i < n; ++i) q2[i] = q[perm[i]];
                void *qm2;
                ccs_sample_set *set2 = make_set(s, q2, n, &qm2);
                outs a, b;
                outs_alloc(&a, n);
                outs_alloc(&b, n);
                ccs_outputs va = outs_view(&a, 255u), vb = outs_view(&b, 255u);
                CHECK(ccs_sample_set_evaluate(s, set, &va, NULL) == ccs_status_ok);
                if (set2) CHECK(ccs_sample_set_evaluate(s, set2, &vb, NULL) == ccs_status_ok);
                char c2[300];
                snprintf(c2, sizeof c2, "%s shuffled", ctx);
                outs_equal(&b, &a, perm, 255u, c2);
                outs_free(&a);
                outs_free(&b);
                free(qm2);
                free(q2);
                free(perm);
            }

            /* 3. the same topology, moved positions: a build and an update */
            if (set) {
                double *mp = moved(m);
                ccs_mesh cm2 = as_mesh(m, mp, bm);
                void *smem2;
                ccs_surface *s2 = build(&cm2, &sc, &smem2);
                CHECK_MSG(s2 != NULL, "%s: moved build failed", ctx);
                if (s2) {
                    char c2[300];
                    snprintf(c2, sizeof c2, "%s moved build", ctx);
                    compare(s2, set, q, n, c2);
                }
                free(smem2);
                if (rule != 2 || bm == 0) {
                    size_t sb = ccs_topology_scratch_bytes(&cm2), tb = 0, ub = 0;
                    void *scr = malloc(sb ? sb : 8);
                    ccs_error e;
                    ccs_topology *topo = NULL;
                    ccs_status st = ccs_topology_measure(&cm2, &sc, scr, sb, &tb, &ub, &e);
                    CHECK_MSG(st == ccs_status_ok, "%s: measure: %s", ctx, e.message);
                    void *tm = malloc(tb ? tb : 8), *um = malloc(ub ? ub : 8);
                    if (st == ccs_status_ok) st = ccs_topology_build(&cm2, &sc, tm, tb, scr, sb, &topo, &e);
                    ccs_surface *s3 = NULL;
                    if (st == ccs_status_ok) st = ccs_surface_update(topo, mp, 0, um, ub, &s3, &e);
                    CHECK_MSG(st == ccs_status_ok, "%s: topology/update: %s", ctx, e.message);
                    if (st == ccs_status_ok) {
                        char c2[300];
                        snprintf(c2, sizeof c2, "%s update", ctx);
                        compare(s3, set, q, n, c2);
                        /* and a set built on the update evaluates the build */
                        void *qm3;
                        ccs_sample_set *set3 = make_set(s3, q, n, &qm3);
                        if (set3) {
                            snprintf(c2, sizeof c2, "%s set of update on build", ctx);
                            compare(s, set3, q, n, c2);
                        }
                        free(qm3);
                    }
                    free(scr); free(tm); free(um);
                }
                free(mp);
            }

            /* 3. another topology refused, nothing written */
            if (set && other && rule == 0 && bm == 0) {
                ccs_mesh co = as_mesh(other, NULL, 0);
                void *om;
                ccs_surface *so = build(&co, &sc, &om);
                if (so) {
                    outs a;
                    ccs_error e;
                    outs_alloc(&a, n);
                    ccs_outputs va = outs_view(&a, 255u);
                    ccs_status st = ccs_sample_set_evaluate(so, set, &va, &e);
                    if (ccs_surface_ptex_face_count(so) != ptex)
                        CHECK_MSG(st == ccs_status_invalid_argument, "%s: set evaluated on %s: %s", ctx,
                                  other->name, ccs_status_string(st));
                    if (st == ccs_status_ok) {
                        /* the same layout (e.g. only creases or tags
                         * differ): then it must be right there too */
                        char c2[300];
                        snprintf(c2, sizeof c2, "%s set on %s (same layout)", ctx, other->name);
                        compare(so, set, q, n, c2);
                        ++same_layout;
                    } else {
                        CHECK(st == ccs_status_invalid_argument);
                        int untouched = 1;
                        for (size_t i = 0; i < 3 * n && untouched; ++i) {
                            unsigned char z[8];
                            memcpy(z, &a.a[0][i], 8);
                            for (int k = 0; k < 8; ++k) untouched &= z[k] == 0xA5;
                        }
                        CHECK_MSG(untouched, "%s: refused evaluation wrote outputs", ctx);
                        ++refused;
                    }
                    outs_free(&a);
                }
                free(om);
            }
            free(qmem);
            free(q);
            free(smem);
        }
}

/* ---- 4: edges of the contract ------------------------------------------------ */

static void check_contract(const tmesh *m) {
    ccs_mesh cm = as_mesh(m, NULL, 0);
    void *smem;
    ccs_surface *s = build(&cm, NULL, &smem);
    CHECK_MSG(s != NULL, "%s: build failed", m->name);
    if (!s) return;
    int ptex = ccs_surface_ptex_face_count(s);
    ccs_error e;
    ccs_sample_set *set = NULL;

    /* the same counts, another layout (every face's first corner moved:
     * the patches at extraordinary vertices turn): refused */
    {
        int nidx = 0;
        for (int f = 0; f < m->obj.face_count; ++f) nidx += m->obj.face_sizes[f];
        int *fv = (int *)malloc(sizeof(int) * (size_t)nidx);
        for (int f = 0, o = 0; f < m->obj.face_count; o += m->obj.face_sizes[f++])
            for (int k = 0; k < m->obj.face_sizes[f]; ++k)
                fv[o + k] = m->obj.face_vertices[o + (k + 1) % m->obj.face_sizes[f]];
        ccs_mesh cr = cm;
        cr.face_vertices = fv;
        void *rm;
        ccs_surface *sr = build(&cr, NULL, &rm);
        ccs_sample qs[3] = {{0, 0.1, 0.2}, {1, 0.0, 0.0}, {2, 0.9, 0.01}};
        void *mq;
        ccs_sample_set *ss = make_set(s, qs, 3, &mq);
        CHECK(sr && ccs_surface_ptex_face_count(sr) == ptex);
        if (sr && ss) {
            outs a;
            outs_alloc(&a, 3);
            ccs_outputs va = outs_view(&a, 255u);
            ccs_status st = ccs_sample_set_evaluate(sr, ss, &va, &e);
            CHECK_MSG(st == ccs_status_invalid_argument, "rotated faces: %s", ccs_status_string(st));
            printf("4. rotated faces (same counts, other layout): %s\n", e.message);
            outs_free(&a);
        }
        free(mq);
        free(rm);
        free(fv);
    }

    /* empty */
    size_t b0 = ccs_sample_set_bytes(s, 0);
    CHECK(b0 > 0);
    void *mem0 = malloc(b0);
    CHECK(ccs_sample_set_build(s, NULL, 0, mem0, b0, &set, &e) == ccs_status_ok && set);
    {
        ccs_outputs none;
        memset(&none, 0, sizeof none);
        CHECK(ccs_sample_set_evaluate(s, set, &none, &e) == ccs_status_ok);
    }
    free(mem0);

    /* one sample, every output */
    ccs_sample one = {ptex - 1, 0.3, 0.7};
    void *m1;
    ccs_sample_set *s1 = make_set(s, &one, 1, &m1);
    if (s1) compare(s, s1, &one, 1, "one sample");
    /* the bytes grow by 32 a sample */
    CHECK(ccs_sample_set_bytes(s, 1) == b0 + 32);
    CHECK(ccs_sample_set_bytes(s, 1000) == b0 + 32000);
    CHECK(ccs_sample_set_bytes(NULL, 5) == 0);

    /* invalid samples: the index named, nothing built, memory untouched */
    enum { NQ = 20 };
    ccs_sample q[NQ];
    for (int i = 0; i < NQ; ++i) { q[i].face = i % ptex; q[i].u = 0.5; q[i].v = 0.25; }
    struct { int face; double u, v; ccs_status st; } bad[] = {
        {-1, 0.5, 0.5, ccs_status_face_out_of_range},
        {0, 0.5, 0.5, ccs_status_face_out_of_range},   /* face = ptex */
        {0, NAN, 0.5, ccs_status_uv_out_of_range},
        {0, 0.5, NAN, ccs_status_uv_out_of_range},
        {0, 1.0000000000000002, 0.5, ccs_status_uv_out_of_range},
        {0, 0.5, -1e-300, ccs_status_uv_out_of_range},
        {0, INFINITY, 0.5, ccs_status_uv_out_of_range},
    };
    size_t nb = ccs_sample_set_bytes(s, NQ);
    unsigned char *mb = (unsigned char *)malloc(nb);
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        ccs_sample qq[NQ];
        memcpy(qq, q, sizeof q);
        int at = (int)(3 + 5 * k) % NQ;
        qq[at].face = k == 1 ? ptex : bad[k].face;
        qq[at].u = bad[k].u;
        qq[at].v = bad[k].v;
        memset(mb, 0x77, nb);
        ccs_sample_set *ps = (ccs_sample_set *)(void *)mb;
        ccs_status st = ccs_sample_set_build(s, qq, NQ, mb, nb, &ps, &e);
        CHECK_MSG(st == bad[k].st && e.status == bad[k].st, "bad sample %zu: %s", k, ccs_status_string(st));
        CHECK_MSG(e.sample == at, "bad sample %zu: err->sample %lld, expected %d", k, e.sample, at);
        CHECK(ps == NULL);
        int untouched = 1;
        for (size_t i = 0; i < nb; ++i) untouched &= mb[i] == 0x77;
        CHECK_MSG(untouched, "bad sample %zu: memory written", k);
    }
    /* too small, NULL and misaligned */
    {
        ccs_sample_set *ps = NULL;
        ccs_status st = ccs_sample_set_build(s, q, NQ, mb, nb - 1, &ps, &e);
        CHECK(st == ccs_status_workspace_too_small && e.bytes_needed == nb && ps == NULL);
        st = ccs_sample_set_build(s, q, NQ, NULL, 0, &ps, &e);
        CHECK(st == ccs_status_workspace_too_small && e.bytes_needed == nb);
        CHECK(ccs_sample_set_build(s, q, NQ, mb + 4, nb - 8, &ps, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_build(NULL, q, NQ, mb, nb, &ps, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_build(s, NULL, NQ, mb, nb, &ps, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_build(s, q, NQ, mb, nb, NULL, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_build(s, q, NQ, mb, nb, &ps, NULL) == ccs_status_ok && ps);
        ccs_outputs none;
        memset(&none, 0, sizeof none);
        CHECK(ccs_sample_set_evaluate(s, NULL, &none, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_evaluate(NULL, ps, &none, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_evaluate(s, ps, NULL, &e) == ccs_status_invalid_argument);
        CHECK(ccs_sample_set_evaluate(s, (const ccs_sample_set *)smem, &none, &e) == ccs_status_invalid_argument);
    }
    free(mb);
    free(m1);
    free(smem);
}

/* ---- 5: threads --------------------------------------------------------------- */

typedef struct job {
    const ccs_surface *s;
    const ccs_sample_set *set;
    outs o;
    int rounds;
    ccs_status st;
} job;

static void *run_job(void *arg) {
    job *j = (job *)arg;
    ccs_outputs v = outs_view(&j->o, 255u);
    for (int r = 0; r < j->rounds; ++r) {
        ccs_error e;
        ccs_status st = ccs_sample_set_evaluate(j->s, j->set, &v, &e);
        if (st != ccs_status_ok) j->st = st;
    }
    return NULL;
}

static void check_threads(const tmesh *m) {
    ccs_mesh cm = as_mesh(m, NULL, 0);
    void *smem;
    ccs_surface *s = build(&cm, NULL, &smem);
    CHECK_MSG(s != NULL, "%s: build failed", m->name);
    if (!s) return;
    tu_rng r = {12345};
    int ptex = ccs_surface_ptex_face_count(s);
    size_t cap = (size_t)ptex * 60;
    ccs_sample *q = (ccs_sample *)malloc(sizeof *q * cap);
    size_t n = make_samples(ptex, &r, q, cap);
    void *qm;
    ccs_sample_set *set = make_set(s, q, n, &qm);
    outs ref;
    outs_alloc(&ref, n);
    ccs_outputs vr = outs_view(&ref, 255u);
    CHECK(ccs_surface_evaluate(s, q, n, &vr, NULL) == ccs_status_ok);
    for (int nt = 1; nt <= 6 && set; ++nt) {
        job jobs[6];
        pthread_t th[6];
        for (int t = 0; t < nt; ++t) {
            jobs[t].s = s; jobs[t].set = set; jobs[t].rounds = 3; jobs[t].st = ccs_status_ok;
            outs_alloc(&jobs[t].o, n);
            CHECK(pthread_create(&th[t], NULL, run_job, &jobs[t]) == 0);
        }
        int same = 1;
        for (int t = 0; t < nt; ++t) {
            pthread_join(th[t], NULL);
            CHECK(jobs[t].st == ccs_status_ok);
            char ctx[64];
            snprintf(ctx, sizeof ctx, "%.30s thread %d of %d", m->name, t, nt);
            same &= outs_equal(&jobs[t].o, &ref, NULL, 255u, ctx);
            outs_free(&jobs[t].o);
        }
        if (same) printf("threads: %s, %d threads on one set of %zu samples: identical\n", m->name, nt, n);
    }
    outs_free(&ref);
    free(qm);
    free(q);
    free(smem);
}

static int cmp_names(const void *a, const void *b) {
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

enum { MAXMESH = 200 };

static int load(const char *path, const char *name, tmesh *m) {
    char msg[256];
    snprintf(m->name, sizeof m->name, "%s", name);
    return ccs_obj_load(path, &m->obj, msg, sizeof msg);
}

int main(void) {
    static tmesh meshes[MAXMESH];
    char *names[MAXMESH];
    int nnames = 0, nm = 0;
    DIR *d = opendir(CCS_DATA_DIR "/meshes");
    CHECK_MSG(d != NULL, "cannot open %s", CCS_DATA_DIR "/meshes");
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) != NULL && nnames < MAXMESH - 2) {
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
    for (int i = 0; i < nnames; ++i) {
        char path[512];
        snprintf(path, sizeof path, "%s/meshes/%s", CCS_DATA_DIR, names[i]);
        if (load(path, names[i], &meshes[nm]) == 0) ++nm;
        else CHECK_MSG(0, "cannot load %s", path);
        free(names[i]);
    }
    if (load(CCS_SOURCE_DIR "/examples/ev_cage.obj", "ev_cage.obj", &meshes[nm]) == 0) ++nm;
    else CHECK_MSG(0, "cannot load examples/ev_cage.obj");
    CHECK_MSG(nm >= 40, "only %d meshes", nm);

    int threads_only = getenv("CCS_TEST_THREADS_ONLY") != NULL;
    if (!threads_only) {
        int built = 0, skipped = 0;
        for (int i = 0; i < nm; ++i) check_mesh(&meshes[i], &meshes[(i + 1) % nm], &built, &skipped);
        printf("1-3. %d meshes x 3 rules x 2 boundary modes: %d surfaces checked, %d rejected by the build "
               "(skipped); %lld samples bit-identical to ccs_surface_evaluate (3 output sets each), "
               "shuffled order, moved build and update; on the next mesh's surface: %d refused, "
               "%d of the same layout evaluated right\n",
               nm, built, skipped, compared, refused, same_layout);
        printf("   float variants: %lld samples of float (u,v), interleaved (stride %d) and packed float "
               "outputs of ccs_surface_evaluatef and ccs_sample_set_evaluatef equal the double values rounded "
               "to float, bit for bit; bad strides and a misaligned pointer refused\n",
               compared_f, FSTRIDE);
        CHECK(compared_f > 0);
        check_contract(&meshes[nm - 1]);
        printf("4. empty set, one sample, invalid samples, too small, NULL / misaligned: checked\n");
    }
    check_threads(&meshes[nm - 1]);
    for (int i = 0; i < nm; ++i) ccs_obj_free(&meshes[i].obj);
    return TEST_RESULT();
}
