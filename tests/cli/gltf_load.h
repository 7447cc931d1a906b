// Reads a .glb/.gltf written by the tool back through tinygltf (an
// independent reader), into flat arrays.
#ifndef CCS_GLTF_LOAD_H
#define CCS_GLTF_LOAD_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace clitest {

struct GltfData {
    std::map<std::string, std::vector<float>> attributes;  // by semantic
    std::map<std::string, int> components;
    std::vector<uint32_t> indices;
    int index_component_type = 0;  // 5123 or 5125
    std::string asset_extras_json;  // serialised asset.extras
    size_t vertex_count = 0;
    bool has(const std::string &s) const { return attributes.count(s) != 0; }
    const std::vector<float> &operator[](const std::string &s) const { return attributes.at(s); }
};

// false with a message in err when tinygltf rejects the file or its layout is
// not the expected one (one mesh, one triangle primitive, float attributes).
bool load_gltf(const std::string &path, GltfData &out, std::string &err);

}  // namespace clitest

#endif
