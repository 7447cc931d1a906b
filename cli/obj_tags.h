// How the tool honours an OBJ's OpenSubdiv tags: the boundary interpolation
// (--boundary, else `t interpolateboundary`, else edge-and-corner), the
// vertex sharpness (`t corner`) and edge sharpness (`t crease`), passed on
// to the library as in the file (OpenSubdiv's reading: negative is 0,
// 10 or more infinitely sharp, in between semi-sharp), the creasing method
// (`t creasemethod`), and a warning line for each thing it does not honour.
#ifndef CCS_CLI_OBJ_TAGS_H
#define CCS_CLI_OBJ_TAGS_H

#include <string>
#include <vector>

#include "ccsmooth.h"
#include "obj_reader.h"
#include "uv_surface.h"

namespace ccs_cli {

// --boundary as given on the command line; given = false: the OBJ decides.
struct BoundaryChoice {
    bool given = false;
    int mode = ccs_boundary_edge_and_corner;  // ccs_boundary
};

// "edge-and-corner" or "edge-only".
const char *boundary_name(int mode);

struct TagPlan {
    int boundary = ccs_boundary_edge_and_corner;  // ccs_boundary in effect
    std::string boundary_source;  // "default", "--boundary" or
                                  // "t interpolateboundary at FILE:LINE"
    // Non-empty when the mesh cannot be built as tagged ("FILE:LINE:
    // reason"): an open mesh, `t interpolateboundary` 0 (none) or an unknown
    // value, and no --boundary.
    std::string error;
    // Vertex sharpness, in OpenSubdiv's reading of `t corner`: one value
    // per vertex (a later tag replaces an earlier one), negative read as 0.
    std::vector<int> corners;  // sharpness >= 10: infinitely sharp (corner_vertices)
    std::vector<int> sharp_vertices;       // 0 < sharpness < 10: semi-sharp,
    std::vector<double> vertex_sharpness;  // as in the file (sharp_vertices)
    int semi_sharp = 0;        // = sharp_vertices.size()
    double semi_sharp_max = 0; // the largest of them (0: none)
    int smooth = 0;            // corner tag vertices left at sharpness <= 0 (no effect)
    int corner_repeated = 0;   // corner tags replaced by a later tag of their vertex
    // Creases for the library, in OpenSubdiv's reading of the tags: pairs
    // that are edges of the mesh, one entry per edge (a later tag replaces
    // an earlier one), sharpness > 0 (negative reads as 0), as in the file:
    // semi-sharp (0 < s < 10) or infinitely sharp (s >= 10).
    std::vector<int> crease_vertices;      // 2 per crease
    std::vector<double> crease_sharpness;  // > 0
    std::vector<int> crease_lines;         // the tag that set each
    int crease_pairs = 0;       // pairs in the file's crease tags
    int crease_semi_sharp = 0;  // crease edges below 10
    double crease_semi_sharp_max = 0;  // the largest of them (0: none)
    int crease_repeated = 0;    // pairs replaced by a later tag
    int crease_smooth = 0;      // edges left at sharpness 0: dropped
    int crease_not_edges = 0;   // pairs that are no edge: ignored
    int crease_method = ccs_crease_uniform;  // passed on; matters for
                                             // semi-sharp values only
    std::string crease_method_source;  // "default" or "t creasemethod at FILE:LINE"
    std::string ignored;       // names of the tags ignored, ", "-separated
    std::string warnings;      // "FILE[:LINE]: warning: ...\n" lines
};

// `open`: the mesh has boundary edges (on a closed one the boundary tag has
// no effect and is not checked).
TagPlan plan_tags(const ccs_obj &obj, const std::string &path, const BoundaryChoice &flag, bool open);

// The infinitely sharp creases' vertex pairs (sharpness >= 10): where the
// surface is only C0 and the tessellator splits vertices by side. A
// semi-sharp crease is smooth in the limit (tangent continuous).
std::vector<int> infinite_crease_vertices(const TagPlan &p);
// The plan's creases, semi-sharp vertices and crease method for the UV
// surface (cli/uv_surface.h); points into p.
UvCreases uv_creases(const TagPlan &p);

}  // namespace ccs_cli

#endif
