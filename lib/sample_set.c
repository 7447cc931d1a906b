/* Prepared sample sets (ccs_sample_set_build / _evaluate): the samples are
 * checked, located and grouped once, so that an evaluation walks them
 * patch by patch, decodes each patch record and fetches its table once per
 * group, and reads nothing per sample but the prepared entry.
 *
 * Build: each sample's patch, depth and cell coordinates (a,b), and for a
 * patch with a special vertex what ccsk_eval_patch computes from them
 * without positions: the patch-frame (s,t) (ccsk_to_patch), the sample at
 * the vertex itself, and for an EV patch the level m, cell (cu,cv) and
 * local (s,t) (ccsk_locate). A stable counting sort then orders them by
 * bucket: one per patch, 65 per EV patch (the vertex itself, the 48 cells
 * of the stored levels 1..3, the 16 cells of the deep levels), so that a
 * group (a non-empty bucket) is one patch and, near an EV, one level and
 * cell: the unit a SIMD evaluation of a group's samples will work on.
 *
 * Evaluate: the same kernels in the same order as ccs_surface_evaluate
 * (ccsk_eval_patch, here with its location hoisted): bit-identical
 * results, written at each sample's caller index.
 *
 * The set holds no positions and no offsets into a surface: it is valid
 * for every surface with the same patch layout (the surface's layout_id,
 * a hash of the ptex map and the patch records' kinds made once by
 * surface_layout.c, is compared). */
#include "sample_set.h"
#include "eval_kernels.h"

#include <stdint.h>
#include <string.h>

static size_t align8(size_t x) { return (x + 7u) & ~(size_t)7u; }

static int ev_patch(int word) { return !CCS_REC_FAN(word) && CCS_REC_N(word) != 4; }

/* Buckets: one per patch, SET_EV_BUCKETS per EV patch; 0 when they
 * overflow size_t. */
static size_t bucket_count(const ccs_surface *s)
{
    const ccs_patch *pt = CCS_CAT(s, s->off_patches, ccs_patch);
    size_t nb = 0;
    for (int p = 0; p < s->patch_count; ++p) nb += ev_patch(pt[p].word) ? SET_EV_BUCKETS : 1;
    return nb;
}

/* Layout of a set's block: header, entries, group starts (during the build
 * the bucket counters, nb + 1), each patch's first bucket (build only). */
static int set_layout(const ccs_surface *s, size_t count, size_t *off_entries, size_t *off_groups,
                      size_t *off_base, size_t *total)
{
    size_t nb = bucket_count(s), P = (size_t)s->patch_count;
    size_t oe = align8(sizeof(ccs_sample_set));
    if (count > (SIZE_MAX - oe) / sizeof(ccs_set_entry)) return 0;
    size_t og = oe + count * sizeof(ccs_set_entry);
    if (nb + 1 > (SIZE_MAX - og) / sizeof(size_t)) return 0;
    size_t ob = og + (nb + 1) * sizeof(size_t);
    if (P > (SIZE_MAX - ob) / sizeof(size_t)) return 0;
    *off_entries = oe; *off_groups = og; *off_base = ob;
    *total = ob + P * sizeof(size_t);
    return 1;
}

size_t ccs_sample_set_bytes(const ccs_surface *surface, size_t count)
{
    size_t oe, og, ob, total;
    if (!surface || surface->magic != CCS_SURFACE_MAGIC) return 0;
    if (!set_layout(surface, count, &oe, &og, &ob, &total)) return SIZE_MAX;
    return total;
}

/* The prepared entry of sample q (checked) and its bucket within its
 * patch's (0 for a patch of one bucket). The same operations as
 * sample_patch() and ccsk_eval_patch(). */
static int prepare(const ccs_surface *s, const ccs_sample *q, ccs_set_entry *e)
{
    int d = CCS_CAT(s, s->off_ptex_depth, unsigned char)[q->face];
    int ci, cj;
    double a, b;
    ccsk_ptex_cell(d, q->u, q->v, &ci, &cj, &a, &b);
    int p = CCS_CAT(s, s->off_ptex_patch, int)[q->face] + (cj << d) + ci;
    int w = CCS_CAT(s, s->off_patches, ccs_patch)[p].word;
    e->patch = p;
    e->depth = (unsigned char)d;
    e->m = 0;
    if (CCS_REC_REGULAR(w)) {
        e->s = a; e->t = b;
        e->cell = SK_REGULAR << 4;
        return 0;
    }
    double ps, pq;
    ccsk_to_patch(CCS_REC_ROT(w), a, b, &ps, &pq);
    if (ps == 0.0 && pq == 0.0) {
        e->s = 0.0; e->t = 0.0;
        e->cell = SK_CORNER << 4;
        return 0;
    }
    if (CCS_REC_FAN(w)) {
        e->s = ps; e->t = pq;
        e->cell = SK_FAN << 4;
        return 0;
    }
    int cu, cv;
    double ss, tt;
    int m = ccsk_locate(ps, pq, &cu, &cv, &ss, &tt);
    e->s = ss; e->t = tt;
    e->m = (unsigned short)m;
    e->cell = (unsigned char)(cu | cv << 2 | (m <= CCS_EV_CACHED_LEVELS ? SK_NET : SK_DEEP) << 4);
    return m <= CCS_EV_CACHED_LEVELS ? 1 + 16 * (m - 1) + (cu | cv << 2) : 49 + (cu | cv << 2);
}

static ccs_status check_surface(const ccs_surface *s, ccs_error *err)
{
    if (!s || s->magic != CCS_SURFACE_MAGIC) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or invalid surface");
        return ccs_status_invalid_argument;
    }
    return ccs_status_ok;
}

ccs_status ccs_sample_set_build(const ccs_surface *s, const ccs_sample *samples, size_t count, void *memory,
                                size_t bytes, ccs_sample_set **out_set, ccs_error *err)
{
    ccs_status st;
    if (err) { ccs__set_error(err, ccs_status_ok, -1, -1, -1, -1, "ok"); err->bytes_needed = 0; }
    if ((st = check_surface(s, err)) != ccs_status_ok) return st;
    if (!out_set || (count && !samples) || (bytes && !memory) || ((size_t)memory & 7u)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or misaligned argument");
        return ccs_status_invalid_argument;
    }
    *out_set = NULL;
    if ((st = ccs__check_samples(s, samples, NULL, count, err)) != ccs_status_ok) return st;
    size_t oe, og, ob, need;
    if (!set_layout(s, count, &oe, &og, &ob, &need)) {
        ccs__set_error(err, ccs_status_mesh_too_large, -1, -1, -1, -1, "a set of %zu samples overflows size_t", count);
        return ccs_status_mesh_too_large;
    }
    if (bytes < need) {
        ccs__set_error(err, ccs_status_workspace_too_small, -1, -1, -1, -1,
                       "workspace of %zu bytes is too small: this set needs %zu", bytes, need);
        if (err) err->bytes_needed = need;
        return ccs_status_workspace_too_small;
    }
    ccs_sample_set *set = (ccs_sample_set *)memory;
    ccs_set_entry *E = (ccs_set_entry *)((char *)memory + oe);
    size_t *cnt = (size_t *)((char *)memory + og);
    size_t *base = (size_t *)((char *)memory + ob);
    const ccs_patch *pt = CCS_CAT(s, s->off_patches, ccs_patch);
    size_t nb = 0;
    for (int p = 0; p < s->patch_count; ++p) {
        base[p] = nb;
        nb += ev_patch(pt[p].word) ? SET_EV_BUCKETS : 1;
    }
    for (size_t k = 0; k <= nb; ++k) cnt[k] = 0;
    /* Counting sort: count, exclusive prefix sums, scatter (stable: a
     * bucket keeps the caller's order). */
    for (size_t i = 0; i < count; ++i) {
        ccs_set_entry e;
        int sub = prepare(s, samples + i, &e);
        ++cnt[base[e.patch] + (size_t)sub];
    }
    size_t run = 0;
    for (size_t k = 0; k < nb; ++k) {
        size_t c = cnt[k];
        cnt[k] = run;
        run += c;
    }
    for (size_t i = 0; i < count; ++i) {
        ccs_set_entry e;
        int sub = prepare(s, samples + i, &e);
        e.index = i;
        E[cnt[base[e.patch] + (size_t)sub]++] = e;
    }
    /* cnt[k] is now the end of bucket k: keep the starts of the non-empty
     * ones, in place (group g <= bucket k). */
    size_t groups = 0, prev = 0;
    for (size_t k = 0; k < nb; ++k) {
        size_t end = cnt[k];
        if (end > prev) cnt[groups++] = prev;
        prev = end;
    }
    cnt[groups] = count;
    set->magic = CCS_SET_MAGIC;
    set->version = CCS_SET_VERSION;
    set->bytes = need;
    set->count = count;
    set->group_count = groups;
    set->ptex_count = s->ptex_count;
    set->patch_count = s->patch_count;
    set->fingerprint = s->layout_id;
    set->off_entries = oe;
    set->off_groups = og;
    *out_set = set;
    return ccs_status_ok;
}

/* The first lines of a patch's data (its record is then read). */
CCS_PF_FN void prefetch_patch(const ccs_surface *s, const ccs_patch *pt)
{
    const double *p = CCS_CAT(s, s->off_data, double) + pt->data;
    if (CCS_REC_IS_GRID(pt->word)) {
        const int *ids = CCS_CAT(s, s->off_grid, int) + pt->ring;
        for (int k = 0; k < 16; ++k) CCS_PREFETCH(p + 3 * ids[k]);
    } else if (CCS_REC_REGULAR(pt->word)) {
        for (int k = 0; k < 48; k += 8) CCS_PREFETCH(p + k);
        CCS_PREFETCH(p + 47);
    }
}

/* The output lines of entry f (the sample 8 ahead: the scattered writes
 * of the caller's order), when there is one. */
CCS_PF_FN void prefetch_outputs(char *const pw[4], size_t pstride, const ccs_set_entry *f)
{
    if (!f) return;
    for (int w = 0; w < 4; ++w)
        if (pw[w]) CCS_PREFETCHW(pw[w] + (size_t)f->index * pstride);
}

/* A sample's outputs in ptex scaling (depth d), its normal unit, and out. */
static void finish_sample(const ccs__sink *sink, size_t i, double *o, double *nrm, unsigned fl, int d, double side,
                          int want)
{
    if (!fl) {
        if (d) ccsk_scale_out(o, side, side * side, want);
        if (want & CCS_WANT_N) ccsk_normalize3(nrm);
    }
    ccs__sink_put(sink, i, o, nrm, fl);
}

/* An EV patch's stored net of level m (1..CCS_EV_CACHED_LEVELS). */
static const double *level_net(const ccsk_patchv *pv, int m)
{
    return pv->data + (m == 1 ? CCS_EV_NET1 : m == 2 ? CCS_EV_NET2 : CCS_EV_NET3);
}

/* Samples of one regular patch evaluated together. */
#define SET_LANES 8

/* ccsk_bspline16 for P, Su, Sv (no second derivatives) at n <= SET_LANES
 * samples (s[l], t[l]) of one patch: the same expressions per lane, in the
 * same order (bit for bit), laid out across lanes so that the compiler
 * vectorises them with the 48 points broadcast. On x86-64 with GCC it is
 * also compiled for AVX2 and AVX-512, chosen when the program loads (no
 * FMA contraction in ISO C mode: the same bits). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && \
    !defined(CCS_NO_TARGET_CLONES) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void regular_lanes(const double *pts, const double *s, const double *t, int n, double o[9][SET_LANES])
{
    double Ns[4][SET_LANES], Ds[4][SET_LANES], Nt[4][SET_LANES], Dt[4][SET_LANES];
    for (int l = 0; l < SET_LANES; ++l) {
        double a[4], b[4], c[4], d[4];
        ccsk_basis1(l < n ? s[l] : 0.0, a, b);
        ccsk_basis1(l < n ? t[l] : 0.0, c, d);
        for (int k = 0; k < 4; ++k) { Ns[k][l] = a[k]; Ds[k][l] = b[k]; Nt[k][l] = c[k]; Dt[k][l] = d[k]; }
    }
    double q0[12][SET_LANES], q1[12][SET_LANES];
    for (int k = 0; k < 12; ++k) {
        double p0 = pts[k], p1 = pts[12 + k], p2 = pts[24 + k], p3 = pts[36 + k];
        for (int l = 0; l < SET_LANES; ++l) {
            q0[k][l] = Nt[0][l] * p0 + Nt[1][l] * p1 + Nt[2][l] * p2 + Nt[3][l] * p3;
            q1[k][l] = Dt[0][l] * p0 + Dt[1][l] * p1 + Dt[2][l] * p2 + Dt[3][l] * p3;
        }
    }
    for (int x = 0; x < 3; ++x)
        for (int l = 0; l < SET_LANES; ++l) {
            o[x][l] = Ns[0][l] * q0[x][l] + Ns[1][l] * q0[3 + x][l] + Ns[2][l] * q0[6 + x][l] + Ns[3][l] * q0[9 + x][l];
            o[3 + x][l] = Ds[0][l] * q0[x][l] + Ds[1][l] * q0[3 + x][l] + Ds[2][l] * q0[6 + x][l] + Ds[3][l] * q0[9 + x][l];
            o[6 + x][l] = Ns[0][l] * q1[x][l] + Ns[1][l] * q1[3 + x][l] + Ns[2][l] * q1[6 + x][l] + Ns[3][l] * q1[9 + x][l];
        }
}

/* Both evaluate calls: outputs as doubles (outd) or float strided (outf). */
static ccs_status set_evaluate(const ccs_surface *s, const ccs_sample_set *set, const ccs_outputs *outd,
                               const ccs_outputsf *outf, int grouped, ccs_error *err)
{
    ccs_status st;
    if ((st = check_surface(s, err)) != ccs_status_ok) return st;
    if (!set || set->magic != CCS_SET_MAGIC || set->version != CCS_SET_VERSION || !(outd || outf)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or invalid sample set or outputs");
        return ccs_status_invalid_argument;
    }
    if (set->ptex_count != s->ptex_count || set->patch_count != s->patch_count ||
        set->fingerprint != s->layout_id) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1,
                       "sample set made for another patch layout (%d ptex faces, %d patches; this surface: %d, %d)",
                       set->ptex_count, set->patch_count, s->ptex_count, s->patch_count);
        return ccs_status_invalid_argument;
    }
    ccs__sink sink;
    if (!ccs__sink_init(&sink, outd, outf, err)) return ccs_status_invalid_argument;
    int want = ccs__sink_want(&sink);
    /* The first output of each kind, for prefetching a sample's lines. */
    char *pw[4] = {0, 0, 0, 0};
    size_t pstride = sink.stride;
    if (outd) {
        pw[0] = (char *)outd->P; pw[1] = (char *)outd->N; pw[2] = (char *)outd->Su; pw[3] = (char *)outd->Sv;
        pstride = 3 * sizeof(double);
    } else {
        pw[0] = (char *)outf->P; pw[1] = (char *)outf->N; pw[2] = (char *)outf->Su; pw[3] = (char *)outf->Sv;
    }
    const ccs_set_entry *E = CCS_CAT(set, set->off_entries, ccs_set_entry);
    const size_t *gs = CCS_CAT(set, set->off_groups, size_t);
    const ccs_patch *patches = CCS_CAT(s, s->off_patches, ccs_patch);
    const double *data = CCS_CAT(s, s->off_data, double);
    const int *grid = CCS_CAT(s, s->off_grid, int);
    for (size_t g = 0; g < set->group_count; ++g) {
        const ccs_set_entry *e = E + gs[g], *end = E + gs[g + 1];
        /* The group after next: its record; the next: its data. */
        if (g + 2 < set->group_count) CCS_PREFETCH(patches + E[gs[g + 2]].patch);
        if (g + 1 < set->group_count) prefetch_patch(s, patches + E[gs[g + 1]].patch);
        const ccs_patch *pt = patches + e->patch;
        ccsk_patchv pv;
        ccsk_tablev tv;
        ccsk_patch_decode(pt->word, pt->data, pt->ring, pt->coef, data, grid, &pv);
        ccs__surface_tablev(s, pv.valence, &tv);
        /* A regular patch's 16 points, gathered once for the group
         * (ccsk_bspline16 on the copy gives the bits of _ids / in place). */
        double pts[48];
        const double *rp = pv.data;
        if (pv.valence == 4 && pv.grid) {
            ccsk_regular_points(&pv, pts);
            rp = pts;
        }
        int d = e->depth;
        double side = (double)(1 << d);
        const ccs_set_entry *next = g + 1 < set->group_count ? E + gs[g + 1] : NULL;
        /* A group whose samples share one 16-point patch: a regular
         * patch's, or a cell of a stored level net of an EV patch (one
         * bucket: one level and cell), SET_LANES samples at a time. */
        int net_cell = pv.valence > 4 && (e->cell >> 4) == SK_NET && (end - 1)->cell == e->cell;
        if ((pv.valence == 4 || net_cell) && !(want & CCS_WANT_D2)) {
            double cellpts[48];
            const double *lp = rp;
            int m = e->m;
            if (net_cell) {
                const double *net45 = level_net(&pv, m);
                const signed char *idx = CCSK_CELL_POINTS[(e->cell >> 2) & 3][e->cell & 3];
                for (int k = 0; k < 16; ++k)
                    for (int x = 0; x < 3; ++x) cellpts[3 * k + x] = net45[3 * idx[k] + x];
                lp = cellpts;
            }
            for (; e < end; e += SET_LANES) {
                int n = end - e < SET_LANES ? (int)(end - e) : SET_LANES;
                double ss[SET_LANES], tt[SET_LANES], ol[9][SET_LANES];
                for (int l = 0; l < n; ++l) { ss[l] = e[l].s; tt[l] = e[l].t; }
                regular_lanes(lp, ss, tt, n, ol);
                for (int l = 0; l < n; ++l) {
                    double o[18], nrm[3];
                    for (int k = 0; k < 9; ++k) o[k] = ol[k][l];
                    for (int k = 9; k < 18; ++k) o[k] = 0.0;
                    ccsk_cross3(o + 3, o + 6, nrm);
                    if (net_cell) {
                        /* ccsk_ev_net45's scaling, then the patch's rotation */
                        double d1 = ccsk_pow2(m + 1);
                        ccsk_scale_out(o, d1, d1 * d1, want);
                        if (pv.rot) ccsk_from_patch(pv.rot, o);
                    }
                    if (!grouped) prefetch_outputs(pw, pstride, e + l + 8 < end ? e + l + 8 : next);
                    finish_sample(&sink, grouped ? (size_t)(e + l - E) : (size_t)e[l].index, o, nrm, 0, d, side,
                                  want);
                }
            }
            continue;
        }
        for (; e < end; ++e) {
            double o[18], nrm[3];
            unsigned fl = 0;
            int kind = e->cell >> 4;
            size_t i = grouped ? (size_t)(e - E) : (size_t)e->index;
            if (!grouped) prefetch_outputs(pw, pstride, e + 8 < end ? e + 8 : next);
            /* ccsk_eval_patch with its location hoisted into the set. */
            if (kind == SK_REGULAR) {
                ccsk_bspline16(rp, e->s, e->t, want, o);
                ccsk_cross3(o + 3, o + 6, nrm);
            } else if (kind == SK_CORNER) {
                for (int k = 0; k < 18; ++k) o[k] = 0.0;
                int no = pv.valence < 0 ? CCSK_FAN_NORMALS_AT(-pv.valence) + 3 * pv.sector : 3;
                for (int x = 0; x < 3; ++x) { o[x] = pv.ring[x]; nrm[x] = pv.ring[no + x]; }
                fl = CCS_FLAG_CORNER;
            } else {
                if (kind == SK_FAN) {
                    /* Sized by this fan (at most 9.4 KB at CCS_FAN_CAP). */
                    double work[2 * 3 * CCSK_FAN_NET(-pv.valence)];
                    ccsk_fan_eval(pv.ring, -pv.valence, pv.flags, pv.sector, e->s, e->t, want, work, o, nrm);
                } else {
                    int m = e->m, cu = e->cell & 3, cv = (e->cell >> 2) & 3;
                    if (kind == SK_NET)
                        ccsk_ev_net45(level_net(&pv, m), m, cu, cv, e->s, e->t, want, o, nrm);
                    else
                        ccsk_ev_deep(tv.K, tv.L, tv.lambda, tv.phi, pv.coef, m, cu, cv, e->s, e->t, want, o, nrm);
                }
                if (pv.rot) ccsk_from_patch(pv.rot, o);
            }
            finish_sample(&sink, i, o, nrm, fl, d, side, want);
        }
    }
    return ccs_status_ok;
}

ccs_status ccs_sample_set_evaluate(const ccs_surface *s, const ccs_sample_set *set, const ccs_outputs *out,
                                   ccs_error *err)
{
    return set_evaluate(s, set, out, NULL, 0, err);
}

ccs_status ccs_sample_set_evaluate_grouped(const ccs_surface *s, const ccs_sample_set *set, const ccs_outputs *out,
                                           ccs_error *err)
{
    return set_evaluate(s, set, out, NULL, 1, err);
}

ccs_status ccs_sample_set_evaluate_groupedf(const ccs_surface *s, const ccs_sample_set *set, const ccs_outputsf *out,
                                            ccs_error *err)
{
    return set_evaluate(s, set, NULL, out, 1, err);
}

ccs_status ccs_sample_set_order(const ccs_sample_set *set, size_t *out_index, ccs_error *err)
{
    if (!set || set->magic != CCS_SET_MAGIC || set->version != CCS_SET_VERSION || (set->count && !out_index)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or invalid sample set or output");
        return ccs_status_invalid_argument;
    }
    const ccs_set_entry *E = CCS_CAT(set, set->off_entries, ccs_set_entry);
    for (size_t j = 0; j < set->count; ++j) out_index[j] = (size_t)E[j].index;
    if (err) ccs__set_error(err, ccs_status_ok, -1, -1, -1, -1, "ok");
    return ccs_status_ok;
}

ccs_status ccs_sample_set_evaluatef(const ccs_surface *s, const ccs_sample_set *set, const ccs_outputsf *out,
                                    ccs_error *err)
{
    return set_evaluate(s, set, NULL, out, 0, err);
}
