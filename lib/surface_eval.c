/* Evaluation of a built surface at (ptex face, u, v): locate the patch in
 * the ptex face's 2^d x 2^d grid, rotate into the patch's frame (EV at
 * (0,0), SPEC §2), evaluate, and rotate the derivatives back. */
#include "surface.h"

#include <math.h>
#include <string.h>

/* (s,t) of patch rotation k from cell coordinates (a,b). */
static void to_patch(int k, double a, double b, double *s, double *t)
{
    switch (k) {
    case 0: *s = a; *t = b; break;
    case 1: *s = b; *t = 1.0 - a; break;
    case 2: *s = 1.0 - a; *t = 1.0 - b; break;
    default: *s = 1.0 - b; *t = a; break;
    }
}

/* Patch-frame derivatives -> cell-frame derivatives for rotation k. */
static void from_patch(int k, double *o)
{
    double Ss[3], St[3], Sss[3], Sst[3], Stt[3];
    memcpy(Ss, o + 3, sizeof Ss); memcpy(St, o + 6, sizeof St);
    memcpy(Sss, o + 9, sizeof Sss); memcpy(Sst, o + 12, sizeof Sst); memcpy(Stt, o + 15, sizeof Stt);
    for (int x = 0; x < 3; ++x) {
        switch (k) {
        case 0: break;
        case 1: o[3 + x] = -St[x]; o[6 + x] = Ss[x]; o[9 + x] = Stt[x]; o[12 + x] = -Sst[x]; o[15 + x] = Sss[x]; break;
        case 2: o[3 + x] = -Ss[x]; o[6 + x] = -St[x]; break;
        default: o[3 + x] = St[x]; o[6 + x] = -Ss[x]; o[9 + x] = Stt[x]; o[12 + x] = -Sst[x]; o[15 + x] = Sss[x]; break;
        }
    }
}

/* Gathers the patch's 2n+8 net (SPEC §2 order) from its ring record and I
 * points. */
static void gather(const ccs_patch *pt, const double *data, double *G)
{
    int n = pt->valence;
    const double *r = data + pt->ring + 6, *I = data + pt->data + CCS_EV_I;
    memcpy(G, r, sizeof(double) * 3);
    for (int j = 0; j < n; ++j) {
        int k = (j + pt->sector) % n;
        memcpy(G + 3 * (1 + j), r + 3 * (1 + k), sizeof(double) * 3);
        memcpy(G + 3 * (1 + n + j), r + 3 * (1 + n + k), sizeof(double) * 3);
    }
    memcpy(G + 3 * (2 * n + 1), I, sizeof(double) * 21);
}

/* One sample into o[18] (ptex-scaled) and nrm[3] (unit); returns the flags. */
static unsigned eval_one(const ccs_surface *s, int face, double u, double v, int want,
                         double *o, double *nrm)
{
    int d = CCS_CAT(s, s->off_ptex_depth, unsigned char)[face];
    int side = 1 << d;
    double U = ldexp(u, d), V = ldexp(v, d);
    int ci = (int)U, cj = (int)V;
    if (ci >= side) ci = side - 1;
    if (cj >= side) cj = side - 1;
    double a = U - ci, b = V - cj;
    const ccs_patch *pt = CCS_CAT(s, s->off_patches, ccs_patch)
                        + CCS_CAT(s, s->off_ptex_patch, int)[face] + (cj << d) + ci;
    const double *data = CCS_CAT(s, s->off_data, double);
    unsigned flags = 0;
    if (pt->valence == 4) {
        ccs__bspline16(data + pt->data, a, b, want, o);
        ccs__cross3(o + 3, o + 6, nrm);
    } else {
        double ps, pt_t;
        to_patch(pt->rot, a, b, &ps, &pt_t);
        if (ps == 0.0 && pt_t == 0.0) {
            const double *r = data + pt->ring;
            memset(o, 0, sizeof(double) * 18);
            memcpy(o, r, sizeof(double) * 3);
            memcpy(nrm, r + 3, sizeof(double) * 3);
            return CCS_FLAG_CORNER;
        }
        int cu, cv;
        double ss, tt;
        int m = ccs__locate(ps, pt_t, &cu, &cv, &ss, &tt);
        if (m <= 2) {
            ccs__ev_net45(data + pt->data + (m == 1 ? CCS_EV_NET1 : CCS_EV_NET2), m, cu, cv, ss, tt, want, o, nrm);
        } else {
            const ccs_table *t = ccs__surface_table(s, pt->valence);
            double G[3 * CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];
            double C[3 * CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];
            gather(pt, data, G);
            ccs__coefficients(t, G, C);
            ccs__ev_deep(t, C, m, cu, cv, ss, tt, want, o, nrm);
        }
        if (pt->rot) from_patch(pt->rot, o);
    }
    if (d) {
        double d1 = (double)side, d2 = d1 * d1;
        for (int k = 3; k < 9; ++k) o[k] *= d1;
        for (int k = 9; k < 18; ++k) o[k] *= d2;
    }
    ccs__normalize3(nrm);
    return flags;
}

ccs_status ccs_surface_evaluate(const ccs_surface *s, const ccs_sample *samples, size_t count,
                                const ccs_outputs *out, ccs_error *err)
{
    if (!s || s->magic != CCS_SURFACE_MAGIC || !out || (count && !samples)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL surface, outputs or samples");
        return ccs_status_invalid_argument;
    }
    for (size_t i = 0; i < count; ++i) {
        const ccs_sample *q = samples + i;
        if (q->face < 0 || q->face >= s->ptex_count) {
            ccs__set_error(err, ccs_status_face_out_of_range, q->face, -1, -1, -1,
                           "sample %zu: face %d outside [0,%d)", i, q->face, s->ptex_count);
            if (err) err->sample = (long long)i;
            return ccs_status_face_out_of_range;
        }
        if (!(q->u >= 0.0 && q->u <= 1.0 && q->v >= 0.0 && q->v <= 1.0)) {
            ccs__set_error(err, ccs_status_uv_out_of_range, q->face, -1, -1, -1,
                           "sample %zu: (u,v) = (%g,%g) outside [0,1]^2", i, q->u, q->v);
            if (err) err->sample = (long long)i;
            return ccs_status_uv_out_of_range;
        }
    }
    int want = ((out->P || out->N) ? CCS_WANT_P : 0) | CCS_WANT_D1 |
               ((out->Suu || out->Suv || out->Svv) ? CCS_WANT_D2 : 0);
    for (size_t i = 0; i < count; ++i) {
        double o[18], nrm[3];
        unsigned fl = eval_one(s, samples[i].face, samples[i].u, samples[i].v, want, o, nrm);
        if (out->P) memcpy(out->P + 3 * i, o, sizeof(double) * 3);
        if (out->Su) memcpy(out->Su + 3 * i, o + 3, sizeof(double) * 3);
        if (out->Sv) memcpy(out->Sv + 3 * i, o + 6, sizeof(double) * 3);
        if (out->Suu) memcpy(out->Suu + 3 * i, o + 9, sizeof(double) * 3);
        if (out->Suv) memcpy(out->Suv + 3 * i, o + 12, sizeof(double) * 3);
        if (out->Svv) memcpy(out->Svv + 3 * i, o + 15, sizeof(double) * 3);
        if (out->N) memcpy(out->N + 3 * i, nrm, sizeof(double) * 3);
        if (out->flags) out->flags[i] = (unsigned char)fl;
    }
    return ccs_status_ok;
}
