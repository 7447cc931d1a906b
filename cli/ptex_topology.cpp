#include "ptex_topology.h"

#include <algorithm>

namespace ccs_cli {

namespace {

struct EdgeKey {
    int64_t key;
    int index;
};

int64_t edge_key(int a, int b)
{
    if (a > b) std::swap(a, b);
    return (static_cast<int64_t>(a) << 32) | static_cast<uint32_t>(b);
}

}  // namespace

bool PtexTopology::build(const ccs_obj &obj, std::string &err)
{
    curves.clear();
    faces.clear();
    face_first_ptex.assign(static_cast<size_t>(obj.face_count), 0);
    face_corner_offset.assign(static_cast<size_t>(obj.face_count), 0);

    // Unique edges, in order of first appearance.
    std::vector<EdgeKey> keys;
    size_t corners = 0;
    for (int f = 0; f < obj.face_count; ++f) corners += static_cast<size_t>(obj.face_sizes[f]);
    keys.reserve(corners);
    for (int f = 0, at = 0; f < obj.face_count; at += obj.face_sizes[f], ++f) {
        face_corner_offset[static_cast<size_t>(f)] = at;
        int n = obj.face_sizes[f];
        for (int k = 0; k < n; ++k) {
            int a = obj.face_vertices[at + k], b = obj.face_vertices[at + (k + 1) % n];
            keys.push_back({edge_key(a, b), static_cast<int>(keys.size())});
        }
    }
    std::vector<EdgeKey> sorted = keys;
    std::sort(sorted.begin(), sorted.end(), [](const EdgeKey &x, const EdgeKey &y) {
        return x.key != y.key ? x.key < y.key : x.index < y.index;
    });
    // corner -> edge id, edge ids in order of first corner.
    std::vector<int> corner_edge(keys.size(), -1);
    std::vector<int> first_corner_edge;  // edge id by rank of first corner
    {
        struct Group {
            int first_corner, start, faces;  // faces: 1 (boundary) or 2
        };
        std::vector<Group> groups;
        for (size_t i = 0; i < sorted.size();) {
            size_t j = i;
            while (j < sorted.size() && sorted[j].key == sorted[i].key) ++j;
            // One face: a boundary edge, sampled for that face alone.
            if (j - i > 2) {
                err = "edge (" + std::to_string(sorted[i].key >> 32) + "," +
                      std::to_string(sorted[i].key & 0xffffffff) + ") used by " + std::to_string(j - i) +
                      " faces (the mesh must be manifold)";
                return false;
            }
            groups.push_back({sorted[i].index, static_cast<int>(i), static_cast<int>(j - i)});
            i = j;
        }
        std::sort(groups.begin(), groups.end(),
                  [](const Group &x, const Group &y) { return x.first_corner < y.first_corner; });
        curves.resize(groups.size());
        for (size_t g = 0; g < groups.size(); ++g) {
            size_t s = static_cast<size_t>(groups[g].start);
            for (size_t m = s; m < s + static_cast<size_t>(groups[g].faces); ++m)
                corner_edge[static_cast<size_t>(sorted[m].index)] = static_cast<int>(g);
            int64_t key = sorted[s].key;
            curves[g].start_vertex = static_cast<int>(key >> 32);
            curves[g].end_vertex = static_cast<int>(key & 0xffffffff);
            curves[g].boundary = groups[g].faces == 1;
        }
    }
    original_edge_count = static_cast<int>(curves.size());

    // Edges next to an n-gon carry its midpoint.
    for (int f = 0; f < obj.face_count; ++f) {
        int n = obj.face_sizes[f];
        if (n == 4) continue;
        int at = face_corner_offset[static_cast<size_t>(f)];
        for (int k = 0; k < n; ++k) curves[static_cast<size_t>(corner_edge[static_cast<size_t>(at + k)])].has_mid = true;
    }

    // Side of corner k's outgoing edge (k -> k+1) and incoming edge
    // (k-1 -> k), seen from vertex k.
    auto full_side = [&](int at, int n, int from, int to) {
        // edge between corners `from` and `to` (adjacent), traversed from->to
        PtexSide s;
        int k = (to == (from + 1) % n) ? from : to;  // corner whose outgoing edge it is
        s.curve = corner_edge[static_cast<size_t>(at + k)];
        const Curve &c = curves[static_cast<size_t>(s.curve)];
        s.reversed = obj.face_vertices[at + from] != c.start_vertex;
        return s;
    };

    for (int f = 0; f < obj.face_count; ++f) {
        int n = obj.face_sizes[f];
        int at = face_corner_offset[static_cast<size_t>(f)];
        face_first_ptex[static_cast<size_t>(f)] = static_cast<int>(faces.size());
        if (n == 4) {
            PtexFace p;
            p.base_face = f;
            p.sub_face = 0;
            for (int k = 0; k < 4; ++k) p.corner_vertex[k] = obj.face_vertices[at + k];
            // corners: (0,0)=q0 (1,0)=q1 (1,1)=q2 (0,1)=q3
            p.side[0] = full_side(at, 4, 0, 1);
            p.side[1] = full_side(at, 4, 1, 2);
            p.side[2] = full_side(at, 4, 3, 2);
            p.side[3] = full_side(at, 4, 0, 3);
            faces.push_back(p);
            continue;
        }
        int inner0 = static_cast<int>(curves.size());
        for (int k = 0; k < n; ++k) {
            Curve c;
            c.start_curve = corner_edge[static_cast<size_t>(at + k)];
            c.face = f;
            curves.push_back(c);
        }
        for (int k = 0; k < n; ++k) {
            int prev = (k + n - 1) % n;
            PtexFace p;
            p.base_face = f;
            p.sub_face = k;
            p.corner_vertex[0] = obj.face_vertices[at + k];
            p.corner_vertex[1] = p.corner_vertex[2] = p.corner_vertex[3] = -1;
            // side 0: corner k -> midpoint of edge (k, k+1)
            PtexSide s0;
            s0.curve = corner_edge[static_cast<size_t>(at + k)];
            s0.half = true;
            {
                const Curve &c = curves[static_cast<size_t>(s0.curve)];
                bool from_start = obj.face_vertices[at + k] == c.start_vertex;
                s0.at_end = !from_start;
                s0.reversed = !from_start;
            }
            // side 3: corner k -> midpoint of edge (k-1, k)
            PtexSide s3;
            s3.curve = corner_edge[static_cast<size_t>(at + prev)];
            s3.half = true;
            {
                const Curve &c = curves[static_cast<size_t>(s3.curve)];
                bool from_start = obj.face_vertices[at + k] == c.start_vertex;
                s3.at_end = !from_start;
                s3.reversed = !from_start;
            }
            PtexSide s1, s2;
            s1.curve = inner0 + k;     // midpoint(k,k+1) -> centre
            s2.curve = inner0 + prev;  // midpoint(k-1,k) -> centre
            p.side[0] = s0;
            p.side[1] = s1;
            p.side[2] = s2;
            p.side[3] = s3;
            faces.push_back(p);
        }
    }
    return true;
}

void PtexTopology::side_range(const PtexSide &s, int *first, int *last) const
{
    int r = curves[static_cast<size_t>(s.curve)].rate;
    int lo = 0, hi = r;
    if (s.half) {
        if (s.at_end) lo = r / 2; else hi = r / 2;
    }
    if (s.reversed) { *first = hi; *last = lo; }
    else { *first = lo; *last = hi; }
}

int PtexTopology::side_rate(const PtexSide &s) const
{
    int r = curves[static_cast<size_t>(s.curve)].rate;
    return s.half ? r / 2 : r;
}

}  // namespace ccs_cli
