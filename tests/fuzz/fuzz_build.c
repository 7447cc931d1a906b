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
 * the coordinates). Then, optionally, creases (fz_read_creases in
 * fuzz_mesh.h). Missing bytes read as 0. */
#include "fuzz_mesh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size, 0};
    fz_mesh_input in;
    if (!fz_read_mesh(&r, size, &in)) return 0;
    fz_read_creases(&r, &in);
    fz_build_and_check(&in.m, in.null_scheme ? NULL : &in.sch, in.tame, in.tame, in.small);
    fz_mesh_input_free(&in);
    return 0;
}
