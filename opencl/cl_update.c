/* The per-frame update on the device (include/ccsmooth_cl.h): a frame
 * sends the control positions as float (12 bytes a vertex) and the device
 * applies the topology's linear map itself, as OpenSubdiv's GPU evaluators
 * run stencils. At upload the host writes that map from the topology
 * (topology.h) in three forms, run by opencl/ccs_update.cl:
 *   - sparse rows (ccs_csr_level): each isolation step's points, by the rules of
 *     ccs__refine_positions; boundary regular grids and ring copies;
 *   - one dense matrix per kind of piece times the piece's gathered points
 *     (ccs_gemv): an extraordinary patch's nets, I points and c from its
 *     valence's table, a fan record's linear part probed from the core's
 *     own fill (fill_kernels.h) with unit positions;
 *   - the normals, which are not linear (ccs_ring_normals from c, and
 *     ccs_fan_normals from tangent rows probed the same way).
 * The surface the device writes is float32, as the evaluation reads it.
 * Past CCS_CL_FLOAT_LEVELS isolation steps, where the device has doubles,
 * the steps, the patch level's points and the matrices' sums are double:
 * at level L the differences of points that make the tangents near fan
 * and extraordinary points are 2^-L of their size. */
#include "cl_internal.h"
#include "topology.h"
#include "fill_kernels.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Up to this many isolation steps the levels are float; beyond (semi-sharp
 * values refine up to 10), double where the device has it. test_cl_update:
 * normals at fan and extraordinary points within 2.3e-4 rad of the CPU
 * update's so, 1.8e-3 at 8 steps with float levels throughout. */
#define CCS_CL_FLOAT_LEVELS 4

/* ---- host arrays of the map ---------------------------------------------- */

typedef struct ivec { int *v; size_t n, cap; int bad; } ivec;
typedef struct dvec { double *v; size_t n, cap; int bad; } dvec;

static void ipush(ivec *a, long long x)
{
    if (a->bad) return;
    if (a->n == a->cap) {
        size_t cap = a->cap ? 2 * a->cap : 256;
        int *v = realloc(a->v, sizeof(int) * cap);
        if (!v) { a->bad = 1; return; }
        a->v = v; a->cap = cap;
    }
    if (x < INT32_MIN || x > INT32_MAX) a->bad = 1;
    a->v[a->n++] = (int)x;
}

static void dpush(dvec *a, double x)
{
    if (a->bad) return;
    if (a->n == a->cap) {
        size_t cap = a->cap ? 2 * a->cap : 256;
        double *v = realloc(a->v, sizeof(double) * cap);
        if (!v) { a->bad = 1; return; }
        a->v = v; a->cap = cap;
    }
    a->v[a->n++] = x;
}

/* Sparse rows: row r writes 3 floats at out[r], its entries are
 * start[r] .. start[r+1]-1. */
typedef struct csr { ivec out, start, col; dvec w; } csr;

static void row_begin(csr *c, long long out)
{
    if (!c->start.n) ipush(&c->start, 0);
    ipush(&c->out, out);
}
static void row_add(csr *c, int col, double w) { ipush(&c->col, col); dpush(&c->w, w); }
static void row_end(csr *c) { ipush(&c->start, (long long)c->col.n); }
static int csr_bad(const csr *c) { return c->out.bad || c->start.bad || c->col.bad || c->w.bad; }
static void csr_free(csr *c) { free(c->out.v); free(c->start.v); free(c->col.v); free(c->w.v); }

static void face_point(csr *c, const ccs_hemesh *m, int f, double w)
{
    int s = m->face_start[f], n = m->face_start[f + 1] - s;
    for (int k = 0; k < n; ++k) row_add(c, m->vert[s + k], w / n);
}

/* One isolation step (the rules of ccs__refine_positions_sharp): vertex v
 * of the next level at 3 v, edge e at 3 (V + e), face f at 3 (V + E + f);
 * child_h, child_v: the next level's semi-sharp values (NULL: none). */
static void refine_rows(csr *c, const ccs_hemesh *m, const float *child_h, const float *child_v, const int *edge_of,
                        int E)
{
    double mw[2 * CCS_VALENCE_HARD_CAP + 2];
    int ends[CCS_VALENCE_HARD_CAP + 1], faces[CCS_VALENCE_HARD_CAP];
    int V = m->V, F = m->F, H = m->H;
    for (int f = 0; f < F; ++f) {
        row_begin(c, 3ll * (V + E + f));
        face_point(c, m, f, 1.0);
        row_end(c);
    }
    for (int h = 0; h < H; ++h) {
        int t = m->twin[h];
        if (t >= 0 && t < h) continue;
        /* Semi-sharp: w of the midpoint, 1 - w of the smooth point. */
        double w = t < 0 ? 1.0 : ccs__sharp_edge_weight(m, child_h, h), end = 0.5 * w + 0.25 * (1.0 - w);
        row_begin(c, 3ll * (V + edge_of[h]));
        row_add(c, m->vert[h], end);
        row_add(c, ccs__dest(m, h), end);
        if (t >= 0 && w != 1.0) {
            face_point(c, m, m->face_of[h], 0.25 * (1.0 - w));
            face_point(c, m, m->face_of[t], 0.25 * (1.0 - w));
        }
        row_end(c);
    }
    for (int v = 0; v < V; ++v) {
        row_begin(c, 3ll * v);
        int n = m->valence[v], k = ccs__sharp_vertex_mask(m, child_h, child_v, v, mw, ends, faces);
        if (k >= 0) {
            row_add(c, v, mw[0]);
            for (int j = 0; j <= k; ++j) if (mw[1 + j] != 0.0) row_add(c, ends[j], mw[1 + j]);
            for (int j = 0; j < k; ++j) if (mw[2 + k + j] != 0.0) face_point(c, m, faces[j], mw[2 + k + j]);
        } else if (m->vflags[v] & CCS_VF_CORNER) {
            row_add(c, v, 1.0);
        } else if ((m->vflags[v] & CCS_VF_BOUNDARY) && !ccs__smooth_dart(m->vflags[v])) {
            int h0 = m->out_he[v], h = h0;
            while (m->twin[ccs__prev(m, h)] >= 0) h = m->twin[ccs__prev(m, h)];
            row_add(c, ccs__dest(m, h0), 0.125);
            row_add(c, v, 0.75);
            row_add(c, m->vert[ccs__prev(m, h)], 0.125);
        } else if (n > 0) {
            double w = 1.0 / ((double)n * n);
            for (int j = 0, h = m->out_he[v]; j < n; ++j, h = m->twin[ccs__prev(m, h)]) {
                row_add(c, ccs__dest(m, h), w);
                face_point(c, m, m->face_of[h], w);
            }
            row_add(c, v, (n - 2.0) / n);
        } else {
            row_add(c, v, 1.0);
        }
        row_end(c);
    }
}

/* A boundary regular patch's 16 grid points from its 36 block ids, probed
 * from ccsk_fill_regular with one unit position at a time. */
static void regular_rows(csr *c, const int *blk36, size_t out)
{
    int local[4][3][3];
    double pos[3 * 36], grid[48], w[16][36];
    for (int q = 0; q < 36; ++q) ((int *)local)[q] = blk36[q] >= 0 ? q : -1;
    memset(pos, 0, sizeof pos);
    for (int q = 0; q < 36; ++q) {
        if (blk36[q] < 0) { for (int r = 0; r < 16; ++r) w[r][q] = 0.0; continue; }
        pos[3 * q] = 1.0;
        ccsk_fill_regular(pos, local, grid);
        pos[3 * q] = 0.0;
        for (int r = 0; r < 16; ++r) w[r][q] = grid[3 * r];
    }
    for (int r = 0; r < 16; ++r) {
        row_begin(c, (long long)(out + 3u * (unsigned)r));
        for (int q = 0; q < 36; ++q)
            if (w[r][q] != 0.0) row_add(c, blk36[q], w[r][q]);
        row_end(c);
    }
}

/* ---- dense kinds ------------------------------------------------------------ */

/* A kind of piece: its matrix (rows x cols at mat), for a fan also its
 * tangent rows (2k x cols at tan) and the pattern of missing net points. */
typedef struct kind {
    int is_fan, n, flags, rows, cols;
    size_t mat, tan;
    unsigned char missing[CCSK_FAN_NET(CCS_FAN_CAP)];
    ivec jobs;  /* (out, ids) pairs, while collecting */
    unsigned j0, count;  /* its jobs in the uploaded job list */
} kind;

/* EV patch data of valence n (CCS_EV_DOUBLES(n) / 3 rows, K columns) from
 * its table: net(1) = W1, net(m) = Phi45 Lambda^(m-2) Proj, I points and
 * c = Proj G, as ccs__fill_ev computes them. */
static void ev_matrix(const ccs_table *t, int n, dvec *m)
{
    int K = CCS_NET_SIZE(n), rows = CCS_EV_DOUBLES(n) / 3;
    const double *lambda = ccs__table_data(t), *proj = lambda + K, *phi45 = proj + (size_t)K * K,
                 *w1 = phi45 + 45u * K;
    for (int r = 0; r < rows; ++r) {
        int at = 3 * r;
        for (int q = 0; q < K; ++q) {
            double v = 0.0;
            if (at < CCS_EV_NET1 + 3 * CCS_NET45) {
                v = w1[(size_t)r * K + q];
            } else if (at >= CCS_EV_NET2 && at < CCS_EV_NET2 + 3 * CCS_NET45) {
                int i = (at - CCS_EV_NET2) / 3;
                for (int j = 0; j < K; ++j) v += phi45[(size_t)i * K + j] * proj[(size_t)j * K + q];
            } else if (at >= CCS_EV_NET3 && at < CCS_EV_NET3 + 3 * CCS_NET45) {
                int i = (at - CCS_EV_NET3) / 3;
                for (int j = 0; j < K; ++j) v += phi45[(size_t)i * K + j] * lambda[j] * proj[(size_t)j * K + q];
            } else if (at >= CCS_EV_I && at < CCS_EV_I + 21) {
                v = q == 2 * n + 1 + (at - CCS_EV_I) / 3;
            } else if (at >= CCS_EV_COEF) {
                v = proj[(size_t)((at - CCS_EV_COEF) / 3) * K + q];
            }
            dpush(m, v);
        }
    }
}

/* A fan record's linear part (CCSK_FAN_NORMALS_AT(k) / 3 rows) and its
 * sectors' tangents (2k rows), cols = the net, probed column by column
 * from the core's fill with one unit position at the net point. */
/* Whether a dart's (t_s, t_a) of ccsk_fan_dart_plane face against the
 * surface (t_s x t_a opposite Su x Sv): a property of the valence, read on
 * a planar fan whose sectors turn counterclockwise (normal +z). The CPU
 * orients its plane by the sampled normals instead; both agree. */
static int dart_swaps(int k, double *work)
{
    int cols = CCSK_FAN_NET(k);
    double *net = work + 12 * (2 * k + 1), ts[3], ta[3];
    for (int q = 0; q < 3 * cols; ++q) net[q] = 0.0;
    for (int i = 0; i < k; ++i)
        for (int a = 0; a <= 2; ++a)
            for (int b = 0; b <= 2; ++b) {
                double c0 = cos(2 * 3.14159265358979323846 * i / k), s0 = sin(2 * 3.14159265358979323846 * i / k);
                double c1 = cos(2 * 3.14159265358979323846 * (i + 1) / k), s1 = sin(2 * 3.14159265358979323846 * (i + 1) / k);
                double *p = net + 3 * ccsk_fan_index(k, i, a, b);
                p[0] = a * c0 + b * c1;
                p[1] = a * s0 + b * s1;
            }
    ccsk_fan_dart_plane(net, k, ts, ta, work);
    return ts[0] * ta[1] - ts[1] * ta[0] < 0;
}

/* Tangent rows scaled by a power of two (exact) to unit size: a dart's
 * plane rows are up to 1e150 (ccsk_fan_dart_plane), beyond float; a
 * sector's Sv row less its Su part can be far below unit. */
static void dart_rows_scale(double *rows, int n, int cols)
{
    for (int r = 0; r < n; ++r) {
        double mx = 0.0;
        for (int c = 0; c < cols; ++c) mx = fmax(mx, fabs(rows[(size_t)r * cols + c]));
        int e = 0;
        if (mx > 0) (void)frexp(mx, &e);
        for (int c = 0; c < cols; ++c) rows[(size_t)r * cols + c] = ldexp(rows[(size_t)r * cols + c], -e);
    }
}

static int fan_matrices(kind *kd, dvec *m, dvec *tv)
{
    int k = kd->n, cols = CCSK_FAN_NET(k), rows = CCSK_FAN_NORMALS_AT(k) / 3;
    double *pos = calloc(3 * (size_t)cols, sizeof(double)), *rec = malloc(sizeof(double) * CCSK_FAN_DOUBLES(k));
    double *work = malloc(sizeof(double) * CCSK_FAN_WORK(k)), *cm = malloc(sizeof(double) * (size_t)(rows + 2 * k) * cols);
    int *ids = malloc(sizeof(int) * (size_t)cols);
    if (!pos || !rec || !work || !cm || !ids) { free(pos); free(rec); free(work); free(cm); free(ids); return -1; }
    for (int q = 0; q < cols; ++q) ids[q] = kd->missing[q] ? -1 : q;
    int dart = (kd->flags & (CCSK_FAN_DART | CCSK_FAN_CORNER)) == CCSK_FAN_DART, swap = dart && dart_swaps(k, work);
    for (int q = 0; q < cols; ++q) {
        for (int r = 0; r < rows + 2 * k; ++r) cm[(size_t)r * cols + q] = 0.0;
        if (kd->missing[q]) continue;
        pos[3 * q] = 1.0;
        ccsk_fill_fan_linear(pos, ids, k, kd->flags, NULL, rec, work);
        pos[3 * q] = 0.0;
        for (int r = 0; r < rows; ++r) cm[(size_t)r * cols + q] = rec[3 * r];
        if (dart) {
            /* Every sector: the dart's exact tangent plane (ccs__fill_fan). */
            double ts[3], ta[3];
            ccsk_fan_dart_plane(rec + CCSK_FAN_NET_AT, k, ts, ta, work + 6 * cols);
            for (int i = 0; i < k; ++i) {
                cm[(size_t)(rows + 2 * i) * cols + q] = swap ? ta[0] : ts[0];
                cm[(size_t)(rows + 2 * i + 1) * cols + q] = swap ? ts[0] : ta[0];
            }
            continue;
        }
        const double *net = ccsk_fan_net39(rec, k, kd->flags, work);
        for (int i = 0; i < k; ++i) {
            double su[3], sv[3];
            ccsk_fan_tangents(net, k, kd->flags, i, su, sv);
            /* 2^39 (exact) brings level-40 tangents back near unit size. */
            cm[(size_t)(rows + 2 * i) * cols + q] = ldexp(su[0], 39);
            cm[(size_t)(rows + 2 * i + 1) * cols + q] = ldexp(sv[0], 39);
        }
    }
    if (!dart)
        for (int i = 0; i < k; ++i) {
            /* Sv's row less its part along Su's: the cross product is the
             * same, but where the two are nearly parallel for any
             * positions (one-face fan vertices) what is left is the small
             * difference, which float sums would lose against Sv. */
            double *ru = cm + (size_t)(rows + 2 * i) * cols, *rv = ru + cols, uu = 0.0, uv = 0.0;
            for (int q = 0; q < cols; ++q) { uu += ru[q] * ru[q]; uv += ru[q] * rv[q]; }
            if (uu > 0)
                for (int q = 0; q < cols; ++q) rv[q] -= uv / uu * ru[q];
        }
    dart_rows_scale(cm + (size_t)rows * cols, 2 * k, cols);
    kd->rows = rows;
    kd->cols = cols;
    kd->mat = m->n;
    for (size_t i = 0; i < (size_t)rows * cols; ++i) dpush(m, cm[i]);
    kd->tan = tv->n;
    for (size_t i = (size_t)rows * cols; i < (size_t)(rows + 2 * k) * cols; ++i) dpush(tv, cm[i]);
    free(pos); free(rec); free(work); free(cm); free(ids);
    return 0;
}

/* Entries of a topology's id array: the end of its last job's. */
static size_t id_count(const ccs_topology *t)
{
    const ccs_job *jobs = CCS_CAT(t, t->off_jobs, ccs_job);
    size_t end = 0;
    for (size_t i = 0; i < t->job_count; ++i) {
        const ccs_job *j = jobs + i;
        size_t n = j->kind == CCS_JOB_REGB ? 36u : j->kind == CCS_JOB_FAN ? (size_t)CCSK_FAN_NET(j->n)
                 : (size_t)CCS_NET_SIZE(j->n) + (j->flags & CCS_JOB_RING ? 2u * (unsigned)j->n + 1u : 0u);
        if (j->ids + n > end) end = j->ids + n;
    }
    return end;
}

/* ---- the device topology -------------------------------------------------- */

typedef struct dcsr { cl_mem out, start, col, w; unsigned rows; } dcsr;

struct ccs_cl_topology {
    ccs_cl_context *c;
    int vertex_count, levels, level_v[CCS_MAX_LEVELS];
    int v0, *dups;                /* level-0 count, and the input vertex each
                                     copy made at creases repeats */
    unsigned char *tmpl;          /* the surface's static part (host copy) */
    int wide;                     /* levels in double (CCS_CL_FLOAT_LEVELS) */
    cl_mem pos[CCS_MAX_LEVELS];   /* positions of levels 0 .. levels-1 */
    int rlevels;                  /* a semi-sharp region's steps (topology.h) */
    cl_mem rpos[CCS_MAX_LEVELS];  /* its levels' positions */
    dcsr rlev[CCS_MAX_LEVELS], rgather; /* its steps; its level 0 from the mesh's */
    cl_mem in32, patch;           /* wide: the frame's float positions, and
                                     the patch level's points in double */
    int patch_v;                  /* the patch level's point count */
    dcsr lev[CCS_MAX_LEVELS], extra;
    cl_mem ids, mat, gjobs, rings, fans, tan;
    int nkinds;
    kind *kinds;
    unsigned njobs, nrings, nfans;
    float *stage;
    size_t bytes;
};

static cl_mem put(ccs_cl_topology *t, const void *host, size_t bytes, cl_mem_flags flags, ccs_cl_error *err,
                  ccs_cl_status *st)
{
    cl_int e;
    if (*st != ccs_cl_status_ok) return NULL;
    if (bytes > t->c->max_alloc) {
        *st = ccs__cl_fail(err, ccs_cl_status_out_of_device_memory, 0,
                           "the device update needs a buffer of %zu bytes, above the allocation limit %zu", bytes,
                           t->c->max_alloc);
        return NULL;
    }
    int copy = host && bytes;
    cl_mem m = clCreateBuffer(t->c->ctx, flags | (copy ? CL_MEM_COPY_HOST_PTR : 0), bytes ? bytes : 4,
                              copy ? (void *)host : NULL, &e);
    if (e != CL_SUCCESS) { *st = ccs__cl_call_fail(err, e, "clCreateBuffer (device update)"); return NULL; }
    t->bytes += bytes;
    return m;
}

/* A read-only buffer of the reals in v: double when dbl, else float. */
static cl_mem put_reals(ccs_cl_topology *t, const dvec *v, int dbl, ccs_cl_error *err, ccs_cl_status *st)
{
    if (dbl) return put(t, v->v, sizeof(double) * v->n, CL_MEM_READ_ONLY, err, st);
    float *f = malloc(sizeof(float) * (v->n ? v->n : 1));
    if (!f && *st == ccs_cl_status_ok) *st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory (device update)");
    for (size_t i = 0; f && i < v->n; ++i) f[i] = (float)v->v[i];
    cl_mem m = f ? put(t, f, sizeof(float) * v->n, CL_MEM_READ_ONLY, err, st) : NULL;
    free(f);
    return m;
}

/* Weights as double when dbl, else float. */
static void put_csr(ccs_cl_topology *t, const csr *c, int dbl, dcsr *d, ccs_cl_error *err, ccs_cl_status *st)
{
    d->rows = (unsigned)c->out.n;
    d->out = put(t, c->out.v, sizeof(int) * c->out.n, CL_MEM_READ_ONLY, err, st);
    d->start = put(t, c->start.v, sizeof(int) * c->start.n, CL_MEM_READ_ONLY, err, st);
    d->col = put(t, c->col.v, sizeof(int) * c->col.n, CL_MEM_READ_ONLY, err, st);
    d->w = put_reals(t, &c->w, dbl, err, st);
}

void ccs_cl_topology_release(ccs_cl_topology *t)
{
    if (!t) return;
    cl_mem all[] = {t->extra.out, t->extra.start, t->extra.col, t->extra.w, t->ids, t->mat, t->gjobs, t->rings,
                    t->fans, t->tan, t->in32, t->patch, t->rgather.out, t->rgather.start, t->rgather.col, t->rgather.w};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; ++i) if (all[i]) clReleaseMemObject(all[i]);
    for (int l = 0; l < CCS_MAX_LEVELS; ++l) {
        cl_mem lv[] = {t->pos[l], t->lev[l].out, t->lev[l].start, t->lev[l].col, t->lev[l].w,
                       t->rpos[l], t->rlev[l].out, t->rlev[l].start, t->rlev[l].col, t->rlev[l].w};
        for (size_t i = 0; i < sizeof lv / sizeof lv[0]; ++i) if (lv[i]) clReleaseMemObject(lv[i]);
    }
    for (int i = 0; i < t->nkinds; ++i) free(t->kinds[i].jobs.v);
    free(t->kinds); free(t->tmpl); free(t->stage); free(t->dups);
    free(t);
}

size_t ccs_cl_topology_bytes(const ccs_cl_topology *t) { return t ? t->bytes : 0; }

static kind *find_kind(ccs_cl_topology *t, int is_fan, int n, int flags, const unsigned char *missing)
{
    for (int i = 0; i < t->nkinds; ++i) {
        kind *k = t->kinds + i;
        if (k->is_fan == is_fan && k->n == n && k->flags == flags &&
            (!is_fan || memcmp(k->missing, missing, (size_t)CCSK_FAN_NET(n)) == 0))
            return k;
    }
    kind *nk = realloc(t->kinds, sizeof(kind) * (size_t)(t->nkinds + 1));
    if (!nk) return NULL;
    t->kinds = nk;
    kind *k = t->kinds + t->nkinds++;
    memset(k, 0, sizeof *k);
    k->is_fan = is_fan; k->n = n; k->flags = flags;
    if (is_fan) memcpy(k->missing, missing, (size_t)CCSK_FAN_NET(n));
    return k;
}

ccs_cl_status ccs_cl_topology_upload(ccs_cl_context *c, const ccs_topology *topo, ccs_cl_topology **out,
                                     ccs_cl_error *err)
{
    ccs__cl_clear_err(err);
    if (!c || !topo || !out || topo->magic != CCS_TOPOLOGY_MAGIC || topo->version != CCS_TOPOLOGY_VERSION)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL context, topology or out_topology, or not a topology");
    *out = NULL;
    const ccs_surface *tmpl = CCS_CAT(topo, topo->off_template, ccs_surface);
    size_t ndata = (tmpl->bytes - tmpl->off_data) / sizeof(double);
    if (ndata > (size_t)INT32_MAX / 2)
        return ccs__cl_fail(err, ccs_cl_status_surface_too_large, 0, "surface data of %zu reals exceeds 32-bit device offsets", ndata);
    ccs_cl_topology *t = calloc(1, sizeof *t);
    csr lev[CCS_MAX_LEVELS], rlev[CCS_MAX_LEVELS], rgather, extra;
    dvec mat;
    dvec tanv;
    ivec gjobs, rings, fans;
    memset(lev, 0, sizeof lev); memset(rlev, 0, sizeof rlev); memset(&rgather, 0, sizeof rgather);
    memset(&extra, 0, sizeof extra); memset(&mat, 0, sizeof mat);
    memset(&tanv, 0, sizeof tanv);
    memset(&gjobs, 0, sizeof gjobs); memset(&rings, 0, sizeof rings); memset(&fans, 0, sizeof fans);
    ccs_cl_status st = ccs_cl_status_ok;
    if (!t) return ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory (device update)");
    t->c = c;
    t->vertex_count = topo->vertex_count;
    t->levels = topo->levels;
    t->tmpl = malloc(topo->static_bytes);
    t->v0 = topo->vertex_count + topo->dup_count;
    t->stage = malloc(sizeof(float) * 3 * (size_t)(t->v0 ? t->v0 : 1));
    t->dups = malloc(sizeof(int) * (size_t)(topo->dup_count ? topo->dup_count : 1));
    if (t->dups) memcpy(t->dups, CCS_CAT(topo, topo->off_dups, int), sizeof(int) * (size_t)topo->dup_count);
    if (!t->tmpl || !t->stage || !t->dups) { st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory (device update)"); goto done; }
    memcpy(t->tmpl, tmpl, topo->static_bytes);

    /* Isolation steps; a region's, its last into the patch level after
     * the mesh's points. */
    t->rlevels = topo->region_levels;
    for (int part = 0; part < 2; ++part)
        for (int l = 0, L = ccs__topology_steps(topo, part); l < L; ++l) {
            ccs_hemesh m;
            const int *edge_of;
            ccs__topology_level(topo, part, l, &m, &edge_of);
            if (!part) t->level_v[l] = m.V;
            const ccs_tlevel *next = l + 1 < L ? ccs__topology_tlevel(topo, part, l + 1) : NULL;
            const float *ch = next && next->hsharp ? CCS_CAT(topo, next->hsharp, float) : NULL;
            const float *cv = next && next->hsharp ? CCS_CAT(topo, next->vsharp, float) : NULL;
            csr *rows = part ? &rlev[l] : &lev[l];
            refine_rows(rows, &m, ch, cv, edge_of, ccs__topology_tlevel(topo, part, l)->E);
            if (part && l + 1 == L)
                for (size_t r = 0; r < rows->out.n; ++r) rows->out.v[r] += 3 * (int)topo->region_at;
        }
    if (t->rlevels) {
        const int *src = CCS_CAT(topo, topo->off_region_src, int);
        for (int i = 0; i < topo->region_v0; ++i) {
            row_begin(&rgather, 3ll * i);
            row_add(&rgather, src[i], 1.0);
            row_end(&rgather);
        }
    }
    /* Pieces. */
    const ccs_job *jobs = CCS_CAT(topo, topo->off_jobs, ccs_job);
    const int *ids = CCS_CAT(topo, topo->off_ids, int);
    for (size_t i = 0; i < topo->job_count; ++i) {
        const ccs_job *j = jobs + i;
        const int *jid = ids + j->ids;
        if (j->kind == CCS_JOB_REGB) { regular_rows(&extra, jid, j->data); continue; }
        kind *kd;
        if (j->kind == CCS_JOB_FAN) {
            unsigned char missing[CCSK_FAN_NET(CCS_FAN_CAP)];
            if (j->n > CCS_FAN_CAP) { st = ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "fan above CCS_FAN_CAP"); goto done; }
            for (int q = 0; q < CCSK_FAN_NET(j->n); ++q) missing[q] = jid[q] < 0;
            kd = find_kind(t, 1, j->n, j->flags, missing);
            /* The third entry: the kind for now, its tangent rows below. */
            if (kd) { ipush(&fans, (long long)j->data); ipush(&fans, (long long)j->ids); ipush(&fans, kd - t->kinds); ipush(&fans, j->n); }
        } else {
            kd = find_kind(t, 0, j->n, 0, NULL);
            if (j->flags & CCS_JOB_RING) {
                int K = CCS_NET_SIZE(j->n);
                for (int q = 0; q < 2 * j->n + 1; ++q) {
                    row_begin(&extra, (long long)(j->ring + 6 + 3u * (unsigned)q));
                    row_add(&extra, jid[K + q], 1.0);
                    row_end(&extra);
                }
                ipush(&rings, (long long)j->ring);
                ipush(&rings, (long long)(j->data + CCS_EV_COEF));
            }
        }
        if (!kd) { st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory (device update)"); goto done; }
        ipush(&kd->jobs, (long long)j->data);
        ipush(&kd->jobs, (long long)j->ids);
    }
    /* Matrices, and the jobs grouped by kind. */
    for (int i = 0; i < t->nkinds; ++i) {
        kind *kd = t->kinds + i;
        if (kd->is_fan) {
            if (fan_matrices(kd, &mat, &tanv)) { st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory (device update)"); goto done; }
        } else {
            const ccs_table *tab = ccs__surface_table(tmpl, kd->n);
            if (!tab) { st = ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "topology has no table for valence %d", kd->n); goto done; }
            kd->rows = CCS_EV_DOUBLES(kd->n) / 3;
            kd->cols = CCS_NET_SIZE(kd->n);
            kd->mat = mat.n;
            ev_matrix(tab, kd->n, &mat);
        }
        kd->j0 = (unsigned)(gjobs.n / 2);
        kd->count = (unsigned)(kd->jobs.n / 2);
        for (size_t q = 0; q < kd->jobs.n; ++q) ipush(&gjobs, kd->jobs.v[q]);
    }
    for (size_t f = 0; f < fans.n / 4 && !fans.bad; ++f) {
        size_t tan = t->kinds[fans.v[4 * f + 2]].tan;
        if (tan > (size_t)INT32_MAX) fans.bad = 1;
        else fans.v[4 * f + 2] = (int)tan;
    }
    int lev_bad = 0;
    for (int l = 0; l < CCS_MAX_LEVELS; ++l) lev_bad |= csr_bad(&lev[l]) | csr_bad(&rlev[l]);
    lev_bad |= csr_bad(&rgather);
    if (lev_bad || csr_bad(&extra) || mat.bad || tanv.bad || gjobs.bad || rings.bad ||
        fans.bad) {
        st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory or 32-bit overflow (device update)");
        goto done;
    }
    /* Past CCS_CL_FLOAT_LEVELS steps, where the device has fp64, the levels,
     * the patch level's points and the matrices are double (ccs_update.cl
     * says why). */
    t->wide = c->fp64 && (topo->levels > CCS_CL_FLOAT_LEVELS || topo->region_levels > CCS_CL_FLOAT_LEVELS);
    size_t acc = t->wide ? sizeof(double) : sizeof(float);
    const ccs_tlevel *last = topo->levels ? &topo->lv[topo->levels - 1] : NULL;
    t->patch_v = last ? last->V + last->E + last->F : t->v0;
    if (t->rlevels) {
        const ccs_tlevel *rl = &topo->rlv[t->rlevels - 1];
        t->patch_v = (int)topo->region_at + rl->V + rl->E + rl->F;
    }
    for (int l = 0; l < topo->levels; ++l) {
        t->pos[l] = put(t, NULL, acc * 3 * (size_t)(l ? t->level_v[l] : t->v0), CL_MEM_READ_WRITE, err, &st);
        put_csr(t, &lev[l], t->wide, &t->lev[l], err, &st);
    }
    for (int l = 0; l < t->rlevels; ++l) {
        t->rpos[l] = put(t, NULL, acc * 3 * (size_t)topo->rlv[l].V, CL_MEM_READ_WRITE, err, &st);
        put_csr(t, &rlev[l], t->wide, &t->rlev[l], err, &st);
    }
    if (t->rlevels) put_csr(t, &rgather, t->wide, &t->rgather, err, &st);
    if (t->wide) {
        t->in32 = put(t, NULL, sizeof(float) * 3 * (size_t)t->v0, CL_MEM_READ_WRITE, err, &st);
        t->patch = put(t, NULL, sizeof(double) * 3 * (size_t)t->patch_v, CL_MEM_READ_WRITE, err, &st);
    }
    put_csr(t, &extra, 0, &t->extra, err, &st);
    t->ids = put(t, ids, sizeof(int) * id_count(topo), CL_MEM_READ_ONLY, err, &st);
    t->mat = put_reals(t, &mat, t->wide, err, &st);
    t->gjobs = put(t, gjobs.v, sizeof(int) * gjobs.n, CL_MEM_READ_ONLY, err, &st);
    t->rings = put(t, rings.v, sizeof(int) * rings.n, CL_MEM_READ_ONLY, err, &st);
    t->fans = put(t, fans.v, sizeof(int) * fans.n, CL_MEM_READ_ONLY, err, &st);
    /* Tangent rows in double where the device has it: at some fan
     * vertices (one face, smooth boundary) the two tangents are nearly
     * parallel, and their cross product needs more than float's digits. */
    t->tan = put_reals(t, &tanv, c->fp64, err, &st);
    t->nrings = (unsigned)(rings.n / 2);
    t->nfans = (unsigned)(fans.n / 4);
done:
    for (int l = 0; l < CCS_MAX_LEVELS; ++l) { csr_free(&lev[l]); csr_free(&rlev[l]); }
    csr_free(&rgather);
    csr_free(&extra);
    free(mat.v); free(tanv.v); free(gjobs.v); free(rings.v); free(fans.v);
    if (st != ccs_cl_status_ok) { ccs_cl_topology_release(t); return st; }
    *out = t;
    return ccs_cl_status_ok;
}

/* ---- a frame -------------------------------------------------------------- */

static cl_int run_csr(ccs_cl_topology *t, cl_kernel k, const dcsr *d, cl_mem in, cl_mem out)
{
    if (!d->rows) return CL_SUCCESS;
    cl_int e = clSetKernelArg(k, 0, sizeof(cl_mem), &d->out);
    e |= clSetKernelArg(k, 1, sizeof(cl_mem), &d->start);
    e |= clSetKernelArg(k, 2, sizeof(cl_mem), &d->col);
    e |= clSetKernelArg(k, 3, sizeof(cl_mem), &d->w);
    e |= clSetKernelArg(k, 4, sizeof(cl_mem), &in);
    e |= clSetKernelArg(k, 5, sizeof(cl_mem), &out);
    e |= clSetKernelArg(k, 6, sizeof(cl_uint), &d->rows);
    if (e != CL_SUCCESS) return e;
    size_t g = d->rows;
    return clEnqueueNDRangeKernel(t->c->queue, k, 1, NULL, &g, NULL, 0, NULL, NULL);
}

/* out[i] = in[i], n reals, in the other precision (ccs_widen, ccs_narrow). */
static cl_int run_convert(ccs_cl_topology *t, cl_kernel k, cl_mem in, cl_mem out, size_t n)
{
    if (!n) return CL_SUCCESS;
    cl_uint nu = (cl_uint)n;
    cl_int e = clSetKernelArg(k, 0, sizeof(cl_mem), &in);
    e |= clSetKernelArg(k, 1, sizeof(cl_mem), &out);
    e |= clSetKernelArg(k, 2, sizeof nu, &nu);
    return e == CL_SUCCESS ? clEnqueueNDRangeKernel(t->c->queue, k, 1, NULL, &n, NULL, 0, NULL, NULL) : e;
}

/* pos: the patch level's points (t->patch when wide, else data). */
static cl_int run_pieces(ccs_cl_topology *t, cl_mem pos, cl_mem data)
{
    cl_int e = CL_SUCCESS;
    cl_kernel k = t->c->k_gemv[t->wide];
    for (int i = 0; i < t->nkinds && e == CL_SUCCESS; ++i) {
        const kind *kd = t->kinds + i;
        if (!kd->count) continue;
        cl_int m = (cl_int)kd->mat, rows = kd->rows, cols = kd->cols;
        cl_uint j0 = kd->j0, nj = kd->count;
        e = clSetKernelArg(k, 0, sizeof(cl_mem), &t->gjobs);
        e |= clSetKernelArg(k, 1, sizeof(cl_mem), &t->ids);
        e |= clSetKernelArg(k, 2, sizeof(cl_mem), &t->mat);
        e |= clSetKernelArg(k, 3, sizeof m, &m);
        e |= clSetKernelArg(k, 4, sizeof rows, &rows);
        e |= clSetKernelArg(k, 5, sizeof cols, &cols);
        e |= clSetKernelArg(k, 6, sizeof(cl_mem), &pos);
        e |= clSetKernelArg(k, 7, sizeof(cl_mem), &data);
        e |= clSetKernelArg(k, 8, sizeof j0, &j0);
        e |= clSetKernelArg(k, 9, sizeof nj, &nj);
        size_t g[2] = {(size_t)rows, (size_t)nj};
        if (e == CL_SUCCESS) e = clEnqueueNDRangeKernel(t->c->queue, k, 2, NULL, g, NULL, 0, NULL, NULL);
    }
    if (e == CL_SUCCESS && t->nrings) {
        k = t->c->k_ring;
        e = clSetKernelArg(k, 0, sizeof(cl_mem), &t->rings);
        e |= clSetKernelArg(k, 1, sizeof(cl_mem), &data);
        e |= clSetKernelArg(k, 2, sizeof(cl_uint), &t->nrings);
        size_t g = t->nrings;
        if (e == CL_SUCCESS) e = clEnqueueNDRangeKernel(t->c->queue, k, 1, NULL, &g, NULL, 0, NULL, NULL);
    }
    if (e == CL_SUCCESS && t->nfans) {
        k = t->c->k_fan[t->wide];
        e = clSetKernelArg(k, 0, sizeof(cl_mem), &t->fans);
        e |= clSetKernelArg(k, 1, sizeof(cl_mem), &t->ids);
        e |= clSetKernelArg(k, 2, sizeof(cl_mem), &t->tan);
        e |= clSetKernelArg(k, 3, sizeof(cl_mem), &pos);
        e |= clSetKernelArg(k, 4, sizeof(cl_mem), &data);
        e |= clSetKernelArg(k, 5, sizeof(cl_uint), &t->nfans);
        size_t g = t->nfans;
        if (e == CL_SUCCESS) e = clEnqueueNDRangeKernel(t->c->queue, k, 1, NULL, &g, NULL, 0, NULL, NULL);
    }
    return e;
}

/* Positions into the staging array as float, every one checked first:
 * on a bad vertex nothing is sent. */
static ccs_cl_status stage(ccs_cl_topology *t, const void *positions, size_t stride, int is_float, ccs_cl_error *err)
{
    size_t elem = is_float ? sizeof(float) : sizeof(double);
    if (stride == 0) stride = 3 * elem;
    if (!t || (t->vertex_count && !positions) || stride < 3 * elem)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL or invalid argument (topology, positions, stride, surface)");
    const char *p = (const char *)positions;
    for (int v = 0; v < t->vertex_count; ++v, p += stride) {
        double x[3];
        for (int c = 0; c < 3; ++c) x[c] = is_float ? ((const float *)p)[c] : ((const double *)p)[c];
        float *o = t->stage + 3 * (size_t)v;
        for (int c = 0; c < 3; ++c) o[c] = (float)x[c];
        if (!(isfinite(o[0]) && isfinite(o[1]) && isfinite(o[2])))
            return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "vertex %d has a non-finite coordinate%s", v,
                                isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) ? " in float" : "");
    }
    for (int d = 0; d < t->v0 - t->vertex_count; ++d)
        memcpy(t->stage + 3 * ((size_t)t->vertex_count + (size_t)d), t->stage + 3 * (size_t)t->dups[d], sizeof(float) * 3);
    return ccs_cl_status_ok;
}

static ccs_cl_status update(ccs_cl_topology *t, const void *positions, size_t stride, int is_float,
                            ccs_cl_surface **inout, ccs_cl_error *err)
{
    ccs__cl_clear_err(err);
    if (!inout) return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL inout_surface");
    if (t && *inout && (*inout)->topology != t)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "the device surface was not made by this device topology");
    ccs_cl_status st0 = stage(t, positions, stride, is_float, err);
    if (st0 != ccs_cl_status_ok) return st0;
    ccs_cl_surface *s = *inout;
    if (!s) {
        ccs_cl_status st = ccs__cl_surface_make(t->c, (const ccs_surface *)t->tmpl, NULL, &s, err);
        if (st != ccs_cl_status_ok) return st;
        s->topology = t;
    }
    cl_mem data = s->data;
    size_t bytes = sizeof(float) * 3 * (size_t)t->v0;
    /* Float positions in; when wide, widened for the levels and the patch
     * level kept in double beside its float copy in data. */
    int wide = t->wide;
    cl_mem patch = wide ? t->patch : data;
    cl_mem lvl0 = t->levels ? t->pos[0] : patch;  /* level 0, in the steps' precision */
    cl_mem in = wide ? t->in32 : lvl0;
    cl_int e = bytes ? clEnqueueWriteBuffer(t->c->queue, in, CL_TRUE, 0, bytes, t->stage, 0, NULL, NULL) : CL_SUCCESS;
    if (e == CL_SUCCESS && wide) e = run_convert(t, t->c->k_widen, in, lvl0, 3 * (size_t)t->v0);
    for (int l = 0; l < t->levels && e == CL_SUCCESS; ++l)
        e = run_csr(t, t->c->k_level[wide], &t->lev[l], t->pos[l], l + 1 < t->levels ? t->pos[l + 1] : patch);
    if (e == CL_SUCCESS && t->rlevels) e = run_csr(t, t->c->k_level[wide], &t->rgather, lvl0, t->rpos[0]);
    for (int l = 0; l < t->rlevels && e == CL_SUCCESS; ++l)
        e = run_csr(t, t->c->k_level[wide], &t->rlev[l], t->rpos[l], l + 1 < t->rlevels ? t->rpos[l + 1] : patch);
    if (e == CL_SUCCESS && wide) e = run_convert(t, t->c->k_narrow, patch, data, 3 * (size_t)t->patch_v);
    if (e == CL_SUCCESS) e = run_csr(t, t->c->k_level[0], &t->extra, data, data);
    if (e == CL_SUCCESS) e = run_pieces(t, patch, data);
    if (e == CL_SUCCESS) e = clFinish(t->c->queue);
    if (e != CL_SUCCESS) {
        if (!*inout) ccs_cl_surface_release(s);
        return ccs__cl_call_fail(err, e, "device update");
    }
    *inout = s;
    return ccs_cl_status_ok;
}

ccs_cl_status ccs_cl_surface_update(ccs_cl_topology *t, const double *positions, size_t stride,
                                    ccs_cl_surface **inout, ccs_cl_error *err)
{
    return update(t, positions, stride, 0, inout, err);
}

ccs_cl_status ccs_cl_surface_updatef(ccs_cl_topology *t, const float *positions, size_t stride,
                                     ccs_cl_surface **inout, ccs_cl_error *err)
{
    return update(t, positions, stride, 1, inout, err);
}
