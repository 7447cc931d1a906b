// The tessellation cut into glTF primitives, one per material, and meshes,
// one per OBJ group or one for all: the triangles of each primitive are
// made contiguous in the index array; the vertices stay shared, so the
// surface is still one watertight mesh.
#ifndef CCS_CLI_MESH_PARTS_H
#define CCS_CLI_MESH_PARTS_H

#include <cstdint>
#include <string>
#include <vector>

#include "gltf_writer.h"
#include "obj_materials.h"

namespace ccs_cli {

// --groups: `o`/`g` ignored (one mesh); a mesh per group, each placed by a
// node of its name at the scene's root; or those nodes as children of one
// node named after the input.
enum class GroupMode { none, meshes, nodes };

// "none", "meshes" or "nodes" -> mode; false for anything else.
bool parse_group_mode(const std::string &s, GroupMode *mode);

// Whether all faces fall into one primitive: then `scene` gets its one mesh
// (or none for the plain output), whose primitive is to span all indices
// once they are known (the streaming writer sets it itself), and nothing
// needs reordering, so the mesh may be streamed.
bool single_primitive(const ObjParts &parts, GroupMode mode, const std::string &name, GltfScene &scene);

// Sets scene.meshes and reorders `indices` (the triangles of ptex face q
// end at ptex_index_end[q] and come from input face ptex_base_face[q]).
// Primitives and meshes are in order of first appearance.
void split_primitives(const ObjParts &parts, GroupMode mode, const std::string &name,
                      const std::vector<int> &ptex_base_face, const std::vector<size_t> &ptex_index_end,
                      std::vector<uint32_t> &indices, GltfScene &scene);

}  // namespace ccs_cli

#endif
