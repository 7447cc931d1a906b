// Suite 'cli': optimised and compact output of `ccsmooth tessellate`
// (default vertex cache / fetch order, --no-optimize, --quantize,
// --compress), every combination on closed and open meshes, in memory and
// streamed, with materials and nodes, curvature colours, ptex and tiled
// texture coordinates, vertices split along creases. Each output is decoded here (EXT_meshopt_compression
// through meshoptimizer's decoders, KHR_mesh_quantization through the
// node's transform) and checked against the --no-optimize plain output,
// which test_cli_tessellate checks against the library:
//   - unquantised: the same vertices (all attributes bit for bit) and, per
//     primitive, the same triangles with the same winding, only reordered;
//   - after welding by position, closed meshes stay watertight and
//     consistently oriented (each directed edge once, its reverse once);
//     open ones keep every directed edge at most once;
//   - quantised, against the unquantised output of the same order: each
//     position within 1/65535 of the bounding box per axis, normals within
//     1 degree (8-bit) or 0.05 degree (16-bit) after the node's inverse
//     transpose, texture coordinates and colours within half a step;
//   - compressed: the bufferView and fallback buffer layout of the
//     extension, both extensions required when used;
//   - ACMR / ATVR (meshopt_analyzeVertexCache, FIFO of 16 and of 32) and
//     overfetch before and after, and file sizes, printed for cage.obj at
//     levels 4 (in memory) and 5 (streamed: kept in order by default,
//     reordered per chunk with --optimize).
// With a second argument (validate_gltf.js) the same outputs are only made
// and run through the Khronos validator: 0 errors and 0 warnings (77:
// skipped without node or the validator).
// Usage: test_cli_compact PATH/TO/ccsmooth [PATH/TO/validate_gltf.js]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#ifdef CCS_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include "cli_test_util.h"
#include "gltf_json.h"

using namespace clitest;
using nlohmann::json;

namespace {

std::string g_tool;
std::vector<std::string> g_outputs;  // for the validator
bool g_checks = true;                // false: only make the outputs and validate them
#ifdef CCS_HAVE_MESHOPTIMIZER
const bool kMeshopt = true;
#else
const bool kMeshopt = false;
#endif

// An output read back: indices per primitive, attributes as doubles,
// positions and normals mapped by the node's transform.
struct Decoded {
    bool ok = false;
    size_t vertices = 0;
    std::vector<std::vector<uint32_t>> primitives;
    std::map<std::string, std::vector<double>> attr;
    std::map<std::string, int> comps, types;
    double scale[3] = {1, 1, 1};
    uint64_t bytes = 0;  // file sizes
};

bool has_ext(const json &j, const char *list, const char *name)
{
    if (!j.contains(list)) return false;
    for (const auto &e : j[list])
        if (e == name) return true;
    return false;
}

// A view's bytes, decompressed when the extension says so (checking its
// layout rules).
std::string view_bytes(const GltfJson &g, size_t v, const std::string &tag)
{
    const json &bv = g.j["bufferViews"][v];
    if (!bv.contains("extensions") || !bv["extensions"].contains("EXT_meshopt_compression")) {
        CHECK_MSG(bv["buffer"] == 0, "%s: view %zu: buffer %d", tag.c_str(), v, bv["buffer"].get<int>());
        return g.view(static_cast<int>(v));
    }
    const json &e = bv["extensions"]["EXT_meshopt_compression"];
    const size_t count = e["count"], stride = e["byteStride"];
    const std::string mode = e["mode"];
    CHECK_MSG(e["buffer"] == 0 && bv["buffer"] == 1, "%s: view %zu buffers", tag.c_str(), v);
    CHECK_MSG(bv["byteLength"] == count * stride, "%s: view %zu length", tag.c_str(), v);
    CHECK_MSG(!bv.contains("byteStride") || bv["byteStride"] == stride, "%s: view %zu stride", tag.c_str(), v);
    CHECK_MSG(mode == "ATTRIBUTES" ? stride % 4 == 0 : (mode == "TRIANGLES" && count % 3 == 0 &&
                                                        (stride == 2 || stride == 4)),
              "%s: view %zu mode %s stride %zu", tag.c_str(), v, mode.c_str(), stride);
    const json &fb = g.j["buffers"][1];
    CHECK_MSG(!fb.contains("uri") && fb["extensions"]["EXT_meshopt_compression"]["fallback"] == true &&
                  bv.value("byteOffset", size_t(0)) + count * stride <= fb["byteLength"].get<size_t>(),
              "%s: fallback buffer", tag.c_str());
    std::string out(count * stride, '\0');
#ifdef CCS_HAVE_MESHOPTIMIZER
    const std::string src = g.bin.substr(e.value("byteOffset", size_t(0)), e["byteLength"].get<size_t>());
    const unsigned char *s = reinterpret_cast<const unsigned char *>(src.data());
    int rc = mode == "ATTRIBUTES" ? meshopt_decodeVertexBuffer(&out[0], count, stride, s, src.size())
                                  : meshopt_decodeIndexBuffer(&out[0], count, stride, s, src.size());
    CHECK_MSG(rc == 0, "%s: view %zu does not decode (%d)", tag.c_str(), v, rc);
#endif
    return out;
}

std::vector<double> accessor(const GltfJson &g, const std::vector<std::string> &views, int a, int *nc, int *type)
{
    const json &ac = g.j["accessors"][static_cast<size_t>(a)];
    const std::string t = ac["type"];
    *nc = t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : 4;
    *type = ac["componentType"];
    const int w = *type == 5126 || *type == 5125 ? 4 : *type == 5122 || *type == 5123 ? 2 : 1;
    const size_t v = ac["bufferView"], n = ac["count"], off = ac.value("byteOffset", size_t(0));
    const size_t stride = g.j["bufferViews"][v].value("byteStride", static_cast<size_t>(*nc * w));
    const bool norm = ac.value("normalized", false);
    std::vector<double> out(n * static_cast<size_t>(*nc));
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < *nc; ++c) {
            const char *p = views[v].data() + off + i * stride + static_cast<size_t>(c * w);
            double x = 0;
            switch (*type) {
            case 5120: { int8_t q; std::memcpy(&q, p, 1); x = norm ? std::max(q / 127.0, -1.0) : q; break; }
            case 5121: { uint8_t q; std::memcpy(&q, p, 1); x = norm ? q / 255.0 : q; break; }
            case 5122: { int16_t q; std::memcpy(&q, p, 2); x = norm ? std::max(q / 32767.0, -1.0) : q; break; }
            case 5123: { uint16_t q; std::memcpy(&q, p, 2); x = norm ? q / 65535.0 : q; break; }
            case 5125: { uint32_t q; std::memcpy(&q, p, 4); x = q; break; }
            default: { float q; std::memcpy(&q, p, 4); x = q; }
            }
            out[i * static_cast<size_t>(*nc) + static_cast<size_t>(c)] = x;
        }
    return out;
}

Decoded decode(const std::string &path)
{
    Decoded d;
    GltfJson g;
    std::string err;
    CHECK_MSG(load_gltf_json(path, g, err), "%s", err.c_str());
    if (!err.empty()) return d;
    d.bytes = read_file(path).size();
    if (path.compare(path.size() - 5, 5, ".gltf") == 0)
        d.bytes += read_file(path.substr(0, path.size() - 5) + ".bin").size();
    std::vector<std::string> views;
    bool compressed = false;
    for (size_t v = 0; v < g.j["bufferViews"].size(); ++v) {
        compressed |= g.j["bufferViews"][v].contains("extensions");
        views.push_back(view_bytes(g, v, path));
    }
    CHECK_MSG(compressed == (has_ext(g.j, "extensionsUsed", "EXT_meshopt_compression") &&
                             has_ext(g.j, "extensionsRequired", "EXT_meshopt_compression")),
              "%s: EXT_meshopt_compression declared", path.c_str());
    // Every mesh node carries the same transform (the meshes share the vertices).
    double t[3] = {0, 0, 0};
    bool first = true, transform = false;
    for (const json &n : g.j["nodes"]) {
        if (!n.contains("mesh")) continue;
        double tn[3] = {0, 0, 0}, sn[3] = {1, 1, 1};
        for (int c = 0; c < 3; ++c) {
            if (n.contains("translation")) tn[c] = n["translation"][static_cast<size_t>(c)];
            if (n.contains("scale")) sn[c] = n["scale"][static_cast<size_t>(c)];
        }
        transform |= n.contains("scale");
        CHECK_MSG(first || (std::memcmp(t, tn, sizeof t) == 0 && std::memcmp(d.scale, sn, sizeof sn) == 0),
                  "%s: mesh nodes differ", path.c_str());
        std::memcpy(t, tn, sizeof t);
        std::memcpy(d.scale, sn, sizeof sn);
        first = false;
    }
    json attributes;
    for (const json &m : g.j["meshes"])
        for (const json &p : m["primitives"]) {
            if (attributes.is_null()) attributes = p["attributes"];
            CHECK_MSG(p["attributes"] == attributes, "%s: primitives do not share the attributes", path.c_str());
            int nc, type;
            std::vector<double> ix = accessor(g, views, p["indices"], &nc, &type);
            d.primitives.emplace_back(ix.begin(), ix.end());
        }
    bool quantized = false;
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        int nc, type;
        std::vector<double> v = accessor(g, views, it.value(), &nc, &type);
        d.vertices = v.size() / static_cast<size_t>(nc);
        quantized |= (it.key() == "POSITION" || it.key() == "NORMAL" || it.key().compare(0, 9, "TEXCOORD_") == 0) &&
                     type != 5126;
        if (it.key() == "POSITION")
            for (size_t i = 0; i < v.size(); ++i) v[i] = t[i % 3] + d.scale[i % 3] * v[i];
        if (it.key() == "NORMAL")  // the inverse transpose of the node's scale
            for (size_t i = 0; i < v.size(); i += 3) {
                double n[3], l = 0;
                for (int c = 0; c < 3; ++c) {
                    n[c] = v[i + static_cast<size_t>(c)] / d.scale[c];
                    l += n[c] * n[c];
                }
                for (int c = 0; c < 3; ++c) v[i + static_cast<size_t>(c)] = n[c] / std::sqrt(l);
            }
        d.attr[it.key()] = v;
        d.comps[it.key()] = nc;
        d.types[it.key()] = type;
    }
    CHECK_MSG(transform == quantized, "%s: node transform without quantised positions or the reverse", path.c_str());
    CHECK_MSG(quantized == (has_ext(g.j, "extensionsUsed", "KHR_mesh_quantization") &&
                            has_ext(g.j, "extensionsRequired", "KHR_mesh_quantization")),
              "%s: KHR_mesh_quantization declared", path.c_str());
    d.ok = d.attr.count("POSITION") != 0;
    return d;
}

// Each vertex as the bytes of all its attributes.
std::vector<std::string> vertex_keys(const Decoded &d)
{
    std::vector<std::string> k(d.vertices);
    for (const auto &a : d.attr) {
        const size_t nc = static_cast<size_t>(d.comps.at(a.first));
        for (size_t v = 0; v < d.vertices; ++v)
            k[v].append(reinterpret_cast<const char *>(&a.second[v * nc]), nc * sizeof(double));
    }
    return k;
}

// Each vertex numbered by the rank of `key` among the distinct keys
// (sorting, not maps: the test also runs under valgrind).
template <class Key>
std::vector<uint32_t> ranks(const std::vector<Key> &key, std::vector<Key> *sorted = nullptr)
{
    std::vector<uint32_t> order(key.size()), rank(key.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<uint32_t>(i);
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
    uint32_t r = 0;
    for (size_t i = 0; i < order.size(); ++i) {
        if (i && key[order[i - 1]] < key[order[i]]) ++r;
        rank[order[i]] = r;
        if (sorted) sorted->push_back(key[order[i]]);
    }
    return rank;
}

// Triangles by vertex rank, each rotated to start at its least corner
// (winding kept), sorted.
std::vector<std::array<uint32_t, 3>> triangle_set(const std::vector<uint32_t> &ix, const std::vector<uint32_t> &id)
{
    std::vector<std::array<uint32_t, 3>> t;
    t.reserve(ix.size() / 3);
    for (size_t i = 0; i + 2 < ix.size(); i += 3) {
        std::array<uint32_t, 3> a = {id[ix[i]], id[ix[i + 1]], id[ix[i + 2]]};
        while (a[0] > a[1] || a[0] > a[2]) a = {a[1], a[2], a[0]};
        t.push_back(a);
    }
    std::sort(t.begin(), t.end());
    return t;
}

// The reference's sorted vertex keys and triangle sets, made once.
struct Reference {
    std::vector<std::string> keys;
    std::vector<std::vector<std::array<uint32_t, 3>>> triangles;
};

Reference reference(const Decoded &ref)
{
    Reference r;
    const std::vector<uint32_t> id = ranks(vertex_keys(ref), &r.keys);
    for (const auto &ix : ref.primitives) r.triangles.push_back(triangle_set(ix, id));
    return r;
}

// The same vertices (all attributes, bit for bit) and, per primitive, the
// same triangles with the same winding, in any order.
void check_permutation(const Decoded &x, const Reference &ref, const std::string &tag)
{
    CHECK_MSG(x.vertices == ref.keys.size() && x.primitives.size() == ref.triangles.size(),
              "%s: %zu vertices, %zu primitives; reference %zu, %zu", tag.c_str(), x.vertices, x.primitives.size(),
              ref.keys.size(), ref.triangles.size());
    if (x.vertices != ref.keys.size() || x.primitives.size() != ref.triangles.size()) return;
    std::vector<std::string> sx;
    const std::vector<uint32_t> idx = ranks(vertex_keys(x), &sx);
    CHECK_MSG(sx == ref.keys, "%s: the vertices are not those of the reference", tag.c_str());
    if (sx != ref.keys) return;
    for (size_t p = 0; p < x.primitives.size(); ++p)
        CHECK_MSG(triangle_set(x.primitives[p], idx) == ref.triangles[p],
                  "%s: primitive %zu: not the reference's triangles", tag.c_str(), p);
}

// Welded by position: closed, each directed edge once and its reverse
// once; open, each directed edge at most once.
void check_watertight(const Decoded &d, bool closed, const std::string &tag)
{
    const std::vector<double> &P = d.attr.at("POSITION");
    std::vector<std::array<double, 3>> pos(d.vertices);
    for (size_t v = 0; v < d.vertices; ++v) pos[v] = {P[3 * v], P[3 * v + 1], P[3 * v + 2]};
    const std::vector<uint32_t> w = ranks(pos);
    std::vector<uint64_t> edges;
    long long degenerate = 0;
    for (const auto &ix : d.primitives)
        for (size_t i = 0; i + 2 < ix.size(); i += 3) {
            const uint32_t t[3] = {w[ix[i]], w[ix[i + 1]], w[ix[i + 2]]};
            degenerate += t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
            for (int k = 0; k < 3; ++k) edges.push_back(static_cast<uint64_t>(t[k]) << 32 | t[(k + 1) % 3]);
        }
    std::vector<uint64_t> reversed(edges.size());
    for (size_t i = 0; i < edges.size(); ++i) reversed[i] = edges[i] << 32 | edges[i] >> 32;
    std::sort(edges.begin(), edges.end());
    std::sort(reversed.begin(), reversed.end());
    long long bad = 0;
    for (size_t i = 0; i + 1 < edges.size(); ++i) bad += edges[i + 1] == edges[i];
    if (closed && edges != reversed) ++bad;  // with no repeats: every edge's reverse is there
    CHECK_MSG(bad == 0 && degenerate == 0, "%s: %lld bad edges, %lld degenerate triangles", tag.c_str(), bad,
              degenerate);
}

// The same triangles in the same order, each up to a rotation (the index
// codec may rotate a triangle; it keeps the winding).
bool same_triangles(const Decoded &x, const Decoded &y)
{
    if (x.primitives.size() != y.primitives.size()) return false;
    for (size_t p = 0; p < x.primitives.size(); ++p) {
        const std::vector<uint32_t> &a = x.primitives[p], &b = y.primitives[p];
        if (a.size() != b.size()) return false;
        for (size_t i = 0; i + 2 < a.size(); i += 3) {
            bool rotation = false;
            for (size_t r = 0; r < 3; ++r)
                rotation |= a[i] == b[i + r] && a[i + 1] == b[i + (r + 1) % 3] && a[i + 2] == b[i + (r + 2) % 3];
            if (!rotation) return false;
        }
    }
    return true;
}

struct QuantError {
    double position = 0;  // worst |error| / (extent / 65535) over the axes
    double normal_deg = 0, texcoord = 0, color = 0;
};

// x quantised, y its unquantised twin in the same order.
QuantError check_quantized(const Decoded &x, const Decoded &y, const std::string &tag)
{
    QuantError q;
    CHECK_MSG(x.vertices == y.vertices && same_triangles(x, y), "%s: order differs from its twin", tag.c_str());
    if (x.vertices != y.vertices || x.attr.size() != y.attr.size()) return q;
    const std::vector<double> &P = y.attr.at("POSITION");
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (size_t i = 0; i < P.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], P[i]);
        hi[i % 3] = std::max(hi[i % 3], P[i]);
    }
    for (size_t i = 0; i < P.size(); ++i)
        q.position = std::max(q.position, std::fabs(x.attr.at("POSITION")[i] - P[i]) /
                                              ((hi[i % 3] - lo[i % 3]) / 65535));
    CHECK_MSG(q.position <= 1, "%s: a position is %.3g steps (1/65535 of the box) off", tag.c_str(), q.position);
    for (const auto &a : y.attr) {
        const std::vector<double> &xv = x.attr.at(a.first), &yv = a.second;
        const int type = x.types.at(a.first);
        if (a.first == "POSITION") continue;
        if (a.first == "NORMAL") {
            for (size_t i = 0; i < yv.size(); i += 3) {
                double dot = xv[i] * yv[i] + xv[i + 1] * yv[i + 1] + xv[i + 2] * yv[i + 2];
                q.normal_deg = std::max(q.normal_deg, std::acos(std::min(1.0, dot)) * 57.29577951308232);
            }
            const double bound = type == 5120 ? 1.0 : type == 5122 ? 0.05 : 0;
            CHECK_MSG(q.normal_deg <= bound, "%s: a normal is %.3g degrees off (type %d)", tag.c_str(), q.normal_deg,
                      type);
            continue;
        }
        double worst = 0;
        for (size_t i = 0; i < yv.size(); ++i) worst = std::max(worst, std::fabs(xv[i] - yv[i]));
        const double bound = type == 5123 ? 0.5 / 65535 : type == 5121 ? 0.5 / 255 : 0;
        CHECK_MSG(worst <= bound * (1 + 1e-6), "%s: %s %.3g off (type %d)", tag.c_str(), a.first.c_str(), worst,
                  type);
        if (a.first.compare(0, 9, "TEXCOORD_") == 0) q.texcoord = worst * 65535;
        if (a.first.compare(0, 6, "COLOR_") == 0) q.color = worst * 255;
    }
    return q;
}

std::string combo_name(int c)
{
    std::string s = c & 1 ? "noopt" : "opt";
    if (c & 2) s += "_q";
    if (c & 4) s += "_c";
    return s;
}

std::vector<std::string> combo_args(int c)
{
    std::vector<std::string> a;
    if (c & 1) a.push_back("--no-optimize");
    if (c & 2) a.push_back("--quantize");
    if (c & 4) a.push_back("--compress");
    return a;
}

struct Case {
    std::string name, obj;
    std::vector<std::string> args;
    bool closed;
    std::vector<std::string> exts;
};

// Every combination of a case; returns the decoded outputs by combination.
std::map<int, Decoded> run_case(const Case &k, const TempDir &dir)
{
    std::map<int, Decoded> out;
    for (const std::string &ext : k.exts)
        for (int c = 0; c < 8; ++c) {
            const std::string tag = k.name + "_" + combo_name(c) + ext;
            const std::string path = dir / tag;
            std::vector<std::string> argv = {g_tool, "tessellate", k.obj, "-o", path, "--quiet"};
            argv.insert(argv.end(), k.args.begin(), k.args.end());
            for (const std::string &a : combo_args(c)) argv.push_back(a);
            RunResult r = run(argv);
            CHECK_MSG(r.status == 0, "%s: exit %d: %s", tag.c_str(), r.status, r.err.c_str());
            if (r.status != 0) continue;
            g_outputs.push_back(path);
            if (!g_checks) continue;
            Decoded d = decode(path);
            if (!d.ok) continue;
            // The unquantised ones other than the default are the same
            // triangles as it (check_permutation).
            if (c == 0 || (c & 2)) check_watertight(d, k.closed, tag);
            if (ext == k.exts[0]) out[c] = std::move(d);
        }
    if (!g_checks) return out;
    const Decoded &plain = out[1];  // --no-optimize, plain
    const Reference ref = reference(plain);
    QuantError worst;
    for (auto &kv : out) {
        const std::string tag = k.name + "_" + combo_name(kv.first);
        if (kv.first == 1) continue;
        if (!(kv.first & 2)) {
            check_permutation(kv.second, ref, tag);
        } else {
            // The twin: unquantised, compressed, so written from memory too.
            QuantError e = check_quantized(kv.second, out[(kv.first & 1) | 4], tag);
            worst.position = std::max(worst.position, e.position);
            worst.normal_deg = std::max(worst.normal_deg, e.normal_deg);
            worst.texcoord = std::max(worst.texcoord, e.texcoord);
            worst.color = std::max(worst.color, e.color);
        }
    }
    const Decoded &q = out[2];
    const bool n8 = q.types.count("NORMAL") && q.types.at("NORMAL") == 5120;
    std::printf("  %-14s %7zu vertices: quantised error: position %.3f step(s) of 1/65535 of the box, normal %.3f deg "
                "(%s, box scale %.3g:%.3g:%.3g), uv %.3f, colour %.3f step(s); bytes plain %llu, quantised %llu, "
                "compressed %llu, both %llu\n",
                k.name.c_str(), plain.vertices, worst.position, worst.normal_deg, n8 ? "8-bit" : "16-bit", q.scale[0],
                q.scale[1], q.scale[2], worst.texcoord, worst.color, static_cast<unsigned long long>(out[0].bytes),
                static_cast<unsigned long long>(out[2].bytes), static_cast<unsigned long long>(out[4].bytes),
                static_cast<unsigned long long>(out[6].bytes));
    return out;
}

#ifdef CCS_HAVE_MESHOPTIMIZER
// ACMR / ATVR and overfetch (24-byte vertices) of a one-primitive output.
// What the default order must be against --no-optimize's.
enum class Expect {
    same,    // the tessellator's order kept
    better,  // reordered: ACMR (FIFO 16) under 0.9 times --no-optimize's
    bound    // reordered (--optimize): ACMR (FIFO 16) at most 0.7
};

void report_cache(const std::string &label, const Decoded &before, const Decoded &after, Expect expect)
{
    double acmr[2][2], atvr[2][2], fetch[2];
    const Decoded *d[2] = {&before, &after};
    for (int k = 0; k < 2; ++k) {
        const std::vector<uint32_t> &ix = d[k]->primitives[0];
        for (int c = 0; c < 2; ++c) {
            meshopt_VertexCacheStatistics s =
                meshopt_analyzeVertexCache(ix.data(), ix.size(), d[k]->vertices, c ? 32 : 16, 0, 0);
            acmr[k][c] = s.acmr;
            atvr[k][c] = s.atvr;
        }
        fetch[k] = meshopt_analyzeVertexFetch(ix.data(), ix.size(), d[k]->vertices, 24).overfetch;
    }
    std::printf("  %s: ACMR (FIFO 16) %.3f -> %.3f, ATVR %.3f -> %.3f; FIFO 32: ACMR %.3f -> %.3f, ATVR %.3f -> "
                "%.3f; overfetch %.3f -> %.3f\n",
                label.c_str(), acmr[0][0], acmr[1][0], atvr[0][0], atvr[1][0], acmr[0][1], acmr[1][1], atvr[0][1],
                atvr[1][1], fetch[0], fetch[1]);
    const bool ok = expect == Expect::same     ? acmr[1][0] == acmr[0][0]
                    : expect == Expect::better ? acmr[1][0] < acmr[0][0] * 0.9
                                               : acmr[1][0] <= 0.7;
    CHECK_MSG(ok, "%s: ACMR %.3f -> %.3f", label.c_str(), acmr[0][0], acmr[1][0]);
}
#endif

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s PATH/TO/ccsmooth [PATH/TO/validate_gltf.js]\n", argv[0]);
        return 2;
    }
    g_tool = argv[1];
    const bool validate = argc > 2;
    g_checks = !validate;
    if (validate && run({"node", "--version"}).status != 0) {
        std::printf("SKIP: node not found (install nodejs, then: npm ci --prefix tests/cli)\n");
        return 77;
    }
    if (validate && run({"node", argv[2]}).status == 77) {  // no files: only loads the validator
        std::printf("SKIP: gltf-validator not installed (run: npm ci --prefix tests/cli)\n");
        return 77;
    }
    TempDir dir;
    {
        RunResult h = run({g_tool, "tessellate", "--help"});
        CHECK(contains(h.out, "--no-optimize") && contains(h.out, "--quantize") && contains(h.out, "--compress"));
    }
    if (!kMeshopt) {
        // Built without meshoptimizer: nothing is reordered and --compress
        // is refused, saying why.
        const std::string cage = source_path("examples/cage.obj");
        RunResult a = run({g_tool, "tessellate", cage, "-o", dir / "a.glb", "--quiet"});
        RunResult b = run({g_tool, "tessellate", cage, "-o", dir / "b.glb", "--quiet", "--no-optimize"});
        CHECK(a.status == 0 && b.status == 0 && read_file(dir / "a.glb") == read_file(dir / "b.glb"));
        RunResult c = run({g_tool, "tessellate", cage, "-o", dir / "c.glb", "--compress"});
        CHECK_MSG(c.status == 2 && contains(c.err, "meshoptimizer"), "exit %d: %s", c.status, c.err.c_str());
        std::printf("SKIP: built without meshoptimizer (libmeshoptimizer-dev); checked that --compress is refused\n");
        return tu_failures ? 1 : 77;
    }
    const std::string holed = dir / "holed_grid.obj", tiled = dir / "tiled.obj", slab = dir / "slab.obj";
    write_file(holed, holed_grid_obj());
    // A cube whose texture coordinates repeat (0..2): kept as floats.
    write_file(tiled,
               "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
               "vt 0 0\nvt 2 0\nvt 2 2\nvt 0 2\n"
               "f 5/1 6/2 7/3 8/4\nf 1/1 2/2 6/3 5/4\nf 2/1 3/2 7/3 6/4\nf 1/1 4/2 3/3 2/4\nf 3/1 4/2 8/3 7/4\n"
               "f 4/1 1/2 5/3 8/4\n");
    // A box 10 times thinner than wide: 16-bit normals.
    write_file(slab,
               "v -1 -1 -0.1\nv 1 -1 -0.1\nv 1 1 -0.1\nv -1 1 -0.1\nv -1 -1 0.1\nv 1 -1 0.1\nv 1 1 0.1\n"
               "v -1 1 0.1\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 1 4 3 2\nf 3 4 8 7\nf 4 1 5 8\n");
    // A cube with all 12 edges creased: its vertices split along them, one
    // normal per side.
    const std::string sharp = dir / "sharp_cube.obj";
    write_file(sharp,
               "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
               "f 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 1 4 3 2\nf 3 4 8 7\nf 4 1 5 8\n"
               "t crease 24/1/0 0 1 1 2 2 3 3 0 4 5 5 6 6 7 7 4 0 4 1 5 2 6 3 7 10\n");
    const std::string cage = source_path("examples/cage.obj");
    const std::vector<Case> cases = {
        {"cage_l3", cage, {"--level", "3"}, true, {".glb", ".gltf"}},
        {"cage_l4", cage, {"--level", "4"}, true, {".glb"}},
        {"cage_l5_stream", cage, {"--level", "5"}, true, {".glb"}},
        {"cage_adaptive", cage, {"--tolerance", "3e-4"}, true, {".glb"}},
        {"box_materials", std::string(CCS_DATA_DIR) + "/materials/box.obj", {"--level", "2", "--groups", "nodes"},
         true, {".gltf", ".glb"}},
        {"holed_grid", holed, {"--level", "3"}, false, {".glb"}},
        {"cage_curv", cage, {"--level", "2", "--curvature"}, true, {".glb"}},
        {"torus_ptex", data_mesh("catmark_torus"), {"--level", "2", "--ptex-uv"}, true, {".glb"}},
        {"tiled_uv", tiled, {"--level", "2"}, true, {".glb"}},
        {"slab", slab, {"--level", "4"}, true, {".glb"}},
        {"sharp_cube", sharp, {"--level", "3"}, true, {".glb"}},
    };
    std::printf("every case in all 8 combinations of --no-optimize, --quantize, --compress:\n");
    std::map<std::string, std::map<int, Decoded>> all;
    for (const Case &k : cases) all[k.name] = run_case(k, dir);
    // The 16-bit normals where the box's sides differ by over 4x; floats
    // where the texture coordinates leave [0, 1].
    if (g_checks)
        CHECK(all["slab"][2].types["NORMAL"] == 5122 && all["torus_ptex"][2].types["NORMAL"] == 5120);
    if (g_checks) {
        CHECK(all["tiled_uv"][2].types["TEXCOORD_0"] == 5126 && all["torus_ptex"][2].types["TEXCOORD_0"] == 5123);
        CHECK(all["cage_curv"][2].types["COLOR_0"] == 5121 && all["cage_curv"][2].types["_MEAN_CURVATURE"] == 5126);
    }
#ifdef CCS_HAVE_MESHOPTIMIZER
    if (g_checks) std::printf("vertex cache (meshopt_analyzeVertexCache) and fetch, --no-optimize -> default:\n");
    if (g_checks) {
        // Uniform grids are made in cache order (bands of 7 columns): kept,
        // and ACMR (FIFO 16) near (7 + 1) / 14 (row by row it was 1.03-1.06).
        report_cache("cage.obj --level 4 (in memory, 38k vertices)", all["cage_l4"][1], all["cage_l4"][0],
                     Expect::same);
        report_cache("cage.obj --level 5 (streamed)", all["cage_l5_stream"][1], all["cage_l5_stream"][0],
                     Expect::same);
        report_cache("cage.obj --level 5 --quantize (in memory, 152k vertices)", all["cage_l5_stream"][3],
                     all["cage_l5_stream"][2], Expect::same);
        for (const char *c : {"cage_l4", "cage_l5_stream"}) {
            const std::vector<uint32_t> &ix = all[c][1].primitives[0];
            const double a = meshopt_analyzeVertexCache(ix.data(), ix.size(), all[c][1].vertices, 16, 0, 0).acmr;
            CHECK_MSG(a < 0.65, "%s: the tessellator's own order has ACMR %.3f (banded grids give about 0.6)", c, a);
        }
        // Adaptive faces (stitched rings) gain from meshoptimizer's pass.
        report_cache("cage.obj --tolerance 3e-4 (in memory, adaptive)", all["cage_adaptive"][1],
                     all["cage_adaptive"][0], Expect::better);
    }
    {
        // --optimize: a streamed mesh's triangles reordered chunk by chunk.
        const std::string path = dir / "cage_l5_stream_optimize.glb";
        RunResult r = run({g_tool, "tessellate", cage, "-o", path, "--level", "5", "--optimize", "--timings"});
        CHECK_MSG(r.status == 0 && contains(r.err, "(streamed"), "--optimize: exit %d: %s", r.status, r.err.c_str());
        RunResult both = run({g_tool, "tessellate", cage, "-o", dir / "x.glb", "--optimize", "--no-optimize"});
        CHECK_MSG(both.status == 2 && contains(both.err, "exclude"), "exit %d: %s", both.status, both.err.c_str());
        g_outputs.push_back(path);
        Decoded d = g_checks ? decode(path) : Decoded();
        if (d.ok) {
            check_watertight(d, true, "cage_l5_stream_optimize");
            check_permutation(d, reference(all["cage_l5_stream"][1]), "cage_l5_stream_optimize");
            report_cache("cage.obj --level 5 --optimize (streamed, per chunk)", all["cage_l5_stream"][1], d,
                         Expect::bound);
        }
    }
#endif
    if (validate) {
        std::vector<std::string> v = {"node", argv[2]};
        v.insert(v.end(), g_outputs.begin(), g_outputs.end());
        RunResult r = run(v);
        if (r.status == 77) {
            std::printf("SKIP: gltf-validator not installed (run: npm ci --prefix tests/cli)\n");
            return 77;
        }
        size_t clean = 0;
        for (const std::string &f : g_outputs) clean += contains(r.out, f + ": errors 0, warnings 0,");
        if (clean != g_outputs.size()) std::fputs(r.out.c_str(), stdout);
        CHECK_MSG(r.status == 0 && clean == g_outputs.size(), "validator: %zu of %zu files clean", clean,
                  g_outputs.size());
        std::printf("validated %zu files: %zu with 0 errors and 0 warnings\n", g_outputs.size(), clean);
    }
    return TEST_RESULT();
}
