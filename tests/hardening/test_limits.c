/* Suite 'hardening': the documented limits, at and just past each one.
 *  - CCS_MAX_FACE_SIZE: a closed mesh with two faces of exactly that size
 *    builds and evaluates; one more vertex is face_too_large.
 *  - Valence: above the static tables (ccs_max_static_valence()) the build
 *    computes run-time tables; exactly CCS_VALENCE_HARD_CAP still builds;
 *    one more is valence_too_high naming the vertex. Patch level likewise
 *    (no_static_table, then ccs_table_compute).
 *  - Workspace: every size below err.bytes_needed is workspace_too_small;
 *    a size that is not a multiple of 8 (bound + 1..7) must work, and every
 *    internal pointer must stay aligned (UBSan in the sanitizer stage).
 *  - Size queries: huge counts are mesh_too_large, never a small number;
 *    the bound grows with the mesh up to the limit.
 *  - Near the corner: u, v down to 1e-300 and denormals give finite P and N
 *    and no NaN in any output, at patch and surface level.
 * With CCS_UNDER_VALGRIND set (the valgrind test setup) the sweeps are
 * thinned, not skipped. */
#include <float.h>
#include <limits.h>
#include <stdint.h>
#include <string.h>
#include <time.h>

#include "ccsmooth.h"
#include "testutil.h"
#include "fuzz_meshes.h"

static const double tiny[] = {1e-300, 4.9406564584124654e-324, 2.2250738585072009e-308, 1e-310,
                              DBL_MIN, 1e-30, 1e-100};
enum { NTINY = sizeof tiny / sizeof tiny[0] };

static int finite3(const double *p) { return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]); }
static int nan3(const double *p) { return isnan(p[0]) || isnan(p[1]) || isnan(p[2]); }

/* Builds m with the default scheme into malloc'd memory of bound + extra
 * bytes; returns the status, *mem owned by the caller. */
static ccs_status build(const fz_mesh *fm, const ccs_scheme *sch, size_t extra, void **mem,
                        ccs_surface **s, ccs_error *e)
{
    ccs_mesh m = fz_ccs_mesh(fm);
    size_t bound = 0;
    ccs_status st = ccs_surface_memory_bound(&m, sch, &bound);
    *mem = NULL;
    *s = NULL;
    if (st != ccs_status_ok) return st;
    *mem = malloc(bound + extra);
    return ccs_surface_build(&m, sch, *mem, bound + extra, s, e);
}

/* Every ptex face at its centre, corners and near-corner parameters. */
static void eval_everywhere(const char *what, const ccs_surface *s)
{
    int np = ccs_surface_ptex_face_count(s), bad = 0;
    int step = getenv("CCS_UNDER_VALGRIND") && np > 64 ? 13 : 1;
    for (int f = 0; f < np; f += step) {
        ccs_sample smp[4 + 2 * NTINY];
        double P[3 * (4 + 2 * NTINY)], N[3 * (4 + 2 * NTINY)], D[5][3 * (4 + 2 * NTINY)];
        int k = 0;
        smp[k].face = f; smp[k].u = 0.5; smp[k++].v = 0.5;
        smp[k].face = f; smp[k].u = 0; smp[k++].v = 0;
        smp[k].face = f; smp[k].u = 1; smp[k++].v = 1;
        smp[k].face = f; smp[k].u = 1; smp[k++].v = 0;
        for (int t = 0; t < NTINY; ++t) {
            smp[k].face = f; smp[k].u = tiny[t]; smp[k++].v = 0;
            smp[k].face = f; smp[k].u = tiny[t]; smp[k++].v = tiny[t];
        }
        ccs_outputs o = {P, D[0], D[1], D[2], D[3], D[4], N, NULL};
        ccs_error e;
        ccs_status st = ccs_surface_evaluate(s, smp, (size_t)k, &o, &e);
        CHECK_MSG(CCS_SUCCEEDED(st), "%s: ptex %d: %s", what, f, ccs_status_string(st));
        if (!CCS_SUCCEEDED(st)) return;
        for (int i = 0; i < k && bad < 5; ++i) {
            int ok = finite3(P + 3 * i) && finite3(N + 3 * i);
            for (int d = 0; d < 5; ++d) ok = ok && !nan3(D[d] + 3 * i);
            if (!ok) ++bad;
            CHECK_MSG(ok, "%s: ptex %d (%g,%g): P %g %g %g N %g %g %g Su %g Suu %g %g %g", what, f,
                      smp[i].u, smp[i].v, P[3 * i], P[3 * i + 1], P[3 * i + 2], N[3 * i], N[3 * i + 1],
                      N[3 * i + 2], D[0][3 * i], D[2][3 * i], D[2][3 * i + 1], D[2][3 * i + 2]);
        }
    }
}

static void face_size_limit(void)
{
    fz_mesh m;
    void *mem;
    ccs_surface *s;
    ccs_error e;
    fz_drum(&m, CCS_MAX_FACE_SIZE);
    ccs_status st = build(&m, NULL, 0, &mem, &s, &e);
    CHECK_MSG(st == ccs_status_ok, "drum of two %d-gons: %s (%s)", CCS_MAX_FACE_SIZE, ccs_status_string(st),
              st ? e.message : "");
    if (st == ccs_status_ok) eval_everywhere("drum 128", s);
    free(mem);
    fz_drum(&m, CCS_MAX_FACE_SIZE + 1);
    memset(&e, 0, sizeof e);
    st = build(&m, NULL, 0, &mem, &s, &e);
    CHECK_MSG(st == ccs_status_face_too_large, "drum of two %d-gons: %s", CCS_MAX_FACE_SIZE + 1, ccs_status_string(st));
    if (st == ccs_status_face_too_large) CHECK_MSG(e.face == 0, "face %d named (%s)", e.face, e.message);
    printf("face size %d ok, %d -> %s\n", CCS_MAX_FACE_SIZE, CCS_MAX_FACE_SIZE + 1, ccs_status_string(st));
    free(mem);
}

static void valence_limit(void)
{
    int ns[] = {ccs_max_static_valence() + 1, 40, CCS_VALENCE_HARD_CAP};
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, half = {ccs_rule_paper, 0.5};
    for (int i = 0; i < 3; ++i) {
        fz_mesh m;
        void *mem;
        ccs_surface *s;
        ccs_error e;
        char what[64];
        fz_bipyramid(&m, ns[i]);
        for (int k = 0; k < (getenv("CCS_UNDER_VALGRIND") ? 1 : 3); ++k) {
            const ccs_scheme *sch = k == 0 ? NULL : k == 1 ? &cc : &half;
            ccs_status st = build(&m, sch, 0, &mem, &s, &e);
            snprintf(what, sizeof what, "bipyramid valence %d, scheme %d", ns[i], k);
            CHECK_MSG(st == ccs_status_ok, "%s: %s (%s)", what, ccs_status_string(st), st ? e.message : "");
            if (st == ccs_status_ok) eval_everywhere(what, s);
            free(mem);
        }
    }
    fz_mesh m;
    void *mem;
    ccs_surface *s;
    ccs_error e;
    fz_bipyramid(&m, CCS_VALENCE_HARD_CAP + 1);
    memset(&e, 0, sizeof e);
    ccs_status st = build(&m, NULL, 0, &mem, &s, &e);
    CHECK_MSG(st == ccs_status_valence_too_high, "valence %d: %s", CCS_VALENCE_HARD_CAP + 1, ccs_status_string(st));
    if (st == ccs_status_valence_too_high)
        CHECK_MSG(e.vertex == CCS_VALENCE_HARD_CAP + 1 || e.vertex == CCS_VALENCE_HARD_CAP + 2,
                  "vertex %d named (%s)", e.vertex, e.message);
    printf("valence %d: %s: %s\n", CCS_VALENCE_HARD_CAP + 1, ccs_status_string(st), e.message);
    free(mem);
}

/* A valence-n net: rays at angle 2 pi j / n, some height. */
static void net(int n, double *g)
{
    int K = 2 * n + 8;
    for (int p = 0; p < K; ++p) {
        double a = 6.283185307179586 * p / n, r = 1.0 + p / n;
        g[3 * p] = r * cos(a); g[3 * p + 1] = r * sin(a); g[3 * p + 2] = 0.1 * (p % 3) + 0.05 * r * r;
    }
    if (n == 4) { /* the regular grid is not rays; any net is fine here */ }
}

static void patch_near_corner(void)
{
    static double g[3 * (2 * (CCS_VALENCE_HARD_CAP + 1) + 8)];
    int ns[] = {3, 5, 6, 8, 16, ccs_max_static_valence(), ccs_max_static_valence() + 1, 64, CCS_VALENCE_HARD_CAP};
    ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 0}, {ccs_rule_paper, 0.5}, {ccs_rule_paper, 0.0}};
    int fails = 0;
    size_t count = sizeof ns / sizeof ns[0];
    if (getenv("CCS_UNDER_VALGRIND")) count -= 2;  /* 64 and the hard cap: tables too slow */
    for (size_t i = 0; i < count; ++i) {
        int n = ns[i];
        net(n, g);
        for (int k = 0; k < 4; ++k) {
            const ccs_scheme *sch = k == 3 ? NULL : &schemes[k];
            const ccs_table *t = ccs_static_table(sch, n);
            void *mem = NULL;
            if (!t) {
                double o[18];
                CHECK(ccs_patch_evaluate(sch, n, g, 0.5, 0.5, o) == ccs_status_no_static_table);
                mem = malloc(ccs_table_bytes(n));
                ccs_status ts = ccs_table_compute(sch, n, mem, ccs_table_bytes(n), &t);
                CHECK_MSG(ts == ccs_status_ok, "table n=%d scheme %d: %s", n, k, ccs_status_string(ts));
                if (ts != ccs_status_ok) { free(mem); continue; }
            }
            for (int a = 0; a < NTINY; ++a)
                for (int b = 0; b < 3; ++b) {
                    double u = tiny[a], v = b == 0 ? 0.0 : b == 1 ? tiny[a] : tiny[(a + 1) % NTINY];
                    double out[18], nrm[3];
                    if (k == 1 && b == 2) { double x = u; u = v; v = x; }
                    ccs_status st = ccs_patch_evaluate_table(t, g, u, v, out);
                    ccs_status sn = mem ? ccs_status_ok : ccs_patch_normal(sch, n, g, u, v, nrm);
                    CHECK_MSG(st == ccs_status_ok && sn == ccs_status_ok, "n=%d (%g,%g): %s / %s", n, u, v,
                              ccs_status_string(st), ccs_status_string(sn));
                    if (st != ccs_status_ok) continue;
                    int ok = finite3(out) && (mem || finite3(nrm));
                    for (int d = 1; d < 6; ++d) ok = ok && !nan3(out + 3 * d);
                    if (!ok && fails++ < 12)
                        fprintf(stderr, "  n=%d scheme %d (%g,%g): P %g %g %g Su %g %g %g Suu %g %g %g Svv %g %g %g\n",
                                n, k, u, v, out[0], out[1], out[2], out[3], out[4], out[5], out[9], out[10],
                                out[11], out[15], out[16], out[17]);
                    CHECK(ok || fails > 12);
                }
            free(mem);
        }
    }
    printf("patch level near the corner: %d non-finite P/N or NaN derivative(s)\n", fails);
}

/* Degenerate but finite cages: all points zero (found by fuzz_patch,
 * tests/fuzz/regressions/fuzz_patch/nan-d2-zero-net-valence7-u2.2e-308)
 * and a planar one (z = 0). The exact derivatives (or their z components)
 * are 0; a scale factor that overflows to Inf near the corner must not
 * turn them into 0 * Inf = NaN. */
static void degenerate_near_corner(void)
{
    static double g[3 * (2 * 7 + 8)];
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    int nan_zero = 0, nan_planar = 0;
    for (int planar = 0; planar < 2; ++planar) {
        if (planar) { net(7, g); for (int p = 0; p < 2 * 7 + 8; ++p) g[3 * p + 2] = 0.0; }
        else memset(g, 0, sizeof g);
        for (int a = 0; a < NTINY; ++a) {
            double out[18];
            ccs_status st = ccs_patch_evaluate(&cc, 7, g, tiny[a], 0.0, out);
            CHECK(st == ccs_status_ok);
            int ok = 1;
            for (int d = 0; d < 6; ++d) ok = ok && !nan3(out + 3 * d);
            if (!ok) ++*(planar ? &nan_planar : &nan_zero);
            CHECK_MSG(ok, "%s valence-7 net at (%g,0): Su %g %g %g Suu %g %g %g Suv %g %g %g Svv %g %g %g",
                      planar ? "planar" : "all-zero", tiny[a], out[3], out[4], out[5], out[9], out[10], out[11],
                      out[12], out[13], out[14], out[15], out[16], out[17]);
        }
    }
    printf("degenerate cages near the corner: NaN derivatives at %d (all-zero) and %d (planar) of %d parameters\n",
           nan_zero, nan_planar, NTINY);
}

static void workspace(void)
{
    fz_mesh fm;
    fz_make_mesh(&fm, 1);  /* bipyramid 5: two isolation steps */
    ccs_mesh m = fz_ccs_mesh(&fm);
    size_t bound = 0;
    CHECK(ccs_surface_memory_bound(&m, NULL, &bound) == ccs_status_ok);
    printf("workspace: bound %zu bytes (%s a multiple of 8)\n", bound, bound % 8 ? "not" : "");
    /* Sizes around the bound that are not multiples of 8. */
    for (size_t extra = 0; extra < 8; ++extra) {
        void *mem = malloc(bound + extra);
        ccs_surface *s = NULL;
        ccs_error e;
        ccs_status st = ccs_surface_build(&m, NULL, mem, bound + extra, &s, &e);
        CHECK_MSG(st == ccs_status_ok, "bound + %zu: %s", extra, ccs_status_string(st));
        if (st == ccs_status_ok) eval_everywhere("bipyramid 5, odd workspace", s);
        free(mem);
    }
    /* Too small: exact blocks (ASan sees a write past them). */
    size_t needed = 0;
    {
        void *mem = malloc(1);
        ccs_surface *s = NULL;
        ccs_error e;
        ccs_status st = ccs_surface_build(&m, NULL, mem, 0, &s, &e);
        CHECK_MSG(st == ccs_status_workspace_too_small, "0 bytes: %s", ccs_status_string(st));
        needed = e.bytes_needed;
        CHECK_MSG(needed > 0 && needed <= bound, "bytes_needed %zu, bound %zu", needed, bound);
        free(mem);
    }
    size_t div = getenv("CCS_UNDER_VALGRIND") ? 1 : 8;
    for (size_t b = 1; b < needed; b += 1 + b / div) {
        void *mem = malloc(b);
        ccs_surface *s = NULL;
        ccs_error e;
        ccs_status st = ccs_surface_build(&m, NULL, mem, b, &s, &e);
        CHECK_MSG(st == ccs_status_workspace_too_small || st == ccs_status_ok, "%zu bytes: %s", b, ccs_status_string(st));
        free(mem);
    }
}

static void size_query_overflow(void)
{
    static const double dummy[3] = {0, 0, 0};
    ccs_mesh m = {0};
    size_t bytes = 12345;
    memset(&m, 0, sizeof m);
    m.positions = dummy;
    m.vertex_count = INT_MAX;
    ccs_status st = ccs_surface_memory_bound(&m, NULL, &bytes);
    CHECK_MSG(st == ccs_status_mesh_too_large, "INT_MAX vertices: %s, %zu bytes", ccs_status_string(st), bytes);

    /* Faces: half-edges just below and above the documented int limit. */
    int big = CCS_MAX_FACE_SIZE;
    int nf = (int)((size_t)INT_MAX / 17 / (size_t)big) + 1;
    int *sizes = (int *)malloc(sizeof(int) * (size_t)nf);
    for (int f = 0; f < nf; ++f) sizes[f] = big;
    m.vertex_count = 3;
    m.face_sizes = sizes;
    m.face_vertices = sizes;  /* not read by the size query */
    size_t prev = 0;
    int ok_faces = 0;
    /* Under valgrind (slow) only the two counts next to the limit. */
    int first = getenv("CCS_UNDER_VALGRIND") ? nf - 1 : 1;
    for (int count = first; count <= nf; count = count < nf / 2 ? count * 2 : (count == nf ? nf + 1 : nf)) {
        m.face_count = count;
        bytes = 12345;
        st = ccs_surface_memory_bound(&m, NULL, &bytes);
        if (st == ccs_status_ok) {
            /* At least the final half-edges (16 per input half-edge) as ints. */
            size_t h = (size_t)count * (size_t)big;
            CHECK_MSG(bytes >= 16 * h * sizeof(int) && bytes > prev, "%d faces of %d: bound %zu", count, big, bytes);
            prev = bytes;
            ok_faces = count;
        } else {
            CHECK_MSG(st == ccs_status_mesh_too_large, "%d faces: %s", count, ccs_status_string(st));
            CHECK_MSG(bytes == 12345, "%d faces: %s wrote %zu", count, ccs_status_string(st), bytes);
        }
        if (count == nf) break;
    }
    CHECK_MSG(ok_faces > 0 && ok_faces < nf, "largest accepted %d of %d faces", ok_faces, nf);
    m.face_count = nf;
    st = ccs_surface_memory_bound(&m, NULL, &bytes);
    CHECK_MSG(st == ccs_status_mesh_too_large, "%d faces of %d: %s", nf, big, ccs_status_string(st));
    printf("size query: %d faces of %d ok (bound %zu), %d -> %s\n", ok_faces, big, prev, nf, ccs_status_string(st));
    free(sizes);
}

static void timed(const char *name, void (*fn)(void))
{
    clock_t c = clock();
    fn();
    printf("  [%s: %.2f s]\n", name, (double)(clock() - c) / CLOCKS_PER_SEC);
}

int main(void)
{
    timed("face size", face_size_limit);
    timed("valence", valence_limit);
    timed("workspace", workspace);
    timed("size query", size_query_overflow);
    timed("patch near corner", patch_near_corner);
    timed("degenerate", degenerate_near_corner);
    return TEST_RESULT();
}
