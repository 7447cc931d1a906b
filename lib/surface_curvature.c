/* Mesh-level curvature: each sample's patch is found as in surface_eval.c;
 * extraordinary patches go through the robust frame of curvature.c
 * (K and H do not depend on the parametrisation, so the patch rotation and
 * the ptex scaling drop out). The record and the frames are eval_kernels.h's. */
#include "surface.h"
#include "eval_kernels.h"

#include <math.h>
#include <string.h>

static void sample_curvature(const ccs_surface *s, const ccs_sample *q, double *K, double *H)
{
    int d = CCS_CAT(s, s->off_ptex_depth, unsigned char)[q->face], ci, cj;
    double a, b;
    ccsk_ptex_cell(d, q->u, q->v, &ci, &cj, &a, &b);
    const ccs_patch *pt = CCS_CAT(s, s->off_patches, ccs_patch)
                        + CCS_CAT(s, s->off_ptex_patch, int)[q->face] + (cj << d) + ci;
    ccsk_patchv pv;
    ccsk_patch_decode(pt->word, pt->data, pt->ring, pt->coef, CCS_CAT(s, s->off_data, double),
                      CCS_CAT(s, s->off_grid, int), &pv);
    if (pv.valence == 4) {
        double o[18], pts[48];
        ccsk_regular_points(&pv, pts);
        ccs__bspline16(pts, a, b, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, o);
        ccs__fundamental_forms(o, K, H);
        return;
    }
    /* Patch frame (EV at (0,0)), as the evaluation's. */
    double ps, pt_t;
    ccsk_to_patch(pv.rot, a, b, &ps, &pt_t);
    if (ps == 0.0 && pt_t == 0.0) { *K = *H = NAN; return; }
    if (pv.valence < 0) {
        /* Fan patch: plain B-spline sub-cells, the usual formulas. */
        double work[2 * 3 * CCSK_FAN_NET(CCS_FAN_CAP)], o[18];
        ccsk_fan_eval(pv.ring, -pv.valence, pv.flags, pv.sector, ps, pt_t,
                      CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, work, o, NULL);
        ccs__fundamental_forms(o, K, H);
        return;
    }
    int n = pv.valence;
    double G[3 * CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];
    const double *r = pv.ring + 6, *I = pv.data + CCS_EV_I;
    memcpy(G, r, sizeof(double) * 3);
    for (int j = 0; j < n; ++j) {
        int k = (j + pv.sector) % n;
        memcpy(G + 3 * (1 + j), r + 3 * (1 + k), sizeof(double) * 3);
        memcpy(G + 3 * (1 + n + j), r + 3 * (1 + n + k), sizeof(double) * 3);
    }
    memcpy(G + 3 * (2 * n + 1), I, sizeof(double) * 21);
    if (ccs_patch_curvature_table(ccs__surface_table(s, n), G, ps, pt_t, K, H) != ccs_status_ok)
        *K = *H = NAN;
}

ccs_status ccs_surface_curvature(const ccs_surface *s, const ccs_sample *samples, size_t count,
                                 double *out_K, double *out_H, ccs_error *err)
{
    if (!s || s->magic != CCS_SURFACE_MAGIC || (count && !samples)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL surface or samples");
        return ccs_status_invalid_argument;
    }
    for (size_t i = 0; i < count; ++i) {
        const ccs_sample *q = samples + i;
        ccs_status st = ccs_status_ok;
        if (q->face < 0 || q->face >= s->ptex_count) st = ccs_status_face_out_of_range;
        else if (!(q->u >= 0.0 && q->u <= 1.0 && q->v >= 0.0 && q->v <= 1.0)) st = ccs_status_uv_out_of_range;
        if (st != ccs_status_ok) {
            ccs__set_error(err, st, q->face, -1, -1, -1, "sample %zu: (face %d, u %g, v %g) invalid", i, q->face, q->u, q->v);
            if (err) err->sample = (long long)i;
            return st;
        }
    }
    for (size_t i = 0; i < count; ++i) {
        double K, H;
        sample_curvature(s, samples + i, &K, &H);
        if (out_K) out_K[i] = K;
        if (out_H) out_H[i] = H;
    }
    return ccs_status_ok;
}
