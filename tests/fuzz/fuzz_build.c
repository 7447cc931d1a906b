/* libFuzzer target 2: mesh validation and ccs_surface_build from raw
 * arrays, then evaluation (fuzz_mesh.h).
 *
 * Input (little-endian):
 *   [scheme byte (+8 raw delta bytes)] [mode] [short-block fraction]
 *   [vertex_count u16] [face_count u16]
 *   face_count face sizes (1 byte each; 255 means "read a u16")
 *   sum(sizes) indices (u16 each; value - 2, so -2..65533)
 *   3 * vertex_count coordinates (int16/256, or raw doubles if mode & 1)
 * mode & 2: position stride 32 bytes (padding) instead of 0 (packed);
 * mode & 4: NULL scheme (library default); mode & 8: edge-only boundary
 * interpolation; mode >> 4: that many corner vertices (u16 - 2 each, after
 * the coordinates). Missing bytes read as 0. */
#include "fuzz_mesh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size, 0};
    int rule;
    double delta;
    fz_scheme(&r, &rule, &delta);
    unsigned mode = fz_u8(&r), small = fz_u8(&r);
    int nv = (int)fz_u16(&r), nf = (int)fz_u16(&r);
    ccs_scheme sch;
    sch.rule = (ccs_rule)rule;
    sch.delta = delta;

    /* Keep one execution small: the input must pay for what it asks. */
    if ((size_t)nf > size || (size_t)nv > 4 * size + 64) return 0;
    int *sizes = (int *)malloc(sizeof(int) * (size_t)(nf ? nf : 1));
    long long total = 0;
    for (int f = 0; f < nf; ++f) {
        unsigned s = fz_u8(&r);
        if (s == 255) s = fz_u16(&r);
        sizes[f] = (int)s;
        total += s;
    }
    if (total > (long long)size + 4096) { free(sizes); return 0; }
    int *idx = (int *)malloc(sizeof(int) * (size_t)(total ? total : 1));
    for (long long i = 0; i < total; ++i) idx[i] = (int)fz_u16(&r) - 2;
    size_t stride = (mode & 2u) ? 32 : 0, step = (mode & 2u) ? 4 : 3;
    double *pos = (double *)malloc(sizeof(double) * step * (size_t)(nv ? nv : 1));
    int raw = (int)(mode & 1u), tame = 1;
    for (int v = 0; v < nv; ++v) {
        for (int c = 0; c < 3; ++c) pos[step * v + c] = fz_coord(&r, raw);
        if (step == 4) pos[step * v + 3] = NAN;  /* padding must never be read */
        for (int c = 0; c < 3; ++c) {
            if (!(fabs(pos[step * v + c]) <= 1e6)) tame = 0;
        }
    }

    ccs_mesh m = {0};
    m.vertex_count = nv;
    m.positions = pos;
    m.position_stride = stride;
    m.face_count = nf;
    m.face_sizes = sizes;
    m.face_vertices = idx;
    m.boundary = (mode & 8u) ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner;
    int corners[15];
    m.corner_count = (int)(mode >> 4);
    for (int i = 0; i < m.corner_count; ++i) corners[i] = (int)fz_u16(&r) - 2;
    m.corner_vertices = corners;
    fz_build_and_check(&m, (mode & 4u) ? NULL : &sch, tame, tame, small);
    free(sizes);
    free(idx);
    free(pos);
    return 0;
}
