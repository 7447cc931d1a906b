/* ccs_surface_evaluate_grid against ccs_surface_evaluate at the same
 * (u,v): every ptex face of closed and open meshes (regular, extraordinary
 * and fan patches, n-gon sub-faces at isolation depth 0..2), grid
 * resolutions 1..32, all outputs. Regular patches sum in another order, so
 * the tolerance is 1e-13 relative (to the bounding-box diagonal for P, to
 * max(diag, |D|) x scale for derivatives); every other point and all flags
 * must be identical. The batch call's values must not depend on which
 * outputs are requested: P + Su + Sv alone (the fast path, no second
 * derivatives) equal the all-outputs values bit for bit. Also: bad
 * arguments. */
#define UU_WITH_OBJ 1
#include "unit_util.h"

static double g_max[4];

static void check(const uu_mesh *m, const ccs_scheme *sch, int boundary, const char *what)
{
    ccs_mesh cm = uu_ccs_mesh(m);
    cm.boundary = boundary;
    size_t bytes;
    CHECK(ccs_surface_memory_bound(&cm, sch, &bytes) == ccs_status_ok);
    void *mem = malloc(bytes);
    ccs_surface *s;
    ccs_error e;
    if (ccs_surface_build(&cm, sch, mem, bytes, &s, &e) != ccs_status_ok) {
        CHECK_MSG(0, "%s: %s", what, e.message);
        free(mem);
        return;
    }
    double diag = uu_bbox_diag(m);
    int np = ccs_surface_ptex_face_count(s), bad = 0;
    for (int res = 1; res <= 32; res *= 2) {
        size_t n = (size_t)(res + 1) * (res + 1);
        double *g = malloc(sizeof(double) * 21 * n), *b = malloc(sizeof(double) * 21 * n);
        unsigned char *gf = malloc(n), *bf = malloc(n);
        ccs_sample *q = malloc(sizeof *q * n);
        for (int f = 0; f < np; ++f) {
            ccs_outputs og = {g, g + 3 * n, g + 6 * n, g + 9 * n, g + 12 * n, g + 15 * n, g + 18 * n, gf};
            ccs_outputs ob = {b, b + 3 * n, b + 6 * n, b + 9 * n, b + 12 * n, b + 15 * n, b + 18 * n, bf};
            CHECK(ccs_surface_evaluate_grid(s, f, res, &og, &e) == ccs_status_ok);
            for (int j = 0; j <= res; ++j)
                for (int i = 0; i <= res; ++i) {
                    ccs_sample x = {f, (double)i / res, (double)j / res};
                    q[(size_t)j * (res + 1) + i] = x;
                }
            CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s, q, n, &ob, &e)));
            ccs_outputs o3 = {g, g + 3 * n, g + 6 * n, NULL, NULL, NULL, NULL, NULL};
            CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s, q, n, &o3, &e)));
            for (int k = 0; k < 3; ++k)
                if (memcmp(g + 3 * k * n, b + 3 * k * n, sizeof(double) * 3 * n) != 0 && bad++ < 5)
                    fprintf(stderr, "%s: face %d res %d: output %d with P+Su+Sv only differs from all outputs\n",
                            what, f, res, k);
            CHECK(ccs_surface_evaluate_grid(s, f, res, &og, &e) == ccs_status_ok);
            for (size_t p = 0; p < n; ++p) {
                if (gf[p] != bf[p] && bad++ < 5) fprintf(stderr, "%s: face %d res %d point %zu: flags differ\n", what, f, res, p);
                for (int k = 0; k < 7; ++k) {
                    const double *x = g + 3 * (k * n + p), *y = b + 3 * (k * n + p);
                    double ref = uu_norm(y), sc = k == 0 ? diag : (ref > diag ? ref : diag);
                    double err = uu_dist(x, y) / (k == 6 ? 1.0 : sc);
                    int cls = k == 0 ? 0 : k < 3 ? 1 : k < 6 ? 2 : 3;
                    if (err > g_max[cls]) g_max[cls] = err;
                    if (!(err <= 1e-13) && bad++ < 5)
                        fprintf(stderr, "%s: face %d res %d point (%zu): output %d differs by %.3g\n", what, f, res,
                                p, k, err);
                }
            }
        }
        free(g); free(b); free(gf); free(bf); free(q);
    }
    CHECK_MSG(bad == 0, "%s: %d differences", what, bad);
    /* Bad arguments. */
    ccs_outputs none = {0};
    CHECK(ccs_surface_evaluate_grid(s, -1, 4, &none, &e) == ccs_status_face_out_of_range);
    CHECK(ccs_surface_evaluate_grid(s, np, 4, &none, &e) == ccs_status_face_out_of_range);
    CHECK(ccs_surface_evaluate_grid(s, 0, 3, &none, &e) == ccs_status_invalid_argument);
    CHECK(ccs_surface_evaluate_grid(s, 0, 0, &none, &e) == ccs_status_invalid_argument);
    CHECK(ccs_surface_evaluate_grid(NULL, 0, 4, &none, &e) == ccs_status_invalid_argument);
    printf("  %-36s %4d ptex faces, isolation %d: ok\n", what, np, ccs_surface_isolation_level(s));
    free(mem);
}

int main(void)
{
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, tuned = {ccs_rule_tuned, 0};
    static const struct { const char *name; int boundary; } meshes[] = {
        {"catmark_cube", 0}, {"catmark_pyramid", 0}, {"catmark_smoothtris0", 0}, {"catmark_toroidal_tet", 0},
        {"catmark_xord_boundary", 0}, {"catmark_xord_boundary", 1}, {"catmark_nonquads", 0},
        {"catmark_fvar_bound3", 1}, {"catmark_edgecorner", 1},
    };
    for (size_t i = 0; i < sizeof meshes / sizeof meshes[0]; ++i) {
        uu_mesh m;
        char what[96];
        if (uu_load_obj(meshes[i].name, &m) != 0) { CHECK(0); continue; }
        snprintf(what, sizeof what, "%s%s paper", meshes[i].name, meshes[i].boundary ? " edge-only" : "");
        check(&m, NULL, meshes[i].boundary, what);
        snprintf(what, sizeof what, "%s%s cc", meshes[i].name, meshes[i].boundary ? " edge-only" : "");
        check(&m, &cc, meshes[i].boundary, what);
        if (i == 0) check(&m, &tuned, 0, "catmark_cube tuned");
        uu_mesh_free(&m);
    }
    printf("max differences: P %.2e, Su/Sv %.2e, 2nd %.2e, N %.2e\n", g_max[0], g_max[1], g_max[2], g_max[3]);
    return TEST_RESULT();
}
