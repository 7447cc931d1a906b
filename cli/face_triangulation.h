// Triangulation of one ptex face in its (u,v) square, given the vertices on
// its four sides and an inner grid. Triangles are counter-clockwise in
// (u,v), i.e. their normal follows S_u x S_v.
#ifndef CCS_CLI_FACE_TRIANGULATION_H
#define CCS_CLI_FACE_TRIANGULATION_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccs_cli {

// Vertex ids (any numbering, e.g. local to the face) of one face. Sides in ptex order, each listed with increasing
// parameter: side[0] (0,0)->(1,0), side[1] (1,0)->(1,1), side[2]
// (0,1)->(1,1), side[3] (0,0)->(0,1); corners appear in both sides that meet
// there. inner holds the (nu-1)*(nv-1) grid vertices at (i/nu, j/nv),
// i = 1..nu-1, j = 1..nv-1, row by row (i fastest).
struct FaceVertices {
    std::vector<uint32_t> side[4];
    std::vector<uint32_t> inner;
    int nu = 1, nv = 1;

    uint32_t grid(int i, int j) const { return inner[static_cast<size_t>((j - 1) * (nu - 1) + (i - 1))]; }
};

// Whether the face is a plain grid (each side has as many segments as the
// inner grid has in its direction); otherwise the inner grid must have
// nu, nv >= 2 and the outer ring is stitched to it.
bool face_is_grid(int r0, int r1, int r2, int r3, int nu, int nv);

// Appends the triangles (3 ids each) of the face.
void triangulate_face(const FaceVertices &f, std::vector<uint32_t> &out);

}  // namespace ccs_cli

#endif
