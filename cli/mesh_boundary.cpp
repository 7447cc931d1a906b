#include "mesh_boundary.h"

#include <algorithm>
#include <cstdint>

#include "ccsmooth.h"

namespace ccs_cli {

namespace {

// The undirected edges of every face corner, sorted: equal keys are the
// faces along one edge.
std::vector<uint64_t> sorted_edges(const ccs_obj &obj)
{
    std::vector<uint64_t> keys;
    for (int f = 0, at = 0; f < obj.face_count; at += obj.face_sizes[f], ++f) {
        const int n = obj.face_sizes[f];
        for (int k = 0; k < n; ++k) {
            uint32_t a = static_cast<uint32_t>(obj.face_vertices[at + k]);
            uint32_t b = static_cast<uint32_t>(obj.face_vertices[at + (k + 1) % n]);
            if (a == b) continue;  // a repeated vertex: no edge
            if (a > b) std::swap(a, b);
            keys.push_back(static_cast<uint64_t>(a) << 32 | b);
        }
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}

// Calls f(a, b) for each edge used by one face.
template <class F>
void for_boundary_edges(const std::vector<uint64_t> &keys, F f)
{
    for (size_t i = 0; i < keys.size();) {
        size_t j = i;
        while (j < keys.size() && keys[j] == keys[i]) ++j;
        if (j - i == 1) f(static_cast<int>(keys[i] >> 32), static_cast<int>(keys[i] & 0xffffffffu));
        i = j;
    }
}

}  // namespace

bool MeshBoundary::irregular(int v) const
{
    const size_t i = static_cast<size_t>(v);
    if (faces[i] == 0) return false;
    if (corner[i]) return !(on_boundary[i] && faces[i] == 1);
    if (on_boundary[i]) return faces[i] != 2;
    return faces[i] != 4;
}

MeshBoundary mesh_boundary(const ccs_obj &obj, int boundary, const std::vector<int> &corners)
{
    MeshBoundary m;
    const size_t V = static_cast<size_t>(obj.vertex_count);
    m.faces.assign(V, 0);
    m.on_boundary.assign(V, 0);
    m.tagged.assign(V, 0);
    for (int f = 0, at = 0; f < obj.face_count; at += obj.face_sizes[f], ++f)
        for (int k = 0; k < obj.face_sizes[f]; ++k) ++m.faces[static_cast<size_t>(obj.face_vertices[at + k])];
    for_boundary_edges(sorted_edges(obj), [&](int a, int b) {
        ++m.boundary_edges;
        m.on_boundary[static_cast<size_t>(a)] = m.on_boundary[static_cast<size_t>(b)] = 1;
    });
    for (int v : corners)
        if (v >= 0 && static_cast<size_t>(v) < V) m.tagged[static_cast<size_t>(v)] = 1;
    m.corner = m.tagged;
    if (boundary == ccs_boundary_edge_and_corner)
        for (size_t v = 0; v < V; ++v)
            if (m.on_boundary[v] && m.faces[v] == 1) m.corner[v] = 1;
    return m;
}

long long boundary_edge_count(const ccs_obj &obj)
{
    long long n = 0;
    for_boundary_edges(sorted_edges(obj), [&](int, int) { ++n; });
    return n;
}

}  // namespace ccs_cli
