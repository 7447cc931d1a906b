// Wavefront .mtl reader: the statements the glTF materials are made from
// (newmtl, Kd, Ks, Ns, Ke, d, Tr, Pr, Pm, map_Kd); others are ignored. A
// bad line is a warning naming the file and line, and is skipped; nothing
// in a .mtl is an error.
#ifndef CCS_CLI_MTL_READER_H
#define CCS_CLI_MTL_READER_H

#include <string>
#include <vector>

namespace ccs_cli {

struct MtlMaterial {
    std::string name;
    std::string file;  // the .mtl
    int line = 0;      // of its newmtl
    // Values as given, in [0, 1] (out of range: clamped, with a warning)
    // except ns (>= 0); has_*: the statement was there.
    bool has_kd = false, has_ks = false, has_ke = false, has_ns = false;
    bool has_d = false, has_tr = false, has_pr = false, has_pm = false;
    double kd[3] = {1, 1, 1}, ks[3] = {0, 0, 0}, ke[3] = {0, 0, 0};
    double ns = 0, d = 1, tr = 0, pr = 1, pm = 0;
    // map_Kd: the image, resolved against the .mtl's folder; empty: none.
    std::string map_kd;
    int map_kd_line = 0;
    bool map_kd_clamp = false;  // -clamp on
};

// Parses .mtl text; `path` names it in warnings and its folder resolves
// map_Kd. Appends the materials it defines (a name defined again keeps its
// first definition) and warnings, "path:line: warning: reason\n".
void parse_mtl(const std::string &text, const std::string &path, std::vector<MtlMaterial> &materials,
               std::string &warnings);

// Reads and parses a file; false (nothing added) when it cannot be read,
// with err "path: reason".
bool load_mtl(const std::string &path, std::vector<MtlMaterial> &materials, std::string &warnings,
              std::string &err);

}  // namespace ccs_cli

#endif
