// The ptex faces of a control mesh as quads whose sides lie on shared edge
// curves, so that a tessellation can sample every shared curve once.
//
// Each original edge (v0 < v1) is a curve sampled at t = i/rate, i = 0..rate,
// from v0 to v1, once for the two faces along it (or the one, on the
// boundary of an open mesh). A quad's side covers a whole edge; a side of an
// n-gon's sub-face covers half of one (the edge's midpoint is then sample
// rate/2, so rate is even). The n inner edges of an n-gon run from the midpoint of
// edge (k, k+1) to the face centre. Ptex sides are numbered
//   0: (0,0)->(1,0)  1: (1,0)->(1,1)  2: (0,1)->(1,1)  3: (0,0)->(0,1)
// and each side refers to a range of samples of its curve.
#ifndef CCS_CLI_PTEX_TOPOLOGY_H
#define CCS_CLI_PTEX_TOPOLOGY_H

#include <cstdint>
#include <string>
#include <vector>

#include "obj_reader.h"

namespace ccs_cli {

struct Curve {
    int start_vertex = -1;  // original edge: v0; inner edge: -1 (midpoint)
    int end_vertex = -1;    // original edge: v1; inner edge: -1 (centre)
    int start_curve = -1;   // inner edge: the original edge whose midpoint starts it
    int face = -1;          // inner edge: its n-gon
    bool has_mid = false;   // original edge next to an n-gon: rate must be even
    bool boundary = false;  // original edge of one face
    int rate = 1;
};

struct PtexSide {
    int curve = -1;
    bool half = false;      // covers half of its curve (n-gon sub-face)
    bool at_end = false;    // the half at the curve's end (samples rate/2..rate)
    bool reversed = false;  // runs from the curve's end towards its start
};

struct PtexFace {
    int base_face = 0;
    int sub_face = 0;       // 0 for quads
    int corner_vertex[4];   // original vertex at each corner, -1 if none
    PtexSide side[4];
};

class PtexTopology {
public:
    // The mesh must already have passed ccs_surface_build (manifold, closed
    // or open); an edge of more than two faces is still refused here.
    bool build(const ccs_obj &obj, std::string &err);

    std::vector<Curve> curves;       // original edges first, then inner edges
    int original_edge_count = 0;
    std::vector<PtexFace> faces;     // ptex order
    std::vector<int> face_first_ptex;  // per input face
    std::vector<int> face_corner_offset;  // per input face into face_vertices

    // Sample range [first, last] of a side on its curve (first may be >
    // last when reversed) for the curve's current rate.
    void side_range(const PtexSide &s, int *first, int *last) const;
    int side_rate(const PtexSide &s) const;
};

}  // namespace ccs_cli

#endif
