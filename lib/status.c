/* Names of the status codes. */
#include "ccs_internal.h"

const char *ccs_status_string(ccs_status status)
{
    static const char *const names[ccs_status_count_] = {
        "ok", "ok_corner", "invalid_argument", "invalid_scheme",
        "valence_too_high", "invalid_valence", "no_static_table",
        "table_failed", "workspace_too_small", "uv_out_of_range",
        "face_out_of_range", "index_out_of_range", "face_too_small",
        "face_too_large", "repeated_vertex", "non_manifold_edge",
        "inconsistent_orientation", "non_manifold_vertex",
        "boundary_not_supported", "non_finite_coordinate", "mesh_too_large",
        "invalid_crease", "semi_sharp_not_supported",
    };
    if ((unsigned)status >= (unsigned)ccs_status_count_)
        return "unknown";
    return names[status];
}
