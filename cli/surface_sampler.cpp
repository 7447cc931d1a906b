#include "surface_sampler.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>

#include "curvature.h"

namespace ccs_cli {

namespace {
constexpr size_t kBatch = 4096;
}

std::string evaluation_error(const ccs_surface *surface, const ccs_sample *samples,
                             ccs_status st, const ccs_error &e)
{
    std::string s = std::string("evaluation failed: ") + ccs_status_string(st);
    if (e.sample >= 0) {
        const ccs_sample &x = samples[e.sample];
        s += " at ptex face " + std::to_string(x.face) + " (input face " +
             std::to_string(ccs_surface_ptex_base_face(surface, x.face)) + ")";
    }
    if (e.message[0]) s += std::string(": ") + std::string(e.message, strnlen(e.message, sizeof e.message));
    return s;
}

bool evaluate_positions(const ccs_surface *surface, const ccs_sample *samples, size_t count,
                        double *P, std::string &err)
{
    for (size_t at = 0; at < count; at += kBatch) {
        size_t n = std::min(kBatch, count - at);
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.P = P + 3 * at;
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
        ccs_status st = ccs_surface_evaluate(surface, samples + at, n, &o, &e);
        if (!CCS_SUCCEEDED(st)) {
            err = evaluation_error(surface, samples + at, st, e);
            return false;
        }
    }
    return true;
}

int eval_threads(int requested, size_t count)
{
    int t = requested;
    if (t <= 0) {
        unsigned hw = std::thread::hardware_concurrency();
        t = hw == 0 ? 1 : static_cast<int>(std::min(hw, 8u));
        if (count < 65536) t = 1;
    }
    const size_t batches = (count + kBatch - 1) / kBatch;
    if (static_cast<size_t>(t) > batches) t = static_cast<int>(std::max<size_t>(batches, 1));
    return std::max(t, 1);
}

namespace {

// One batch: samples [at, at + n) evaluated into `out`; corners (where the
// curvature is taken nearby) appended to `corners`.
struct BatchBuffers {
    std::vector<ccs_sample> S;
    std::vector<double> P, N, D;
    std::vector<float> Pf, Nf;  // streaming
    std::vector<unsigned char> flags;
    std::vector<size_t> grid_index;  // grid blocks: each point's grid index
    BatchBuffers() : S(kBatch), P(3 * kBatch), N(3 * kBatch), D(15 * kBatch), flags(kBatch) {}
};

ccs_status eval_batch(const ccs_surface *surface, size_t at, size_t n, const SampleRequest &req, TessMesh &out,
                      BatchBuffers &b, std::vector<size_t> &corners, ccs_error &e)
{
    ccs_outputs o;
    std::memset(&o, 0, sizeof o);
    o.P = b.P.data();
    o.N = b.N.data();
    o.flags = b.flags.data();
    if (req.curvature) {
        o.Su = b.D.data();
        o.Sv = b.D.data() + 3 * kBatch;
        o.Suu = b.D.data() + 6 * kBatch;
        o.Suv = b.D.data() + 9 * kBatch;
        o.Svv = b.D.data() + 12 * kBatch;
    }
    std::memset(&e, 0, sizeof e);
    e.sample = -1;
    ccs_status st = ccs_surface_evaluate(surface, b.S.data(), n, &o, &e);
    if (!CCS_SUCCEEDED(st)) return st;
    if (req.sink) {
        b.Pf.resize(3 * kBatch);
        b.Nf.resize(3 * kBatch);
    }
    float *pos = req.sink ? b.Pf.data() : &out.position[3 * at], *nrm = req.sink ? b.Nf.data() : &out.normal[3 * at];
    for (size_t i = 0; i < 3 * n; ++i) {
        pos[i] = static_cast<float>(b.P[i]);
        nrm[i] = static_cast<float>(b.N[i]);
    }
    if (req.sink && !req.sink->points(at, n, pos, nrm)) {
        std::strncpy(e.message, "writing the output failed", sizeof e.message - 1);
        return ccs_status_invalid_argument;  // reported through e.message
    }
    if (req.curvature)
        for (size_t i = 0; i < n; ++i) {
            if (b.flags[i] & CCS_FLAG_CORNER) {
                corners.push_back(at + i);
                continue;
            }
            Curvature k = curvature_from_derivatives(&o.Su[3 * i], &o.Sv[3 * i], &o.Suu[3 * i], &o.Suv[3 * i],
                                                     &o.Svv[3 * i], &b.N[3 * i]);
            out.mean_curvature[at + i] = static_cast<float>(k.mean);
            out.gaussian_curvature[at + i] = static_cast<float>(k.gaussian);
        }
    return st;
}

// Largest inner grid evaluated through ccs_surface_evaluate_grid (its
// (res+1)^2 scratch per thread: 1.6 MB of positions and normals at 256).
constexpr int kGridMax = 256;

bool grid_block(const PointBlock &blk)
{
    return blk.nu == blk.nv && blk.nu >= 2 && blk.nu <= kGridMax && (blk.nu & (blk.nu - 1)) == 0;
}

struct GridBuffers {
    std::vector<double> P, N, D;
    std::vector<unsigned char> flags;
    std::vector<ccs_sample> S;
};

// A block whose inner grid is a power-of-two square: the ptex face on that
// grid in one call (regular patches share their basis rows), its points
// picked from it (side points too, where they lie on the grid; others, as
// on adaptive sides, one by one).
ccs_status eval_grid_block(const ccs_surface *surface, const PointBlock &blk, const double *xuv,
                           const SampleRequest &req, TessMesh &out, GridBuffers &g, BatchBuffers &b,
                           std::vector<size_t> &corners, ccs_error &e, float *pos, float *nrm)
{
    const int res = blk.nu;
    const size_t G = static_cast<size_t>(res + 1) * static_cast<size_t>(res + 1);
    g.P.resize(3 * G);
    g.N.resize(3 * G);
    g.flags.resize(G);
    ccs_outputs o;
    std::memset(&o, 0, sizeof o);
    o.P = g.P.data();
    o.N = g.N.data();
    o.flags = g.flags.data();
    if (req.curvature) {
        g.D.resize(15 * G);
        o.Su = g.D.data();
        o.Sv = g.D.data() + 3 * G;
        o.Suu = g.D.data() + 6 * G;
        o.Suv = g.D.data() + 9 * G;
        o.Svv = g.D.data() + 12 * G;
    }
    std::memset(&e, 0, sizeof e);
    e.sample = -1;
    ccs_status st = ccs_surface_evaluate_grid(surface, blk.face, res, &o, &e);
    if (!CCS_SUCCEEDED(st)) {
        g.S.assign(1, ccs_sample{blk.face, 0.0, 0.0});
        e.sample = 0;
        return st;
    }
    const size_t inner = static_cast<size_t>(res - 1) * static_cast<size_t>(res - 1);
    const size_t n = blk.explicit_count + inner;
    // Grid index of each of the block's points, or G where a side point is
    // off the grid.
    b.S.resize(std::max(b.S.size(), n));
    std::vector<size_t> &at = b.grid_index;
    at.resize(n);
    size_t off_grid = 0;
    for (size_t k = 0; k < blk.explicit_count; ++k) {
        double u = xuv[2 * (blk.explicit_first + k)], v = xuv[2 * (blk.explicit_first + k) + 1];
        double iu = u * res, iv = v * res;
        if (iu == static_cast<double>(static_cast<int>(iu)) && iv == static_cast<double>(static_cast<int>(iv)))
            at[k] = static_cast<size_t>(iv) * static_cast<size_t>(res + 1) + static_cast<size_t>(iu);
        else {
            at[k] = G;
            b.S[off_grid++] = ccs_sample{blk.face, u, v};
        }
    }
    for (size_t q = 0; q < inner && req.curvature; ++q) {
        size_t i = q % static_cast<size_t>(res - 1) + 1, j = q / static_cast<size_t>(res - 1) + 1;
        at[blk.explicit_count + q] = j * static_cast<size_t>(res + 1) + i;
    }
    // Off-grid side points (adaptive sides): evaluated one batch at a time.
    std::vector<double> &xP = b.P, &xN = b.N, &xD = b.D;
    std::vector<unsigned char> &xf = b.flags;
    if (off_grid) {
        xP.resize(3 * off_grid);
        xN.resize(3 * off_grid);
        xf.resize(off_grid);
        xD.resize(15 * off_grid);
        ccs_outputs x;
        std::memset(&x, 0, sizeof x);
        x.P = xP.data();
        x.N = xN.data();
        x.flags = xf.data();
        if (req.curvature) {
            x.Su = xD.data();
            x.Sv = xD.data() + 3 * off_grid;
            x.Suu = xD.data() + 6 * off_grid;
            x.Suv = xD.data() + 9 * off_grid;
            x.Svv = xD.data() + 12 * off_grid;
        }
        st = ccs_surface_evaluate(surface, b.S.data(), off_grid, &x, &e);
        if (!CCS_SUCCEEDED(st)) return st;
    }
    const size_t first = blk.first;
    size_t xi = 0;
    // Without curvature the inner grid converts row by row (contiguous,
    // vectorised); the side points below go one by one.
    const size_t nk = req.curvature ? n : blk.explicit_count;
    if (!req.curvature) {
        const size_t w = static_cast<size_t>(res - 1);
        for (size_t j = 1; j < static_cast<size_t>(res); ++j) {
            const size_t src = 3 * (j * static_cast<size_t>(res + 1) + 1), dst = 3 * (blk.explicit_count + (j - 1) * w);
            const double *gp = &g.P[src], *gn = &g.N[src];
            float *fp = pos + dst, *fn = nrm + dst;
            for (size_t c = 0; c < 3 * w; ++c) {
                fp[c] = static_cast<float>(gp[c]);
                fn[c] = static_cast<float>(gn[c]);
            }
        }
    }
    for (size_t k = 0; k < nk; ++k) {
        const double *p, *nn, *d[5];
        unsigned char fl;
        size_t stride;
        if (at[k] < G) {
            p = &g.P[3 * at[k]];
            nn = &g.N[3 * at[k]];
            fl = g.flags[at[k]];
            stride = 3 * G;
            if (req.curvature)
                for (int c = 0; c < 5; ++c) d[c] = &g.D[c * stride + 3 * at[k]];
        } else {
            p = &xP[3 * xi];
            nn = &xN[3 * xi];
            fl = xf[xi];
            stride = 3 * off_grid;
            if (req.curvature)
                for (int c = 0; c < 5; ++c) d[c] = &xD[c * stride + 3 * xi];
            ++xi;
        }
        for (int c = 0; c < 3; ++c) {
            pos[3 * k + c] = static_cast<float>(p[c]);
            nrm[3 * k + c] = static_cast<float>(nn[c]);
        }
        if (req.curvature) {
            if (fl & CCS_FLAG_CORNER) {
                corners.push_back(first + k);
            } else {
                Curvature cv = curvature_from_derivatives(d[0], d[1], d[2], d[3], d[4], nn);
                out.mean_curvature[first + k] = static_cast<float>(cv.mean);
                out.gaussian_curvature[first + k] = static_cast<float>(cv.gaussian);
            }
        }
    }
    return ccs_status_ok;
}

// Points of a block (explicit side points, then the inner grid).
size_t block_points(const PointBlock &blk)
{
    return blk.explicit_count + static_cast<size_t>(blk.nu - 1) * static_cast<size_t>(blk.nv - 1);
}

// Blocks per work item: consecutive blocks give one contiguous range of
// points, handed to a streaming sink in one write (fewer, larger writes:
// two threads writing one file contend for its lock).
constexpr size_t kGroup = 64;

}  // namespace

PointEvaluator::PointEvaluator(const ccs_surface *surface, const SampleRequest &req, TessMesh &out, size_t total,
                               const std::function<void(const char *, long long, long long)> &progress)
    : PointEvaluator(ready_surface(surface), ccs_surface_ptex_face_count(surface), req, out, total, progress)
{
}

PointEvaluator::PointEvaluator(const SurfaceFuture &surface, int ptex_faces, const SampleRequest &req, TessMesh &out,
                               size_t total, const std::function<void(const char *, long long, long long)> &progress)
    : surface_(surface), req_(req), out_(out), total_(total), progress_(progress)
{
    if (!req.sink) {
        out.position.resize(3 * total);
        out.normal.resize(3 * total);
    }
    if (req.curvature) {
        out.mean_curvature.resize(total);
        out.gaussian_curvature.resize(total);
    }
    // Work items: groups of kGroup blocks (a block is a ptex face's points).
    nblocks_ = static_cast<size_t>(ptex_faces);
    batches_ = (nblocks_ + kGroup - 1) / kGroup;
    threads_ = eval_threads(req.threads, total);
    fail_batch_ = batches_;
    corners_.resize(static_cast<size_t>(threads_));
}

// The surface once built (each thread through its own copy of the future),
// or null after failing the evaluation.
const ccs_surface *PointEvaluator::wait_surface()
{
    SurfaceFuture f = surface_;
    const ccs_surface *s = f.get();
    std::string why;
    if (!surface_usable(s, static_cast<int>(nblocks_), why)) {
        fail(0, why);
        return nullptr;
    }
    return s;
}

// Records the failure of work item `batch` (the earliest one's message is
// kept, so the report does not depend on the threads) and stops the rest.
void PointEvaluator::fail(size_t batch, const std::string &message)
{
    {
        std::lock_guard<std::mutex> lock(fail_mutex_);
        if (batch < fail_batch_ || fail_message_.empty()) {
            fail_batch_ = batch;
            fail_message_ = message;
        }
        failed_ = true;
    }
    // Through the mutex the waiters check failed_ under, so that none can
    // miss the wake-up between its check and its wait.
    {
        std::lock_guard<std::mutex> lock(ready_mutex_);
    }
    ready_cv_.notify_all();
}

PointEvaluator::~PointEvaluator()
{
    if (!pool_.empty()) {
        failed_ = true;
        publish(total_, out_.blocks.size());
        for (std::thread &th : pool_) th.join();
    }
}

void PointEvaluator::start()
{
    try {
        for (int t = 1; t < threads_; ++t) pool_.emplace_back(&PointEvaluator::work, this, t, false);
    } catch (const std::system_error &) {
        // No more threads: the ones started and the caller do the work.
    }
}

void PointEvaluator::publish(size_t points_ready, size_t blocks_ready)
{
    {
        std::lock_guard<std::mutex> lock(ready_mutex_);
        blocks_ready_ = blocks_ready;
        ready_.store(points_ready, std::memory_order_release);
    }
    ready_cv_.notify_all();
}

void PointEvaluator::work(int t, bool report)
{
    BatchBuffers b;
    GridBuffers g;
    ccs_error e;
    std::vector<float> gp, gn;  // a group's points, when streaming
    const ccs_surface *const surface = wait_surface();
    if (!surface) return;
    const long long total_faces = static_cast<long long>(nblocks_);
    std::vector<size_t> &corners = corners_[static_cast<size_t>(t)];
    for (;;) {
        if (failed_.load(std::memory_order_relaxed)) return;
        size_t k = next_.fetch_add(1);
        if (k >= batches_) return;
        const size_t b0 = k * kGroup, b1 = std::min(b0 + kGroup, nblocks_);
        // Wait for the builder to have made these blocks.
        size_t nblocks;
        {
            std::unique_lock<std::mutex> lock(ready_mutex_);
            ready_cv_.wait(lock, [&] { return blocks_ready_ >= b1 || failed_; });
            nblocks = blocks_ready_;
        }
        if (failed_) return;
        // The blocks never move (reserved before the first was published),
        // but the builder appends to the vector meanwhile: read them through
        // its data pointer, never through size-checked operator[].
        const PointBlock *const blocks = out_.blocks.data();
        ccs_status st = ccs_status_ok;
        // A run of grid blocks [run_first, here) collected in gp/gn.
        size_t run_first = blocks[b0].first, run_n = 0;
        auto flush_run = [&]() {
            if (req_.sink && run_n && !req_.sink->points(run_first, run_n, gp.data(), gn.data())) {
                std::strncpy(e.message, "writing the output failed", sizeof e.message - 1);
                st = ccs_status_invalid_argument;  // reported through e.message
            }
            run_n = 0;
        };
        for (size_t q = b0; q < b1 && CCS_SUCCEEDED(st); ++q) {
            const PointBlock &blk = blocks[q];
            const size_t n = block_points(blk);
            if (grid_block(blk)) {
                float *pos, *nrm;
                if (req_.sink) {
                    if (run_n == 0) run_first = blk.first;
                    // Grow only: a shrink and regrow would zero-fill again.
                    if (gp.size() < 3 * (run_n + n)) {
                        gp.resize(3 * (run_n + n));
                        gn.resize(3 * (run_n + n));
                    }
                    pos = gp.data() + 3 * run_n;
                    nrm = gn.data() + 3 * run_n;
                    run_n += n;
                } else {
                    pos = out_.position.data() + 3 * blk.first;
                    nrm = out_.normal.data() + 3 * blk.first;
                }
                st = eval_grid_block(surface, blk, out_.explicit_uv.data(), req_, out_, g, b, corners, e, pos, nrm);
                if (!CCS_SUCCEEDED(st) && g.S.size() == 1) b.S[0] = g.S[0];
                continue;
            }
            flush_run();
            for (size_t at = blk.first; at < blk.first + n && CCS_SUCCEEDED(st); at += kBatch) {
                size_t m = std::min(kBatch, blk.first + n - at);
                b.S.resize(std::max(b.S.size(), kBatch));
                b.P.resize(std::max(b.P.size(), 3 * kBatch));
                b.N.resize(std::max(b.N.size(), 3 * kBatch));
                b.D.resize(std::max(b.D.size(), 15 * kBatch));
                b.flags.resize(std::max(b.flags.size(), kBatch));
                out_.expand_samples(at, m, b.S.data(), nblocks);
                st = eval_batch(surface, at, m, req_, out_, b, corners, e);
            }
        }
        if (CCS_SUCCEEDED(st)) flush_run();
        if (!CCS_SUCCEEDED(st)) {
            fail(k, std::strcmp(e.message, "writing the output failed") == 0
                        ? std::string(e.message)
                        : evaluation_error(surface, b.S.data(), st, e));
            return;
        }
        if (report && progress_) progress_("evaluating", blocks[b1 - 1].face + 1, total_faces);
    }
}

bool PointEvaluator::finish(std::string &err)
{
    publish(total_, out_.blocks.size());
    work(0, true);
    for (std::thread &th : pool_) th.join();
    pool_.clear();
    if (failed_) {
        err = fail_message_.empty() ? "evaluation stopped" : fail_message_;
        return false;
    }
    return fix_corners(surface_.get(), err);
}

bool evaluate_points(const ccs_surface *surface, const SampleRequest &req, TessMesh &out,
                     const std::function<void(const char *, long long, long long)> &progress,
                     std::string &err)
{
    PointEvaluator ev(surface, req, out, out.point_count, progress);
    ev.start();
    return ev.finish(err);
}

bool PointEvaluator::fix_corners(const ccs_surface *surface, std::string &err)
{
    TessMesh &out = out_;
    const std::vector<std::vector<size_t>> &corners = corners_;
    // Curvature is not defined at an extraordinary vertex: take it just
    // inside the owning face.
    std::vector<size_t> all;
    for (const std::vector<size_t> &c : corners) all.insert(all.end(), c.begin(), c.end());
    std::vector<double> N(3 * kBatch), D(15 * kBatch);
    for (size_t at = 0; at < all.size(); at += kBatch) {
        size_t n = std::min(kBatch, all.size() - at);
        std::vector<ccs_sample> near(n);
        for (size_t i = 0; i < n; ++i) {
            ccs_sample s = out.sample(all[at + i]);
            s.u = s.u < 0.5 ? s.u + kCornerOffset : s.u - kCornerOffset;
            s.v = s.v < 0.5 ? s.v + kCornerOffset : s.v - kCornerOffset;
            near[i] = s;
        }
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.N = N.data();
        o.Su = D.data();
        o.Sv = D.data() + 3 * kBatch;
        o.Suu = D.data() + 6 * kBatch;
        o.Suv = D.data() + 9 * kBatch;
        o.Svv = D.data() + 12 * kBatch;
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
        ccs_status st = ccs_surface_evaluate(surface, near.data(), n, &o, &e);
        if (!CCS_SUCCEEDED(st)) {
            err = evaluation_error(surface, near.data(), st, e);
            return false;
        }
        for (size_t i = 0; i < n; ++i) {
            Curvature k = curvature_from_derivatives(&o.Su[3 * i], &o.Sv[3 * i], &o.Suu[3 * i],
                                                     &o.Suv[3 * i], &o.Svv[3 * i], &N[3 * i]);
            out.mean_curvature[all[at + i]] = static_cast<float>(k.mean);
            out.gaussian_curvature[all[at + i]] = static_cast<float>(k.gaussian);
        }
    }
    return true;
}

}  // namespace ccs_cli
