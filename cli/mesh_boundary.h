// The boundary of a control mesh, read from its faces alone: the edges used
// by one face, the vertices on them, and which vertices are corners
// (interpolated: V' = V) under a boundary interpolation. Defined for any
// mesh, also a non-manifold one (`info` reports on those too).
#ifndef CCS_CLI_MESH_BOUNDARY_H
#define CCS_CLI_MESH_BOUNDARY_H

#include <vector>

#include "obj_reader.h"

namespace ccs_cli {

struct MeshBoundary {
    std::vector<int> faces;         // per vertex: face corners at it
    std::vector<char> on_boundary;  // per vertex: on an edge of one face
    std::vector<char> tagged;       // per vertex: a `t corner` vertex
    std::vector<char> corner;       // tagged, or (edge-and-corner) on the
                                    // boundary with one face
    long long boundary_edges = 0;

    // A vertex whose patches are not the regular ones of its kind: interior
    // of valence != 4, boundary of faces != 2, corner of faces != 1 or
    // interior (what `curvature` looks at).
    bool irregular(int v) const;
};

// `boundary`: ccs_boundary; `corners`: the tagged corner vertices.
MeshBoundary mesh_boundary(const ccs_obj &obj, int boundary, const std::vector<int> &corners);

// Edges used by exactly one face.
long long boundary_edge_count(const ccs_obj &obj);

}  // namespace ccs_cli

#endif
