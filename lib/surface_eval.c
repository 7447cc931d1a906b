/* Evaluation of a built surface at (ptex face, u, v): locate the patch in
 * the ptex face's 2^d x 2^d grid, rotate into the patch's frame (EV at
 * (0,0), docs/scheme.md §2), evaluate, and rotate the derivatives back. All of it
 * but the record lookup is in eval_kernels.h, shared with OpenCL. */
#include "surface.h"
#include "eval_kernels.h"

#include <math.h>
#include <string.h>

/* The patch of sample (face, u, v) and the cell coordinates (a, b) in it;
 * *depth = the ptex face's isolation depth d. */
static const ccs_patch *sample_patch(const ccs_surface *s, int face, double u, double v, int *depth, double *a,
                                     double *b)
{
    int d = CCS_CAT(s, s->off_ptex_depth, unsigned char)[face];
    int ci, cj;
    ccsk_ptex_cell(d, u, v, &ci, &cj, a, b);
    *depth = d;
    return CCS_CAT(s, s->off_patches, ccs_patch) + CCS_CAT(s, s->off_ptex_patch, int)[face] + (cj << d) + ci;
}

void ccs__surface_tablev(const ccs_surface *s, int n, ccsk_tablev *tv)
{
    if (n != 4 && n > 0) {
        const ccs_table *t = ccs__surface_table(s, n);
        const double *td = ccs__table_data(t);
        tv->K = t->K; tv->L = t->lambda_max;
        tv->lambda = td; tv->phi = td + t->K + (size_t)t->K * t->K;
    } else {
        memset(tv, 0, sizeof *tv);
    }
}

/* One sample into o[18] (ptex-scaled) and nrm[3] (unit); returns the flags. */
static unsigned eval_one(const ccs_surface *s, int face, double u, double v, int want,
                         double *o, double *nrm)
{
    int d;
    double a, b;
    const ccs_patch *pt = sample_patch(s, face, u, v, &d, &a, &b);
    ccsk_patchv pv;
    ccsk_tablev tv;
    ccsk_patch_decode(pt->word, pt->data, pt->ring, pt->coef, CCS_CAT(s, s->off_data, double),
                      CCS_CAT(s, s->off_grid, int), &pv);
    ccs__surface_tablev(s, pv.valence, &tv);
    unsigned fl = ccsk_eval_patch(&pv, &tv, d, a, b, want, o, nrm);
    return fl ? CCS_FLAG_CORNER : 0u;
}

/* Random samples spend most of their time waiting for patch data (a
 * 10k-patch surface is several MB, beyond L2): the batch loop prefetches
 * three stages ahead, the patch record of sample i + 3D, then what the
 * record points to at i + 2D (a grid patch's ids, or the data), then a
 * grid patch's points at i + D, whose ids are then already near. Hints
 * only: no effect on results. */
#define CCS_PF_DIST 4

/* A grid patch's 16 points, its ids read (stage 1). */
CCS_PF_FN void prefetch_points(const ccs_surface *s, const ccs_sample *q)
{
    int d;
    double a, b;
    const ccs_patch *pt = sample_patch(s, q->face, q->u, q->v, &d, &a, &b);
    if (!CCS_REC_IS_GRID(pt->word)) return;
    const int *ids = CCS_CAT(s, s->off_grid, int) + pt->ring;
    const double *p = CCS_CAT(s, s->off_data, double);
    for (int k = 0; k < 16; ++k) CCS_PREFETCH(p + 3 * ids[k]);
}

/* The lines a sample will read first (stage 2): a grid patch's ids, a
 * boundary regular patch's 384 bytes, or the four rows of its cell in the
 * 45-point net of an EV sample's level (levels 1..3 hold 63/64 of the
 * patch). */
CCS_PF_FN void prefetch_data(const ccs_surface *s, const ccs_sample *q)
{
    int d;
    double a, b;
    const ccs_patch *pt = sample_patch(s, q->face, q->u, q->v, &d, &a, &b);
    const double *p = CCS_CAT(s, s->off_data, double) + pt->data;
    if (CCS_REC_IS_GRID(pt->word)) {
        CCS_PREFETCH(CCS_CAT(s, s->off_grid, int) + pt->ring);
        CCS_PREFETCH(CCS_CAT(s, s->off_grid, int) + pt->ring + 15);
        return;
    }
    if (CCS_REC_REGULAR(pt->word)) {
        for (int k = 0; k < 48; k += 8) CCS_PREFETCH(p + k);
        CCS_PREFETCH(p + 47);
        return;
    }
    if (CCS_REC_FAN(pt->word)) return;
    double ps, pq, ss, tt;
    int cu, cv;
    ccsk_to_patch(CCS_REC_ROT(pt->word), a, b, &ps, &pq);
    if (ps == 0.0 && pq == 0.0) return;
    int m = ccsk_locate(ps, pq, &cu, &cv, &ss, &tt);
    if (m > 3) return;
    p += m == 1 ? CCS_EV_NET1 : m == 2 ? CCS_EV_NET2 : CCS_EV_NET3;
    const signed char *idx = ccs__cell_points[cv][cu];
    for (int r = 0; r < 4; ++r) {
        CCS_PREFETCH(p + 3 * idx[4 * r]);
        CCS_PREFETCH(p + 3 * idx[4 * r + 3] + 2);
    }
}

ccs_status ccs__check_samples(const ccs_surface *s, const ccs_sample *sd, const ccs_samplef *sf, size_t count,
                              ccs_error *err)
{
    for (size_t i = 0; i < count; ++i) {
        const ccs_sample q = ccs__sample_at(sd, sf, i);
        if (q.face < 0 || q.face >= s->ptex_count) {
            ccs__set_error(err, ccs_status_face_out_of_range, q.face, -1, -1, -1,
                           "sample %zu: face %d outside [0,%d)", i, q.face, s->ptex_count);
            if (err) err->sample = (long long)i;
            return ccs_status_face_out_of_range;
        }
        if (!(q.u >= 0.0 && q.u <= 1.0 && q.v >= 0.0 && q.v <= 1.0)) {
            ccs__set_error(err, ccs_status_uv_out_of_range, q.face, -1, -1, -1,
                           "sample %zu: (u,v) = (%g,%g) outside [0,1]^2", i, q.u, q.v);
            if (err) err->sample = (long long)i;
            return ccs_status_uv_out_of_range;
        }
    }
    return ccs_status_ok;
}

int ccs__sink_init(ccs__sink *k, const ccs_outputs *d, const ccs_outputsf *f, ccs_error *err)
{
    k->d = d;
    k->f = f;
    k->stride = 0;
    if (d) return 1;
    k->stride = f->stride ? f->stride : 3 * sizeof(float);
    const float *p[7] = {f->P, f->Su, f->Sv, f->Suu, f->Suv, f->Svv, f->N};
    int ok = k->stride >= 3 * sizeof(float) && k->stride % sizeof(float) == 0;
    for (int j = 0; j < 7; ++j) ok = ok && ((size_t)p[j] & (sizeof(float) - 1)) == 0;
    if (!ok)
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1,
                       "float outputs: stride %zu (0, or a multiple of 4 of at least 12) or a pointer not 4-byte "
                       "aligned", f->stride);
    return ok;
}

/* The batch loop of both calls: samples as doubles (sd) or floats (sf). */
static ccs_status evaluate(const ccs_surface *s, const ccs_sample *sd, const ccs_samplef *sf, size_t count,
                           const ccs_outputs *outd, const ccs_outputsf *outf, ccs_error *err)
{
    if (!s || s->magic != CCS_SURFACE_MAGIC || !(outd || outf) || (count && !(sd || sf))) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL surface, outputs or samples");
        return ccs_status_invalid_argument;
    }
    ccs__sink k;
    if (!ccs__sink_init(&k, outd, outf, err)) return ccs_status_invalid_argument;
    ccs_status st = ccs__check_samples(s, sd, sf, count, err);
    if (st != ccs_status_ok) return st;
    int want = ccs__sink_want(&k);
    for (size_t i = 0; i < count; ++i) {
        double o[18], nrm[3];
        if (i + 3 * CCS_PF_DIST < count) {
            const ccs_sample q = ccs__sample_at(sd, sf, i + 3 * CCS_PF_DIST);
            int d;
            double a, b;
            CCS_PREFETCH(sample_patch(s, q.face, q.u, q.v, &d, &a, &b));
        }
        if (i + 2 * CCS_PF_DIST < count) {
            const ccs_sample q = ccs__sample_at(sd, sf, i + 2 * CCS_PF_DIST);
            prefetch_data(s, &q);
        }
        if (i + CCS_PF_DIST < count) {
            const ccs_sample q = ccs__sample_at(sd, sf, i + CCS_PF_DIST);
            prefetch_points(s, &q);
        }
        const ccs_sample q = ccs__sample_at(sd, sf, i);
        unsigned fl = eval_one(s, q.face, q.u, q.v, want, o, nrm);
        ccs__sink_put(&k, i, o, nrm, fl);
    }
    return ccs_status_ok;
}

ccs_status ccs_surface_evaluate(const ccs_surface *s, const ccs_sample *samples, size_t count,
                                const ccs_outputs *out, ccs_error *err)
{
    return evaluate(s, samples, NULL, count, out, NULL, err);
}

ccs_status ccs_surface_evaluatef(const ccs_surface *s, const ccs_samplef *samples, size_t count,
                                 const ccs_outputsf *out, ccs_error *err)
{
    return evaluate(s, NULL, samples, count, NULL, out, err);
}
