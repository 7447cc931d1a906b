// The material and group of each face of an OBJ, from its `usemtl`, `g`,
// `o` and `mtllib` records: a face has the material of the last usemtl
// before it (none before the first) and the group of the last g or o
// before it. The material libraries are read here; whatever is missing or
// wrong in them is a warning, never an error.
#ifndef CCS_CLI_OBJ_MATERIALS_H
#define CCS_CLI_OBJ_MATERIALS_H

#include <string>
#include <vector>

#include "mtl_reader.h"
#include "obj_reader.h"

namespace ccs_cli {

struct ObjMaterial {
    std::string name;      // as usemtl gives it
    bool defined = false;  // found in a .mtl; else a default material
    MtlMaterial mtl;
};

struct ObjParts {
    std::vector<int> face_material;      // per face: into materials; -1: none
    std::vector<int> face_group;         // per face: into groups
    std::vector<ObjMaterial> materials;  // those faces use, in order of first use
    std::vector<std::string> groups;     // names, in order of first use
    std::string warnings;                // "file[:line]: warning: ...\n" lines
};

// `default_group` names the faces before any g or o (and a `g` without a
// name). Relative mtllib paths are taken from the OBJ's folder.
ObjParts read_obj_parts(const ccs_obj &obj, const std::string &obj_path, const std::string &default_group);

}  // namespace ccs_cli

#endif
