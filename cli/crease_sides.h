// Which side of an infinitely sharp crease a ptex face's points lie on. The
// surface is only C0 along a crease, so the tessellator gives each side its
// own vertices and normals there.
#ifndef CCS_CLI_CREASE_SIDES_H
#define CCS_CLI_CREASE_SIDES_H

#include <cstdint>
#include <vector>

#include "obj_reader.h"
#include "ptex_topology.h"

namespace ccs_cli {

class CreaseSides {
public:
    // crease_vertices: pairs of control vertices (TagPlan). Returns whether
    // anything is split (an interior crease edge).
    bool build(const ccs_obj &obj, const PtexTopology &topo, const std::vector<int> &crease_vertices);
    // Original-edge curve c is a crease between two faces: its inner
    // samples (and midpoint) get a vertex per face.
    bool curve_split(int c) const { return curve_split_[static_cast<size_t>(c)] != 0; }
    // Control vertex v's fan falls into several sectors between sharp
    // edges (not at a dart, where the surface has one tangent plane).
    bool vertex_split(int v) const { return vertex_split_[static_cast<size_t>(v)] != 0; }
    // The sector of input face f's corner at v (a corner id, equal for the
    // faces of one sector).
    uint32_t sector(int f, int v) const;

private:
    const ccs_obj *obj_ = nullptr;
    const PtexTopology *topo_ = nullptr;
    std::vector<char> curve_split_, vertex_split_;
    std::vector<uint32_t> root_;  // corner -> its sector's corner
};

}  // namespace ccs_cli

#endif
