// `ccsmooth eval`: point evaluation, "face u v" lines in, "P Su Sv" out.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "surface_loader.h"
#include "surface_sampler.h"

#ifdef CCS_HAVE_OPENCL
#include "ccsmooth_cl.h"
#endif

namespace ccs_cli {

namespace {

const char kHelp[] =
    "Usage: ccsmooth eval MESH.obj [--scheme cc|paper|tuned] [--delta D]\n"
    "                     [--boundary edge-and-corner|edge-only]\n"
    "                     [--backend cpu|cl] [--cl-device SEL] < samples\n"
    "\n"
    "Reads lines 'face u v' from stdin (face: ptex face index, u and v in [0,1];\n"
    "blank lines and lines starting with # are skipped) and writes one line per\n"
    "sample: 'px py pz sux suy suz svx svy svz' (%.17g). At an extraordinary\n"
    "vertex (u = v = 0 of its ptex face) the derivatives are written as 0.\n"
    "Errors are reported as '<stdin>:LINE: reason' with a non-zero exit status.\n"
    "\n"
    CCS_CLI_TAGS_HELP
    "\n"
    "Options:\n"
    CCS_CLI_SCHEME_HELP
    CCS_CLI_BOUNDARY_HELP
    "  --backend cpu|cl  cpu: the exact f64 evaluator (default); cl: the OpenCL\n"
    "                    batch evaluator (float32 on the device); the device that\n"
    "                    ran is printed on stderr\n"
    "  --cl-device SEL   OpenCL device: gpu, cpu, an index, P:D or a name\n"
    "                    substring (default: $CCSMOOTH_CL_DEVICE, else first GPU,\n"
    "                    else first CPU)\n";

constexpr size_t kBatch = 1024;

bool parse_sample_line(char *line, ccs_sample *s, std::string &why)
{
    char *end;
    long f = std::strtol(line, &end, 10);
    if (end == line) { why = "expected 'face u v'"; return false; }
    if (f < 0 || f > 0x7fffffffL) { why = "face index " + std::to_string(f) + " out of range"; return false; }
    char *p = end;
    double u = std::strtod(p, &end);
    if (end == p) { why = "expected 'face u v': no u"; return false; }
    p = end;
    double v = std::strtod(p, &end);
    if (end == p) { why = "expected 'face u v': no v"; return false; }
    while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
    if (*end != '\0' && *end != '#') { why = "trailing text after 'face u v'"; return false; }
    s->face = static_cast<int>(f);
    s->u = u;
    s->v = v;
    return true;
}

}  // namespace

int run_eval(int argc, char **argv)
{
    const std::string cmd = "eval";
    std::string input;
    SchemeChoice scheme;
    BoundaryChoice boundary;
    bool rule_given = false, delta_given = false, use_cl = false;
    std::string cl_device;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i], err;
        if (a == "-h" || a == "--help") {
            std::fputs(kHelp, stdout);
            return kExitOk;
        }
        if (a == "--backend" || a == "--cl-device") {
            if (i + 1 >= argc) return usage_error(cmd, a + " needs a value");
            std::string val = argv[++i];
            if (a == "--cl-device") { cl_device = val; continue; }
            if (val == "cl") use_cl = true;
            else if (val == "cpu") use_cl = false;
            else return usage_error(cmd, "--backend must be cpu or cl, not '" + val + "'");
            continue;
        }
        int s = parse_scheme_option(argc, argv, &i, scheme, &delta_given, err);
        if (s < 0) return usage_error(cmd, err);
        if (s > 0) {
            if (a == "--scheme") rule_given = true;
            continue;
        }
        s = parse_boundary_option(argc, argv, &i, boundary, err);
        if (s < 0) return usage_error(cmd, err);
        if (s > 0) continue;
        if (!a.empty() && a[0] == '-') return usage_error(cmd, "unknown option '" + a + "'");
        if (!input.empty()) return usage_error(cmd, "unexpected argument '" + a + "'");
        input = a;
    }
    if (input.empty()) return usage_error(cmd, "no input OBJ file");
    std::string err;
    if (!finish_scheme(scheme, rule_given, delta_given, err)) return usage_error(cmd, err);

    LoadedMesh mesh;
    if (!mesh.load(input, err, boundary) || !mesh.build(scheme, err)) {
        std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
        return kExitFailure;
    }
    std::fputs(mesh.tag_warnings().c_str(), stderr);
    const ccs_surface *surface = mesh.surface();
    const int faces = ccs_surface_ptex_face_count(surface);
#ifdef CCS_HAVE_OPENCL
    struct ClState {
        ccs_cl_context *ctx = nullptr;
        ccs_cl_surface *surf = nullptr;
        ~ClState() { if (surf) ccs_cl_surface_release(surf); if (ctx) ccs_cl_context_destroy(ctx); }
    } cl;
    if (use_cl) {
        ccs_cl_options opts;
        std::memset(&opts, 0, sizeof opts);
        if (!cl_device.empty()) opts.device = cl_device.c_str();
        static ccs_cl_error ce;
        ccs_cl_status cs = ccs_cl_context_create(&opts, &cl.ctx, &ce);
        if (cs == ccs_cl_status_ok) cs = ccs_cl_surface_upload(cl.ctx, surface, &cl.surf, &ce);
        if (cs != ccs_cl_status_ok) {
            std::fprintf(stderr, "ccsmooth: OpenCL: %s: %s\n", ccs_cl_status_string(cs), ce.message);
            if (ce.build_log[0]) std::fprintf(stderr, "%s\n", ce.build_log);
            return kExitFailure;
        }
        std::fprintf(stderr, "ccsmooth: backend cl (%s)\n", ccs_cl_device_name(cl.ctx));
    } else {
        std::fprintf(stderr, "ccsmooth: backend cpu\n");
    }
#else
    if (use_cl) {
        std::fprintf(stderr, "ccsmooth: --backend cl: this ccsmooth was built without OpenCL\n");
        return kExitFailure;
    }
    (void)cl_device;
#endif

    std::vector<ccs_sample> samples;
    std::vector<long long> lines;
    std::vector<double> P(3 * kBatch), Su(3 * kBatch), Sv(3 * kBatch);
    std::vector<unsigned char> flags(kBatch);
    auto flush = [&]() -> bool {
        if (samples.empty()) return true;
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.P = P.data();
        o.Su = Su.data();
        o.Sv = Sv.data();
        o.flags = flags.data();
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
#ifdef CCS_HAVE_OPENCL
        if (use_cl) {
            ccs_cl_outputs co;
            std::memset(&co, 0, sizeof co);
            co.precision = ccs_cl_f64;
            co.P = P.data();
            co.Su = Su.data();
            co.Sv = Sv.data();
            static ccs_cl_error ce;
            ccs_cl_status cs = ccs_cl_evaluate(cl.surf, samples.data(), samples.size(), &co, nullptr, &ce);
            if (cs != ccs_cl_status_ok) {
                std::fprintf(stderr, "<stdin>:%lld: OpenCL: %s: %s\n", lines.front(), ccs_cl_status_string(cs),
                             ce.message);
                return false;
            }
        } else
#endif
        {
        ccs_status st = ccs_surface_evaluate(surface, samples.data(), samples.size(), &o, &e);
        if (!CCS_SUCCEEDED(st)) {
            long long line = e.sample >= 0 && static_cast<size_t>(e.sample) < lines.size()
                                 ? lines[static_cast<size_t>(e.sample)] : lines.front();
            std::fprintf(stderr, "<stdin>:%lld: %s\n", line,
                         evaluation_error(surface, samples.data(), st, e).c_str());
            return false;
        }
        }
        for (size_t i = 0; i < samples.size(); ++i) {
            const double *p = &P[3 * i], *a = &Su[3 * i], *b = &Sv[3 * i];
            std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p[0], p[1], p[2],
                        a[0], a[1], a[2], b[0], b[1], b[2]);
        }
        samples.clear();
        lines.clear();
        return std::fflush(stdout) == 0;
    };

    std::string line;
    long long number = 0;
    int c;
    bool eof = false;
    while (!eof) {
        line.clear();
        while ((c = std::getchar()) != EOF && c != '\n') line += static_cast<char>(c);
        if (c == EOF) {
            eof = true;
            if (line.empty()) break;
        }
        ++number;
        size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        if (line.find('\0') != std::string::npos) {
            std::fprintf(stderr, "<stdin>:%lld: NUL byte in input\n", number);
            return kExitFailure;
        }
        ccs_sample s;
        std::string why;
        if (!parse_sample_line(&line[0], &s, why)) {
            std::fprintf(stderr, "<stdin>:%lld: %s\n", number, why.c_str());
            return kExitFailure;
        }
        if (s.face >= faces) {
            std::fprintf(stderr, "<stdin>:%lld: face %d out of range (the mesh has %d ptex faces)\n",
                         number, s.face, faces);
            return kExitFailure;
        }
        if (!(s.u >= 0 && s.u <= 1 && s.v >= 0 && s.v <= 1)) {
            std::fprintf(stderr, "<stdin>:%lld: (u, v) = (%.17g, %.17g) outside [0,1]^2\n", number,
                         s.u, s.v);
            return kExitFailure;
        }
        samples.push_back(s);
        lines.push_back(number);
        if (samples.size() == kBatch && !flush()) return kExitFailure;
    }
    if (!flush()) return kExitFailure;
    if (std::ferror(stdout)) {
        std::fprintf(stderr, "ccsmooth: error writing stdout\n");
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace ccs_cli
