/* Mesh-level invariants shared by fuzz_obj and fuzz_build: size query,
 * build into an exactly sized block (ASan sees any write past it), a
 * too-small block first, error reports that name elements in range, and
 * evaluation of every ptex face at its corners, centre and near-corner
 * parameters (1e-300, denormals). */
#ifndef CCS_FUZZ_MESH_H
#define CCS_FUZZ_MESH_H

#include "ccsmooth.h"
#include "fuzz_common.h"

/* Bounds that keep one execution fast and inside libFuzzer's memory limit;
 * larger meshes are skipped, not errors. */
#define FZ_MAX_BYTES (16u << 20)
#define FZ_MAX_PTEX_EVAL 48

static inline void fz_check_error(const ccs_mesh *m, ccs_status st, const ccs_error *e, int finite)
{
    if (finite) FUZZ_ASSERT(st != ccs_status_non_finite_coordinate, "finite positions: %s", e->message);
    FUZZ_ASSERT(st > ccs_status_ok_corner && st < ccs_status_count_, "status %d", (int)st);
    FUZZ_ASSERT(e->status == st, "err.status %s, returned %s", ccs_status_string(e->status), ccs_status_string(st));
    FUZZ_ASSERT(memchr(e->message, '\0', sizeof e->message) != NULL, "message not terminated");
    FUZZ_ASSERT(e->message[0] != '\0', "%s without a message", ccs_status_string(st));
    FUZZ_ASSERT(e->face >= -1 && e->face < (m->face_count > 0 ? m->face_count : 0),
                "err.face %d of %d faces (%s)", e->face, m->face_count, e->message);
    int nv = m->vertex_count > 0 ? m->vertex_count : 0;
    /* index_out_of_range reports the offending index itself in err.vertex. */
    if (st != ccs_status_index_out_of_range)
        FUZZ_ASSERT(e->vertex >= -1 && e->vertex < nv, "err.vertex %d of %d (%s)", e->vertex, nv, e->message);
#ifdef CCS_FUZZ_ALLOW_RAW_CREASE_ENDS
    /* Known, reported: a crease end outside [0,V) is named as given. A long
     * campaign may build with this; CI and the replay tests never do. */
    if (st == ccs_status_invalid_crease) return;
#endif
    FUZZ_ASSERT(e->edge_v0 >= -1 && e->edge_v0 < nv && e->edge_v1 >= -1 && e->edge_v1 < nv,
                "err.edge (%d,%d) of %d vertices (%s)", e->edge_v0, e->edge_v1, nv, e->message);
}

static inline void fz_eval_surface(const ccs_surface *s, int tame)
{
    static const double uv[][2] = {
        {0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}, {0.25, 0.75}, {1e-300, 0}, {0, 1e-300},
        {4.9406564584124654e-324, 4.9406564584124654e-324}, {2.2250738585072009e-308, 1e-310},
        {0.5, 0}, {1e-9, 1e-12}};
    enum { NUV = sizeof uv / sizeof uv[0] };
    ccs_sample smp[NUV];
    double buf[7][3 * NUV];
    unsigned char flags[NUV];
    ccs_outputs o = {buf[0], buf[1], buf[2], buf[3], buf[4], buf[5], buf[6], flags};
    ccs_error e;
    int np = ccs_surface_ptex_face_count(s), f, i;
    memset(flags, 0, sizeof flags);
    FUZZ_ASSERT(np >= 0, "%d ptex faces", np);
    if (np == 0) {  /* an empty mesh builds an empty surface */
        smp[0].face = 0; smp[0].u = smp[0].v = 0.5;
        ccs_status st = ccs_surface_evaluate(s, smp, 1, &o, &e);
        FUZZ_ASSERT(st == ccs_status_face_out_of_range, "empty surface: %s", ccs_status_string(st));
    }
    for (f = 0; f < np && f < FZ_MAX_PTEX_EVAL; ++f) {
        for (i = 0; i < NUV; ++i) { smp[i].face = f; smp[i].u = uv[i][0]; smp[i].v = uv[i][1]; }
        ccs_status st = ccs_surface_evaluate(s, smp, NUV, &o, &e);
        FUZZ_ASSERT(CCS_SUCCEEDED(st), "ptex %d: %s (%s)", f, ccs_status_string(st), e.message);
        if (!tame) continue;
        for (i = 0; i < NUV; ++i) {
            double mx = uv[i][0] > uv[i][1] ? uv[i][0] : uv[i][1];
            FUZZ_ASSERT(fz_all_finite(buf[0] + 3 * i, 3), "ptex %d (%g,%g): P not finite", f, uv[i][0], uv[i][1]);
            FUZZ_ASSERT(fz_all_finite(buf[6] + 3 * i, 3), "ptex %d (%g,%g): N not finite", f, uv[i][0], uv[i][1]);
            for (int k = 1; k < 6; ++k) {
                if (fz_check_nan_at(mx)) FUZZ_ASSERT(!fz_any_nan(buf[k] + 3 * i, 3), "ptex %d (%g,%g): NaN in output %d", f, uv[i][0], uv[i][1], k);
                if (mx >= ldexp(1.0, -200))
                    FUZZ_ASSERT(fz_all_finite(buf[k] + 3 * i, 3), "ptex %d (%g,%g): output %d not finite", f, uv[i][0], uv[i][1], k);
            }
            /* The extraordinary vertex may be any corner of a ptex quad. */
            if (flags[i] & CCS_FLAG_CORNER)
                FUZZ_ASSERT((uv[i][0] == 0.0 || uv[i][0] == 1.0) && (uv[i][1] == 0.0 || uv[i][1] == 1.0),
                            "corner flag at (%g,%g)", uv[i][0], uv[i][1]);
        }
    }
}

/* Runs the size query and the build; `small` (0..255) picks the size of a
 * deliberately short first attempt. tame: every coordinate within 1e6 (then outputs
 * must be finite); finite: the positions are finite (then a
 * non_finite_coordinate error is a finding; callers pass tame). */
static inline void fz_build_and_check(const ccs_mesh *m, const ccs_scheme *sch, int tame, int finite,
                                      unsigned small)
{
    size_t bound = 0;
    ccs_error e;
    ccs_surface *s = NULL;
    ccs_status st = ccs_surface_memory_bound(m, sch, &bound);
    if (st != ccs_status_ok) {
        FUZZ_ASSERT(st == ccs_status_mesh_too_large || st == ccs_status_invalid_argument ||
                    st == ccs_status_invalid_scheme || st == ccs_status_face_too_small ||
                    st == ccs_status_face_too_large,
                    "memory_bound: %s", ccs_status_string(st));
        return;
    }
    FUZZ_ASSERT(bound > 0, "bound 0");
    if (bound > FZ_MAX_BYTES) return;

    /* Short block first: must fail cleanly (or succeed if it is enough). */
    size_t sb = bound * small / 256u;
    void *mem = malloc(sb ? sb : 1);
    if (!mem) return;
    memset(&e, 0, sizeof e);
    st = ccs_surface_build(m, sch, mem, sb, &s, &e);
    ccs_status short_st = st;
    if (st == ccs_status_ok) {
        FUZZ_ASSERT(ccs_surface_bytes(s) <= sb, "surface bytes %zu > block %zu", ccs_surface_bytes(s), sb);
    } else if (st == ccs_status_workspace_too_small) {
        FUZZ_ASSERT(e.bytes_needed > sb && e.bytes_needed <= bound,
                    "bytes_needed %zu, block %zu, bound %zu", e.bytes_needed, sb, bound);
    } else {
        fz_check_error(m, st, &e, finite);
    }
    free(mem);

    mem = malloc(bound);
    if (!mem) return;
    memset(&e, 0, sizeof e);
    s = NULL;
    st = ccs_surface_build(m, sch, mem, bound, &s, &e);
    FUZZ_ASSERT(st != ccs_status_workspace_too_small, "the bound (%zu) is too small: needs %zu", bound, e.bytes_needed);
    if (short_st != ccs_status_workspace_too_small)
        FUZZ_ASSERT(short_st == st, "short block says %s, full block %s", ccs_status_string(short_st), ccs_status_string(st));
    if (st == ccs_status_ok) {
        FUZZ_ASSERT(s != NULL && ccs_surface_bytes(s) <= bound, "surface");
        FUZZ_ASSERT(ccs_surface_at(mem) == s, "ccs_surface_at");
        fz_eval_surface(s, tame);
    } else {
        fz_check_error(m, st, &e, finite);
    }
    free(mem);
}

/* A mesh decoded from fuzz_build's input format (fuzz_build.c); owns its
 * arrays. */
typedef struct fz_mesh_input {
    ccs_mesh m;
    ccs_scheme sch;
    int null_scheme, tame;
    unsigned small;
    size_t step;          /* doubles per vertex in pos (3, or 4 with padding) */
    int *sizes, *idx;
    double *pos;
    int corners[15];
    int crease_v[2 * 255], sharp_v[255];
    double crease_s[255], sharp_s[255];
} fz_mesh_input;

/* A sharpness: mostly infinite (10, 12), else the values the validation
 * must reject or name (0, negative, NaN, Inf, semi-sharp) or raw bytes. */
static inline double fz_sharpness(fz_reader *r)
{
    switch (fz_u8(r) & 15u) {
    case 3: return 12.0;
    case 4: return 0.0;
    case 5: return -1.0;
    case 6: return NAN;
    case 7: return INFINITY;
    case 8: return 2.5;
    case 9: return 9.999999999999998;  /* just below infinite */
    case 10: return 1e-300;
    case 11: return -0.0;
    case 12: return fz_raw_double(r);
    case 13: return 1e308;
    default: return 10.0;
    }
}

/* Optional creases after the mesh (absent when the input ends, so older
 * inputs mean the same): [crease count u8], per crease [a u16] [b u16]
 * [sharpness selector]; a with bit 15 set picks the edge after face
 * corner (a & 0x7fff) % corners (b unused), else a - 2, b - 2 as given;
 * then [sharp vertex count u8], per vertex [v u16 - 2] [selector];
 * then [method]: bit 7 set gives (method & 3) - 1 (invalid ones included). */
static inline void fz_read_creases(fz_reader *r, fz_mesh_input *in)
{
    ccs_mesh *m = &in->m;
    if (!fz_left(r)) return;
    long long total = 0;
    for (int f = 0; f < m->face_count; ++f) total += m->face_sizes[f];
    int nc = (int)fz_u8(r);
    for (int i = 0; i < nc; ++i) {
        unsigned a = fz_u16(r), b = fz_u16(r);
        if ((a & 0x8000u) && total > 0) {
            long long k = (long long)(a & 0x7fffu) % total, at = 0;
            int f = 0;
            while (at + m->face_sizes[f] <= k) at += m->face_sizes[f++];
            long long nx = k + 1 < at + m->face_sizes[f] ? k + 1 : at;
            in->crease_v[2 * i] = m->face_vertices[k];
            in->crease_v[2 * i + 1] = m->face_vertices[nx];
        } else {
            in->crease_v[2 * i] = (int)a - 2;
            in->crease_v[2 * i + 1] = (int)b - 2;
        }
        in->crease_s[i] = fz_sharpness(r);
    }
    int ns = (int)fz_u8(r);
    for (int i = 0; i < ns; ++i) {
        in->sharp_v[i] = (int)fz_u16(r) - 2;
        in->sharp_s[i] = fz_sharpness(r);
    }
    unsigned method = fz_u8(r);
    m->crease_count = nc;
    m->crease_vertices = in->crease_v;
    m->crease_sharpness = in->crease_s;
    m->sharp_vertex_count = ns;
    m->sharp_vertices = in->sharp_v;
    m->vertex_sharpness = in->sharp_s;
    m->crease_method = (method & 0x80u) ? (int)(method & 3u) - 1 : (int)(method & 1u);
}

static inline void fz_mesh_input_free(fz_mesh_input *in)
{
    free(in->sizes);
    free(in->idx);
    free(in->pos);
}

/* Returns 0 (nothing to free) when the input asks for more than it pays for. */
static inline int fz_read_mesh(fz_reader *r, size_t size, fz_mesh_input *in)
{
    int rule;
    double delta;
    memset(in, 0, sizeof *in);
    fz_scheme(r, &rule, &delta);
    unsigned mode = fz_u8(r);
    in->small = fz_u8(r);
    int nv = (int)fz_u16(r), nf = (int)fz_u16(r);
    in->sch.rule = (ccs_rule)rule;
    in->sch.delta = delta;
    in->null_scheme = (mode & 4u) != 0;

    /* Keep one execution small: the input must pay for what it asks. */
    if ((size_t)nf > size || (size_t)nv > 4 * size + 64) return 0;
    in->sizes = (int *)malloc(sizeof(int) * (size_t)(nf ? nf : 1));
    long long total = 0;
    for (int f = 0; f < nf; ++f) {
        unsigned s = fz_u8(r);
        if (s == 255) s = fz_u16(r);
        in->sizes[f] = (int)s;
        total += s;
    }
    if (total > (long long)size + 4096) { free(in->sizes); return 0; }
    in->idx = (int *)malloc(sizeof(int) * (size_t)(total ? total : 1));
    for (long long i = 0; i < total; ++i) in->idx[i] = (int)fz_u16(r) - 2;
    size_t stride = (mode & 2u) ? 32 : 0, step = (mode & 2u) ? 4 : 3;
    in->step = step;
    in->pos = (double *)malloc(sizeof(double) * step * (size_t)(nv ? nv : 1));
    int raw = (int)(mode & 1u);
    in->tame = 1;
    for (int v = 0; v < nv; ++v) {
        for (int c = 0; c < 3; ++c) in->pos[step * v + c] = fz_coord(r, raw);
        if (step == 4) in->pos[step * v + 3] = NAN;  /* padding must never be read */
        for (int c = 0; c < 3; ++c) {
            if (!(fabs(in->pos[step * v + c]) <= 1e6)) in->tame = 0;
        }
    }
    ccs_mesh *m = &in->m;
    m->vertex_count = nv;
    m->positions = in->pos;
    m->position_stride = stride;
    m->face_count = nf;
    m->face_sizes = in->sizes;
    m->face_vertices = in->idx;
    m->boundary = (mode & 8u) ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner;
    m->corner_count = (int)(mode >> 4);
    for (int i = 0; i < m->corner_count; ++i) in->corners[i] = (int)fz_u16(r) - 2;
    m->corner_vertices = in->corners;
    return 1;
}

#endif
