/* libFuzzer target 5: the per-frame update path. A mesh in fuzz_build's
 * format, then frames: each moves the positions (or poisons one with NaN or
 * Inf) and remakes one surface block with ccs_surface_update[f] from one
 * topology. Invariants: the topology measures and builds in exactly the
 * sizes it states (ASan sees any write past them) and rejects what
 * ccs_surface_build rejects, with the same status; an update evaluates bit
 * for bit like a fresh build of the same positions; a rejected update names
 * the vertex and leaves the block byte-for-byte unchanged.
 *
 * Input: fuzz_build's (fuzz_build.c), then a frame count byte (0..7) and
 * per frame: [kind] [vertex u16] [dx dy dz: int16/256 each], kind & 3:
 * 0 translate every vertex by (dx,dy,dz) scaled by its index parity,
 * 1 move one vertex, 2 NaN in one vertex, 3 Inf in one vertex;
 * kind & 4: float positions (ccs_surface_updatef) for this frame.
 * Frame 0 has only [vertex u16]. After the frames, optionally, creases
 * (fz_read_creases in fuzz_mesh.h; after the frames so older inputs mean
 * the same). */
#include "fuzz_mesh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Bit-for-bit comparison of two surfaces on fz_eval_surface's samples. */
static void same_values(const ccs_surface *a, const ccs_surface *b)
{
    static const double uv[][2] = {{0, 0}, {1, 1}, {0.5, 0.5}, {0.25, 0.75}, {1e-300, 0}, {1e-9, 1e-12}, {0.875, 0.0625}};
    enum { NUV = sizeof uv / sizeof uv[0] };
    int np = ccs_surface_ptex_face_count(a);
    FUZZ_ASSERT(np == ccs_surface_ptex_face_count(b), "ptex faces %d vs %d", np, ccs_surface_ptex_face_count(b));
    for (int f = 0; f < np && f < FZ_MAX_PTEX_EVAL; ++f) {
        ccs_sample smp[NUV];
        double x[2][7][3 * NUV];
        unsigned char fl[2][NUV];
        ccs_status st[2];
        for (int i = 0; i < NUV; ++i) { smp[i].face = f; smp[i].u = uv[i][0]; smp[i].v = uv[i][1]; }
        for (int k = 0; k < 2; ++k) {
            ccs_outputs o = {x[k][0], x[k][1], x[k][2], x[k][3], x[k][4], x[k][5], x[k][6], fl[k]};
            ccs_error e;
            memset(x[k], 0, sizeof x[k]);
            memset(fl[k], 0, sizeof fl[k]);
            st[k] = ccs_surface_evaluate(k ? b : a, smp, NUV, &o, &e);
        }
        FUZZ_ASSERT(st[0] == st[1], "ptex %d: update %s, build %s", f, ccs_status_string(st[0]), ccs_status_string(st[1]));
        FUZZ_ASSERT(memcmp(x[0], x[1], sizeof x[0]) == 0 && memcmp(fl[0], fl[1], sizeof fl[0]) == 0,
                    "ptex %d: update and build differ", f);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size, 0};
    fz_mesh_input in;
    if (!fz_read_mesh(&r, size, &in)) return 0;
    fz_reader cr = r;  /* the creases follow the frames, which are read later */
    unsigned nfr = fz_u8(&cr) & 7u;
    cr.at += 2 + 9 * (size_t)nfr;
    fz_read_creases(&cr, &in);
    const ccs_scheme *sch = in.null_scheme ? NULL : &in.sch;
    ccs_mesh *m = &in.m;
    ccs_error e, eb;
    size_t bound = 0;
    void *scratch = NULL, *tmem = NULL, *smem = NULL, *copy = NULL, *bmem = NULL;
    float *fpos = NULL;
    if (ccs_surface_memory_bound(m, sch, &bound) != ccs_status_ok || bound > FZ_MAX_BYTES) goto done;
    size_t sb = ccs_topology_scratch_bytes(m), tb = 0, ub = 0;
    if (sb == 0 || sb > 4 * FZ_MAX_BYTES) goto done;
    scratch = malloc(sb);
    bmem = malloc(bound);
    ccs_surface *built = NULL, *upd = NULL;
    ccs_status bst = ccs_surface_build(m, sch, bmem, bound, &built, &eb);
    ccs_status mst = ccs_topology_measure(m, sch, scratch, sb, &tb, &ub, &e);
    if (mst != ccs_status_ok) {
        /* The topology reads no positions: a build may fail on them alone. */
        FUZZ_ASSERT(mst != ccs_status_workspace_too_small, "scratch_bytes %zu too small", sb);
        FUZZ_ASSERT(bst == mst || bst == ccs_status_non_finite_coordinate, "measure %s, build %s",
                    ccs_status_string(mst), ccs_status_string(bst));
        goto done;
    }
    FUZZ_ASSERT(bst == ccs_status_ok || bst == ccs_status_non_finite_coordinate || bst == ccs_status_table_failed,
                "measured, but the build says %s", ccs_status_string(bst));
    tmem = malloc(tb);
    ccs_topology *topo = NULL;
    ccs_status tst = ccs_topology_build(m, sch, tmem, tb, scratch, sb, &topo, &e);
    if (tst == ccs_status_table_failed) goto done;
    FUZZ_ASSERT(tst == ccs_status_ok, "topology build: %s (%s)", ccs_status_string(tst), e.message);
    FUZZ_ASSERT(ccs_topology_bytes(topo) == tb, "topology bytes %zu, measured %zu", ccs_topology_bytes(topo), tb);
    smem = malloc(ub);
    copy = malloc(ub);
    int have = 0, nv = m->vertex_count;
    fpos = (float *)malloc(sizeof(float) * 3 * (size_t)(nv ? nv : 1));
    unsigned frames = fz_u8(&r) & 7u;
    for (unsigned fr = 0; fr <= frames; ++fr) {
        unsigned kind = fr ? fz_u8(&r) : 1u;
        int v = nv ? (int)(fz_u16(&r) % (unsigned)nv) : 0;
        double d[3];
        for (int c = 0; c < 3; ++c) d[c] = fr ? (double)(int16_t)fz_u16(&r) / 256.0 : 0.0;
        if (nv && (kind & 3u) == 0)
            for (int w = 0; w < nv; ++w)
                for (int c = 0; c < 3; ++c) in.pos[in.step * w + c] += (w & 1) ? d[c] : -d[c];
        if (nv && (kind & 3u) == 1)
            for (int c = 0; c < 3; ++c) in.pos[in.step * v + c] += d[c];
        double keep = nv ? in.pos[in.step * v + 1] : 0.0;
        if (nv && (kind & 3u) >= 2) in.pos[in.step * v + 1] = (kind & 3u) == 2 ? NAN : INFINITY;
        int as_float = (kind & 4u) != 0;
        if (as_float)
            for (int w = 0; w < nv; ++w)
                for (int c = 0; c < 3; ++c) {
                    fpos[3 * w + c] = (float)in.pos[in.step * w + c];
                    in.pos[in.step * w + c] = fpos[3 * w + c];  /* the build sees the same values */
                }
        if (have) memcpy(copy, smem, ub);
        ccs_status ust = as_float ? ccs_surface_updatef(topo, fpos, 0, smem, ub, &upd, &e)
                                  : ccs_surface_update(topo, in.pos, m->position_stride, smem, ub, &upd, &e);
        bst = ccs_surface_build(m, sch, bmem, bound, &built, &eb);
        if (ust != ccs_status_ok) {
            FUZZ_ASSERT(ust == ccs_status_non_finite_coordinate, "update: %s (%s)", ccs_status_string(ust), e.message);
            FUZZ_ASSERT(bst == ust && e.vertex == eb.vertex, "update names vertex %d (%s), build %s vertex %d",
                        e.vertex, ccs_status_string(ust), ccs_status_string(bst), eb.vertex);
            if (have) FUZZ_ASSERT(memcmp(copy, smem, ub) == 0, "a rejected update changed the block");
        } else {
            FUZZ_ASSERT(bst == ccs_status_ok, "update ok, build %s (%s)", ccs_status_string(bst), eb.message);
            same_values(upd, built);
            have = 1;
        }
        if (nv && (kind & 3u) >= 2) in.pos[in.step * v + 1] = keep;
    }
done:
    free(scratch);
    free(tmem);
    free(smem);
    free(copy);
    free(bmem);
    free(fpos);
    fz_mesh_input_free(&in);
    return 0;
}
