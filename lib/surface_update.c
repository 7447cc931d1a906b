/* Per-frame update: a surface from new positions through a topology
 * (topology.h). begin checks every position before it writes anything,
 * copies the template and the positions and runs the isolation steps,
 * whose last level is the start of the data array (all that interior
 * regular patches need); parts then fill the rest of the data array
 * through the stored ids with the build's own functions (patch_fill.c), so
 * the values equal a build's bit for bit. Parts write disjoint ranges and
 * read only what begin wrote. */
#include "topology.h"
#include "eval_kernels.h"

#include <math.h>
#include <string.h>

static int usable(const ccs_topology *t) { return t && t->magic == CCS_TOPOLOGY_MAGIC && t->version == CCS_TOPOLOGY_VERSION; }

static ccs_status fail(ccs_error *err, ccs_status st, int vertex, const char *what)
{
    ccs__set_error(err, st, -1, vertex, -1, -1, "%s", what);
    return st;
}

/* The first vertex with a non-finite coordinate, or -1. Packed positions
 * are first scanned as one array (x - x is 0 exactly when x is finite; the
 * loop vectorises); only a bad one is looked for vertex by vertex. */
static int non_finite(const void *positions, size_t stride, int is_float, int V)
{
    if (stride == (is_float ? 3 * sizeof(float) : 3 * sizeof(double))) {
        size_t n = 3 * (size_t)V;
        int ok = 1;
        if (is_float) {
            const float *f = positions;
            for (size_t i = 0; i < n; ++i) ok &= f[i] - f[i] == 0.0f;
        } else {
            const double *d = positions;
            for (size_t i = 0; i < n; ++i) ok &= d[i] - d[i] == 0.0;
        }
        if (ok) return -1;
    }
    const char *p = positions;
    for (int v = 0; v < V; ++v, p += stride) {
        double x, y, z;
        if (is_float) { const float *f = (const float *)p; x = f[0]; y = f[1]; z = f[2]; }
        else { const double *d = (const double *)p; x = d[0]; y = d[1]; z = d[2]; }
        if (!(isfinite(x) && isfinite(y) && isfinite(z))) return v;
    }
    return -1;
}

static ccs_status begin(const ccs_topology *t, const void *positions, size_t stride, int is_float, void *memory,
                        size_t bytes, ccs_surface **out, ccs_error *err)
{
    if (err) { ccs__set_error(err, ccs_status_ok, -1, -1, -1, -1, "ok"); err->bytes_needed = 0; }
    size_t elem = is_float ? sizeof(float) : sizeof(double);
    if (stride == 0) stride = 3 * elem;
    if (!usable(t) || !out || !memory || ((size_t)memory & 7u) || stride < 3 * elem ||
        (t->vertex_count && !positions))
        return fail(err, ccs_status_invalid_argument, -1, "NULL, misaligned or invalid argument (topology, positions, stride, memory)");
    if (bytes < t->update_bytes) {
        ccs__set_error(err, ccs_status_workspace_too_small, -1, -1, -1, -1,
                       "surface memory of %zu bytes is too small: this topology's surfaces need %zu", bytes,
                       t->update_bytes);
        if (err) err->bytes_needed = t->update_bytes;
        return ccs_status_workspace_too_small;
    }
    int bad = non_finite(positions, stride, is_float, t->vertex_count);
    if (bad >= 0) {
        ccs__set_error(err, ccs_status_non_finite_coordinate, -1, bad, -1, -1, "vertex %d has a non-finite coordinate", bad);
        return ccs_status_non_finite_coordinate;
    }
    /* Checked: from here on the block is written. */
    ccs_surface *s = memory;
    memcpy(s, CCS_CAT(t, t->off_template, char), t->static_bytes);
    double *p0 = (double *)((char *)memory + t->off_pos[0]);
    const char *src = positions;
    if (!is_float && stride == 3 * sizeof(double)) {
        memcpy(p0, src, sizeof(double) * 3 * (size_t)t->vertex_count);
        src += stride * (size_t)t->vertex_count;
    }
    for (int v = src == positions ? 0 : t->vertex_count; v < t->vertex_count; ++v, src += stride) {
        if (is_float) {
            const float *f = (const float *)src;
            p0[3 * v] = f[0]; p0[3 * v + 1] = f[1]; p0[3 * v + 2] = f[2];
        } else {
            memcpy(p0 + 3 * (size_t)v, src, sizeof(double) * 3);
        }
    }
    ccs__topology_dups(t, p0);
    if (t->region_levels)
        ccs__topology_region0(t, p0, (double *)((char *)memory + t->off_rpos[0]));
    for (int part = 0; part < 2; ++part)
        for (int l = 0, L = ccs__topology_steps(t, part); l < L; ++l) {
            ccs_hemesh m;
            const int *edge_of;
            ccs__topology_level(t, part, l, &m, &edge_of);
            const ccs_tlevel *next = l + 1 < L ? ccs__topology_tlevel(t, part, l + 1) : NULL;
            const float *ch = next && next->hsharp ? CCS_CAT(t, next->hsharp, float) : NULL;
            const float *cv = next && next->hsharp ? CCS_CAT(t, next->vsharp, float) : NULL;
            ccs__refine_positions_sharp(&m, ch, cv, edge_of, ccs__topology_tlevel(t, part, l)->E,
                                        (const double *)((char *)memory + ccs__topology_pos(t, part, l)),
                                        (double *)((char *)memory + ccs__topology_pos(t, part, l + 1)));
        }
    *out = s;
    return ccs_status_ok;
}

ccs_status ccs_surface_update_begin(const ccs_topology *t, const double *positions, size_t stride, void *memory,
                                    size_t bytes, ccs_surface **out, ccs_error *err)
{
    return begin(t, positions, stride, 0, memory, bytes, out, err);
}

ccs_status ccs_surface_update_beginf(const ccs_topology *t, const float *positions, size_t stride, void *memory,
                                     size_t bytes, ccs_surface **out, ccs_error *err)
{
    return begin(t, positions, stride, 1, memory, bytes, out, err);
}

/* An EV patch: its net gathered, then the build's fill; the ring record
 * with the vertex's first patch. */
static void ev_job(const ccs_topology *t, const ccs_surface *s, const ccs_job *j, const int *ids, const double *pos,
                   double *data)
{
    int n = j->n, K = CCS_NET_SIZE(n);
    double G[3 * K], C[3 * K];
    const double *tr = CCS_CAT(t, t->off_tr[n], double);
    for (int k = 0; k < K; ++k) memcpy(G + 3 * k, pos + 3 * (size_t)ids[k], sizeof(double) * 3);
    ccs__fill_ev_t(ccs__surface_table(s, n), n, tr, G, C, data + j->data);
    if (j->flags & CCS_JOB_RING) ccs__fill_ring(pos, ids + K, n, C, data + j->ring);
}

static void fan_job(const ccs_surface *s, const ccs_job *j, const int *ids, const double *pos, double *data)
{
    double work[ccs__fan_work(j->n)];
    ccs__fill_fan(pos, ids, j->n, j->flags, ccs__surface_dart(s, j->n), data + j->data, work);
}

static size_t share(size_t n, int part, int parts) { return (size_t)((unsigned long long)n * (unsigned)part / (unsigned)parts); }

void ccs_surface_update_part(const ccs_topology *t, ccs_surface *s, int part, int parts)
{
    if (!usable(t) || !s || parts < 1 || part < 0 || part >= parts) return;
    const double *pos = (const double *)((const char *)s + t->off_pos[t->levels]);
    double *data = CCS_AT(s, s->off_data, double);
    const ccs_job *jobs = CCS_CAT(t, t->off_jobs, ccs_job);
    const int *ids = CCS_CAT(t, t->off_ids, int);
    for (size_t i = share(t->job_count, part, parts), i1 = share(t->job_count, part + 1, parts); i < i1; ++i) {
        const ccs_job *j = jobs + i;
        if (j->kind == CCS_JOB_REGB) {
            int blk[4][3][3];
            memcpy(blk, ids + j->ids, sizeof blk);
            ccs__fill_regular(pos, blk, data + j->data);
        } else if (j->kind == CCS_JOB_FAN) {
            fan_job(s, j, ids + j->ids, pos, data);
        } else {
            ev_job(t, s, j, ids + j->ids, pos, data);
        }
    }
}

ccs_status ccs_surface_update(const ccs_topology *t, const double *positions, size_t stride, void *memory,
                              size_t bytes, ccs_surface **out, ccs_error *err)
{
    ccs_status st = begin(t, positions, stride, 0, memory, bytes, out, err);
    if (st == ccs_status_ok) ccs_surface_update_part(t, *out, 0, 1);
    return st;
}

ccs_status ccs_surface_updatef(const ccs_topology *t, const float *positions, size_t stride, void *memory,
                               size_t bytes, ccs_surface **out, ccs_error *err)
{
    ccs_status st = begin(t, positions, stride, 1, memory, bytes, out, err);
    if (st == ccs_status_ok) ccs_surface_update_part(t, *out, 0, 1);
    return st;
}
