/* The OpenCL device update (ccs_cl_topology_upload + ccs_cl_surface_update[f])
 * against the CPU update of the same float positions (ccs_surface_updatef,
 * evaluated in double by ccs_surface_evaluate).
 *
 * Meshes: every OBJ in tests/data/meshes that ccsmooth builds, in both
 * boundary modes, with plain CC, the paper's rule (default delta) and the
 * tuned rule; the positions are the mesh's own moved by a random offset of
 * up to 5% of the bounding box per coordinate (three frames, so a surface
 * is remade in place twice). Samples: 400 random (face, u, v) per mesh and
 * all four corners of every ptex face (extraordinary and fan vertices
 * included: their ring and fan normals are the device's own).
 *
 * Tolerances (float32 on the device), as tests/opencl/test_cl_eval.c:
 *   P        <= 1e-5 x bounding-box diagonal;
 *   Su, Sv   <= 1e-3 |ref| + 1e-5 diag 4^(d+1), d the isolation level;
 *   N        <= 1e-3 (unit vectors; where |Su x Sv| is not tiny);
 *   flags    equal.
 * Also: double positions (strided) give the same device surface as the
 * same floats; a non-finite coordinate (or a double beyond float's range)
 * is invalid_argument naming the vertex and leaves the device surface's
 * last frame; a surface of another device topology is refused. Exit 77 (skip) only when no OpenCL device exists. */
#define _POSIX_C_SOURCE 200809L
#include "ccsmooth.h"
#include "ccsmooth_cl.h"
#include "obj_reader.h"
#include "testutil.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long rng = 0x9E3779B97F4A7C15ull;
static double urand(void)
{
    rng ^= rng >> 12; rng ^= rng << 25; rng ^= rng >> 27;
    return (double)((rng * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}

static double n3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static double d3(const double *a, const double *b)
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return n3(d);
}

static int g_float_only;  /* the context runs as if without fp64 */

typedef struct stats { int meshes, configs, samples, creased, semi, deepest; double eP, eD, eN; } stats;

static int run_mesh(ccs_cl_context *ctx, const char *name, const ccs_obj *o, const ccs_mesh *mesh,
                    const ccs_scheme *sch, stats *z);

/* One mesh x scheme x boundary mode: three frames. Returns 0 when the CPU
 * does not build it (skipped), 1 when compared. */
static int run(ccs_cl_context *ctx, const char *name, const ccs_obj *o, const ccs_scheme *sch, int boundary,
               int creased, stats *z)
{
    ccs_mesh cm = {.vertex_count = o->vertex_count, .face_count = o->face_count, .face_sizes = o->face_sizes,
                   .face_vertices = o->face_vertices, .boundary = boundary};
    /* The file's creases: infinitely sharp (creased 1: the level-0 copies
     * the cut makes are filled by the device update's staging), or as
     * written (creased 2: semi-sharp values refine the mesh first, the
     * device following the CPU's rules row by row). */
    double *sharp = NULL;
    if (creased) {
        sharp = malloc(sizeof(double) * (size_t)(o->crease_count + 1));
        for (int i = 0; i < o->crease_count; ++i)
            sharp[i] = creased == 1 ? 10.0 : o->crease_sharpness[i] > 0 ? o->crease_sharpness[i] : 0.0;
        cm.crease_count = o->crease_count; cm.crease_vertices = o->crease_vertices; cm.crease_sharpness = sharp;
    }
    double *vsharp = NULL;
    if (creased == 2) {
        cm.crease_method = o->crease_method == 1 ? ccs_crease_chaikin : ccs_crease_uniform;
        vsharp = malloc(sizeof(double) * (size_t)(o->corner_count + 1));
        for (int i = 0; i < o->corner_count; ++i) vsharp[i] = o->corner_sharpness[i] > 0 ? o->corner_sharpness[i] : 0.0;
        cm.sharp_vertex_count = o->corner_count; cm.sharp_vertices = o->corner_vertices; cm.vertex_sharpness = vsharp;
    }
    int got = run_mesh(ctx, name, o, &cm, sch, z);
    free(sharp);
    free(vsharp);
    if (got && creased == 1) z->creased++;
    if (got && creased == 2) z->semi++;
    return got;
}

static int run_mesh(ccs_cl_context *ctx, const char *name, const ccs_obj *o, const ccs_mesh *mesh,
                    const ccs_scheme *sch, stats *z)
{
    ccs_mesh cm = *mesh;
    ccs_error err;
    size_t sb = ccs_topology_scratch_bytes(&cm), tb, ub;
    void *scr = malloc(sb ? sb : 8);
    if (ccs_topology_measure(&cm, sch, scr, sb, &tb, &ub, &err) != ccs_status_ok) { free(scr); return 0; }
    void *tmem = malloc(tb), *umem = malloc(ub);
    ccs_topology *topo = NULL;
    CHECK_MSG(ccs_topology_build(&cm, sch, tmem, tb, scr, sb, &topo, &err) == ccs_status_ok, "%s: topology: %s", name,
              err.message);
    free(scr);
    ccs_cl_topology *dt = NULL;
    ccs_cl_error ce;
    ccs_cl_status cs = ccs_cl_topology_upload(ctx, topo, &dt, &ce);
    CHECK_MSG(cs == ccs_cl_status_ok, "%s: ccs_cl_topology_upload: %s", name, ce.message);
    if (cs != ccs_cl_status_ok) { free(tmem); free(umem); return 1; }

    int nv = o->vertex_count;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < nv; ++i)
        for (int c = 0; c < 3; ++c) { lo[c] = fmin(lo[c], o->positions[3 * i + c]); hi[c] = fmax(hi[c], o->positions[3 * i + c]); }
    double box[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}, diag = n3(box);
    float *fp = malloc(sizeof(float) * 3 * (size_t)(nv ? nv : 1));
    ccs_cl_surface *ds = NULL;
    for (int frame = 0; frame < 3; ++frame) {
        for (int i = 0; i < 3 * nv; ++i) fp[i] = (float)(o->positions[i] + 0.05 * box[i % 3] * (2 * urand() - 1));
        ccs_surface *s = NULL;
        CHECK_MSG(ccs_surface_updatef(topo, fp, 0, umem, ub, &s, &err) == ccs_status_ok, "%s: CPU update: %s", name, err.message);
        cs = ccs_cl_surface_updatef(dt, fp, 0, &ds, &ce);
        CHECK_MSG(cs == ccs_cl_status_ok, "%s frame %d: ccs_cl_surface_updatef: %s", name, frame, ce.message);
        if (cs != ccs_cl_status_ok || !s) break;
        int np = ccs_surface_ptex_face_count(s), L = ccs_surface_isolation_level(s);
        size_t n = 400 + 4 * (size_t)np;
        ccs_sample *q = malloc(sizeof *q * n);
        for (size_t i = 0; i < 400; ++i) { q[i].face = (int)(urand() * np) % np; q[i].u = urand(); q[i].v = urand(); }
        for (int f = 0; f < np; ++f)
            for (int c = 0; c < 4; ++c) { ccs_sample c4 = {f, (double)(c & 1), (double)(c >> 1)}; q[400 + 4 * (size_t)f + c] = c4; }
        double *ref = malloc(sizeof(double) * 12 * n), *dev = malloc(sizeof(double) * 12 * n);
        unsigned char *rf = malloc(n), *df = malloc(n);
        ccs_outputs ro = {ref, ref + 3 * n, ref + 6 * n, NULL, NULL, NULL, ref + 9 * n, rf};
        CHECK(ccs_surface_evaluate(s, q, n, &ro, &err) == ccs_status_ok);
        ccs_cl_outputs dout = {ccs_cl_f64, dev, dev + 3 * n, dev + 6 * n, NULL, NULL, NULL, dev + 9 * n, df};
        CHECK_MSG(ccs_cl_evaluate(ds, q, n, &dout, NULL, &ce) == ccs_cl_status_ok, "%s: evaluate: %s", name, ce.message);
        double s1 = 1e-5 * diag * pow(4.0, L + 1);
        /* Normals at extraordinary and fan points come from the level-L
         * points nearest them, 2^-L apart (semi-sharp values refine up to
         * 10 steps): the device keeps the levels in double where it has
         * fp64 (PoCL does), so their bound does not grow with L. */
        double tN = 1e-3;
        /* Without fp64 the levels stay float: about a bit a level past 4
         * (1.8e-3 rad measured at 8 levels). */
        if (g_float_only && L > 4) tN = ldexp(1e-3, L - 4);
        if (L > z->deepest) z->deepest = L;
        int bad = 0;
        for (size_t i = 0; i < n && bad < 3; ++i) {
            double eP = d3(dev + 3 * i, ref + 3 * i) / diag;
            double eU = d3(dev + 3 * (n + i), ref + 3 * (n + i)), eV = d3(dev + 3 * (2 * n + i), ref + 3 * (2 * n + i));
            double tU = 1e-3 * n3(ref + 3 * (n + i)) + s1, tV = 1e-3 * n3(ref + 3 * (2 * n + i)) + s1;
            double eN = d3(dev + 3 * (3 * n + i), ref + 3 * (3 * n + i));
            if (eP > z->eP) z->eP = eP;
            if (eU / tU > z->eD) z->eD = eU / tU;
            if (eV / tV > z->eD) z->eD = eV / tV;
            if (eN > z->eN) z->eN = eN;
            if (!(eP <= 1e-5 && eU <= tU && eV <= tV && eN <= tN && rf[i] == df[i])) {
                ++bad;
                CHECK_MSG(0, "%s frame %d sample %zu (face %d, %.17g, %.17g): P err %.3g diag, Su %.3g (tol %.3g), "
                          "Sv %.3g (tol %.3g), N %.3g (tol %.3g), flags %d/%d", name, frame, i, q[i].face, q[i].u, q[i].v,
                          eP, eU, tU, eV, tV, eN, tN, rf[i], df[i]);
            }
        }
        z->samples += (int)n;
        if (frame == 1) {
            /* Double positions, strided (4 doubles a vertex), holding the
             * same floats: the same device surface, bit for bit. */
            double *dp = malloc(sizeof(double) * 4 * (size_t)(nv ? nv : 1));
            double *dev2 = malloc(sizeof(double) * 12 * n);
            for (int i = 0; i < nv; ++i) { for (int c = 0; c < 3; ++c) dp[4 * i + c] = fp[3 * i + c]; dp[4 * i + 3] = NAN; }
            CHECK_MSG(ccs_cl_surface_update(dt, dp, 4 * sizeof(double), &ds, &ce) == ccs_cl_status_ok, "%s: double update: %s",
                      name, ce.message);
            ccs_cl_outputs d2o = {ccs_cl_f64, dev2, dev2 + 3 * n, dev2 + 6 * n, NULL, NULL, NULL, dev2 + 9 * n, df};
            CHECK(ccs_cl_evaluate(ds, q, n, &d2o, NULL, &ce) == ccs_cl_status_ok);
            CHECK_MSG(memcmp(dev, dev2, sizeof(double) * 12 * n) == 0, "%s: double and float updates differ", name);
            free(dp); free(dev2);
        }
        if (frame == 2 && nv > 0) {
            /* A non-finite coordinate: refused, naming the vertex; the
             * device surface keeps this frame. */
            float keep = fp[3 * (nv / 2) + 1];
            fp[3 * (nv / 2) + 1] = NAN;
            char want[64];
            snprintf(want, sizeof want, "vertex %d ", nv / 2);
            cs = ccs_cl_surface_updatef(dt, fp, 0, &ds, &ce);
            CHECK_MSG(cs == ccs_cl_status_invalid_argument && strstr(ce.message, want), "%s: NaN: %d %s", name, (int)cs,
                      ce.message);
            fp[3 * (nv / 2) + 1] = keep;
            CHECK(ccs_cl_evaluate(ds, q, n, &dout, NULL, &ce) == ccs_cl_status_ok);
            double e = 0;
            for (size_t i = 0; i < 3 * n; ++i) e = fmax(e, fabs(dev[i] - ref[i]) / diag);
            CHECK_MSG(e <= 1e-5, "%s: after a refused frame P error %g", name, e);
        }
        free(q); free(ref); free(dev); free(rf); free(df);
    }
    ccs_cl_surface_release(ds);
    ccs_cl_topology_release(dt);
    free(fp); free(tmem); free(umem);
    z->configs++;
    return 1;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* Every file in both boundary modes under the first `rules` rules (the
 * boundary modes from edge-only down to `modes` of them), then the creased
 * files again with their creases (after the others, so that their random
 * positions stay those of earlier runs). */
static void run_files(ccs_cl_context *ctx, const char *dir, char **names, int nn, int rules, int modes, stats *z)
{
    const ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 1.0}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_tuned, 0.0}};
    for (int i = 0; i < nn; ++i) {
        char path[2048], msg[256];
        ccs_obj o;
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        if (ccs_obj_load(path, &o, msg, sizeof msg)) continue;
        int any = 0;
        for (int b = 2 - modes; b < 2; ++b)
            for (int r = 0; r < rules; ++r)
                any |= run(ctx, names[i], &o, &schemes[r], b ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner,
                           0, z);
        z->meshes += any;
        ccs_obj_free(&o);
    }
    for (int i = 0; i < nn; ++i) {
        char path[2048], msg[256];
        ccs_obj o;
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        if (ccs_obj_load(path, &o, msg, sizeof msg) == 0) {
            int semi = 0;
            for (int c = 0; c < o.crease_count; ++c) semi |= o.crease_sharpness[c] > 0 && o.crease_sharpness[c] < 10;
            for (int c = 0; c < o.corner_count; ++c) semi |= o.corner_sharpness[c] > 0 && o.corner_sharpness[c] < 10;
            for (int pass = 1; pass <= 1 + semi; ++pass)
                for (int b = 2 - modes; b < 2 && o.crease_count; ++b)
                    for (int r = 0; r < rules; ++r)
                        run(ctx, names[i], &o, &schemes[r], b ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner,
                            pass, z);
            ccs_obj_free(&o);
        }
    }
}

/* A mesh whose semi-sharp region refines deeper than the rest, which
 * takes isolation steps of its own (topology.h: both parts on the device):
 * a 9 x 9 grid of quads, wavy, one quad split into two triangles three
 * faces from a semi-sharp crease of 3 edges (s = 2.5, 3 steps against 2).
 * Both crease methods, every rule and boundary mode. */
static void run_region(ccs_cl_context *ctx, stats *z)
{
    enum { N = 9, NV = (N + 1) * (N + 1) };
    static double pos[3 * NV];
    static int sizes[N * N + 1], verts[4 * N * N + 2], cv[6];
    static double cs[3];
    int nf = 0, nidx = 0;
    for (int j = 0; j <= N; ++j)
        for (int i = 0; i <= N; ++i) {
            double *p = pos + 3 * (j * (N + 1) + i);
            p[0] = i; p[1] = j; p[2] = 0.3 * sin(0.9 * i) * cos(0.7 * j);
        }
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            int a = j * (N + 1) + i, b = a + 1, c = a + N + 2, d = a + N + 1;
            if (i == 7 && j == 7) {
                sizes[nf++] = 3; verts[nidx++] = a; verts[nidx++] = b; verts[nidx++] = c;
                sizes[nf++] = 3; verts[nidx++] = a; verts[nidx++] = c; verts[nidx++] = d;
            } else {
                sizes[nf++] = 4; verts[nidx++] = a; verts[nidx++] = b; verts[nidx++] = c; verts[nidx++] = d;
            }
        }
    for (int k = 0; k < 3; ++k) {
        cv[2 * k] = 3 * (N + 1) + 2 + k; cv[2 * k + 1] = cv[2 * k] + 1; cs[k] = 2.5;
    }
    ccs_obj o;
    memset(&o, 0, sizeof o);
    o.vertex_count = NV; o.positions = pos; o.face_count = nf; o.face_sizes = sizes; o.face_vertices = verts;
    o.crease_count = 3; o.crease_vertices = cv; o.crease_sharpness = cs;
    const ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 1.0}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_tuned, 0.0}};
    int before = z->semi;
    for (int method = 0; method < 2; ++method) {
        o.crease_method = method;
        for (int b = 0; b < 2; ++b)
            for (int r = 0; r < 3; ++r)
                run(ctx, method ? "region grid (chaikin)" : "region grid", &o, &schemes[r],
                    b ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner, 2, z);
    }
    printf("%d configurations of a mesh whose semi-sharp region refines 3 steps, the rest 2\n", z->semi - before);
    CHECK(z->semi - before == 12);
}

int main(void)
{
    ccs_cl_context *ctx = NULL;
    ccs_cl_error ce;
    ccs_cl_status cs = ccs_cl_context_create(NULL, &ctx, &ce);
    if (cs == ccs_cl_status_no_platform || cs == ccs_cl_status_no_device) {
        printf("SKIP: no OpenCL device (%s)\n", ce.message);
        return 77;
    }
    CHECK_MSG(cs == ccs_cl_status_ok, "context: %s", ce.message);
    if (cs != ccs_cl_status_ok) return TEST_RESULT();
    printf("device: %s\n", ccs_cl_device_name(ctx));

    char dir[1024];
    snprintf(dir, sizeof dir, "%s/meshes", CCS_DATA_DIR);
    DIR *d = opendir(dir);
    CHECK_MSG(d != NULL, "cannot open %s", dir);
    char *names[256];
    int nn = 0;
    for (struct dirent *e; d && (e = readdir(d)) && nn < 256;) {
        size_t l = strlen(e->d_name);
        if (l > 4 && strcmp(e->d_name + l - 4, ".obj") == 0) names[nn++] = strdup(e->d_name);
    }
    if (d) closedir(d);
    qsort(names, (size_t)nn, sizeof names[0], by_name);

    stats z = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    run_files(ctx, dir, names, nn, 3, 2, &z);
    printf("%d meshes, %d configurations, %d samples: max P error %.3g diag, max Su/Sv error %.3g of tolerance, "
           "max N error %.3g\n", z.meshes, z.configs, z.samples, z.eP, z.eD, z.eN);
    CHECK(z.meshes >= 40);
    printf("%d configurations with the files' creases, infinitely sharp\n", z.creased);
    CHECK(z.creased >= 60);
    printf("%d configurations with the files' semi-sharp creases as written (up to %d levels)\n", z.semi, z.deepest);
    CHECK(z.semi >= 30);
    run_region(ctx, &z);

    /* The float-only path (a device without fp64, as many GPUs have):
     * plain Catmull-Clark and edge-only boundaries (one-face fan vertices),
     * every file and its creases. */
    setenv("CCSMOOTH_CL_NO_FP64", "1", 1);
    ccs_cl_context *fctx = NULL;
    cs = ccs_cl_context_create(NULL, &fctx, &ce);
    unsetenv("CCSMOOTH_CL_NO_FP64");
    CHECK_MSG(cs == ccs_cl_status_ok, "float-only context: %s", ce.message);
    if (cs == ccs_cl_status_ok) {
        stats zf = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        g_float_only = 1;
        run_files(fctx, dir, names, nn, 1, 1, &zf);
        g_float_only = 0;
        printf("float-only path: %d configurations, %d samples: max P error %.3g diag, max Su/Sv error %.3g of "
               "tolerance, max N error %.3g (up to %d levels)\n", zf.configs, zf.samples, zf.eP, zf.eD, zf.eN, zf.deepest);
        CHECK(zf.configs >= 60);
        ccs_cl_context_destroy(fctx);
    }
    for (int i = 0; i < nn; ++i) free(names[i]);

    /* A device surface of another device topology is refused. */
    {
        static const int sizes[6] = {4, 4, 4, 4, 4, 4};
        static const int verts[24] = {0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, 6, 0, 2, 4};
        static const float cube[24] = {0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1, 0, 1, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0};
        ccs_mesh cm = {.vertex_count = 8, .face_count = 6, .face_sizes = sizes, .face_vertices = verts};
        ccs_error err;
        size_t sb = ccs_topology_scratch_bytes(&cm), tb, ub;
        void *scr = malloc(sb);
        CHECK(ccs_topology_measure(&cm, NULL, scr, sb, &tb, &ub, &err) == ccs_status_ok);
        void *m1 = malloc(tb), *m2 = malloc(tb);
        ccs_topology *t1, *t2;
        CHECK(ccs_topology_build(&cm, NULL, m1, tb, scr, sb, &t1, &err) == ccs_status_ok);
        CHECK(ccs_topology_build(&cm, NULL, m2, tb, scr, sb, &t2, &err) == ccs_status_ok);
        ccs_cl_topology *d1 = NULL, *d2 = NULL;
        ccs_cl_surface *s1 = NULL;
        CHECK(ccs_cl_topology_upload(ctx, t1, &d1, &ce) == ccs_cl_status_ok);
        CHECK(ccs_cl_topology_upload(ctx, t2, &d2, &ce) == ccs_cl_status_ok);
        CHECK(ccs_cl_surface_updatef(d1, cube, 0, &s1, &ce) == ccs_cl_status_ok);
        CHECK(ccs_cl_surface_updatef(d2, cube, 0, &s1, &ce) == ccs_cl_status_invalid_argument);
        CHECK(ccs_cl_surface_updatef(NULL, cube, 0, &s1, &ce) == ccs_cl_status_invalid_argument);
        /* double positions beyond float's range: non-finite once rounded */
        double big[24];
        for (int i = 0; i < 24; ++i) big[i] = cube[i];
        big[7] = 1e300;
        CHECK(ccs_cl_surface_update(d1, big, 0, &s1, &ce) == ccs_cl_status_invalid_argument && strstr(ce.message, "vertex 2 "));
        CHECK(ccs_cl_topology_bytes(d1) > 0);
        ccs_cl_surface_release(s1);
        ccs_cl_topology_release(d1);
        ccs_cl_topology_release(d2);
        free(scr); free(m1); free(m2);
    }
    ccs_cl_context_destroy(ctx);
    return TEST_RESULT();
}
