// Batched evaluation through ccs_surface_evaluate (samples in, arrays out).
#ifndef CCS_CLI_SURFACE_SAMPLER_H
#define CCS_CLI_SURFACE_SAMPLER_H

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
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

// The same, overlapped with the making of the points: construct with the
// final number of points (arrays are sized then), start() the helper
// threads, publish() from the building thread as points (and their blocks)
// become complete (TessMesh::blocks and explicit_uv must not reallocate
// meanwhile), then finish() in the building thread, which joins the work.
class PointEvaluator {
public:
    PointEvaluator(const ccs_surface *surface, const SampleRequest &req, TessMesh &out, size_t total,
                   const std::function<void(const char *, long long, long long)> &progress);
    // The surface may still be being built: the threads wait for it (a null
    // one fails the evaluation). ptex_faces: the mesh's count, checked
    // against the surface's.
    PointEvaluator(const SurfaceFuture &surface, int ptex_faces, const SampleRequest &req, TessMesh &out,
                   size_t total, const std::function<void(const char *, long long, long long)> &progress);
    ~PointEvaluator();
    PointEvaluator(const PointEvaluator &) = delete;
    PointEvaluator &operator=(const PointEvaluator &) = delete;
    void start();
    void publish(size_t points_ready, size_t blocks_ready);
    bool finish(std::string &err);
    int threads() const { return threads_; }
    // Whether the evaluation has failed (the building thread may stop).
    bool failed() const { return failed_.load(std::memory_order_relaxed); }

private:
    void work(int t, bool report);
    const ccs_surface *wait_surface();
    void fail(size_t batch, const std::string &message);
    bool fix_corners(const ccs_surface *surface, std::string &err);

    SurfaceFuture surface_;
    SampleRequest req_;
    TessMesh &out_;
    size_t total_, batches_ = 0, nblocks_ = 0;
    std::function<void(const char *, long long, long long)> progress_;
    int threads_ = 1;
    std::vector<std::thread> pool_;
    std::atomic<size_t> next_{0}, ready_{0};
    size_t blocks_ready_ = 0;
    std::mutex ready_mutex_;
    std::condition_variable ready_cv_;
    std::atomic<bool> failed_{false};
    std::mutex fail_mutex_;
    size_t fail_batch_ = 0;
    std::string fail_message_;
    std::vector<std::vector<size_t>> corners_;
};

// "ptex face 12 (input face 3): uv_out_of_range: ..." from an evaluation
// error.
std::string evaluation_error(const ccs_surface *surface, const ccs_sample *samples,
                             ccs_status st, const ccs_error &e);

}  // namespace ccs_cli

#endif
