// Batched evaluation through ccs_surface_evaluate (samples in, arrays out).
#ifndef CCS_CLI_SURFACE_SAMPLER_H
#define CCS_CLI_SURFACE_SAMPLER_H

#include <functional>
#include <string>
#include <vector>

#include "ccsmooth.h"
#include "tessellator.h"

namespace ccs_cli {

struct SampleRequest {
    bool curvature = false;
    TessSink *sink = nullptr;  // positions and normals go here, not to out
    int threads = 0;  // evaluation threads; 0: automatic (see eval_threads)
};

// Threads used for `count` samples when `requested` were asked for (0:
// the hardware's count, at most 8; 1 below 65536 samples).
int eval_threads(int requested, size_t count);

// Positions only, in double (xyz per sample).
bool evaluate_positions(const ccs_surface *surface, const ccs_sample *samples, size_t count,
                        double *P, std::string &err);

// Fills out.position, out.normal (and the curvature arrays) for the
// points out.samples() lists, in batches of a few thousand spread over
// req.threads threads (each sample is evaluated independently, so the
// result does not depend on the thread count). Where a sample sits at an extraordinary vertex
// (derivatives 0, curvature undefined) its curvature is taken a little
// inside its face, at distance kCornerOffset in u and v.
bool evaluate_points(const ccs_surface *surface, const SampleRequest &req, TessMesh &out,
                     const std::function<void(const char *, long long, long long)> &progress,
                     std::string &err);

constexpr double kCornerOffset = 1.0 / 1024;

// "ptex face 12 (input face 3): uv_out_of_range: ..." from an evaluation
// error.
std::string evaluation_error(const ccs_surface *surface, const ccs_sample *samples,
                             ccs_status st, const ccs_error &e);

}  // namespace ccs_cli

#endif
