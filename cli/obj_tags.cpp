#include "obj_tags.h"

namespace ccs_cli {

const char *boundary_name(int mode)
{
    return mode == ccs_boundary_edge_only ? "edge-only" : "edge-and-corner";
}

namespace {

// OpenSubdiv's values of `t interpolateboundary` (regression shapes,
// far_utils.h): 0 none, 1 edge-and-corner, 2 edge-only.
std::string tag_value_name(int v)
{
    if (v == 1) return "1 (edge-and-corner)";
    if (v == 2) return "2 (edge-only)";
    if (v == 0) return "0 (none, not supported)";
    return std::to_string(v) + " (not a boundary interpolation)";
}

// "1 corner tag vertex has" / "3 corner tag vertices have".
std::string corner_count_phrase(int n)
{
    return std::to_string(n) + (n == 1 ? " corner tag vertex has" : " corner tag vertices have");
}

}  // namespace

TagPlan plan_tags(const ccs_obj &obj, const std::string &path, const BoundaryChoice &flag, bool open)
{
    TagPlan p;
    const int tag = obj.interpolate_boundary;
    const std::string tag_at = path + ":" + std::to_string(obj.interpolate_boundary_line);
    const int tag_mode = tag == 1 ? ccs_boundary_edge_and_corner : tag == 2 ? ccs_boundary_edge_only : -1;
    if (flag.given) {
        p.boundary = flag.mode;
        p.boundary_source = "--boundary";
        if (open && tag >= 0 && tag_mode != flag.mode)
            p.warnings += tag_at + ": warning: --boundary " + boundary_name(flag.mode) +
                          " overrides t interpolateboundary " + tag_value_name(tag) + "\n";
    } else if (tag >= 0 && tag_mode >= 0) {
        p.boundary = tag_mode;
        p.boundary_source = "t interpolateboundary " + std::to_string(tag) + " at " + tag_at;
    } else if (tag >= 0 && open) {
        p.boundary_source = "t interpolateboundary " + std::to_string(tag) + " at " + tag_at;
        p.error = tag_at + ": t interpolateboundary " +
                  (tag == 0 ? std::string("0 (none) is not supported")
                            : std::to_string(tag) + " is not a boundary interpolation") +
                  ": open meshes are interpolated as 1 (edge-and-corner) or 2 (edge-only); choose one with "
                  "--boundary edge-and-corner|edge-only";
    } else if (tag >= 0) {
        p.boundary_source = "default (t interpolateboundary " + std::to_string(tag) + " at " + tag_at +
                            ": no boundary, no effect)";
    } else {
        p.boundary_source = "default";
    }

    // Corners: OpenSubdiv takes sharpness >= 10 as infinite; semi-sharp ones
    // (0 < s < 10) are rounded up, sharpness 0 is smooth (no corner).
    for (int i = 0; i < obj.corner_count; ++i) {
        double s = obj.corner_sharpness ? obj.corner_sharpness[i] : 10.0;
        if (!(s > 0)) {
            ++p.smooth;
            continue;
        }
        if (s < 10) ++p.semi_sharp;
        p.corners.push_back(obj.corner_vertices[i]);
    }
    if (p.semi_sharp || p.smooth) {
        std::string w = path + ": warning: ";
        if (p.semi_sharp)
            w += corner_count_phrase(p.semi_sharp) + " sharpness below 10: taken as infinitely sharp "
                 "(semi-sharp corners are not supported)";
        if (p.semi_sharp && p.smooth) w += "; ";
        if (p.smooth) w += corner_count_phrase(p.smooth) + " sharpness 0: ignored (smooth)";
        p.warnings += w + "\n";
    }

    // Everything else the reader met and nothing honours.
    std::string &ignored = p.ignored;
    for (const char *s = obj.ignored_tags; *s; ++s) ignored += *s == ',' ? std::string(", ") : std::string(1, *s);
    if (obj.hole_count > 0) ignored += (ignored.empty() ? "" : ", ") + std::string("hole");
    if (!ignored.empty())
        p.warnings += path + ": warning: tags ignored (not supported yet): " + ignored + "\n";
    return p;
}

}  // namespace ccs_cli
