/* ccs_surface_curvature against curvature computed here from the
 * derivatives of ccs_surface_evaluate (fundamental forms), away from the
 * extraordinary vertices, on a mesh with valence 3, 5 and 6 vertices and on
 * a pentagon/triangle mesh; near the vertices it must stay finite. The sign
 * convention (ccsmooth.h: H = +1/r on a sphere with outward normals) on a
 * cube-sphere cage. */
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
    /* H > 0 bending away from n (ccsmooth.h) */
    *H = -(e * G - 2 * f * F + g * E) / (2 * (E * G - F * F));
}

static void run(const char *path, const ccs_scheme *sc)
{
    ccs_obj obj;
    char msg[256];
    if (ccs_obj_load(path, &obj, msg, sizeof msg)) { fprintf(stderr, "%s\n", msg); ++tu_failures; return; }
    ccs_mesh m = {.vertex_count = obj.vertex_count, .positions = obj.positions, .face_count = obj.face_count,
                  .face_sizes = obj.face_sizes, .face_vertices = obj.face_vertices};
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

/* A cube of 6 x g x g quads, equal-angle projected onto the unit sphere,
 * faces counter-clockwise seen from outside. Its limit surface is close to
 * the unit sphere: with outward normals H ~ +1/r and K ~ 1/r^2. */
static void sphere_curvature(const ccs_scheme *sc)
{
    enum { g = 8, L = g + 1 };
    static double pos[3 * L * L * L];
    static int id[L * L * L], fv[4 * 6 * g * g], fs[6 * g * g];
    int nv = 0, nf = 0;
    for (int i = 0; i < L * L * L; ++i) id[i] = -1;
    for (int a = 0; a < L; ++a)
        for (int b = 0; b < L; ++b)
            for (int c = 0; c < L; ++c) {
                if (a % g && b % g && c % g) continue;
                double x[3] = {a, b, c};
                for (int k = 0; k < 3; ++k) x[k] = tan((x[k] / g - 0.5) * 1.5707963267948966);
                double r = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
                for (int k = 0; k < 3; ++k) pos[3 * nv + k] = x[k] / r;
                id[(a * L + b) * L + c] = nv++;
            }
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side <= g; side += g)
            for (int i = 0; i < g; ++i)
                for (int j = 0; j < g; ++j) {
                    int q[4], cnr[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
                    for (int k = 0; k < 4; ++k) {
                        int t[3];
                        t[axis] = side;
                        t[(axis + 1) % 3] = cnr[k][0];
                        t[(axis + 2) % 3] = cnr[k][1];
                        q[k] = id[(t[0] * L + t[1]) * L + t[2]];
                    }
                    /* (axis+1, axis+2) is right-handed about +axis: flip on the low side */
                    for (int k = 0; k < 4; ++k) fv[4 * nf + k] = q[side ? k : 3 - k];
                    fs[nf++] = 4;
                }
    ccs_mesh m = {.vertex_count = nv, .positions = pos, .face_count = nf, .face_sizes = fs, .face_vertices = fv};
    size_t bytes;
    ccs_surface *s;
    ccs_error err;
    CHECK(ccs_surface_memory_bound(&m, sc, &bytes) == ccs_status_ok);
    void *mem = malloc(bytes);
    CHECK(mem && ccs_surface_build(&m, sc, mem, bytes, &s, &err) == ccs_status_ok);
    enum { N = 2000 };
    static ccs_sample q[N];
    static double P[3 * N], Nrm[3 * N], K[N], H[N];
    tu_rng r = {5};
    int faces = ccs_surface_ptex_face_count(s);
    for (int i = 0; i < N; ++i) {
        q[i].face = (int)(tu_next(&r) % (unsigned)faces);
        q[i].u = tu_range(&r, 0.01, 0.99);
        q[i].v = tu_range(&r, 0.01, 0.99);
    }
    ccs_outputs out = {P, NULL, NULL, NULL, NULL, NULL, Nrm, NULL};
    CHECK(ccs_surface_evaluate(s, q, N, &out, &err) == ccs_status_ok);
    CHECK(ccs_surface_curvature(s, q, N, K, H, &err) == ccs_status_ok);
    double hr_lo = 1e300, hr_hi = -1e300, kr_lo = 1e300, kr_hi = -1e300, outward = 1;
    for (int i = 0; i < N; ++i) {
        double rr = sqrt(P[3 * i] * P[3 * i] + P[3 * i + 1] * P[3 * i + 1] + P[3 * i + 2] * P[3 * i + 2]);
        double dn = (P[3 * i] * Nrm[3 * i] + P[3 * i + 1] * Nrm[3 * i + 1] + P[3 * i + 2] * Nrm[3 * i + 2]) / rr;
        outward = fmin(outward, dn);
        hr_lo = fmin(hr_lo, H[i] * rr); hr_hi = fmax(hr_hi, H[i] * rr);
        kr_lo = fmin(kr_lo, K[i] * rr * rr); kr_hi = fmax(kr_hi, K[i] * rr * rr);
    }
    printf("sphere rule %d: normal . radial >= %.4f, H*r in [%.4f, %.4f], K*r^2 in [%.4f, %.4f]\n",
           sc->rule, outward, hr_lo, hr_hi, kr_lo, kr_hi);
    CHECK(outward > 0.99);               /* the cage's orientation: normals outward */
    /* The sign, and about a sphere's magnitude: the cage's limit surface
     * is not a sphere (the tuned rule flattens most near the valence-3
     * corners: H r down to 0.89 within 0.01 of a face of them). */
    CHECK(hr_lo > 0.75 && hr_hi < 1.33);
    CHECK(kr_lo > 0.55 && kr_hi < 1.8);
    free(mem);
}

int main(void)
{
    static const ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 1}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_tuned, 0}};
    for (int k = 0; k < 3; ++k) {
        run(CCS_SOURCE_DIR "/examples/cage.obj", &schemes[k]);
        run(CCS_DATA_DIR "/meshes/catmark_pyramid.obj", &schemes[k]);
        sphere_curvature(&schemes[k]);
    }
    return TEST_RESULT();
}
