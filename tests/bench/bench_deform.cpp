// Deforming-mesh benchmark: the per-frame cost of new positions on a fixed
// topology, ccsmooth against OpenSubdiv, one thread (plus one 2-thread line).
//
// Meshes: bench_eval's two (bench_meshes.h, built by the same calls):
//   regular:  25 x 25 quad torus with 4 edges rotated, two CC steps
//             (10000 quads, 16 isolated extraordinary vertices);
//   ev-dense: 840-triangle torus, two CC steps (10080 quads, 1260 EVs).
// Scheme: plain Catmull-Clark {ccs_rule_catmull_clark, 1}.
// Positions: 16 frames precomputed (the base positions scaled radially and
// lifted by two sine waves travelling around the torus's axis), cycled:
// every frame has new positions. Setup (topology, stencil tables) is not timed.
//
// What is timed, per frame (positions -> a surface ready to evaluate):
//   update    ccs_surface_update(topology, positions) into the same block;
//   updatef   ccs_surface_updatef from float positions (same block);
//   update2t  ccs_surface_update_begin on the main thread, then parts 0 and
//             1 on two persistent std::threads (woken per frame by a
//             condition variable; the wake-up and the join are timed);
//   build     ccs_surface_build(mesh with the positions) into the same block
//             (today's only way without a topology: validation, isolation,
//             tables and patches every frame);
//   osd       OpenSubdiv's per-frame refinement of a deforming mesh, as
//             Osd::Mesh::UpdateVertexBuffer + Refine do it on the CPU:
//             Osd::CpuVertexBuffer::UpdateData (copy of the float control
//             points) + Osd::CpuEvaluator::EvalStencils of one
//             Far::StencilTable: the stencils of the adaptive refinement
//             (TopologyRefiner::RefineAdaptive at the patch table's
//             isolation level, StencilTableFactory::Create with
//             intermediate levels, factorized to the control points) with
//             the patch table's local-point stencils (PatchTableFactory
//             default end caps: Gregory basis) appended
//             (AppendLocalPointStencilTable, factorized). float32, as Osd's
//             CPU evaluator works; ccsmooth computes in double.
// Each timed pass runs 32 frames; the contenders' passes alternate (so they
// see the same machine load, in a rotating order) and the median pass's
// wall time per frame is reported (the ratios and the last line use it),
// with the best pass and the median of the thread's CPU time beside it.
// Before timing, and again after it, the updated surfaces are checked
// against ccs_surface_build of the same positions at sample points
// (P, Su, Sv, N, flags must be bit-identical; abort otherwise), updatef
// against update and build of the same (float-valued) numbers, the
// 2-thread update against the build too; OpenSubdiv's refined points are checked to
// give its patches within 1e-3 of the bounding-box diagonal of ccsmooth's
// limit (a gross check that its pipeline is the real one).
// Usage: bench_deform [passes] [osd_isolation_level]   (default 15, 3)
// Last line: update_ratio_vs_osd=<OSD ms / ccsmooth update ms, the smaller
// of the two meshes' ratios>.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>
#include <time.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "ccsmooth.h"
#ifdef CCS_HAVE_CL
#include "ccsmooth_cl.h"
#endif

#ifdef CCS_HAVE_OSD
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>
#include "../osd/osd_common.h"
#endif

#include "bench_meshes.h"

static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Wall-clock and this thread's CPU time of one pass, in ms per frame. The
// CPU time leaves out the time the thread was preempted (the machine may be
// running other jobs); the wall time is what a frame loop sees.
struct Pass { double wall, cpu; };
static double thread_cpu() {
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
struct Clock {
    double w, c;
    Clock() : w(now()), c(thread_cpu()) {}
    Pass per_frame(int frames) const {
        Pass p = {(now() - w) * 1e3 / frames, (thread_cpu() - c) * 1e3 / frames};
        return p;
    }
};

static long heap_bytes() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
    struct mallinfo2 mi = mallinfo2();
    return (long)mi.uordblks + (long)mi.hblkhd;
#else
    return -1;
#endif
}

static void die(const char *what, ccs_status st, const ccs_error &err) {
    std::printf("FAILED: %s: %s: %s\n", what, ccs_status_string(st), err.message);
    std::exit(1);
}

static double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Two persistent threads running update parts 0 and 1 of one frame.
class PartPool {
public:
    PartPool() : topo_(0), surf_(0), gen_(0), done_(0), quit_(false) {
        for (int i = 0; i < 2; ++i) th_[i] = std::thread(&PartPool::run, this, i);
    }
    ~PartPool() {
        { std::lock_guard<std::mutex> l(m_); quit_ = true; ++gen_; }
        cv_.notify_all();
        for (int i = 0; i < 2; ++i) th_[i].join();
    }
    void parts(const ccs_topology *t, ccs_surface *s) {
        std::unique_lock<std::mutex> l(m_);
        topo_ = t; surf_ = s; done_ = 0; ++gen_;
        cv_.notify_all();
        done_cv_.wait(l, [this] { return done_ == 2; });
    }
private:
    void run(int part) {
        unsigned long seen = 0;
        for (;;) {
            const ccs_topology *t;
            ccs_surface *s;
            {
                std::unique_lock<std::mutex> l(m_);
                cv_.wait(l, [&] { return gen_ != seen; });
                seen = gen_;
                if (quit_) return;
                t = topo_; s = surf_;
            }
            ccs_surface_update_part(t, s, part, 2);
            {
                std::lock_guard<std::mutex> l(m_);
                if (++done_ == 2) done_cv_.notify_one();
            }
        }
    }
    std::thread th_[2];
    std::mutex m_;
    std::condition_variable cv_, done_cv_;
    const ccs_topology *topo_;
    ccs_surface *surf_;
    unsigned long gen_;
    int done_;
    bool quit_;
};

// P, Su, Sv, N and flags of `s` at the samples, as raw bytes.
static std::vector<unsigned char> eval_bytes(const ccs_surface *s, const std::vector<ccs_sample> &smp) {
    size_t n = smp.size();
    std::vector<double> v(12 * n);
    std::vector<unsigned char> fl(n);
    ccs_outputs out;
    std::memset(&out, 0, sizeof out);
    out.P = &v[0]; out.Su = &v[3 * n]; out.Sv = &v[6 * n]; out.N = &v[9 * n]; out.flags = &fl[0];
    ccs_error err;
    ccs_status st = ccs_surface_evaluate(s, &smp[0], n, &out, &err);
    if (!CCS_SUCCEEDED(st)) die("evaluate", st, err);
    std::vector<unsigned char> b(v.size() * sizeof(double) + n);
    std::memcpy(&b[0], &v[0], v.size() * sizeof(double));
    std::memcpy(&b[v.size() * sizeof(double)], &fl[0], n);
    return b;
}

static void expect_same(const char *label, const char *what, const ccs_surface *a, const ccs_surface *b,
                        const std::vector<ccs_sample> &smp) {
    if (eval_bytes(a, smp) != eval_bytes(b, smp)) {
        std::printf("FAILED: [%s] %s: the surfaces differ at the check samples\n", label, what);
        std::exit(1);
    }
}

// Median wall, best wall and median CPU ms per frame of a contender's passes.
struct Stat {
    double med, best, cpu;
    Stat() : med(NAN), best(NAN), cpu(NAN) {}
    explicit Stat(const std::vector<Pass> &p) {
        std::vector<double> w, c;
        for (size_t i = 0; i < p.size(); ++i) { w.push_back(p[i].wall); c.push_back(p[i].cpu); }
        med = median(w); cpu = median(c);
        best = w.empty() ? NAN : *std::min_element(w.begin(), w.end());
    }
};
struct Row { Stat update, updatef, update2t, build, osd; };

static Row bench(const char *label, const Mesh &m, int passes, int osd_level) {
    const int NF = 16, PASS_FRAMES = 32;
    int nv = m.nv(), nf = (int)m.sizes.size();
    ccs_scheme scheme = {ccs_rule_catmull_clark, 1.0};
    ccs_error err;
    ccs_status st;

    // 16 frames of positions: a wave travelling around the torus's axis.
    std::vector<std::vector<double> > pos(NF, std::vector<double>(3 * nv));
    std::vector<std::vector<float> > fpos(NF, std::vector<float>(3 * nv));
    for (int f = 0; f < NF; ++f) {
        double ph = 2 * M_PI * f / NF;
        for (int i = 0; i < nv; ++i) {
            const double *p = &m.pos[3 * i];
            double a = std::atan2(p[1], p[0]), r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
            double s = 1 + 0.05 * std::sin(3 * a + ph), dz = 0.2 * std::sin(2 * a - ph);
            double q[3] = {p[0] * s, p[1] * s, p[2] + dz + 0.02 * r};
            for (int c = 0; c < 3; ++c) { pos[f][3 * i + c] = q[c]; fpos[f][3 * i + c] = (float)q[c]; }
        }
    }
    // The float frames as doubles: updatef must equal update of these.
    std::vector<std::vector<double> > fpos_d(NF);
    for (int f = 0; f < NF; ++f) fpos_d[f].assign(fpos[f].begin(), fpos[f].end());
    int nev = 0;
    {
        std::vector<int> val(nv, 0);
        for (size_t k = 0; k < m.verts.size(); ++k) ++val[m.verts[k]];
        for (int i = 0; i < nv; ++i) nev += val[i] != 4 && val[i] > 0;
    }

    ccs_mesh cm;
    std::memset(&cm, 0, sizeof cm);
    cm.vertex_count = nv; cm.positions = &pos[0][0]; cm.position_stride = 0;
    cm.face_count = nf; cm.face_sizes = &m.sizes[0]; cm.face_vertices = &m.verts[0];

    // ccsmooth: topology (exact sizes), one surface block per contender.
    double t0 = now();
    size_t scratch_bytes = ccs_topology_scratch_bytes(&cm), tbytes = 0, sbytes = 0;
    std::vector<double> scratch(scratch_bytes / 8 + 1);
    st = ccs_topology_measure(&cm, &scheme, &scratch[0], scratch_bytes, &tbytes, &sbytes, &err);
    if (st != ccs_status_ok) die("topology_measure", st, err);
    void *tmem = std::malloc(tbytes);
    ccs_topology *topo = 0;
    st = ccs_topology_build(&cm, &scheme, tmem, tbytes, &scratch[0], scratch_bytes, &topo, &err);
    if (st != ccs_status_ok) die("topology_build", st, err);
    double t_topo = now() - t0;
    std::vector<double>().swap(scratch);
    if (ccs_topology_bytes(topo) != tbytes) {
        std::printf("FAILED: [%s] ccs_topology_bytes %zu != measured %zu\n", label, ccs_topology_bytes(topo), tbytes);
        std::exit(1);
    }
    void *umem = std::malloc(sbytes), *fmem = std::malloc(sbytes), *pmem = std::malloc(sbytes);
    ccs_surface *us = 0, *fs = 0, *ps = 0;

    size_t bound = 0;
    st = ccs_surface_memory_bound(&cm, &scheme, &bound);
    if (st != ccs_status_ok) { err.message[0] = 0; die("memory_bound", st, err); }
    void *bmem = std::malloc(bound), *cmem = std::malloc(bound);
    ccs_surface *bs = 0, *cs = 0;
    t0 = now();
    st = ccs_surface_build(&cm, &scheme, bmem, bound, &bs, &err);
    double t_build1 = now() - t0;
    if (st != ccs_status_ok) die("build", st, err);
    size_t built_bytes = ccs_surface_bytes(bs);
    int np = ccs_surface_ptex_face_count(bs);
    std::printf("[%s] %d quads, %d vertices, %d extraordinary, %d ptex faces, isolation steps %d\n", label, nf, nv,
                nev, np, ccs_surface_isolation_level(bs));
    if (ccs_topology_ptex_face_count(topo) != np || ccs_topology_vertex_count(topo) != nv) {
        std::printf("FAILED: [%s] topology counts differ from the surface's\n", label);
        std::exit(1);
    }

    // Check samples: every 97th ptex face's corners and centre, plus random
    // (face, u, v).
    std::vector<ccs_sample> smp;
    for (int f = 0; f < np; f += 97) {
        static const double uv[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
        for (int k = 0; k < 5; ++k) { ccs_sample q = {f, uv[k][0], uv[k][1]}; smp.push_back(q); }
    }
    unsigned long long x = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 512; ++i) {
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r1 = x * 2685821657736338717ull;
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r2 = x * 2685821657736338717ull;
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r3 = x * 2685821657736338717ull;
        ccs_sample q = {(int)((r1 >> 11) % (unsigned long long)np), (double)(r2 >> 11) * (1.0 / 9007199254740992.0),
                        (double)(r3 >> 11) * (1.0 / 9007199254740992.0)};
        smp.push_back(q);
    }

    PartPool pool;
    // Checks of every ccsmooth contender on frames a and b (the blocks hold
    // earlier surfaces: remade in place).
    auto check = [&](int f) {
        cm.positions = &pos[f][0];
        st = ccs_surface_build(&cm, &scheme, bmem, bound, &bs, &err);
        if (st != ccs_status_ok) die("build", st, err);
        st = ccs_surface_update(topo, &pos[f][0], 0, umem, sbytes, &us, &err);
        if (st != ccs_status_ok) die("update", st, err);
        expect_same(label, "update vs build", us, bs, smp);
        st = ccs_surface_update_begin(topo, &pos[f][0], 0, pmem, sbytes, &ps, &err);
        if (st != ccs_status_ok) die("update_begin", st, err);
        pool.parts(topo, ps);
        expect_same(label, "2-thread update vs build", ps, bs, smp);
        st = ccs_surface_updatef(topo, &fpos[f][0], 0, fmem, sbytes, &fs, &err);
        if (st != ccs_status_ok) die("updatef", st, err);
        st = ccs_surface_update(topo, &fpos_d[f][0], 0, umem, sbytes, &us, &err);
        if (st != ccs_status_ok) die("update", st, err);
        expect_same(label, "updatef vs update of the same numbers", fs, us, smp);
        cm.positions = &fpos_d[f][0];
        st = ccs_surface_build(&cm, &scheme, cmem, bound, &cs, &err);
        if (st != ccs_status_ok) die("build", st, err);
        expect_same(label, "updatef vs build of the same numbers", fs, cs, smp);
    };
    check(0);
    check(5);

    // The timed passes: PASS_FRAMES frames each, frames cycled.
    int frame = 0;
    auto pass_update = [&]() {
        Clock t;
        for (int k = 0; k < PASS_FRAMES; ++k, frame = (frame + 1) % NF) {
            st = ccs_surface_update(topo, &pos[frame][0], 0, umem, sbytes, &us, &err);
            if (st != ccs_status_ok) die("update", st, err);
        }
        return t.per_frame(PASS_FRAMES);
    };
    auto pass_updatef = [&]() {
        Clock t;
        for (int k = 0; k < PASS_FRAMES; ++k, frame = (frame + 1) % NF) {
            st = ccs_surface_updatef(topo, &fpos[frame][0], 0, fmem, sbytes, &fs, &err);
            if (st != ccs_status_ok) die("updatef", st, err);
        }
        return t.per_frame(PASS_FRAMES);
    };
    auto pass_update2t = [&]() {
        Clock t;
        for (int k = 0; k < PASS_FRAMES; ++k, frame = (frame + 1) % NF) {
            st = ccs_surface_update_begin(topo, &pos[frame][0], 0, pmem, sbytes, &ps, &err);
            if (st != ccs_status_ok) die("update_begin", st, err);
            pool.parts(topo, ps);
        }
        return t.per_frame(PASS_FRAMES);
    };
    auto pass_build = [&]() {
        Clock t;
        for (int k = 0; k < PASS_FRAMES; ++k, frame = (frame + 1) % NF) {
            cm.positions = &pos[frame][0];
            st = ccs_surface_build(&cm, &scheme, bmem, bound, &bs, &err);
            if (st != ccs_status_ok) die("build", st, err);
        }
        return t.per_frame(PASS_FRAMES);
    };
    std::vector<Pass> tu, tf, t2, tb, to;

#ifdef CCS_HAVE_OSD
    using namespace OpenSubdiv;
    long heap0 = heap_bytes();
    t0 = now();
    Far::TopologyRefiner *ref = ccs_osd::make_refiner(nv, nf, &m.sizes[0], &m.verts[0]);
    Far::PatchTableFactory::Options po(osd_level);  // default end caps: Gregory basis
    ref->RefineAdaptive(po.GetRefineAdaptiveOptions());
    const Far::PatchTable *pt = Far::PatchTableFactory::Create(*ref, po);
    Far::StencilTableFactory::Options so;
    so.generateOffsets = true;
    so.generateIntermediateLevels = true;  // adaptive: every level's points
    const Far::StencilTable *vst = Far::StencilTableFactory::Create(*ref, so);
    int nrefined = vst->GetNumStencils(), nlocal = 0;
    if (const Far::StencilTable *lst = pt->GetLocalPointStencilTable()) {
        nlocal = lst->GetNumStencils();
        const Far::StencilTable *comb = Far::StencilTableFactory::AppendLocalPointStencilTable(*ref, vst, lst);
        delete vst;
        vst = comb;
    }
    int ncoarse = ref->GetLevel(0).GetNumVertices();
    int ntotal = ncoarse + vst->GetNumStencils();
    Osd::CpuVertexBuffer *vb = Osd::CpuVertexBuffer::Create(3, ntotal);
    Osd::BufferDescriptor srcDesc(0, 3, 3), dstDesc(ncoarse * 3, 3, 3);
    double t_osd_setup = now() - t0;
    long heap1 = heap_bytes();
    size_t stencil_bytes = vst->GetSizes().size() * sizeof(int) + vst->GetOffsets().size() * sizeof(Far::Index) +
                           vst->GetControlIndices().size() * sizeof(Far::Index) +
                           vst->GetWeights().size() * sizeof(float);
    size_t vb_bytes = (size_t)ntotal * 3 * sizeof(float);
    auto osd_frame = [&](int f) {
        vb->UpdateData(&fpos[f][0], 0, ncoarse);
        Osd::CpuEvaluator::EvalStencils(vb, srcDesc, vb, dstDesc, vst);
    };
    auto pass_osd = [&]() {
        Clock t;
        for (int k = 0; k < PASS_FRAMES; ++k, frame = (frame + 1) % NF) osd_frame(frame);
        return t.per_frame(PASS_FRAMES);
    };
    // Gross check of the OpenSubdiv pipeline: its patches on the refined
    // points of frame 3 against ccsmooth's limit.
    {
        osd_frame(3);
        cm.positions = &pos[3][0];
        st = ccs_surface_build(&cm, &scheme, bmem, bound, &bs, &err);
        if (st != ccs_status_ok) die("build", st, err);
        size_t n = smp.size();
        std::vector<double> P(3 * n);
        ccs_outputs out;
        std::memset(&out, 0, sizeof out);
        out.P = &P[0];
        st = ccs_surface_evaluate(bs, &smp[0], n, &out, &err);
        if (!CCS_SUCCEEDED(st)) die("evaluate", st, err);
        Osd::CpuPatchTable *cpt = Osd::CpuPatchTable::Create(pt);
        Far::PatchMap pm(*pt);
        std::vector<Osd::PatchCoord> pc(n);
        for (size_t k = 0; k < n; ++k)
            pc[k] = Osd::PatchCoord(*pm.FindPatch(smp[k].face, smp[k].u, smp[k].v), (float)smp[k].u, (float)smp[k].v);
        std::vector<float> oP(3 * n);
        Osd::BufferDescriptor d3(0, 3, 3);
        Osd::CpuEvaluator::EvalPatches(vb->BindCpuBuffer(), d3, &oP[0], d3, (int)n, &pc[0],
                                       cpt->GetPatchArrayBuffer(), cpt->GetPatchIndexBuffer(),
                                       cpt->GetPatchParamBuffer());
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, gap = 0;
        for (int i = 0; i < nv; ++i)
            for (int c = 0; c < 3; ++c) { lo[c] = std::min(lo[c], pos[3][3 * i + c]); hi[c] = std::max(hi[c], pos[3][3 * i + c]); }
        double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
        for (size_t k = 0; k < 3 * n; ++k) gap = std::max(gap, std::fabs(P[k] - (double)oP[k]));
        std::printf("  check: OpenSubdiv patches vs ccsmooth limit at %zu samples: max gap %.3g (%.3g of the diagonal)\n",
                    n, gap, gap / diag);
        if (!(gap <= 1e-3 * diag)) { std::printf("FAILED: [%s] OpenSubdiv pipeline check\n", label); std::exit(1); }
        delete cpt;
    }
    for (int rep = 0; rep < passes; ++rep) {
        // rotate the order too, so no contender always follows the same one
        for (int j = 0; j < 5; ++j)
            switch ((j + rep) % 5) {
            case 0: tu.push_back(pass_update()); break;
            case 1: tf.push_back(pass_updatef()); break;
            case 2: t2.push_back(pass_update2t()); break;
            case 3: tb.push_back(pass_build()); break;
            case 4: to.push_back(pass_osd()); break;
            }
    }
#else
    (void)osd_level;
    for (int rep = 0; rep < passes; ++rep)
        for (int j = 0; j < 4; ++j)
            switch ((j + rep) % 4) {
            case 0: tu.push_back(pass_update()); break;
            case 1: tf.push_back(pass_updatef()); break;
            case 2: t2.push_back(pass_update2t()); break;
            case 3: tb.push_back(pass_build()); break;
            }
#endif
    // the blocks were remade many times: check once more
    check(7);

#ifdef CCS_HAVE_CL
    // The device update (OpenCL, default device: PoCL's CPU device here):
    // float positions in, the surface made on the device; each call ends
    // with the device done (clFinish). Same frames, median of passes.
    double cl_med = NAN, cl_best = NAN, cl_gap = NAN;
    size_t cl_bytes = 0;
    std::string cl_name;
    {
        ccs_cl_context *ctx = 0;
        ccs_cl_error ce;
        if (ccs_cl_context_create(0, &ctx, &ce) == ccs_cl_status_ok) {
            cl_name = ccs_cl_device_name(ctx);
            ccs_cl_topology *dt = 0;
            ccs_cl_surface *ds = 0;
            if (ccs_cl_topology_upload(ctx, topo, &dt, &ce) != ccs_cl_status_ok ||
                ccs_cl_surface_updatef(dt, &fpos[0][0], 0, &ds, &ce) != ccs_cl_status_ok) {
                std::printf("FAILED: [%s] device update: %s\n", label, ce.message);
                std::exit(1);
            }
            cl_bytes = ccs_cl_topology_bytes(dt) + ccs_cl_surface_bytes(ds);
            std::vector<double> w;
            for (int rep = 0; rep < passes; ++rep) {
                Clock t;
                for (int k = 0; k < PASS_FRAMES; ++k, frame = (frame + 1) % NF)
                    if (ccs_cl_surface_updatef(dt, &fpos[frame][0], 0, &ds, &ce) != ccs_cl_status_ok) {
                        std::printf("FAILED: [%s] device update: %s\n", label, ce.message);
                        std::exit(1);
                    }
                w.push_back(t.per_frame(PASS_FRAMES).wall);
            }
            cl_med = median(w);
            cl_best = *std::min_element(w.begin(), w.end());
            // the device's surface of frame 5 against the CPU update's
            ccs_cl_surface_updatef(dt, &fpos[5][0], 0, &ds, &ce);
            st = ccs_surface_update(topo, &fpos_d[5][0], 0, umem, sbytes, &us, &err);
            if (st != ccs_status_ok) die("update", st, err);
            size_t n = smp.size();
            std::vector<double> a(3 * n), b(3 * n);
            ccs_outputs o1;
            std::memset(&o1, 0, sizeof o1);
            o1.P = &a[0];
            ccs_surface_evaluate(us, &smp[0], n, &o1, &err);
            ccs_cl_outputs o2;
            std::memset(&o2, 0, sizeof o2);
            o2.precision = ccs_cl_f64; o2.P = &b[0];
            ccs_cl_evaluate(ds, &smp[0], n, &o2, 0, &ce);
            cl_gap = 0;
            for (size_t k = 0; k < 3 * n; ++k) cl_gap = std::max(cl_gap, std::fabs(a[k] - b[k]));
            ccs_cl_surface_release(ds);
            ccs_cl_topology_release(dt);
            ccs_cl_context_destroy(ctx);
        }
    }
#endif

    // Evaluation of what an update makes (interior regular patches read
    // through grid ids) against a build's (their 48 reals): 1 M random
    // (face, u, v), P + Su + Sv, best of 3, alternating.
    double eval_upd = 1e300, eval_built = 1e300;
    {
        const size_t n = 1000000;
        std::vector<ccs_sample> rs(n);
        unsigned long long y = 0x2545F4914F6CDD1Dull;
        for (size_t i = 0; i < n; ++i) {
            y ^= y >> 12; y ^= y << 25; y ^= y >> 27; unsigned long long r1 = y * 2685821657736338717ull;
            y ^= y >> 12; y ^= y << 25; y ^= y >> 27; unsigned long long r2 = y * 2685821657736338717ull;
            y ^= y >> 12; y ^= y << 25; y ^= y >> 27; unsigned long long r3 = y * 2685821657736338717ull;
            ccs_sample q = {(int)((r1 >> 11) % (unsigned long long)np), (double)(r2 >> 11) * (1.0 / 9007199254740992.0),
                            (double)(r3 >> 11) * (1.0 / 9007199254740992.0)};
            rs[i] = q;
        }
        std::vector<double> P(3 * n), Su(3 * n), Sv(3 * n);
        ccs_outputs out;
        std::memset(&out, 0, sizeof out);
        out.P = &P[0]; out.Su = &Su[0]; out.Sv = &Sv[0];
        for (int rep = 0; rep < 3; ++rep)
            for (int which = 0; which < 2; ++which) {
                double t = now();
                st = ccs_surface_evaluate(which ? bs : us, &rs[0], n, &out, &err);
                t = now() - t;
                if (!CCS_SUCCEEDED(st)) die("evaluate", st, err);
                double &best = which ? eval_built : eval_upd;
                best = std::min(best, t);
            }
        eval_upd = n / eval_upd * 1e-6; eval_built = n / eval_built * 1e-6;
    }

    Row r;
    r.update = Stat(tu); r.updatef = Stat(tf); r.update2t = Stat(t2); r.build = Stat(tb); r.osd = Stat(to);
    std::printf("  setup: ccsmooth topology %.2f ms (one build %.2f ms)", t_topo * 1e3, t_build1 * 1e3);
#ifdef CCS_HAVE_OSD
    std::printf(", OpenSubdiv refiner + patch table + stencils %.2f ms", t_osd_setup * 1e3);
#endif
    std::printf("\n");
    std::printf("  ms per frame over %d interleaved passes of %d frames (1 thread unless said):\n", passes, PASS_FRAMES);
    std::printf("                                  median     best  cpu median\n");
    std::printf("    ccsmooth update             %8.3f %8.3f %8.3f\n", r.update.med, r.update.best, r.update.cpu);
    std::printf("    ccsmooth updatef (float in) %8.3f %8.3f %8.3f\n", r.updatef.med, r.updatef.best, r.updatef.cpu);
    std::printf("    ccsmooth update, 2 threads  %8.3f %8.3f        -  (begin + 2 parts; %.2fx the 1-thread update)\n",
                r.update2t.med, r.update2t.best, r.update.med / r.update2t.med);
    std::printf("    ccsmooth build              %8.3f %8.3f %8.3f\n", r.build.med, r.build.best, r.build.cpu);
#ifdef CCS_HAVE_CL
    if (!cl_name.empty())
        std::printf("    ccsmooth device update      %8.3f %8.3f        -  (OpenCL %s, float in, to the device done; "
                    "P gap to the CPU update %.2g; %zu device bytes)\n", cl_med, cl_best, cl_name.c_str(), cl_gap,
                    cl_bytes);
#endif
#ifdef CCS_HAVE_OSD
    std::printf("    OpenSubdiv stencils         %8.3f %8.3f %8.3f  (UpdateData + EvalStencils, %d refined + %d local "
                "points, float32)\n", r.osd.med, r.osd.best, r.osd.cpu, nrefined, nlocal);
#endif
    std::printf("  bytes: ccsmooth topology %zu + surface %zu = %zu; built surface %zu (bound %zu)\n", tbytes, sbytes,
                tbytes + sbytes, built_bytes, bound);
    std::printf("  evaluate 1M random samples (P+Su+Sv, best of 3): updated surface %.2f M/s, built surface %.2f M/s\n",
                eval_upd, eval_built);
#ifdef CCS_HAVE_OSD
    std::printf("  bytes: OpenSubdiv stencil table %zu + vertex buffer %zu = %zu per-frame data; heap of refiner + "
                "patch table + stencils + buffer %ld\n",
                stencil_bytes, vb_bytes, stencil_bytes + vb_bytes, heap1 - heap0);
    std::printf("  ratios (median wall): osd/update %.3f, build/update %.3f; from cpu medians: %.3f, %.3f\n",
                r.osd.med / r.update.med, r.build.med / r.update.med, r.osd.cpu / r.update.cpu,
                r.build.cpu / r.update.cpu);
    delete vb; delete vst; delete pt; delete ref;
#else
    std::printf("  ratios (median wall): osd/update nan (OpenSubdiv not built), build/update %.3f\n",
                r.build.med / r.update.med);
#endif
    std::free(umem); std::free(fmem); std::free(pmem); std::free(bmem); std::free(cmem); std::free(tmem);
    return r;
}

int main(int argc, char **argv) {
    int passes = argc > 1 ? std::atoi(argv[1]) : 15;
    int osd_level = argc > 2 ? std::atoi(argv[2]) : 3;
    if (passes < 1) passes = 1;
    // bench_eval's meshes, by the same calls
    Mesh dense = cc_step(cc_step(torus_grid(28, 15, 3.0, 1.2, true)));
    Mesh reg0 = torus_grid(25, 25, 3.0, 1.0, false);
    rotate_edge(reg0, 3 * 25 + 5, 4 * 25 + 5);
    rotate_edge(reg0, 12 * 25 + 17, 12 * 25 + 18);
    rotate_edge(reg0, 20 * 25 + 3, 21 * 25 + 3);
    rotate_edge(reg0, 7 * 25 + 20, 7 * 25 + 21);
    Mesh regular = cc_step(cc_step(reg0));
    std::printf("bench_deform: plain Catmull-Clark, %d passes, OpenSubdiv isolation level %d\n", passes, osd_level);
    Row a = bench("regular", regular, passes, osd_level);
    Row b = bench("ev-dense", dense, passes, osd_level);
    std::printf("update_ratio_vs_osd=%.4g\n", std::min(a.osd.med / a.update.med, b.osd.med / b.update.med));
    return 0;
}
