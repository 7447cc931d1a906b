// Paths of the files an OBJ refers to (mtllib, map_Kd): resolved against
// the folder of the file that names them, and reached from the output as
// relative paths (for .gltf image URIs).
#ifndef CCS_CLI_FILE_PATHS_H
#define CCS_CLI_FILE_PATHS_H

#include <cstddef>
#include <string>

namespace ccs_cli {

// The folder part of a path ("." when it has none).
std::string folder_of(const std::string &path);

// `text`, a path as written in a file of `folder`: kept when absolute, else
// taken from the folder; when that names no file and `text` has
// backslashes (files written on Windows), the same with slashes, if that
// names one.
std::string resolve_path(const std::string &folder, const std::string &text);

// The path to `target` from `folder` (both taken from the current folder):
// relative, "../" where needed; absolute when no relative path exists.
std::string relative_path(const std::string &target, const std::string &folder);

// Reads at most `limit` bytes of a file (more: an error); false with err
// "path: reason".
bool read_whole_file(const std::string &path, std::string &bytes, std::string &err,
                     size_t limit = size_t(1) << 30);

}  // namespace ccs_cli

#endif
