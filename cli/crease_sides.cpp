#include "crease_sides.h"

#include <algorithm>
#include <unordered_map>
#include <utility>

namespace ccs_cli {

namespace {

uint64_t edge_key(int a, int b)
{
    return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
}

uint32_t find(std::vector<uint32_t> &parent, uint32_t x)
{
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

bool CreaseSides::build(const ccs_obj &obj, const PtexTopology &topo, const std::vector<int> &crease_vertices)
{
    obj_ = &obj;
    topo_ = &topo;
    std::vector<uint64_t> creases;
    for (size_t i = 0; i + 1 < crease_vertices.size(); i += 2)
        creases.push_back(edge_key(crease_vertices[i], crease_vertices[i + 1]));
    std::sort(creases.begin(), creases.end());
    auto is_crease = [&](uint64_t k) { return std::binary_search(creases.begin(), creases.end(), k); };
    curve_split_.assign(topo.curves.size(), 0);
    vertex_split_.assign(static_cast<size_t>(obj.vertex_count), 0);
    bool any = false;
    for (int c = 0; c < topo.original_edge_count; ++c) {
        const Curve &cv = topo.curves[static_cast<size_t>(c)];
        if (!cv.boundary && is_crease(edge_key(cv.start_vertex, cv.end_vertex))) curve_split_[static_cast<size_t>(c)] = any = 1;
    }
    if (!any) return false;
    // Corners of faces sharing a smooth edge lie in one sector at either
    // end of it.
    size_t corners = 0;
    for (int f = 0; f < obj.face_count; ++f) corners += static_cast<size_t>(obj.face_sizes[f]);
    root_.resize(corners);
    for (size_t c = 0; c < corners; ++c) root_[c] = static_cast<uint32_t>(c);
    std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> first;  // edge -> corners at min, max vertex
    std::vector<char> touches(static_cast<size_t>(obj.vertex_count), 0);
    for (int f = 0; f < obj.face_count; ++f) {
        const int at = topo.face_corner_offset[static_cast<size_t>(f)], n = obj.face_sizes[f];
        for (int k = 0; k < n; ++k) {
            const int a = obj.face_vertices[at + k], b = obj.face_vertices[at + (k + 1) % n];
            uint32_t ca = static_cast<uint32_t>(at + k), cb = static_cast<uint32_t>(at + (k + 1) % n);
            if (a > b) std::swap(ca, cb);
            const uint64_t key = edge_key(a, b);
            if (is_crease(key)) {
                touches[static_cast<size_t>(a)] = touches[static_cast<size_t>(b)] = 1;
                continue;
            }
            auto it = first.emplace(key, std::make_pair(ca, cb));
            if (it.second) continue;
            root_[find(root_, ca)] = find(root_, it.first->second.first);
            root_[find(root_, cb)] = find(root_, it.first->second.second);
        }
    }
    std::vector<uint32_t> seen(static_cast<size_t>(obj.vertex_count), UINT32_MAX);
    for (size_t c = 0; c < corners; ++c) {
        const uint32_t r = root_[c] = find(root_, static_cast<uint32_t>(c));
        const size_t v = static_cast<size_t>(obj.face_vertices[c]);
        if (!touches[v]) continue;
        if (seen[v] == UINT32_MAX) seen[v] = r;
        else if (seen[v] != r) vertex_split_[v] = 1;
    }
    return true;
}

uint32_t CreaseSides::sector(int f, int v) const
{
    const int at = topo_->face_corner_offset[static_cast<size_t>(f)], n = obj_->face_sizes[f];
    for (int k = 0; k < n; ++k)
        if (obj_->face_vertices[at + k] == v) return root_[static_cast<size_t>(at + k)];
    return UINT32_MAX;
}

}  // namespace ccs_cli
