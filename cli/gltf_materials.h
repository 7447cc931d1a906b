// How the OBJ's materials become glTF materials (the table in docs/cli.md)
// and their map_Kd images: read, checked to be PNG or JPEG, embedded in a
// .glb or referenced from a .gltf by a URI relative to it.
#ifndef CCS_CLI_GLTF_MATERIALS_H
#define CCS_CLI_GLTF_MATERIALS_H

#include <string>
#include <vector>

#include "gltf_writer.h"
#include "obj_materials.h"

namespace ccs_cli {

// The material without its texture.
GltfMaterial gltf_material(const ObjMaterial &m);

// Sets scene.materials (one per entry of `materials`, in order), textures
// and images. An image that cannot be read, is neither PNG nor JPEG, or
// has no texture coordinates to use (`texcoords` false) is skipped with a
// warning ("file:line: warning: ...\n").
void add_materials(const std::vector<ObjMaterial> &materials, bool texcoords, const std::string &output_path,
                   GltfScene &scene, std::string &warnings);

}  // namespace ccs_cli

#endif
