/* ccs_surface_curvature against curvature computed here from the
 * derivatives of ccs_surface_evaluate (fundamental forms), away from the
 * extraordinary vertices, on a mesh with valence 3, 5 and 6 vertices and on
 * a pentagon/triangle mesh; near the vertices it must stay finite. */
#include "ccsmooth.h"
#include "obj_reader.h"
#include "testutil.h"

#include <math.h>
#include <string.h>

static void kh(const double *Su, const double *Sv, const double *Suu, const double *Suv,
               const double *Svv, double *K, double *H)
{
    double n[3] = {Su[1] * Sv[2] - Su[2] * Sv[1], Su[2] * Sv[0] - Su[0] * Sv[2], Su[0] * Sv[1] - Su[1] * Sv[0]};
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) n[k] /= l;
#define D(a, b) (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
    double E = D(Su, Su), F = D(Su, Sv), G = D(Sv, Sv), e = D(Suu, n), f = D(Suv, n), g = D(Svv, n);
#undef D
    *K = (e * g - f * f) / (E * G - F * F);
    *H = (e * G - 2 * f * F + g * E) / (2 * (E * G - F * F));
}

static void run(const char *path, const ccs_scheme *sc)
{
    ccs_obj obj;
    char msg[256];
    if (ccs_obj_load(path, &obj, msg, sizeof msg)) { fprintf(stderr, "%s\n", msg); ++tu_failures; return; }
    ccs_mesh m = {obj.vertex_count, obj.positions, 0, obj.face_count, obj.face_sizes, obj.face_vertices, 0, 0, NULL};
    size_t bytes;
    ccs_surface *s;
    ccs_error err;
    CHECK(ccs_surface_memory_bound(&m, sc, &bytes) == ccs_status_ok);
    void *mem = malloc(bytes);
    CHECK(ccs_surface_build(&m, sc, mem, bytes, &s, &err) == ccs_status_ok);
    enum { N = 4000 };
    static ccs_sample q[N];
    static double P[3 * N], Su[3 * N], Sv[3 * N], Suu[3 * N], Suv[3 * N], Svv[3 * N], K[N], H[N];
    tu_rng r = {9};
    int faces = ccs_surface_ptex_face_count(s);
    for (int i = 0; i < N; ++i) {
        q[i].face = (int)(tu_next(&r) % (unsigned)faces);
        if (i < N / 2) { q[i].u = tu_range(&r, 0.05, 0.95); q[i].v = tu_range(&r, 0.05, 0.95); }
        else { /* deep towards the corners */
            double t = ldexp(1.0, -(int)(tu_next(&r) % 50)) * tu_range(&r, 0.5, 1); /* 1 - t != 1 */
            int c = (int)(tu_next(&r) % 4);
            double a = t, b = t * tu_uniform(&r);
            q[i].u = (c == 1 || c == 2) ? 1 - a : a;
            q[i].v = (c >= 2) ? 1 - b : b;
        }
    }
    ccs_outputs out = {P, Su, Sv, Suu, Suv, Svv, NULL, NULL};
    CHECK(ccs_surface_evaluate(s, q, N, &out, &err) == ccs_status_ok);
    CHECK(ccs_surface_curvature(s, q, N, K, H, &err) == ccs_status_ok);
    double worst = 0;
    int finite = 1;
    for (int i = 0; i < N; ++i) {
        if (!isfinite(K[i]) || !isfinite(H[i])) { if (finite) printf("non-finite at face %d (%.17g, %.17g): K %g H %g\n", q[i].face, q[i].u, q[i].v, K[i], H[i]); finite = 0; }
        if (i >= N / 2) continue;
        double k, h;
        kh(Su + 3 * i, Sv + 3 * i, Suu + 3 * i, Suv + 3 * i, Svv + 3 * i, &k, &h);
        worst = fmax(worst, fabs(k - K[i]) / (1 + fabs(k)));
        worst = fmax(worst, fabs(h - H[i]) / (1 + fabs(h)));
    }
    printf("%s rule %d: curvature vs fundamental forms: worst relative %.2e\n", path, sc->rule, worst);
    CHECK(worst <= 1e-9);
    CHECK(finite);
    free(mem);
    ccs_obj_free(&obj);
}

int main(void)
{
    static const ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 1}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_tuned, 0}};
    for (int k = 0; k < 3; ++k) {
        run(CCS_SOURCE_DIR "/examples/cage.obj", &schemes[k]);
        run(CCS_SHARED_DIR "/meshes/catmark_pyramid.obj", &schemes[k]);
    }
    return TEST_RESULT();
}
