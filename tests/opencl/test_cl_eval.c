/* OpenCL batch evaluator against the double CPU path (ccs_surface_evaluate).
 *
 * Meshes: catmark_cube, catmark_toroidal_tet, catmark_righthanded,
 * catmark_smoothtris0 (tests/data/meshes), open meshes (catmark_xord_boundary,
 * _edgecorner, _fvar_bound3, _quadstrips, both boundary modes), catmark_cube with two
 * infinitely sharp edges (a valence-3 crease vertex and two darts), and a generated mesh whose
 * extraordinary vertices have every valence 3..max_valence and one above
 * it (run-time table): disjoint n-gonal prisms, n = 3..max+1, whose cap
 * centres get valence n after the first Catmull–Clark step and whose
 * corners have valence 3. Schemes: plain CC and the paper's rule at the
 * default delta*(n).
 *
 * Samples per mesh and scheme: 1M uniform random (face, u, v), plus every
 * extraordinary corner exactly (flagged by the CPU path) and 64 samples
 * within 1e-6 of each (radii 1e-9..1e-6, log-uniform).
 *
 * Tolerances (the device computes in float32, eps32 = 6e-8):
 *   P:   |P_cl - P_cpu| <= 1e-5 * bounding-box diagonal (the requirement).
 *   Su, Sv (and second derivatives, checked on a subset): the data and
 *        tables are rounded to float, so a derivative carries an absolute
 *        error ~ eps32 * |control points| * (the 2^(m+1) * 2^d chain-rule
 *        scale) * (sum of |basis weights|, < 4) on levels 1 and 2 (which
 *        use absolute positions) and a relative error ~ (m + K) * eps32 on
 *        deeper levels (which use coefficients relative to the limit
 *        point). We require
 *            |dS_cl - dS_cpu| <= 1e-3 * |dS_cpu| + 1e-5 * diag * 4^(d+1),
 *        i.e. float-rounding-sized errors with a margin of ~20x, and report
 *        the measured maxima. Second derivatives use 1e-3 and 16^(d+1),
 *        plus 256 eps32 |S'| / r at distance r from a cell corner, the
 *        float rounding of a fan patch's relative net (see compare()). 
 * Near an EV the samples' (u,v) are rounded to float before both paths
 * see them: the device receives float parameters, and at an EV off the
 * ptex origin (u0 = 0.25, 0.5, ...) a 1e-7 offset is only resolved to 2^-24
 * there; comparing the function at one parameter separates that from the
 * evaluation error.
 *
 * The same samples (random, and near EVs with and without second
 * derivatives) also go through a prepared sample set on the device
 * (ccs_cl_sample_set_upload of a CPU-built set), at the same tolerances:
 * outputs in the caller's order, and grouped ones, which mapped back
 * through ccs_sample_set_order must equal the caller-order ones bit for
 * bit.
 *
 * Also: batches of 0, 1 and odd sizes; a batch split in many device
 * allocations (max_alloc_bytes forced small) must equal the unsplit one;
 * f32 host buffers equal the f64 ones rounded; invalid samples, an unknown
 * device and a failing build return their statuses.
 *
 * Exit 77 (skip) only when no OpenCL platform or device exists at all. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "ccsmooth.h"
#include "ccsmooth_cl.h"
#include "obj_reader.h"
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct mesh {
    int nv, nf;
    double *pos;
    int *sizes, *verts;
    char name[64];
} mesh;

static double diag_of(const mesh *m)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < m->nv; ++i)
        for (int c = 0; c < 3; ++c) {
            lo[c] = fmin(lo[c], m->pos[3 * i + c]);
            hi[c] = fmax(hi[c], m->pos[3 * i + c]);
        }
    return sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/* Disjoint n-gonal prisms, n = 3..nmax, along x. */
static mesh prisms(int nmax)
{
    mesh m;
    memset(&m, 0, sizeof m);
    int nv = 0, nf = 0, nidx = 0;
    for (int n = 3; n <= nmax; ++n) { nv += 2 * n; nf += n + 2; nidx += 4 * n + 2 * n; }
    m.pos = malloc(sizeof(double) * 3 * (size_t)nv);
    m.sizes = malloc(sizeof(int) * (size_t)nf);
    m.verts = malloc(sizeof(int) * (size_t)nidx);
    int v = 0, f = 0, k = 0;
    double x0 = 0;
    for (int n = 3; n <= nmax; ++n) {
        double r = 1.0 + 0.05 * n;
        int b = v;
        for (int l = 0; l < 2; ++l)
            for (int i = 0; i < n; ++i) {
                double a = 2 * PI * i / n;
                m.pos[3 * v] = x0 + r * cos(a);
                m.pos[3 * v + 1] = r * sin(a);
                m.pos[3 * v + 2] = l ? 1.0 + 0.02 * n : 0.0;
                ++v;
            }
        /* bottom cap (seen from below: clockwise in xy), top cap, sides */
        m.sizes[f++] = n;
        for (int i = 0; i < n; ++i) m.verts[k++] = b + (n - i) % n;
        m.sizes[f++] = n;
        for (int i = 0; i < n; ++i) m.verts[k++] = b + n + i;
        for (int i = 0; i < n; ++i) {
            m.sizes[f++] = 4;
            m.verts[k++] = b + i;
            m.verts[k++] = b + (i + 1) % n;
            m.verts[k++] = b + n + (i + 1) % n;
            m.verts[k++] = b + n + i;
        }
        x0 += 2 * r + 0.5;
    }
    m.nv = nv; m.nf = nf;
    snprintf(m.name, sizeof m.name, "prisms 3..%d", nmax);
    return m;
}

static int load(const char *file, mesh *m)
{
    char path[1024], err[256];
    ccs_obj o;
    snprintf(path, sizeof path, "%s/meshes/%s", CCS_DATA_DIR, file);
    if (ccs_obj_load(path, &o, err, sizeof err)) { fprintf(stderr, "%s\n", err); return -1; }
    m->nv = o.vertex_count; m->nf = o.face_count;
    m->pos = o.positions; m->sizes = o.face_sizes; m->verts = o.face_vertices;
    o.positions = NULL; o.face_sizes = NULL; o.face_vertices = NULL;
    ccs_obj_free(&o);
    snprintf(m->name, sizeof m->name, "%s", file);
    return 0;
}

/* Boundary interpolation of the meshes built next (open meshes), and
 * their infinitely sharp creases. */
static int g_boundary = ccs_boundary_edge_and_corner;
static int g_ncrease, g_crease[8];
/* The rounding gathered in a fan's relative net, in eps32 |S'| / r (see
 * compare()): measured up to ~50 at boundary fans. At a dart of valence 3
 * it measured 5.7e3 at r = 2.7e-11 (the dart's subdominant eigenvalue,
 * 0.462, makes |S'| tend to 0 like r^0.11, so a bound in |S'| undercounts
 * its net's size); the creased run allows 16384. */
static double g_fan_rounding = 256;
static double g_sharp[4] = {10, 10, 10, 10};

static ccs_surface *build(const mesh *m, const ccs_scheme *sch)
{
    ccs_mesh cm = {.vertex_count = m->nv, .positions = m->pos, .face_count = m->nf, .face_sizes = m->sizes,
                   .face_vertices = m->verts, .boundary = g_boundary,
                   .crease_count = g_ncrease, .crease_vertices = g_crease, .crease_sharpness = g_sharp};
    size_t bytes;
    ccs_error err;
    if (ccs_surface_memory_bound(&cm, sch, &bytes) != ccs_status_ok) return NULL;
    void *mem = malloc(bytes);
    ccs_surface *s;
    if (ccs_surface_build(&cm, sch, mem, bytes, &s, &err) != ccs_status_ok) {
        fprintf(stderr, "%s: build: %s\n", m->name, err.message);
        free(mem);
        return NULL;
    }
    return s;
}

static double n3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static double d3(const double *a, const double *b)
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return n3(d);
}

/* Ptex depth of each face, read through the evaluator: the finest grid
 * whose cell corners are EVs is found by probing; here the depth only
 * scales tolerances, so the isolation level bounds it. */
static int depth_bound(const ccs_surface *s) { int L = ccs_surface_isolation_level(s); return L < 0 ? 2 : L; }

/* The device path compare() checks: the one-shot call, or a prepared
 * sample set of the same samples (built on the CPU, uploaded), its
 * outputs in the caller's order, or in the set's order mapped back
 * through ccs_sample_set_order (and then equal, bit for bit, to the
 * caller-order outputs). */
enum { PATH_ONE_SHOT, PATH_SET, PATH_SET_GROUPED };
static int g_path = PATH_ONE_SHOT;
static const char *const g_path_name[] = {"", " (sample set)", " (sample set, grouped)"};

static ccs_cl_status cl_path(ccs_cl_surface *cs, const ccs_surface *s, const ccs_sample *q, size_t n,
                             const ccs_cl_outputs *co, ccs_cl_error *ce)
{
    if (g_path == PATH_ONE_SHOT) return ccs_cl_evaluate(cs, q, n, co, NULL, ce);
    size_t bytes = ccs_sample_set_bytes(s, n);
    void *mem = malloc(bytes ? bytes : 8);
    ccs_sample_set *set = NULL;
    ccs_cl_sample_set *dset = NULL;
    ccs_error err;
    ccs_cl_status st = ccs_cl_status_invalid_argument;
    if (!mem || ccs_sample_set_build(s, q, n, mem, bytes, &set, &err) != ccs_status_ok) {
        snprintf(ce->message, sizeof ce->message, "ccs_sample_set_build failed");
        free(mem);
        return st;
    }
    st = ccs_cl_sample_set_upload(cs, set, &dset, ce);
    if (st == ccs_cl_status_ok) st = ccs_cl_sample_set_evaluate(cs, dset, co, NULL, ce);
    if (st == ccs_cl_status_ok && g_path == PATH_SET_GROUPED) {
        /* The grouped outputs, mapped to the caller's order, must be the
         * caller-order call's bits. */
        size_t *order = malloc(sizeof(size_t) * (n ? n : 1));
        double *g = malloc(sizeof(double) * 3 * 7 * (n ? n : 1));
        unsigned char *gf = malloc(n ? n : 1);
        ccs_cl_outputs go = *co;
        void *const src[7] = {co->P, co->Su, co->Sv, co->Suu, co->Suv, co->Svv, co->N};
        void **dst[7] = {&go.P, &go.Su, &go.Sv, &go.Suu, &go.Suv, &go.Svv, &go.N};
        for (int k = 0; k < 7; ++k) *dst[k] = src[k] ? g + 3 * (size_t)k * n : NULL;
        go.flags = co->flags ? gf : NULL;
        st = ccs_cl_sample_set_evaluate_grouped(cs, dset, &go, NULL, ce);
        CHECK(ccs_sample_set_order(set, order, NULL) == ccs_status_ok);
        long differ = 0;
        for (size_t j = 0; j < n && st == ccs_cl_status_ok; ++j) {
            for (int k = 0; k < 7; ++k)
                if (src[k] && memcmp((double *)src[k] + 3 * order[j], g + 3 * ((size_t)k * n + j), 3 * sizeof(double)))
                    ++differ;
            if (co->flags && co->flags[order[j]] != gf[j]) ++differ;
        }
        CHECK_MSG(differ == 0, "grouped device set: %ld outputs differ from the caller-order ones", differ);
        free(order); free(g); free(gf);
    }
    ccs_cl_sample_set_release(dset);
    free(mem);
    return st;
}

typedef struct maxerr { double P, d1, d2; double d1_rel, d1_abs; } maxerr;

/* Compares CL (f64 host buffers) against CPU on the samples; d2: also
 * second derivatives. Returns the number of violations. */
static long compare(ccs_cl_surface *cs, const ccs_surface *s, const ccs_sample *q, size_t n, double diag,
                    int d2, const char *what, maxerr *me)
{
    size_t b3 = sizeof(double) * 3 * n;
    double *cpu = malloc(6 * b3), *gpu = malloc(6 * b3);
    unsigned char *fc = malloc(n + 1), *fg = malloc(n + 1);
    ccs_outputs o = {cpu, cpu + 3 * n, cpu + 6 * n, d2 ? cpu + 9 * n : NULL, d2 ? cpu + 12 * n : NULL,
                     d2 ? cpu + 15 * n : NULL, NULL, fc};
    ccs_error err;
    ccs_status st = ccs_surface_evaluate(s, q, n, &o, &err);
    CHECK_MSG(CCS_SUCCEEDED(st), "%s: cpu: %s", what, err.message);
    ccs_cl_outputs co;
    memset(&co, 0, sizeof co);
    co.precision = ccs_cl_f64;
    co.P = gpu; co.Su = gpu + 3 * n; co.Sv = gpu + 6 * n;
    if (d2) { co.Suu = gpu + 9 * n; co.Suv = gpu + 12 * n; co.Svv = gpu + 15 * n; }
    co.flags = fg;
    ccs_cl_error ce;
    ccs_cl_status cst = cl_path(cs, s, q, n, &co, &ce);
    CHECK_MSG(cst == ccs_cl_status_ok, "%s: cl%s: %s", what, g_path_name[g_path], ce.message);
    long bad = 0;
    int dmax = depth_bound(s);
    double s1 = 1e-5 * diag * pow(4.0, dmax + 1), s2 = 1e-5 * diag * pow(16.0, dmax + 1);
    for (size_t i = 0; i < n && cst == ccs_cl_status_ok; ++i) {
        double eP = d3(gpu + 3 * i, cpu + 3 * i) / diag;
        if (eP > me->P) me->P = eP;
        if (!(eP <= 1e-5)) {
            if (bad++ < 5) fprintf(stderr, "%s: sample %zu (face %d, %.17g, %.17g): P error %.3g of diag\n", what, i,
                                   q[i].face, q[i].u, q[i].v, eP);
        }
        if (fc[i] != fg[i] && bad++ < 5) fprintf(stderr, "%s: sample %zu: flags %d vs %d\n", what, i, fc[i], fg[i]);
        /* Fan patches (boundary and corner vertices) take second
         * derivatives from second differences of a net relative to the
         * limit point, whose points are ~|S'| r in size at distance r from
         * the vertex: in float32 that leaves an absolute error of about
         * eps32 |S'| / r (patch units) in S'', times the rounding gathered
         * over the ~log2(1/r) steps down to the sample's level (measured
         * up to ~50 at r = 1e-10). Where that bound exceeds |S''| itself
         * the float result has no digits to compare (closer than ~1e-10
         * to a fan vertex), and S'' is skipped. */
        double side = ldexp(1.0, dmax), gu = q[i].u * side, gv = q[i].v * side;
        double ru = fabs(gu - floor(gu + 0.5)), rv = fabs(gv - floor(gv + 0.5)), r = sqrt(ru * ru + rv * rv) / side;
        double d1ref = fmax(n3(cpu + 3 * (n + i)), n3(cpu + 3 * (2 * n + i)));
        double fan2 = g_fan_rounding * 6e-8 * d1ref / (side * fmax(r, 1e-300));
        for (int k = 1; k < (d2 ? 6 : 3); ++k) {
            const double *a = gpu + 3 * (k * n + i), *b = cpu + 3 * (k * n + i);
            double e = d3(a, b), ref = n3(b), tol = 1e-3 * ref + (k < 3 ? s1 : s2 + fan2);
            if (!isfinite(ref)) continue;  /* overflowed on the CPU too: not comparable */
            if (k >= 3 && fan2 > ref) continue;  /* no float digits left by the bound above */
            double *use = k < 3 ? &me->d1 : &me->d2;
            if (e / tol > *use) *use = e / tol;
            if (k < 3 && ref >= 1e-2 * diag && e / ref > me->d1_rel) me->d1_rel = e / ref;
            if (!(e <= tol)) {
                if (bad++ < 5)
                    fprintf(stderr, "%s: sample %zu (face %d, %.9g, %.9g): derivative %d error %.3g, |ref| %.3g "
                            "(fan rounding: %.3g eps32 |S'| / r)\n", what, i, q[i].face, q[i].u, q[i].v, k, e, ref,
                            e * side * fmax(r, 1e-300) / (6e-8 * d1ref));
            }
        }
    }
    free(cpu); free(gpu); free(fc); free(fg);
    return bad;
}

/* Exact EV corners: cell corners at multiples of 1/4 flagged by the CPU. */
static size_t ev_corners(const ccs_surface *s, ccs_sample **out)
{
    int np = ccs_surface_ptex_face_count(s);
    size_t n = (size_t)np * 25, k = 0;
    ccs_sample *q = malloc(sizeof *q * n);
    unsigned char *fl = malloc(n);
    for (int f = 0; f < np; ++f)
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j) { q[k].face = f; q[k].u = i / 4.0; q[k].v = j / 4.0; ++k; }
    ccs_outputs o;
    memset(&o, 0, sizeof o);
    o.flags = fl;
    double *P = malloc(sizeof(double) * 3 * n);
    o.P = P;
    ccs_surface_evaluate(s, q, n, &o, NULL);
    size_t m = 0;
    for (size_t i = 0; i < n; ++i) if (fl[i] & CCS_FLAG_CORNER) q[m++] = q[i];
    free(fl); free(P);
    *out = q;
    return m;
}

static double clampu(double x) { return x < 0 ? -x : x > 1 ? 2 - x : x; }

static void test_mesh(ccs_cl_context *ctx, const mesh *m, const ccs_scheme *sch, const char *sname, size_t nrand)
{
    ccs_surface *s = build(m, sch);
    CHECK_MSG(s != NULL, "%s: build failed", m->name);
    if (!s) return;
    double diag = diag_of(m);
    ccs_cl_surface *cs = NULL;
    ccs_cl_error ce;
    ccs_cl_status st = ccs_cl_surface_upload(ctx, s, &cs, &ce);
    CHECK_MSG(st == ccs_cl_status_ok, "%s: upload: %s", m->name, ce.message);
    if (st != ccs_cl_status_ok) { free(s); return; }
    int np = ccs_surface_ptex_face_count(s);
    tu_rng r = {0x243F6A8885A308D3ull ^ (uint64_t)np};
    ccs_sample *q = malloc(sizeof *q * nrand);
    for (size_t i = 0; i < nrand; ++i) {
        q[i].face = (int)(tu_next(&r) % (uint64_t)np);
        q[i].u = tu_uniform(&r);
        q[i].v = tu_uniform(&r);
    }
    char what[160];
    maxerr me = {0, 0, 0, 0, 0};
    snprintf(what, sizeof what, "%s [%s] random", m->name, sname);
    long bad = compare(cs, s, q, nrand, diag, 0, what, &me);
    maxerr me2 = {0, 0, 0, 0, 0};
    bad += compare(cs, s, q, nrand < 100000 ? nrand : 100000, diag, 1, what, &me2);
    /* EV corners and their 1e-6 neighbourhoods. */
    ccs_sample *ev;
    size_t nev = ev_corners(s, &ev);
    size_t nn = nev * 65;
    ccs_sample *near = malloc(sizeof *near * (nn ? nn : 1));
    size_t k = 0;
    for (size_t e = 0; e < nev; ++e) {
        near[k++] = ev[e];
        for (int j = 0; j < 64; ++j) {
            double rad = pow(10.0, -9.0 + 3.0 * tu_uniform(&r)), a = 2 * PI * tu_uniform(&r);
            ccs_sample x = ev[e];
            x.u = (double)(float)clampu(x.u + rad * cos(a));
            x.v = (double)(float)clampu(x.v + rad * sin(a));
            near[k++] = x;
        }
    }
    maxerr me3 = {0, 0, 0, 0, 0};
    snprintf(what, sizeof what, "%s [%s] near EVs", m->name, sname);
    if (nn) bad += compare(cs, s, near, nn, diag, 1, what, &me3);
    /* The same samples through a prepared set on the device, in the
     * caller's order and grouped (a shuffled order: the samples are
     * random), against the same CPU results and tolerances. */
    maxerr ms1 = {0, 0, 0, 0, 0}, ms2 = {0, 0, 0, 0, 0}, ms3 = {0, 0, 0, 0, 0};
    for (g_path = PATH_SET; g_path <= PATH_SET_GROUPED; ++g_path) {
        snprintf(what, sizeof what, "%s [%s] random%s", m->name, sname, g_path_name[g_path]);
        bad += compare(cs, s, q, nrand, diag, 0, what, &ms1);
        bad += compare(cs, s, q, nrand < 100000 ? nrand : 100000, diag, 1, what, &ms2);
        snprintf(what, sizeof what, "%s [%s] near EVs%s", m->name, sname, g_path_name[g_path]);
        if (nn) bad += compare(cs, s, near, nn, diag, 0, what, &ms3);
        if (nn) bad += compare(cs, s, near, nn, diag, 1, what, &ms3);
    }
    g_path = PATH_ONE_SHOT;
    CHECK_MSG(bad == 0, "%s [%s]: %ld violations", m->name, sname, bad);
    printf("%-24s sample set: max P error %.2e of diag (near EVs %.2e); share of the tolerance used: Su,Sv %.2e, "
           "2nd %.2e, near EVs %.2e, %.2e\n", m->name, ms1.P, ms3.P, ms1.d1, ms2.d2, ms3.d1, ms3.d2);
    printf("%-24s %-14s %7zu random + %5zu EVs x 65: max P error %.2e of diag (near EVs %.2e); share of the "
           "tolerance used: Su,Sv %.2e, 2nd %.2e, near EVs %.2e, %.2e; max rel. Su,Sv error %.2e\n",
           m->name, sname, nrand, nev, me.P, me3.P, me.d1, me2.d2, me3.d1, me3.d2, me.d1_rel);
    free(q); free(ev); free(near);
    ccs_cl_surface_release(cs);
    free(s);
}

/* Batch sizes, splitting, f32 buffers, invalid samples. */
static void test_batches(const mesh *m)
{
    ccs_surface *s = build(m, NULL);
    CHECK(s != NULL);
    if (!s) return;
    ccs_cl_options opt;
    memset(&opt, 0, sizeof opt);
    ccs_cl_context *big = NULL, *small = NULL;
    ccs_cl_error ce;
    CHECK(ccs_cl_context_create(&opt, &big, &ce) == ccs_cl_status_ok);
    opt.max_alloc_bytes = 12 * 1000 + 5;  /* 1000 samples per device batch */
    CHECK_MSG(ccs_cl_context_create(&opt, &small, &ce) == ccs_cl_status_ok, "%s", ce.message);
    ccs_cl_surface *cb = NULL, *cs = NULL;
    /* The upload itself must fit the small limit: this mesh's data does. */
    CHECK(ccs_cl_surface_upload(big, s, &cb, &ce) == ccs_cl_status_ok);
    ccs_cl_status up = ccs_cl_surface_upload(small, s, &cs, &ce);
    CHECK_MSG(up == ccs_cl_status_out_of_device_memory, "small upload: %s", ccs_cl_status_string(up));
    ccs_cl_context_destroy(small);
    small = NULL;
    size_t dbytes = 0;
    {
        ccs_cl_surface *probe = cb;
        dbytes = ccs_cl_surface_bytes(probe);
    }
    opt.max_alloc_bytes = dbytes;  /* every surface buffer fits; batches of dbytes/12 samples */
    CHECK(ccs_cl_context_create(&opt, &small, &ce) == ccs_cl_status_ok);
    CHECK_MSG(ccs_cl_surface_upload(small, s, &cs, &ce) == ccs_cl_status_ok, "%s", ce.message);
    int np = ccs_surface_ptex_face_count(s);
    size_t N = dbytes / 12 * 3 + 7;  /* > 3 device batches, odd */
    tu_rng r = {77};
    ccs_sample *q = malloc(sizeof *q * N);
    for (size_t i = 0; i < N; ++i) {
        q[i].face = (int)(tu_next(&r) % (uint64_t)np);
        q[i].u = tu_uniform(&r); q[i].v = tu_uniform(&r);
    }
    double *a = malloc(sizeof(double) * 9 * N), *b = malloc(sizeof(double) * 9 * N);
    float *f = malloc(sizeof(float) * 9 * N);
    ccs_cl_outputs o;
    memset(&o, 0, sizeof o);
    o.precision = ccs_cl_f64;
    ccs_cl_timing tm;
    size_t sizes[] = {0, 1, 3, 17, 1001, 4097, N};
    for (size_t t = 0; t < sizeof sizes / sizeof sizes[0]; ++t) {
        size_t n = sizes[t];
        for (size_t i = 0; i < 9 * N; ++i) a[i] = b[i] = -7.0;
        o.P = a; o.Su = a + 3 * N; o.Sv = a + 6 * N;
        CHECK(ccs_cl_evaluate(cb, q, n, &o, &tm, &ce) == ccs_cl_status_ok);
        CHECK(n == 0 || tm.batches == 1);
        o.P = b; o.Su = b + 3 * N; o.Sv = b + 6 * N;
        CHECK(ccs_cl_evaluate(cs, q, n, &o, &tm, &ce) == ccs_cl_status_ok);
        if (n == N) { CHECK_MSG(tm.batches >= 4, "batches %zu", tm.batches); printf("split batch: %zu samples in %zu device batches\n", n, tm.batches); }
        CHECK(memcmp(a, b, sizeof(double) * 9 * N) == 0);
        /* untouched beyond n */
        CHECK(n == N || a[3 * n] == -7.0);
        /* matches the CPU's P */
        if (n) {
            double *cp = malloc(sizeof(double) * 3 * n);
            ccs_outputs co;
            memset(&co, 0, sizeof co);
            co.P = cp;
            ccs_surface_evaluate(s, q, n, &co, NULL);
            double e = 0;
            for (size_t i = 0; i < 3 * n; ++i) e = fmax(e, fabs(cp[i] - a[i]));
            CHECK_MSG(e <= 1e-5 * diag_of(m), "batch %zu: P error %g", n, e);
            free(cp);
        }
    }
    /* f32 host buffers: the f64 results rounded. */
    ccs_cl_outputs of;
    memset(&of, 0, sizeof of);
    of.precision = ccs_cl_f32;
    of.P = f; of.Su = f + 3 * N; of.Sv = f + 6 * N;
    CHECK(ccs_cl_evaluate(cs, q, N, &of, NULL, &ce) == ccs_cl_status_ok);
    o.P = a; o.Su = a + 3 * N; o.Sv = a + 6 * N;
    CHECK(ccs_cl_evaluate(cs, q, N, &o, NULL, &ce) == ccs_cl_status_ok);
    size_t diff = 0;
    for (size_t i = 0; i < 9 * N; ++i) diff += (double)f[i] != a[i];
    CHECK_MSG(diff == 0, "%zu f32 values differ from the f64 ones", diff);
    /* The copy path (device output buffers, then a host copy or conversion:
     * what GPUs take; CPU devices write into these arrays directly) gives
     * the same bits, split into the same batches. */
    {
        setenv("CCSMOOTH_CL_COPY_OUTPUTS", "1", 1);
        ccs_cl_context *cc = NULL;
        ccs_cl_surface *ccs = NULL;
        CHECK(ccs_cl_context_create(&opt, &cc, &ce) == ccs_cl_status_ok);
        unsetenv("CCSMOOTH_CL_COPY_OUTPUTS");
        CHECK(cc && ccs_cl_surface_upload(cc, s, &ccs, &ce) == ccs_cl_status_ok);
        double *c64 = malloc(sizeof(double) * 9 * N);
        float *c32 = malloc(sizeof(float) * 9 * N);
        ccs_cl_outputs oc = o;
        oc.P = c64; oc.Su = c64 + 3 * N; oc.Sv = c64 + 6 * N;
        CHECK(ccs && ccs_cl_evaluate(ccs, q, N, &oc, &tm, &ce) == ccs_cl_status_ok);
        CHECK(memcmp(c64, a, sizeof(double) * 9 * N) == 0);
        oc = of;
        oc.P = c32; oc.Su = c32 + 3 * N; oc.Sv = c32 + 6 * N;
        CHECK(ccs && ccs_cl_evaluate(ccs, q, N, &oc, &tm, &ce) == ccs_cl_status_ok);
        CHECK(memcmp(c32, f, sizeof(float) * 9 * N) == 0);
        printf("copy path: %zu samples in %zu batches, f64 and f32 equal to the direct path's\n", N, tm.batches);
        free(c64); free(c32);
        ccs_cl_surface_release(ccs);
        ccs_cl_context_destroy(cc);
    }
    /* Invalid samples: status, index, nothing written. */
    ccs_sample bad[4] = {{0, 0.5, 0.5}, {np, 0.5, 0.5}, {0, NAN, 0.1}, {0, 0.1, 1.5}};
    for (int k = 1; k < 4; ++k) {
        ccs_sample qq[3] = {bad[0], bad[k], bad[0]};
        for (int i = 0; i < 9; ++i) a[i] = -7.0;
        ccs_cl_status st = ccs_cl_evaluate(cs, qq, 3, &o, NULL, &ce);
        CHECK_MSG(st == ccs_cl_status_invalid_sample && ce.sample == 1, "invalid sample %d: %s", k, ccs_cl_status_string(st));
        CHECK(a[0] == -7.0);
        if (k == 1) printf("invalid sample message: %s\n", ce.message);
    }
    CHECK(ccs_cl_evaluate(NULL, q, 1, &o, NULL, &ce) == ccs_cl_status_invalid_argument);
    CHECK(ccs_cl_evaluate(cs, NULL, 1, &o, NULL, &ce) == ccs_cl_status_invalid_argument);
    free(q); free(a); free(b); free(f);
    ccs_cl_surface_release(cs);
    ccs_cl_surface_release(cb);
    ccs_cl_context_destroy(small);
    ccs_cl_context_destroy(big);
    free(s);
}

/* The selectors ccsmooth_cl.h documents, on the devices this machine has:
 * indices, "p:d", types in any case, and names found in the platform's
 * name, vendor or version or the device's name ("pocl" on PoCL, whose
 * platform is "Portable Computing Language", devices "pthread-..."). */
static void test_selectors(void)
{
    char list[8192], name[600];
    long len = ccs_cl_list_devices(list, sizeof list);
    CHECK(len > 0 && (size_t)len < sizeof list);
    int n = 0, first_cpu = -1, first_gpu = -1, first_pocl = -1;
    for (char *line = list; *line; ++n) {
        char *end = strchr(line, '\n');
        *end = 0;
        if (strstr(line, "(cpu)") && first_cpu < 0) first_cpu = n;
        if (strstr(line, "(gpu)") && first_gpu < 0) first_gpu = n;
        if (strstr(line, "Portable Computing Language") && first_pocl < 0) first_pocl = n;
        line = end + 1;
    }
    for (int i = 0; i < n; ++i) {
        char sel[16];
        snprintf(sel, sizeof sel, "%d", i);
        CHECK_MSG(ccs_cl_select_device(sel, name, sizeof name) == i, "selector \"%s\"", sel);
    }
    CHECK(ccs_cl_select_device("0:0", NULL, 0) == 0);
    CHECK(ccs_cl_select_device("999", NULL, 0) == -1);
    CHECK(ccs_cl_select_device("no-such-device-zz", name, sizeof name) == -1 && name[0] == 0);
    const char *types[] = {"cpu", "CPU", "Cpu"};
    for (int k = 0; k < 3; ++k)
        CHECK_MSG(ccs_cl_select_device(types[k], NULL, 0) == first_cpu, "selector \"%s\"", types[k]);
    CHECK(ccs_cl_select_device("gpu", NULL, 0) == first_gpu && ccs_cl_select_device("GPU", NULL, 0) == first_gpu);
    CHECK(ccs_cl_select_device(NULL, NULL, 0) == (first_gpu >= 0 ? first_gpu : first_cpu >= 0 ? first_cpu : 0));
    if (first_pocl >= 0) {
        const char *pocl[] = {"pocl", "PoCL", "portable computing", "pthread"};
        for (int k = 0; k < 4; ++k) {
            int got = ccs_cl_select_device(pocl[k], name, sizeof name);
            CHECK_MSG(got == first_pocl, "selector \"%s\" picks %d (%s), PoCL is %d", pocl[k], got, name, first_pocl);
        }
        printf("selectors: \"pocl\", \"portable computing\", \"pthread\" pick %s\n", name);
    }
    printf("selectors: %d devices, cpu %d, gpu %d\n", n, first_cpu, first_gpu);
}

/* Prepared device sets: empty, one sample, normals and f32 outputs, a
 * set of another layout, NULL arguments. */
static void test_set_edges(ccs_cl_context *ctx, const mesh *m, const mesh *other)
{
    ccs_surface *s = build(m, NULL), *s2 = build(other, NULL);
    CHECK(s != NULL && s2 != NULL);
    if (!s || !s2) { free(s); free(s2); return; }
    ccs_cl_surface *cs = NULL;
    ccs_cl_error ce;
    CHECK(ccs_cl_surface_upload(ctx, s, &cs, &ce) == ccs_cl_status_ok);
    enum { NS = 5000 };
    ccs_sample *q = malloc(sizeof *q * NS);
    tu_rng r = {0x13198A2E03707344ull};
    int np = ccs_surface_ptex_face_count(s);
    for (int i = 0; i < NS; ++i) {
        q[i].face = (int)(tu_next(&r) % (uint64_t)np);
        q[i].u = tu_uniform(&r);
        q[i].v = tu_uniform(&r);
    }
    size_t bytes = ccs_sample_set_bytes(s, NS);
    void *mem = malloc(bytes), *mem2 = malloc(ccs_sample_set_bytes(s2, NS));
    double *cpu = malloc(sizeof(double) * 6 * NS), *dev = malloc(sizeof(double) * 6 * NS);
    float *f = malloc(sizeof(float) * 6 * NS);
    unsigned char *fl = malloc(NS);
    ccs_sample_set *set = NULL, *set2 = NULL;
    ccs_cl_sample_set *d = NULL;
    for (size_t n = 0; n <= NS; n = n ? NS : 1) {
        CHECK(ccs_sample_set_build(s, q, n, mem, bytes, &set, NULL) == ccs_status_ok);
        CHECK_MSG(ccs_cl_sample_set_upload(cs, set, &d, &ce) == ccs_cl_status_ok, "upload of %zu: %s", n, ce.message);
        ccs_outputs o = {cpu, NULL, NULL, NULL, NULL, NULL, cpu + 3 * NS, NULL};
        CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s, q, n, &o, NULL)));
        ccs_cl_outputs co;
        memset(&co, 0, sizeof co);
        co.precision = ccs_cl_f64;
        co.P = dev; co.N = dev + 3 * NS; co.flags = fl;
        CHECK_MSG(ccs_cl_sample_set_evaluate(cs, d, &co, NULL, &ce) == ccs_cl_status_ok, "%zu: %s", n, ce.message);
        double eN = 0, eP = 0;
        for (size_t i = 0; i < n; ++i) {
            eP = fmax(eP, d3(dev + 3 * i, cpu + 3 * i));
            eN = fmax(eN, d3(dev + 3 * (NS + i), cpu + 3 * (NS + i)));
        }
        CHECK_MSG(eP <= 1e-5 * diag_of(m) && eN <= 1e-3, "set of %zu: P error %.3g, N error %.3g", n, eP, eN);
        co.precision = ccs_cl_f32;
        co.P = f; co.N = f + 3 * NS;
        CHECK(ccs_cl_sample_set_evaluate(cs, d, &co, NULL, &ce) == ccs_cl_status_ok);
        long differ = 0;
        for (size_t i = 0; i < 3 * n; ++i) differ += f[i] != (float)dev[i] || f[3 * NS + i] != (float)dev[3 * NS + i];
        CHECK_MSG(differ == 0, "set of %zu: %ld f32 outputs differ from the f64 ones rounded", n, differ);
        if (n == NS) printf("device set of %d: P error %.2e, N error %.2e, f32 = f64 rounded\n", NS, eP, eN);
        ccs_cl_sample_set_release(d);
        d = NULL;
        if (n == NS) break;
    }
    /* A set of another surface's layout. */
    for (int i = 0; i < 10; ++i) q[i].face = i % ccs_surface_ptex_face_count(s2);
    CHECK(ccs_sample_set_build(s2, q, 10, mem2, ccs_sample_set_bytes(s2, NS), &set2, NULL) == ccs_status_ok);
    CHECK(ccs_cl_sample_set_upload(cs, set2, &d, &ce) == ccs_cl_status_invalid_argument && d == NULL);
    printf("other layout: %s\n", ce.message);
    CHECK(ccs_cl_sample_set_upload(NULL, set, &d, &ce) == ccs_cl_status_invalid_argument);
    CHECK(ccs_cl_sample_set_upload(cs, NULL, &d, &ce) == ccs_cl_status_invalid_argument);
    ccs_cl_outputs co;
    memset(&co, 0, sizeof co);
    co.P = f;
    CHECK(ccs_cl_sample_set_evaluate(cs, NULL, &co, NULL, &ce) == ccs_cl_status_invalid_argument);
    CHECK(ccs_cl_sample_set_bytes(NULL) == 0);
    ccs_cl_sample_set_release(NULL);
    free(q); free(mem); free(mem2); free(cpu); free(dev); free(f); free(fl);
    ccs_cl_surface_release(cs);
    free(s); free(s2);
}

static void test_errors(void)
{
    ccs_cl_options opt;
    ccs_cl_context *c = NULL;
    ccs_cl_error ce;
    memset(&opt, 0, sizeof opt);
    opt.device = "no-such-device-zz";
    CHECK(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_no_device && c == NULL);
    printf("unknown device: %s\n", ce.message);
    opt.device = "999";
    CHECK(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_no_device);
    opt.device = "0:0";
    CHECK(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_ok);
    ccs_cl_context_destroy(c);
    /* The selector of the header's example, through a context as a user
     * writes it. */
    if (ccs_cl_select_device("pocl", NULL, 0) >= 0) {
        opt.device = "pocl";
        CHECK_MSG(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_ok, "device \"pocl\": %s", ce.message);
        ccs_cl_context_destroy(c);
    }
    opt.device = NULL;
    opt.build_options = "-DCCS_CL_TEST_BUILD_ERROR";
    CHECK(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_build_failed && c == NULL);
    CHECK_MSG(strstr(ce.build_log, "CCS_CL_TEST_BUILD_ERROR") != NULL, "build log: %s", ce.build_log);
    printf("build failure: %s; log %zu bytes\n", ce.message, strlen(ce.build_log));
    /* Binary cache: the second context loads what the first stored. */
    char dir[] = "/tmp/ccs_cl_cache_XXXXXX";
    if (mkdtemp(dir)) {
        memset(&opt, 0, sizeof opt);
        opt.cache_dir = dir;
        CHECK(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_ok);
        CHECK(ccs_cl_program_from_cache(c) == 0);
        ccs_cl_context_destroy(c);
        CHECK(ccs_cl_context_create(&opt, &c, &ce) == ccs_cl_status_ok);
        CHECK_MSG(ccs_cl_program_from_cache(c) == 1, "binary cache in %s not used", dir);
        ccs_cl_context_destroy(c);
        printf("binary cache: reused from %s\n", dir);
    }
    CHECK(ccs_cl_context_create(NULL, NULL, &ce) == ccs_cl_status_invalid_argument);
    CHECK(strcmp(ccs_cl_status_string(ccs_cl_status_build_failed), "build_failed") == 0);
    CHECK(strcmp(ccs_cl_status_string((ccs_cl_status)99), "unknown") == 0);
}

int main(int argc, char **argv)
{
    size_t nrand = argc > 1 ? (size_t)atof(argv[1]) : 1000000;
    char list[4096];
    long ln = ccs_cl_list_devices(list, sizeof list);
    if (ln <= 0) {
        printf("SKIP: no OpenCL %s on this machine\n", ln < 0 ? "platform" : "device");
        return 77;
    }
    printf("OpenCL devices:\n%s", list);
    ccs_cl_context *ctx = NULL;
    ccs_cl_error ce;
    ccs_cl_status st = ccs_cl_context_create(NULL, &ctx, &ce);
    if (st != ccs_cl_status_ok) {
        fprintf(stderr, "context: %s: %s\n%s\n", ccs_cl_status_string(st), ce.message, ce.build_log);
        return 1;
    }
    printf("device: %s\n", ccs_cl_device_name(ctx));
    const char *files[] = {"catmark_cube.obj", "catmark_toroidal_tet.obj", "catmark_righthanded.obj",
                           "catmark_smoothtris0.obj"};
    mesh ms[5];
    int nm = 0;
    for (int i = 0; i < 4; ++i) {
        if (load(files[i], &ms[nm]) == 0) ++nm;
        else CHECK_MSG(0, "cannot load %s", files[i]);
    }
    int vmax = ccs_max_static_valence() + 1;
    if (vmax > CCS_VALENCE_HARD_CAP) vmax = CCS_VALENCE_HARD_CAP;
    ms[nm++] = prisms(vmax);
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    for (int i = 0; i < nm; ++i) {
        test_mesh(ctx, &ms[i], &cc, "CC", nrand);
        test_mesh(ctx, &ms[i], NULL, "paper default", nrand);
    }
    /* Open meshes: boundary regular and corner patches, and fan patches at
     * boundary vertices of 1, 3 or more faces (exact local subdivision). */
    const char *open_files[] = {"catmark_xord_boundary.obj", "catmark_edgecorner.obj", "catmark_fvar_bound3.obj",
                                "catmark_quadstrips.obj"};
    for (int i = 0; i < 4; ++i) {
        mesh om;
        if (load(open_files[i], &om) != 0) { CHECK_MSG(0, "cannot load %s", open_files[i]); continue; }
        for (int b = 0; b < 2; ++b) {
            g_boundary = b ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner;
            test_mesh(ctx, &om, &cc, b ? "CC edge-only" : "CC edge+corner", nrand / 5);
            test_mesh(ctx, &om, NULL, b ? "paper edge-only" : "paper edge+corner", nrand / 5);
        }
        g_boundary = ccs_boundary_edge_and_corner;
        free(om.pos); free(om.sizes); free(om.verts);
    }
    /* Infinitely sharp creases: two edges of the cube's first face, a
     * crease vertex and two darts of valence 3 (fans with their own
     * limit point, CCSK_FAN_DART). */
    g_ncrease = 2;
    g_crease[0] = ms[0].verts[0]; g_crease[1] = ms[0].verts[1];
    g_crease[2] = ms[0].verts[1]; g_crease[3] = ms[0].verts[2];
    g_fan_rounding = 16384;
    test_mesh(ctx, &ms[0], &cc, "CC creased", nrand / 5);
    test_mesh(ctx, &ms[0], NULL, "paper creased", nrand / 5);
    g_ncrease = 0;
    g_fan_rounding = 256;
    test_batches(&ms[0]);
    test_set_edges(ctx, &ms[1], &ms[0]);
    test_selectors();
    test_errors();
    ccs_cl_context_destroy(ctx);
    for (int i = 0; i < nm; ++i) { free(ms[i].pos); free(ms[i].sizes); free(ms[i].verts); }
    return TEST_RESULT();
}
