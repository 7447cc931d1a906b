/* Patch-level public entry points: one patch from its 2n+8 control points
 * (SPEC §2 order), with a static or a run-time table. */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

/* SPEC §2 order of a valence-4 net -> index in the 4x4 grid (row-major in
 * v, grid (-1..2)^2). */
static const unsigned char regular_grid[16] = {5, 6, 9, 4, 1, 10, 8, 0, 2, 3, 7, 11, 15, 14, 13, 12};

static int uv_ok(double u, double v) { return u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0; }

/* Evaluates with a table (NULL for valence 4); nrm may be NULL. */
static ccs_status patch_eval(const ccs_table *t, int n, const double *ctrl,
                             double u, double v, double *out, double *nrm)
{
    double res[18];
    if (n == 4) {
        double pts[48];
        for (int k = 0; k < 16; ++k) memcpy(pts + 3 * regular_grid[k], ctrl + 3 * k, sizeof(double) * 3);
        ccs__bspline16(pts, u, v, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, res);
        if (nrm) { ccs__cross3(res + 3, res + 6, nrm); ccs__normalize3(nrm); }
        if (out) memcpy(out, res, sizeof res);
        return ccs_status_ok;
    }
    int K = t->K;
    double c[3 * CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];
    if (u == 0.0 && v == 0.0) {
        ccs__coefficients(t, ctrl, c);
        memset(res, 0, sizeof res);
        ccs__ev_corner(c, res, nrm);
        if (out) memcpy(out, res, sizeof res);
        return ccs_status_ok_corner;
    }
    int cu, cv;
    double s, tt, dir[3];
    int m = ccs__locate(u, v, &cu, &cv, &s, &tt);
    if (m == 1) {
        const double *w1 = ccs__table_data(t) + K + (size_t)K * K + 45u * K;
        double net[3 * CCS_NET45];
        const signed char *idx = ccs__cell_points[cv][cu];
        memset(net, 0, sizeof net);
        for (int k = 0; k < 16; ++k) {
            const double *row = w1 + (size_t)idx[k] * K;
            double *p = net + 3 * idx[k];
            for (int q = 0; q < K; ++q) {
                p[0] += row[q] * ctrl[3 * q];
                p[1] += row[q] * ctrl[3 * q + 1];
                p[2] += row[q] * ctrl[3 * q + 2];
            }
        }
        ccs__ev_net45(net, 1, cu, cv, s, tt, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, res, dir);
    } else {
        ccs__coefficients(t, ctrl, c);
        ccs__ev_deep(t, c, m, cu, cv, s, tt, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, res, dir);
    }
    if (nrm) { memcpy(nrm, dir, sizeof dir); ccs__normalize3(nrm); }
    if (out) memcpy(out, res, sizeof res);
    return ccs_status_ok;
}

/* The table for (scheme, n), or the error explaining why there is none. */
static ccs_status find_table(const ccs_scheme *scheme, int n, const ccs_table **t)
{
    *t = NULL;
    if (n >= 3 && n != 4 && (*t = ccs_static_table(scheme, n)) != NULL) return ccs_status_ok;
    ccs_rule_params p;
    ccs_status st = ccs__rule_params(scheme, n, &p);
    if (st != ccs_status_ok) return st;
    return n == 4 ? ccs_status_ok : ccs_status_no_static_table;
}

ccs_status ccs_patch_evaluate(const ccs_scheme *scheme, int valence,
                              const double *ctrl, double u, double v, double *out)
{
    const ccs_table *t;
    if (!ctrl || !out) return ccs_status_invalid_argument;
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return patch_eval(t, valence, ctrl, u, v, out, NULL);
}

ccs_status ccs_patch_evaluate_table(const ccs_table *table, const double *ctrl,
                                    double u, double v, double *out)
{
    if (!table || table->magic != CCS_TABLE_MAGIC || !ctrl || !out) return ccs_status_invalid_argument;
    if (!uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return patch_eval(table, table->valence, ctrl, u, v, out, NULL);
}

ccs_status ccs_patch_normal(const ccs_scheme *scheme, int valence,
                            const double *ctrl, double u, double v, double *out_normal)
{
    const ccs_table *t;
    if (!ctrl || !out_normal) return ccs_status_invalid_argument;
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return patch_eval(t, valence, ctrl, u, v, NULL, out_normal);
}
