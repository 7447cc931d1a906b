// glTF 2.0 writer for one indexed triangle mesh: .glb (one file) or .gltf
// plus .bin, chosen by the output name. Attributes are streamed from the
// caller's arrays (gathered through an optional remap), so the writer holds
// no copy of the buffer; every write is checked and the files are renamed
// into place only when complete.
#ifndef CCS_CLI_GLTF_WRITER_H
#define CCS_CLI_GLTF_WRITER_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "atomic_file.h"

namespace ccs_cli {

struct GltfAttribute {
    std::string semantic;             // "POSITION", "NORMAL", "_MEAN_CURVATURE", ...
    int components = 3;               // 1 (SCALAR), 2 (VEC2), 3 (VEC3)
    const float *data = nullptr;      // components floats per source element
    const uint32_t *remap = nullptr;  // vertex i reads element remap[i]; null: i
};

struct GltfMesh {
    std::string name;
    std::string generator;
    std::string asset_extras_json;    // a JSON object, or empty
    size_t vertex_count = 0;
    std::vector<GltfAttribute> attributes;
    const uint32_t *indices = nullptr;
    size_t index_count = 0;
};

class GltfOutput {
public:
    // Checks the name (.glb or .gltf) and creates the temporary files, so an
    // unwritable target fails before any work is done.
    bool open(const std::string &path, std::string &err);
    // Writes everything and renames the files into place.
    bool write(const GltfMesh &mesh, std::string &err);
    // Total bytes written (all files).
    uint64_t bytes_written() const { return bytes_; }
    bool binary() const { return binary_; }

private:
    bool binary_ = true;
    std::string path_, bin_name_;
    AtomicFile main_, bin_;
    uint64_t bytes_ = 0;
};

// Whether `path` ends in .glb or .gltf (case-insensitive).
bool gltf_name_ok(const std::string &path, bool *binary);

// JSON string literal (quoted, escaped).
std::string json_string(const std::string &s);
// A float as a JSON number that parses back to exactly that float.
std::string json_float(float f);

}  // namespace ccs_cli

#endif
