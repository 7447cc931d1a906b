/* Curvature of a patch, robust near the extraordinary vertex (docs/tuned.md
 * "Numerics"). Close to the vertex the derivatives are dominated by the
 * subdominant pair c_1, c_2, which lies in the tangent plane; the normal
 * part of the second derivatives is smaller by about lambda1^m and is lost
 * to rounding of the tangential terms unless their normal components are
 * exactly zero. So the coefficients are rotated into the frame of c_1, c_2
 * and those two normal components are zeroed (moving the surface by the
 * rounding of the net). Curvature is invariant under the rotation. */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void ccs__fundamental_forms(const double *o, double *K, double *H)
{
    double n[3];
    ccs__cross3(o + 3, o + 6, n);
    ccs__normalize3(n);
    double E = dot3(o + 3, o + 3), F = dot3(o + 3, o + 6), G = dot3(o + 6, o + 6);
    double e = dot3(o + 9, n), f = dot3(o + 12, n), g = dot3(o + 15, n);
    double d = E * G - F * F;
    *K = (e * g - f * f) / d;
    /* minus: e, f, g are negative where the surface bends away from n */
    *H = -(e * G - 2.0 * f * F + g * E) / (2.0 * d);
}

static ccs_status curvature(const ccs_table *t, int n, const double *ctrl, double u, double v,
                            double *K, double *H)
{
    double o[18];
    if (u == 0.0 && v == 0.0) return ccs_status_ok_corner;
    (void)n;
    int cu, cv;
    double s, tt;
    int m = ccs__locate(u, v, &cu, &cv, &s, &tt);
    if (m == 1) {
        ccs_status st = ccs_patch_evaluate_table(t, ctrl, u, v, o);
        if (st != ccs_status_ok) return st;
        ccs__fundamental_forms(o, K, H);
        return ccs_status_ok;
    }
    int Kn = t->K;
    double c[3 * CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];
    ccs__coefficients(t, ctrl, c);
    /* Orthonormal frame: e1 along c_1, e2 in the c_1, c_2 plane. */
    double e1[3], e2[3], e3[3];
    memcpy(e1, c + 3, sizeof e1);
    ccs__normalize3(e1);
    ccs__cross3(c + 3, c + 6, e3);
    ccs__normalize3(e3);
    ccs__cross3(e3, e1, e2);
    for (int j = 0; j < Kn; ++j) {
        double x = c[3 * j], y = c[3 * j + 1], z = c[3 * j + 2];
        c[3 * j] = e1[0] * x + e1[1] * y + e1[2] * z;
        c[3 * j + 1] = e2[0] * x + e2[1] * y + e2[2] * z;
        c[3 * j + 2] = e3[0] * x + e3[1] * y + e3[2] * z;
    }
    c[5] = 0.0;
    c[8] = 0.0;
    ccs__ev_deep(t, c, m, cu, cv, s, tt, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, o, NULL);
    ccs__fundamental_forms(o, K, H);
    return ccs_status_ok;
}

ccs_status ccs_patch_curvature_table(const ccs_table *table, const double *ctrl, double u,
                                     double v, double *out_K, double *out_H)
{
    if (!table || table->magic != CCS_TABLE_MAGIC || !ctrl || !out_K || !out_H) return ccs_status_invalid_argument;
    if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) return ccs_status_uv_out_of_range;
    return curvature(table, table->valence, ctrl, u, v, out_K, out_H);
}

ccs_status ccs_patch_curvature(const ccs_scheme *scheme, int valence, const double *ctrl,
                               double u, double v, double *out_K, double *out_H)
{
    if (!ctrl || !out_K || !out_H) return ccs_status_invalid_argument;
    const ccs_table *t = valence == 4 ? NULL : ccs_static_table(scheme, valence);
    ccs_status st;
    ccs_rule_params p;
    if (!t && (st = ccs__rule_params(scheme, valence, &p)) != ccs_status_ok) return st;
    if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) return ccs_status_uv_out_of_range;
    if (valence == 4) {
        double o[18];
        st = ccs_patch_evaluate(scheme, 4, ctrl, u, v, o);
        if (st != ccs_status_ok) return st;
        ccs__fundamental_forms(o, out_K, out_H);
        return ccs_status_ok;
    }
    if (!t) return ccs_status_no_static_table;
    return curvature(t, valence, ctrl, u, v, out_K, out_H);
}
