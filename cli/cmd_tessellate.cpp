// `ccsmooth tessellate`: the limit surface as a glTF 2.0 triangle mesh.
#include <cmath>
#include <cstdio>
#include <future>
#include <string>
#include <system_error>
#include <vector>

#include "args.h"
#include "commands.h"
#include "curvature.h"
#include "gltf_materials.h"
#include "gltf_writer.h"
#include "huge_pages.h"
#include "mesh_optimize.h"
#include "mesh_parts.h"
#include "obj_materials.h"
#include "progress.h"
#include "surface_loader.h"
#include "surface_sampler.h"
#include "tess_rates.h"
#include "tessellator.h"

namespace ccs_cli {

namespace {

const char kHelp[] =
    "Usage: ccsmooth tessellate IN.obj -o OUT.glb|OUT.gltf [options]\n"
    "\n"
    "Tessellates the limit surface of a Catmull-Clark control mesh, closed or\n"
    "open, into a glTF 2.0 triangle mesh (.glb: one file; .gltf: JSON plus\n"
    "OUT.bin). Points on shared edges and corners are evaluated once and shared,\n"
    "so a closed input gives a closed, consistently oriented triangle mesh, and\n"
    "an open one a mesh whose only edges of one triangle lie on its boundary.\n"
    "\n"
    CCS_CLI_TAGS_HELP
    "\n"
    "Options:\n"
    "  -o, --output FILE   output file, .glb or .gltf (required)\n"
    "  --level N           uniform: each ptex face split into 2^N x 2^N quads,\n"
    "                      2 triangles each (default 3; 0..12). A quad's side\n"
    "                      next to an n-gon gets twice the points to match the\n"
    "                      n-gon's smaller ptex faces.\n"
    "  --tolerance T       adaptive: segment counts per edge chosen from the limit\n"
    "                      surface so that it stays within T (model units) of the\n"
    "                      triangles (docs/cli.md); both faces along an edge\n"
    "                      sample it identically\n"
    CCS_CLI_SCHEME_HELP
    CCS_CLI_BOUNDARY_HELP
    "  --curvature         COLOR_0 from mean curvature (Moreland cool-warm map,\n"
    "                      symmetric range written to asset.extras.ccsmooth), plus\n"
    "                      float attributes _MEAN_CURVATURE and _GAUSSIAN_CURVATURE\n"
    "                      (from Su, Sv, Suu, Suv, Svv; at an extraordinary vertex,\n"
    "                      where curvature is undefined, taken 1/1024 inside the\n"
    "                      face)\n"
    "  --curvature-range LO:HI\n"
    "                      with --curvature: map mean curvature LO..HI onto the\n"
    "                      colour map (LO blue, (LO+HI)/2 grey, HI red) instead\n"
    "                      of the symmetric range from the 98th percentile of\n"
    "                      |H|; use one range for files that are compared\n"
    "  --uv-interpolation none|corners-only|corners-plus1|corners-plus2|boundaries|all\n"
    "                      how the OBJ's vt are interpolated, with the meanings\n"
    "                      of OpenSubdiv's FVarLinearInterpolation (docs/cli.md):\n"
    "                      smooth everywhere (none), also keeping UV corners\n"
    "                      (corners-only, the default, as Blender's modifier),\n"
    "                      also where 3 or more UV regions meet (corners-plus1),\n"
    "                      also darts and 2-region corners (corners-plus2),\n"
    "                      linear along seams and boundaries (boundaries), or\n"
    "                      bilinear in each face (all). UVs are always\n"
    "                      subdivided with plain Catmull-Clark, whatever\n"
    "                      --scheme the positions use; seams stay seams\n"
    "  --ptex-uv           TEXCOORD_0 = the ptex face's own (u,v) (vertices split\n"
    "                      along ptex face borders)\n"
    "  --groups none|meshes|nodes\n"
    "                      what the OBJ's o/g groups become: nothing (one mesh,\n"
    "                      the default), a mesh per group placed by a node of\n"
    "                      its name at the scene root, or those nodes as children\n"
    "                      of one node named after the input\n"
    "  --no-optimize       keep the tessellator's triangle and vertex order\n"
    "                      everywhere. By default a uniform mesh keeps it (its\n"
    "                      grids are made in vertex cache order, better than a\n"
    "                      reordering pass), and an adaptive one written from\n"
    "                      memory is put in vertex cache and fetch order with\n"
    "                      meshoptimizer (with --compress, --optimize makes\n"
    "                      the file about 15% smaller)\n"
    "  --optimize          meshoptimizer's reordering also for uniform meshes and,\n"
    "                      chunk by chunk, for streamed ones (their vertices stay\n"
    "                      in order); costs about as much CPU time as the\n"
    "                      tessellation itself\n"
    "  --quantize          KHR_mesh_quantization: POSITION 16-bit per axis of its\n"
    "                      box (the node's translation and scale restore it),\n"
    "                      NORMAL 8-bit (16-bit when the box's sides differ by\n"
    "                      over 4x), TEXCOORD_0 16-bit when within [0, 1],\n"
    "                      COLOR_0 8-bit; the extension is required\n"
    "  --compress          EXT_meshopt_compression of the index and attribute\n"
    "                      data, without an uncompressed fallback (the extension\n"
    "                      is required); best with --quantize\n"
    "  --threads N         evaluation threads (default: the number of CPUs, at\n"
    "                      most 8; the output does not depend on it)\n"
    "  --timings           also print the wall and CPU time of each phase on\n"
    "                      stderr\n"
    "  --quiet             no progress and no summary on stderr\n"
    "  -h, --help          this help\n"
    "\n"
    "Attributes: POSITION, NORMAL (the library's unit normal: the limit normal at\n"
    "extraordinary vertices), and TEXCOORD_0 when the OBJ has vt: their limit as\n"
    "OpenSubdiv's face-varying interpolation gives it (--uv-interpolation; `all`:\n"
    "bilinear in each control face's vt over each ptex (sub-)face, an n-gon's\n"
    "sub-face k spanning corner k, the two edge midpoints and the average), with\n"
    "v flipped to glTF's top-left origin; vertices are split only at texture\n"
    "seams and along infinitely sharp crease edges (`t crease`, sharpness 10 or\n"
    "more), where each side gets its own normal (semi-sharp creases are smooth\n"
    "in the limit: not split).\n"
    "Indices are uint16 when they fit, else uint32.\n"
    "Materials: each usemtl material (from the mtllib files) becomes a primitive\n"
    "with a glTF material: Kd base colour, d or 1-Tr alpha (BLEND below 1), Ke\n"
    "emission, metallic 0 and roughness (2/(Ns+2))^(1/4) (Pr/Pm when given),\n"
    "map_Kd a base colour texture (PNG or JPEG; embedded in a .glb, referenced\n"
    "from a .gltf). Faces before any usemtl get no material. All primitives share\n"
    "the vertices: the surface stays watertight across material borders. A\n"
    "missing .mtl or image, a bad .mtl line or an undefined material is a warning;\n"
    "the rest is converted. Several primitives are written from memory (not\n"
    "streamed). See docs/cli.md.\n"
    "Big meshes of one primitive (no --curvature, no texture coordinates) are\n"
    "streamed as they are made, in the tessellator's order (see --optimize);\n"
    "--quantize and --compress need the whole mesh and write it from memory.\n"
    "The output is written to a temporary file beside it and renamed at the end:\n"
    "an error never leaves a partial file.\n";

std::string base_name(const std::string &path)
{
    size_t s = path.find_last_of('/');
    std::string b = s == std::string::npos ? path : path.substr(s + 1);
    size_t dot = b.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? b : b.substr(0, dot);
}

// Streams a tessellation without texture coordinates or curvature, in one
// primitive, into the output as it is made (big meshes only: uint32
// indices).
class StreamSink : public TessSink {
public:
    StreamSink(GltfOutput &out, const std::string &name, const std::string &generator, const std::string &extras,
               const GltfScene &scene)
        : out_(out), name_(name), generator_(generator), extras_(extras), scene_(scene) {}
    bool accept(size_t points, size_t indices) override
    {
        if (out_.encoding().quantize || out_.encoding().compress) return false;  // needs the whole mesh
        // uint16 indices, or a buffer too big for a .glb: the in-memory
        // path decides and says so.
        if (points <= 65535) return false;
        if (out_.binary() && (static_cast<double>(points) * 24 + static_cast<double>(indices) * 4) > 4.0e9)
            return false;
        out_.stream_begin(name_, generator_, extras_, {{"POSITION", 3}, {"NORMAL", 3}}, points, indices, scene_);
        out_.stream_counts(points, indices);
        return true;
    }
    bool indices(size_t first, const uint32_t *v, size_t n) override { return out_.stream_indices(first, v, n); }
    bool points(size_t first, size_t n, const float *P, const float *N) override
    {
        return out_.stream_attribute(0, first, P, n) && out_.stream_attribute(1, first, N, n);
    }

private:
    GltfOutput &out_;
    std::string name_, generator_, extras_;
    const GltfScene &scene_;
};

std::string json_number(double d)
{
    if (!std::isfinite(d)) return "null";
    char b[40];
    std::snprintf(b, sizeof b, "%.9g", d);
    return b;
}

// The in-memory path: every attribute gathered through the vertex remap,
// curvature colours from the whole range.
bool write_in_memory(TessMesh &tm, const TessOptions &opt, GltfOutput &out, const std::string &name,
                     const std::string &generator, std::string extras, bool range_given, double range_lo,
                     double range_hi, GltfScene scene, std::string &err)
{
    const bool identity = tm.vertex_point.size() == tm.point_count && !tm.has_texcoord();
    const uint32_t *remap = identity ? nullptr : tm.vertex_point.data();
    GltfMesh gm;
    gm.name = name;
    gm.generator = generator;
    gm.vertex_count = tm.vertex_count();
    gm.attributes.push_back({"POSITION", 3, tm.position.data(), remap});
    if (tm.vertex_normal.empty()) gm.attributes.push_back({"NORMAL", 3, tm.normal.data(), remap});
    else gm.attributes.push_back({"NORMAL", 3, tm.vertex_normal.data(), nullptr});  // split along creases
    if (tm.has_texcoord()) gm.attributes.push_back({"TEXCOORD_0", 2, tm.texcoord.data(), nullptr});
    std::vector<float> colour;
    if (opt.curvature) {
        for (float &h : tm.mean_curvature) if (!std::isfinite(h)) h = 0;
        for (float &k : tm.gaussian_curvature) if (!std::isfinite(k)) k = 0;
        double lo = range_lo, hi = range_hi;
        if (!range_given) {
            hi = symmetric_range(tm.mean_curvature);
            lo = -hi;
        }
        colour.resize(3 * tm.mean_curvature.size());
        for (size_t i = 0; i < tm.mean_curvature.size(); ++i)
            cool_warm((tm.mean_curvature[i] - lo) / (hi - lo), &colour[3 * i]);
        gm.attributes.push_back({"COLOR_0", 3, colour.data(), remap});
        gm.attributes.push_back({"_MEAN_CURVATURE", 1, tm.mean_curvature.data(), remap});
        gm.attributes.push_back({"_GAUSSIAN_CURVATURE", 1, tm.gaussian_curvature.data(), remap});
        if (range_given)
            extras += ",\"color_map\":\"Moreland cool-warm over mean_curvature_range (blue low, grey at the "
                      "middle, red high)\"";
        else
            extras += ",\"color_map\":\"Moreland cool-warm (blue negative, grey 0, red positive mean "
                      "curvature)\"";
        extras += ",\"mean_curvature_range\":[" + json_number(lo) + "," + json_number(hi) + "]";
    }
    extras += "}}";
    gm.asset_extras_json = extras;
    gm.indices = tm.indices.data();
    gm.index_count = tm.indices.size();
    gm.scene = std::move(scene);
    return out.write(gm, err);
}

}  // namespace

int run_tessellate(int argc, char **argv)
{
    const std::string cmd = "tessellate";
    std::string input, output;
    TessOptions opt;
    SchemeChoice scheme;
    BoundaryChoice boundary;
    bool rule_given = false, delta_given = false, level_given = false, quiet = false;
    bool ptex_uv = false, range_given = false, timings = false, uv_given = false;
    GltfEncoding encoding;
    bool no_optimize = false;
    GroupMode groups = GroupMode::none;
    double range_lo = 0, range_hi = 0;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i], err;
        if (a == "-h" || a == "--help") {
            std::fputs(kHelp, stdout);
            if (!meshopt_available())
                std::fputs("This build has no meshoptimizer: the order is always kept and --compress is refused.\n",
                           stdout);
            return kExitOk;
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
        if (a == "-o" || a == "--output" || a == "--level" || a == "--tolerance" || a == "--threads") {
            if (i + 1 >= argc) return usage_error(cmd, a + " needs a value");
            std::string v = argv[++i];
            if (a == "-o" || a == "--output") {
                output = v;
            } else if (a == "--threads") {
                if (!parse_int_arg(v, &opt.threads) || opt.threads < 1 || opt.threads > 256)
                    return usage_error(cmd, "--threads must be an integer in 1..256, not '" + v + "'");
            } else if (a == "--level") {
                if (!parse_int_arg(v, &opt.level) || opt.level < 0 || opt.level > kMaxLevel)
                    return usage_error(cmd, "--level must be an integer in 0.." +
                                                std::to_string(kMaxLevel) + ", not '" + v + "'");
                level_given = true;
            } else {
                if (!parse_double_arg(v, &opt.tolerance) || !(opt.tolerance > 0))
                    return usage_error(cmd, "--tolerance must be a positive number, not '" + v + "'");
            }
        } else if (a == "--curvature") {
            opt.curvature = true;
        } else if (a == "--curvature-range") {
            if (i + 1 >= argc) return usage_error(cmd, a + " needs a value");
            std::string v = argv[++i];
            size_t colon = v.find(':');
            if (colon == std::string::npos || !parse_double_arg(v.substr(0, colon), &range_lo) ||
                !parse_double_arg(v.substr(colon + 1), &range_hi) || !(range_lo < range_hi))
                return usage_error(cmd, "--curvature-range must be LO:HI with LO < HI, not '" + v + "'");
            range_given = true;
        } else if (a == "--groups") {
            if (i + 1 >= argc) return usage_error(cmd, a + " needs a value");
            std::string v = argv[++i];
            if (!parse_group_mode(v, &groups))
                return usage_error(cmd, "--groups must be none, meshes or nodes, not '" + v + "'");
        } else if (a == "--no-optimize") {
            encoding.optimize = false;
            no_optimize = true;
        } else if (a == "--optimize") {
            encoding.optimize_streamed = true;
        } else if (a == "--quantize") {
            encoding.quantize = true;
        } else if (a == "--compress") {
            encoding.compress = true;
        } else if (a == "--uv-interpolation") {
            if (i + 1 >= argc) return usage_error(cmd, a + " needs a value");
            std::string v = argv[++i];
            if (!parse_uv_interpolation(v, &opt.uv_interpolation))
                return usage_error(cmd, "--uv-interpolation must be none, corners-only, corners-plus1, corners-plus2, "
                                        "boundaries or all, not '" + v + "'");
            uv_given = true;
        } else if (a == "--ptex-uv") {
            ptex_uv = true;
        } else if (a == "--quiet") {
            quiet = true;
        } else if (a == "--timings") {
            timings = true;
        } else if (!a.empty() && a[0] == '-' && a != "-") {
            return usage_error(cmd, "unknown option '" + a + "'");
        } else if (input.empty()) {
            input = a;
        } else {
            return usage_error(cmd, "unexpected argument '" + a + "'");
        }
    }
    if (input.empty()) return usage_error(cmd, "no input OBJ file");
    if (output.empty()) return usage_error(cmd, "no output file (-o OUT.glb or OUT.gltf)");
    if (range_given && !opt.curvature) return usage_error(cmd, "--curvature-range needs --curvature");
    if (uv_given && ptex_uv) return usage_error(cmd, "--uv-interpolation and --ptex-uv exclude each other");
    if (level_given && opt.tolerance > 0)
        return usage_error(cmd, "--level and --tolerance exclude each other");
    if (no_optimize && encoding.optimize_streamed)
        return usage_error(cmd, "--optimize and --no-optimize exclude each other");
    // Uniform grids come out banded (face_triangulation.cpp): ACMR 0.60-0.63
    // against 0.685 after meshoptimizer's pass (test_cli_compact), so the
    // pass is only the default for adaptive meshes (--optimize asks for it:
    // it makes compressed output 15 % smaller, bench_tessellate).
    if (opt.tolerance == 0 && !encoding.optimize_streamed) encoding.optimize = false;
    {
        std::string err;
        if (!finish_scheme(scheme, rule_given, delta_given, err)) return usage_error(cmd, err);
        bool binary;
        if (!gltf_name_ok(output, &binary))
            return usage_error(cmd, "output name must end in .glb or .gltf: '" + output + "'");
        if (encoding.compress && !meshopt_available())
            return usage_error(cmd, "--compress needs meshoptimizer, which this build of ccsmooth lacks "
                                    "(install libmeshoptimizer-dev and rebuild)");
    }

    use_huge_page_heap();  // the big arrays are touched once: fewer page faults
    Progress progress(!quiet);
    std::string err;
    // Create the output's temporary files first: an unwritable target fails
    // before any work.
    GltfOutput out;
    out.set_encoding(encoding);
    if (!out.open(output, err)) {
        std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
        return kExitFailure;
    }
    LoadedMesh mesh;
    if (!mesh.load(input, err, boundary)) {
        std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
        return kExitFailure;
    }
    const double t_read = progress.seconds(), c_read = process_cpu_seconds();
    // The surface is built on a thread of its own while the topology, the
    // rates and the triangles (which need only the OBJ) are made; its error,
    // if any, is the one reported.
    std::string build_err;
    double t_build = 0;
    auto build = [&]() -> const ccs_surface * {
        const double t = progress.seconds();
        const bool ok = mesh.build(scheme, build_err);
        t_build = progress.seconds() - t;
        return ok ? mesh.surface() : nullptr;
    };
    SurfaceFuture surface;
    if (opt.threads != 1) {
        try {
            surface = std::async(std::launch::async, build).share();
        } catch (const std::system_error &) {
        }
    }
    if (!surface.valid()) surface = ready_surface(build());  // one thread asked for, or none to be had
    auto build_failed = [&]() {
        if (surface.get()) return false;
        std::fprintf(stderr, "ccsmooth: %s\n", build_err.c_str());
        return true;
    };
    if (!quiet) std::fputs(mesh.tag_warnings().c_str(), stderr);

    opt.tex = ptex_uv ? TexMode::ptex : (mesh.obj().face_texcoords ? TexMode::obj : TexMode::none);
    opt.tags = &mesh.tags();
    if (uv_given && opt.tex == TexMode::none && !quiet)
        std::fprintf(stderr, "ccsmooth: %s: warning: --uv-interpolation has no effect: no face has vt\n",
                     input.c_str());
    const std::string name = base_name(input);
    // Materials and groups: one primitive (streamable) or several, whose
    // triangles are sorted into place after the tessellation.
    GltfScene scene;
    const ObjParts parts = read_obj_parts(mesh.obj(), input, name);
    const bool single = single_primitive(parts, groups, name, scene);
    std::string material_warnings = parts.warnings;
    add_materials(parts.materials, opt.tex != TexMode::none, output, scene, material_warnings);
    if (!quiet) std::fputs(material_warnings.c_str(), stderr);
    opt.record_face_ranges = !single;
    opt.progress = [&](const char *phase, long long done, long long total) {
        progress.update(phase, done, total);
    };
    const std::string generator = "ccsmooth " + std::to_string(CCSMOOTH_VERSION_MAJOR) + "." +
                                  std::to_string(CCSMOOTH_VERSION_MINOR) + "." +
                                  std::to_string(CCSMOOTH_VERSION_PATCH);
    std::string extras = "{\"ccsmooth\":{\"source\":" + json_string(input) +
                         ",\"scheme\":" + json_string(scheme.describe()) +
                         ",\"boundary\":" + json_string(boundary_name(mesh.tags().boundary));
    if (opt.tolerance > 0) extras += ",\"tolerance\":" + json_number(opt.tolerance);
    else extras += ",\"level\":" + std::to_string(opt.level);
    if (opt.tex == TexMode::ptex) extras += ",\"texcoord\":\"ptex (u,v)\"";
    else if (opt.tex == TexMode::obj)
        extras += std::string(",\"texcoord\":\"obj vt, v flipped\",\"uv_interpolation\":\"") +
                  uv_interpolation_name(opt.uv_interpolation) + "\"";
    StreamSink sink(out, name, generator, extras + "}}", scene);
    opt.sink = single ? &sink : nullptr;
    TessMesh tm;
    if (!tessellate(mesh.obj(), surface, opt, tm, err)) {
        progress.finish();
        if (build_failed()) return kExitFailure;
        if (!out.write_error().empty())
            std::fprintf(stderr, "ccsmooth: %s\n", out.write_error().c_str());
        else
            std::fprintf(stderr, "ccsmooth: %s: %s\n", input.c_str(), err.c_str());
        return kExitFailure;
    }
    progress.finish();
    if (!quiet && !tm.uv_warning.empty())
        std::fprintf(stderr, "ccsmooth: %s: warning: %s\n", input.c_str(), tm.uv_warning.c_str());
    if (!quiet && tm.rate_capped_sides > 0)
        std::fprintf(stderr,
                     "ccsmooth: warning: %d ptex faces needed more than %d segments per side; the "
                     "tolerance is not met there\n",
                     tm.rate_capped_sides, opt.max_rate);

    const double t_write0 = progress.seconds(), c_write0 = process_cpu_seconds();
    if (tm.streamed) {
        if (!out.stream_finish(err)) {
            std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
            return kExitFailure;
        }
    } else {
        if (!single) split_primitives(parts, groups, name, tm.ptex_base_face, tm.ptex_index_end, tm.indices, scene);
        else if (!scene.meshes.empty()) scene.meshes[0].primitives[0].count = tm.indices.size();  // all of them
        if (!write_in_memory(tm, opt, out, name, generator, extras, range_given, range_lo, range_hi,
                             std::move(scene), err)) {
            std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
            return kExitFailure;
        }
    }
    const size_t vertices = tm.streamed ? tm.point_count : tm.vertex_count();
    if (timings) {
        const double t_end = progress.seconds(), c_end = process_cpu_seconds();
        std::fprintf(stderr,
                     "ccsmooth: timings, wall / cpu seconds: read %.3f / %.3f, topology and rates %.3f / %.3f "
                     "(surface built alongside in %.3f), points and triangles (%d evaluation threads alongside) "
                     "%.3f / %.3f, rest of the evaluation (%d threads) %.3f / %.3f, attributes and write %.3f / "
                     "%.3f, total %.3f / %.3f%s\n",
                     t_read, c_read, tm.seconds_rates, tm.cpu_rates, t_build,
                     eval_threads(opt.threads, tm.point_count) - 1, tm.seconds_build, tm.cpu_build,
                     eval_threads(opt.threads, tm.point_count), tm.seconds_evaluate, tm.cpu_evaluate,
                     t_end - t_write0 + (t_write0 - t_read - tm.seconds_rates - tm.seconds_build -
                                         tm.seconds_evaluate),
                     c_end - c_write0 + (c_write0 - c_read - tm.cpu_rates - tm.cpu_build - tm.cpu_evaluate),
                     t_end, c_end, tm.streamed ? " (streamed: written during the phases)" : "");
    }
    if (!quiet)
        std::fprintf(stderr,
                     "ccsmooth: %s: %d faces (%d ptex), %zu vertices, %zu triangles, %.3f s -> %s "
                     "(%llu bytes)\n",
                     input.c_str(), mesh.obj().face_count, tm.ptex_faces, vertices,
                     tm.index_count / 3, progress.seconds(), output.c_str(),
                     static_cast<unsigned long long>(out.bytes_written()));
    return kExitOk;
}

}  // namespace ccs_cli
