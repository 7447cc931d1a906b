#include "mesh_parts.h"

#include <algorithm>
#include <map>

namespace ccs_cli {

namespace {

int group_of(const ObjParts &parts, GroupMode mode, size_t face)
{
    return mode == GroupMode::none ? 0 : parts.face_group[face];
}

std::string mesh_name(const ObjParts &parts, GroupMode mode, int group, const std::string &name)
{
    return mode == GroupMode::none ? name : parts.groups[static_cast<size_t>(group)];
}

}  // namespace

bool parse_group_mode(const std::string &s, GroupMode *mode)
{
    if (s == "none") *mode = GroupMode::none;
    else if (s == "meshes") *mode = GroupMode::meshes;
    else if (s == "nodes") *mode = GroupMode::nodes;
    else return false;
    return true;
}

bool single_primitive(const ObjParts &parts, GroupMode mode, const std::string &name, GltfScene &scene)
{
    const size_t n = parts.face_material.size();
    for (size_t f = 1; f < n; ++f)
        if (parts.face_material[f] != parts.face_material[0] || group_of(parts, mode, f) != group_of(parts, mode, 0))
            return false;
    scene.meshes.clear();
    scene.nested = mode == GroupMode::nodes;
    const int material = n ? parts.face_material[0] : -1;
    if (n == 0 || (mode == GroupMode::none && material < 0)) return true;  // the plain output
    GltfMeshEntry m;
    m.name = mesh_name(parts, mode, group_of(parts, mode, 0), name);
    m.primitives.push_back({0, 0, material});
    scene.meshes.push_back(m);
    return true;
}

void split_primitives(const ObjParts &parts, GroupMode mode, const std::string &name,
                      const std::vector<int> &ptex_base_face, const std::vector<size_t> &ptex_index_end,
                      std::vector<uint32_t> &indices, GltfScene &scene)
{
    // Primitives by (group, material), numbered in order of first use.
    std::map<std::pair<int, int>, size_t> index_of;
    std::vector<std::pair<int, int>> keys;
    std::vector<size_t> face_prim(ptex_base_face.size()), count;
    size_t start = 0;
    for (size_t q = 0; q < ptex_base_face.size(); start = ptex_index_end[q], ++q) {
        const size_t f = static_cast<size_t>(ptex_base_face[q]);
        const std::pair<int, int> key(group_of(parts, mode, f), parts.face_material[f]);
        auto it = index_of.find(key);
        if (it == index_of.end()) {
            it = index_of.emplace(key, keys.size()).first;
            keys.push_back(key);
            count.push_back(0);
        }
        face_prim[q] = it->second;
        count[it->second] += ptex_index_end[q] - start;
    }
    // Meshes in order of their groups' first use, each with its primitives
    // in order; the index array follows the same order.
    std::vector<int> group_order;
    std::vector<std::vector<size_t>> group_prims(std::max<size_t>(parts.groups.size(), 1));
    for (size_t p = 0; p < keys.size(); ++p) {
        std::vector<size_t> &gp = group_prims[static_cast<size_t>(keys[p].first)];
        if (gp.empty()) group_order.push_back(keys[p].first);
        gp.push_back(p);
    }
    std::vector<size_t> first(keys.size());
    size_t at = 0;
    scene.meshes.clear();
    scene.nested = mode == GroupMode::nodes;
    for (int g : group_order) {
        GltfMeshEntry m;
        m.name = mesh_name(parts, mode, g, name);
        for (size_t p : group_prims[static_cast<size_t>(g)]) {
            if (count[p] == 0) continue;
            first[p] = at;
            m.primitives.push_back({at, count[p], keys[p].second});
            at += count[p];
        }
        if (!m.primitives.empty()) scene.meshes.push_back(m);
    }
    std::vector<uint32_t> out(indices.size());
    start = 0;
    for (size_t q = 0; q < ptex_base_face.size(); start = ptex_index_end[q], ++q) {
        size_t &dst = first[face_prim[q]];
        std::copy(indices.begin() + static_cast<std::ptrdiff_t>(start),
                  indices.begin() + static_cast<std::ptrdiff_t>(ptex_index_end[q]),
                  out.begin() + static_cast<std::ptrdiff_t>(dst));
        dst += ptex_index_end[q] - start;
    }
    indices.swap(out);
}

}  // namespace ccs_cli
