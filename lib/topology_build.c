/* Topology build: everything about a mesh that its positions do not change,
 * computed once (topology.h). It runs the build's own pieces without
 * positions: validation, the isolation steps' connectivity, the layout of
 * the surface (surface_layout.c) and, per patch, the ids patch_gather.c
 * finds. Measuring runs the same steps in scratch, with run-time tables
 * sized instead of computed. */
#include "topology.h"
#include "eval_kernels.h"
#include "fill_kernels.h"

#include <stdint.h>
#include <string.h>

#define A8(x) (((unsigned long long)(x) + 7u) & ~7ull)

/* What a topology is made of, laid out by an arena: the template at its
 * front, the level meshes and the layout's scratch at its back. */
typedef struct prepared {
    unsigned long long need;  /* the scratch it takes (0: not known yet) */
    ccs_parts pt;
    const ccs_hemesh *m;  /* the patch level */
    int depth;
    ccs_surface *s;
    ccs_layout lo;
} prepared;

static ccs_status prepare(const ccs_mesh *mesh, const ccs_scheme *scheme, int dry, ccs_arena *a, prepared *p,
                          ccs_error *err)
{
    ccs_status st;
    ccs_mesh m0 = *mesh;
    m0.positions = NULL;  /* never read */
    ccs_surface *s;
    int *base_ptex;
    p->need = 0;
    if ((st = ccs__surface_begin(mesh, a, &s, &base_ptex)) != ccs_status_ok) return st;
    if ((st = ccs__parts_begin(&m0, scheme, base_ptex, a, &p->pt, err)) != ccs_status_ok) return st;
    p->need = (unsigned long long)a->front + a->back + ccs__parts_rest_bytes(&m0, &p->pt, scheme, 1);
    if ((st = ccs__parts_refine(&p->pt, base_ptex, a, &p->m, &p->depth)) != ccs_status_ok) return st;
    if ((st = ccs__surface_layout(mesh, scheme, p->m, p->depth, base_ptex, dry, 1, a, s, &p->lo, err)) != ccs_status_ok)
        return st;
    /* The template is the front so far; the data array follows it. */
    s->off_data = a->front + (dry ? p->lo.table_bytes : 0);
    s->bytes = s->off_data + sizeof(double) * p->lo.ndata;
    p->s = s;
    return ccs_status_ok;
}

typedef struct emitted { size_t J, N; unsigned char used[CCS_VALENCE_HARD_CAP + 1]; } emitted;

/* Walks the patches in the build's order and emits (or, with NULL arrays,
 * counts) the jobs with their ids. Interior regular patches have none:
 * they read the level's positions through the template's grid ids. */
static void emit(const prepared *p, ccs_job *jobs, int *ids, emitted *c)
{
    const ccs_hemesh *m = p->m;
    const ccs_surface *s = p->s;
    const ccs_patch *patches = CCS_CAT(s, s->off_patches, ccs_patch);
    int tmp[CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];  /* >= 36 and >= a fan net */
    size_t J = 0, N = 0;
    memset(c->used, 0, sizeof c->used);
    for (int g = 0; g < m->F; ++g) {
        if (m->drop && m->drop[g]) continue;
        const ccs_patch *pt = patches + ccs__patch_of(s, m, g);
        int kind = p->lo.info[g] & 3, first = p->lo.info[g] >> 2 & 1, q = p->lo.info[g] >> 3;
        if (kind == PK_REGULAR) {
            if (first) continue;  /* the grid bit */
            int blk[4][3][3];
            ccs__regular_blocks(m, 4 * g + ((4 - m->pinfo[g].r) & 3), blk);
            if (jobs) {
                ccs_job j = {CCS_JOB_REGB, 4, 0, 0, N, pt->data, 0};
                jobs[J] = j;
                memcpy(ids + N, blk, sizeof blk);
            }
            ++J; N += 36;
            continue;
        }
        int h0 = 4 * g + q, ev = m->vert[h0], n = m->valence[ev];
        if (kind == PK_FAN) {
            if (!first) continue;
            if (jobs) {
                ccs_job j = {CCS_JOB_FAN, n, ccs__fan_flags(m, ev), 0, N, pt->ring, 0};
                jobs[J] = j;
                ccs__fan_ids(m, ev, ids + N);
            }
            ++J; N += CCSK_FAN_NET(n);
            continue;
        }
        int K = CCS_NET_SIZE(n);
        c->used[n] = 1;
        if (jobs) {
            ccs_job j = {CCS_JOB_EV, n, first ? CCS_JOB_RING : 0, 0, N, pt->data, pt->ring};
            jobs[J] = j;
            ccs__gather_net(m, h0, n, ids + N);
        }
        ++J; N += (size_t)K;
        if (first) {
            if (jobs) {
                ccs__gather_net(m, m->out_he[ev], n, tmp);
                memcpy(ids + N, tmp, sizeof(int) * (size_t)(2 * n + 1));
            }
            N += (size_t)(2 * n + 1);
        }
    }
    c->J = J; c->N = N;
}

static unsigned long long level_bytes(const ccs_hemesh *m)
{
    unsigned long long V = (unsigned long long)m->V, F = (unsigned long long)m->F, H = (unsigned long long)m->H;
    return 4 * A8(4 * H) + A8(4 * (F + 1)) + 2 * A8(4 * V) + A8(V) + (m->hsharp ? A8(4 * H) + A8(4 * V) : 0);
}

typedef struct sizes {
    unsigned long long topology, surface, update;
    emitted e;
} sizes;

static void measure_sizes(const prepared *p, sizes *z)
{
    const ccs_parts *pt = &p->pt;
    emit(p, NULL, NULL, &z->e);
    unsigned long long t = A8(sizeof(ccs_topology)) + p->s->off_data;
    for (int l = 0; l < pt->L; ++l) t += level_bytes(&pt->lv[l]);
    for (int l = 0; l < pt->LB; ++l) t += level_bytes(&pt->sv[l]);
    if (pt->lv[0].hsharp) t += A8(sizeof(int) * (unsigned)pt->lv[0].mate_count);
    if (pt->region) {
        t += A8(sizeof(int) * (unsigned)pt->sv[0].V);  /* the input vertex each of S's level-0 vertices repeats */
        if (pt->sv[0].hsharp) t += A8(sizeof(int) * (unsigned)pt->sv[0].mate_count);
    }
    t += A8(sizeof(ccs_job) * z->e.J) + A8(sizeof(int) * z->e.N) + A8(sizeof(int) * (unsigned)pt->lv[0].dups);
    for (int n = 3; n <= CCS_VALENCE_HARD_CAP; ++n)
        if (z->e.used[n]) t += A8(sizeof(double) * ccs__ev_transpose_doubles(n));
    z->topology = t;
    z->surface = p->s->bytes;
    /* Levels before the patch level after the surface; the patch level is
     * the start of its data array. */
    unsigned long long u = z->surface;
    for (int l = 0; l < pt->L; ++l) u += A8(24ull * (unsigned)pt->lv[l].V);
    for (int l = 0; l < pt->LB; ++l) u += A8(24ull * (unsigned)pt->sv[l].V);
    z->update = u;
}

static ccs_status check_args(const ccs_mesh *mesh, const ccs_scheme *scheme, void *scratch, size_t scratch_bytes,
                             ccs_error *err)
{
    ccs_counts c;
    ccs_rule_params rp;
    ccs_status st;
    if (err) { ccs__set_error(err, ccs_status_ok, -1, -1, -1, -1, "ok"); err->bytes_needed = 0; }
    if ((scratch_bytes && !scratch) || ((size_t)scratch & 7u)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or misaligned scratch");
        return ccs_status_invalid_argument;
    }
    if ((st = ccs__read_counts(mesh, 0, &c)) != ccs_status_ok || (st = ccs__rule_params(scheme, 5, &rp)) != ccs_status_ok) {
        ccs__set_error(err, st, -1, -1, -1, -1, "%s", st == ccs_status_invalid_scheme ? "invalid scheme (rule or delta)" :
                       st == ccs_status_mesh_too_large ? "mesh too large for 32-bit indices" : "invalid mesh description");
        return st;
    }
    return ccs_status_ok;
}

/* Too little scratch: the bytes it takes once the mesh's level 0 (and a
 * semi-sharp region's S) exist, else those ccs_topology_scratch_bytes
 * gives from the counts. */
static ccs_status scratch_short(const ccs_mesh *mesh, size_t have, unsigned long long need, ccs_error *err)
{
    size_t n = need > SIZE_MAX ? SIZE_MAX : (size_t)need;
    if (n <= have) n = ccs_topology_scratch_bytes(mesh);
    ccs__set_error(err, ccs_status_workspace_too_small, -1, -1, -1, -1,
                   "scratch of %zu bytes is too small: this mesh needs %zu", have, n);
    if (err) err->bytes_needed = n;
    return ccs_status_workspace_too_small;
}

size_t ccs_topology_scratch_bytes(const ccs_mesh *mesh)
{
    ccs_counts c;
    if (ccs__read_counts(mesh, 0, &c) != ccs_status_ok) return 0;
    /* Levels as the build counts them: at most H edges; one step for
     * all-quad meshes, two otherwise. */
    int S = ccs__semi_levels_of(mesh), L = c.all_quads ? 1 : 2;
    if (S > L) L = S;
    unsigned long long V = c.V + 2 * c.C, F = c.F, H = c.H, P = c.P, back = ccs__level0_bytes(c.V, F, H, c.C, c.sharp);
    for (int l = 0; l < L; ++l) {
        back += ccs__refine_bytes(V, H, F, H, l < S);
        V = V + H + F; F = H; H = 4 * H;
    }
    back += A8(8 * V) + A8(F) + 64;
    unsigned long long front = A8(sizeof(ccs_surface)) + A8(sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1))
                             + A8(4 * (c.F + 1)) + A8(4 * P) + A8(4 * (P + 1)) + A8(P) + A8(sizeof(ccs_patch) * F);
    if (c.C) /* dart masks of every valence (the measure lays them out), and their scratch */
        front += 8ull * 3 * (CCS_FAN_CAP + 1) * (CCS_FAN_CAP + 1) + 8ull * ccsk_dart_masks_work(CCS_FAN_CAP);
    /* A run-time table's scratch, for the largest valence possible (the
     * scheme is not known here). */
    size_t nmax = c.maxface > c.H ? c.maxface : c.H;
    if (nmax > CCS_VALENCE_HARD_CAP) nmax = CCS_VALENCE_HARD_CAP;
    if (nmax < 3) nmax = 3;
    unsigned long long total = front + back + A8(8ull * ccs__table_scratch((int)nmax)) + ccs__region_bound(&c, L) + 1024;
    return total > (unsigned long long)SIZE_MAX ? 0 : (size_t)total;
}

ccs_status ccs_topology_measure(const ccs_mesh *mesh, const ccs_scheme *scheme, void *scratch, size_t scratch_bytes,
                                size_t *out_topology_bytes, size_t *out_surface_bytes, ccs_error *err)
{
    ccs_status st;
    if ((st = check_args(mesh, scheme, scratch, scratch_bytes, err)) != ccs_status_ok) return st;
    if (!out_topology_bytes || !out_surface_bytes) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL output");
        return ccs_status_invalid_argument;
    }
    ccs_arena a = {(char *)scratch, scratch ? scratch_bytes & ~(size_t)7u : 0, 0, 0, 0, NULL, 0};
    prepared p;
    st = prepare(mesh, scheme, 1, &a, &p, err);
    if (st == ccs_status_workspace_too_small && a.failed) return scratch_short(mesh, scratch_bytes, p.need, err);
    if (st != ccs_status_ok) return st;
    sizes z;
    measure_sizes(&p, &z);
    if (z.topology > SIZE_MAX || z.update > SIZE_MAX) {
        ccs__set_error(err, ccs_status_mesh_too_large, -1, -1, -1, -1, "this mesh needs more bytes than size_t can hold");
        return ccs_status_mesh_too_large;
    }
    *out_topology_bytes = (size_t)z.topology;
    *out_surface_bytes = (size_t)z.update;
    return ccs_status_ok;
}

/* FNV-1a over the topology's bytes: an id that stamps its surfaces. */
static unsigned long long fnv(const unsigned char *b, size_t n)
{
    unsigned long long h = 1469598103934665603ull;
    for (size_t i = 0; i < n; ++i) { h ^= b[i]; h *= 1099511628211ull; }
    return h ? h : 1;
}

static size_t put(ccs_arena *a, const ccs_topology *t, const void *src, size_t bytes)
{
    char *d = ccs__front(a, bytes);
    if (!d) return 0;
    if (src) memcpy(d, src, bytes);
    return (size_t)(d - (const char *)t);
}

ccs_status ccs_topology_build(const ccs_mesh *mesh, const ccs_scheme *scheme, void *memory, size_t bytes,
                              void *scratch, size_t scratch_bytes, ccs_topology **out_topology, ccs_error *err)
{
    ccs_status st;
    size_t tbytes, sbytes;
    if (!out_topology || (bytes && !memory) || ((size_t)memory & 7u)) {
        if (err) { ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or misaligned argument"); err->bytes_needed = 0; }
        return ccs_status_invalid_argument;
    }
    *out_topology = NULL;
    if ((st = ccs_topology_measure(mesh, scheme, scratch, scratch_bytes, &tbytes, &sbytes, err)) != ccs_status_ok)
        return st;
    if (bytes < tbytes) {
        ccs__set_error(err, ccs_status_workspace_too_small, -1, -1, -1, -1,
                       "topology memory of %zu bytes is too small: this mesh needs %zu", bytes, tbytes);
        if (err) err->bytes_needed = tbytes;
        return ccs_status_workspace_too_small;
    }
    /* The topology is the front of a split arena over `memory`, after its
     * header; the level meshes and table scratch come from the scratch. */
    ccs_topology *t = memory;
    size_t head = (size_t)A8(sizeof(ccs_topology));
    ccs_arena a = {(char *)scratch, scratch_bytes & ~(size_t)7u, 0, 0, 0, (char *)memory + head, tbytes - head};
    prepared p;
    st = prepare(mesh, scheme, 0, &a, &p, err);
    if (st == ccs_status_workspace_too_small && a.failed) return scratch_short(mesh, scratch_bytes, p.need, err);
    if (st != ccs_status_ok) return st;
    sizes z;
    measure_sizes(&p, &z);

    memset(t, 0, head);
    t->off_template = head;
    t->static_bytes = p.s->off_data;
    const ccs_parts *pt = &p.pt;
    for (int part = 0; part < 1 + pt->region; ++part)
        for (int l = 0; l < (part ? pt->LB : pt->L); ++l) {
            const ccs_hemesh *m = part ? &pt->sv[l] : &pt->lv[l];
            ccs_tlevel *tl = part ? &t->rlv[l] : &t->lv[l];
            int *edge_of = ccs__back(&a, sizeof(int) * (size_t)m->H);
            if (!edge_of) return scratch_short(mesh, scratch_bytes, p.need, err);
            tl->V = m->V; tl->F = m->F; tl->H = m->H;
            tl->E = ccs__edge_ids(m, edge_of);
            tl->vert = put(&a, t, m->vert, sizeof(int) * (size_t)m->H);
            tl->face_start = put(&a, t, m->face_start, sizeof(int) * ((size_t)m->F + 1));
            tl->face_of = put(&a, t, m->face_of, sizeof(int) * (size_t)m->H);
            tl->twin = put(&a, t, m->twin, sizeof(int) * (size_t)m->H);
            tl->valence = put(&a, t, m->valence, sizeof(int) * (size_t)m->V);
            tl->out_he = put(&a, t, m->out_he, sizeof(int) * (size_t)m->V);
            tl->vflags = put(&a, t, m->vflags, (size_t)m->V);
            tl->edge_of = put(&a, t, edge_of, sizeof(int) * (size_t)m->H);
            if (m->hsharp) {
                tl->hsharp = put(&a, t, m->hsharp, sizeof(float) * (size_t)m->H);
                tl->vsharp = put(&a, t, m->vsharp, sizeof(float) * (size_t)m->V);
            }
        }
    t->chaikin = mesh->crease_method == ccs_crease_chaikin;
    if (pt->lv[0].hsharp) {
        t->mate_count = pt->lv[0].mate_count;
        t->off_mate = put(&a, t, pt->lv[0].mate, sizeof(int) * (size_t)pt->lv[0].mate_count);
    }
    if (pt->region) {
        const ccs_hemesh *s0 = &pt->sv[0];
        int nv = pt->rg.mesh.vertex_count;
        t->region_v0 = s0->V;
        t->off_region_src = put(&a, t, NULL, sizeof(int) * (size_t)s0->V);
        if (!a.failed) {
            int *src = CCS_AT(t, t->off_region_src, int);
            for (int i = 0; i < s0->V; ++i) src[i] = pt->rg.vsrc[i < nv ? i : s0->dup_src[i - nv]];
        }
        if (s0->hsharp) {
            t->region_mate_count = s0->mate_count;
            t->off_region_mate = put(&a, t, s0->mate, sizeof(int) * (size_t)s0->mate_count);
        }
    }
    t->job_count = z.e.J;
    t->off_jobs = put(&a, t, NULL, sizeof(ccs_job) * z.e.J);
    t->off_ids = put(&a, t, NULL, sizeof(int) * z.e.N);
    t->dup_count = pt->lv[0].dups;
    t->off_dups = put(&a, t, pt->lv[0].dup_src, sizeof(int) * (size_t)pt->lv[0].dups);
    for (int n = 3; n <= CCS_VALENCE_HARD_CAP; ++n) {
        if (!z.e.used[n]) continue;
        t->off_tr[n] = put(&a, t, NULL, sizeof(double) * ccs__ev_transpose_doubles(n));
        if (!a.failed) ccs__ev_transpose(ccs__surface_table(p.s, n), CCS_AT(t, t->off_tr[n], double));
    }
    if (a.failed || head + a.front != tbytes) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "internal error: topology size mismatch");
        return ccs_status_invalid_argument;
    }
    emitted e;
    emit(&p, CCS_AT(t, t->off_jobs, ccs_job), CCS_AT(t, t->off_ids, int), &e);

    t->vertex_count = mesh->vertex_count;
    t->levels = pt->L;
    t->region_levels = pt->region ? pt->LB : 0;
    t->ptex_count = p.s->ptex_count;
    t->surface_bytes = (size_t)z.surface;
    t->update_bytes = (size_t)z.update;
    size_t at = (size_t)z.surface;
    for (int l = 0; l < pt->L; ++l) {
        t->off_pos[l] = at;
        at += (size_t)A8(24ull * (unsigned)pt->lv[l].V);
    }
    t->off_pos[pt->L] = p.s->off_data;
    for (int l = 0; l < t->region_levels; ++l) {
        t->off_rpos[l] = at;
        at += (size_t)A8(24ull * (unsigned)pt->sv[l].V);
    }
    t->region_at = (size_t)pt->lv[pt->L].V;
    t->off_rpos[t->region_levels] = p.s->off_data + 24 * t->region_at;
    t->bytes = tbytes;
    t->magic = CCS_TOPOLOGY_MAGIC;
    t->version = CCS_TOPOLOGY_VERSION;
    t->id = fnv((const unsigned char *)t + head, tbytes - head);
    CCS_AT(t, t->off_template, ccs_surface)->topology_id = t->id;
    *out_topology = t;
    return ccs_status_ok;
}

size_t ccs_topology_bytes(const ccs_topology *t) { return t && t->magic == CCS_TOPOLOGY_MAGIC ? t->bytes : 0; }

ccs_topology *ccs_topology_at(void *memory)
{
    ccs_topology *t = (ccs_topology *)memory;
    return t && ((size_t)memory & 7u) == 0 && t->magic == CCS_TOPOLOGY_MAGIC ? t : NULL;
}

int ccs_topology_vertex_count(const ccs_topology *t) { return t && t->magic == CCS_TOPOLOGY_MAGIC ? t->vertex_count : 0; }
int ccs_topology_ptex_face_count(const ccs_topology *t) { return t && t->magic == CCS_TOPOLOGY_MAGIC ? t->ptex_count : 0; }
