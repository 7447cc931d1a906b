// Suite 'cli': materials and groups through `ccsmooth tessellate`.
//   - tests/data/materials/box.obj (2 groups, 3 materials, a textured one
//     whose image name has a space): the primitives, meshes, nodes and
//     materials expected for --groups none (default), meshes and nodes, in
//     .gltf (image referenced by a relative URI) and .glb (embedded);
//   - watertightness across material borders: after welding by position
//     every edge of the closed box is used by exactly two triangles, in
//     opposite directions, some of them in different primitives; without
//     texture coordinates the same holds for the vertex indices themselves
//     (the primitives share the vertices);
//   - the mapping: Kd, d, Tr, Ke, Ns, Pr/Pm, map_Kd -clamp;
//   - warnings, each on stderr with the file (and line), exit 0 and a
//     complete output: missing .mtl, missing image, bad .mtl lines, usemtl
//     before any mtllib (and with none), an undefined material, an image
//     neither PNG nor JPEG, a texture without texture coordinates, junk in
//     a .mtl; no temporary file is left;
//   - paths with spaces, several libraries on one mtllib line, faces before
//     any usemtl (no material), one material on a streamed mesh;
//   - with a second argument (validate_gltf.js): every output above, and
//     some with --curvature, --tolerance and --ptex-uv, has 0 errors and 0
//     warnings in the Khronos validator (77: skipped without node or it).
// Usage: test_cli_materials PATH/TO/ccsmooth [PATH/TO/validate_gltf.js]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "cli_test_util.h"
#include "gltf_json.h"

using namespace clitest;
using nlohmann::json;

namespace {

std::string g_tool;
std::vector<std::string> g_outputs;  // for the validator

const std::string kFixtures = std::string(CCS_DATA_DIR) + "/materials";
const int kFaceTriangles = 32;  // a quad at --level 2

RunResult tessellate(const std::string &obj, const std::string &out, const std::vector<std::string> &args = {})
{
    std::vector<std::string> argv = {g_tool, "tessellate", obj, "-o", out};
    argv.insert(argv.end(), args.begin(), args.end());
    if (std::find(args.begin(), args.end(), "--level") == args.end() &&
        std::find(args.begin(), args.end(), "--tolerance") == args.end()) {
        argv.push_back("--level");
        argv.push_back("2");
    }
    RunResult r = run(argv);
    CHECK_MSG(r.status == 0, "%s: exit %d: %s", out.c_str(), r.status, r.err.c_str());
    if (r.status == 0) g_outputs.push_back(out);
    return r;
}

GltfJson load(const std::string &path)
{
    GltfJson g;
    std::string err;
    CHECK_MSG(load_gltf_json(path, g, err), "%s", err.c_str());
    return g;
}

struct Prim {
    std::string mesh, material;  // material "" when none
    std::vector<uint32_t> indices;
};

std::vector<Prim> primitives(const GltfJson &g)
{
    std::vector<Prim> out;
    for (const auto &m : g.j["meshes"])
        for (const auto &p : m["primitives"]) {
            Prim x;
            x.mesh = m["name"].get<std::string>();
            if (p.contains("material"))
                x.material = g.j["materials"][p["material"].get<size_t>()]["name"].get<std::string>();
            x.indices = g.indices(p["indices"].get<int>());
            CHECK(p["mode"].get<int>() == 4);
            // Every primitive shares the one set of vertex attributes.
            CHECK(p["attributes"] == g.j["meshes"][0]["primitives"][0]["attributes"]);
            out.push_back(x);
        }
    return out;
}

const json *material(const GltfJson &g, const std::string &name)
{
    if (!g.j.contains("materials")) return nullptr;
    for (const auto &m : g.j["materials"])
        if (m["name"] == name) return &m;
    return nullptr;
}

// Closedness over all primitives: vertices welded by position (weld) or
// taken as they are; every edge must be used once in each direction, and
// there must be `triangles` of them (0: some).
// Returns the edges whose two triangles lie in different primitives.
size_t check_closed(const std::string &label, const GltfJson &g, const std::vector<Prim> &prims, bool weld,
                    size_t triangles = 6 * kFaceTriangles)
{
    size_t total = 0;
    for (const Prim &p : prims) total += p.indices.size();
    CHECK_MSG(triangles ? total == 3 * triangles : total > 0, "%s: %zu triangles, expected %zu", label.c_str(),
              total / 3, triangles);
    const int pos = g.j["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
    const std::vector<float> P = g.floats(pos, 3);
    std::map<std::array<uint32_t, 3>, uint32_t> ids;
    std::vector<uint32_t> id(P.size() / 3);
    for (size_t i = 0; i < id.size(); ++i) {
        std::array<uint32_t, 3> k;
        std::memcpy(k.data(), &P[3 * i], 12);
        id[i] = weld ? ids.emplace(k, static_cast<uint32_t>(ids.size())).first->second : static_cast<uint32_t>(i);
    }
    std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> directed;  // -> primitives using it
    for (size_t p = 0; p < prims.size(); ++p)
        for (size_t t = 0; t + 2 < prims[p].indices.size(); t += 3)
            for (int c = 0; c < 3; ++c) {
                uint32_t a = id[prims[p].indices[t + c]], b = id[prims[p].indices[t + (c + 1) % 3]];
                CHECK_MSG(a != b, "%s: degenerate triangle", label.c_str());
                directed[{a, b}].push_back(p);
            }
    size_t bad = 0, across = 0;
    for (const auto &e : directed) {
        auto back = directed.find({e.first.second, e.first.first});
        if (e.second.size() != 1 || back == directed.end() || back->second.size() != 1) {
            ++bad;
            continue;
        }
        if (e.second[0] != back->second[0]) ++across;
    }
    CHECK_MSG(bad == 0, "%s: %zu directed edges not matched by exactly one opposite edge (%s)", label.c_str(), bad,
              weld ? "welded by position" : "by vertex index");
    return across / 2;
}

void check_image(const std::string &label, const GltfJson &g, const std::string &png_path)
{
    CHECK_MSG(g.j.contains("images") && g.j["images"].size() == 1, "%s: one image expected", label.c_str());
    if (!g.j.contains("images") || g.j["images"].empty()) return;
    const json &im = g.j["images"][0];
    CHECK(im["mimeType"] == "image/png");
    const std::string png = read_file(png_path);
    CHECK(!png.empty());
    const bool binary = g.j["buffers"][0].count("uri") == 0;
    if (binary) {
        CHECK_MSG(im.contains("bufferView") && !im.contains("uri"), "%s: image not embedded", label.c_str());
        if (im.contains("bufferView")) CHECK_MSG(g.view(im["bufferView"].get<int>()) == png, "%s", label.c_str());
    } else {
        CHECK_MSG(im.contains("uri") && !im.contains("bufferView"), "%s: image not referenced", label.c_str());
        if (im.contains("uri")) {
            const std::string uri = im["uri"].get<std::string>();
            CHECK_MSG(uri.find(' ') == std::string::npos && uri[0] != '/', "%s: uri '%s'", label.c_str(), uri.c_str());
            CHECK_MSG(read_file(g.folder + "/" + uri_decode(uri)) == png, "%s: uri '%s' is not the image",
                      label.c_str(), uri.c_str());
        }
    }
    CHECK(g.j["textures"].size() == 1 && g.j["textures"][0]["source"] == 0);
}

// The box fixture in each --groups mode and format.
void test_box(const TempDir &dir)
{
    const std::string box = kFixtures + "/box.obj";
    struct Expect {
        std::string mesh, material;
        size_t faces;
    };
    const std::map<std::string, std::vector<Expect>> expected = {
        {"none", {{"box", "red", 3}, {"box", "checker", 1}, {"box", "glass", 2}}},
        {"meshes", {{"lid", "red", 2}, {"lid", "checker", 1}, {"base", "glass", 2}, {"base", "red", 1}}},
        {"nodes", {{"lid", "red", 2}, {"lid", "checker", 1}, {"base", "glass", 2}, {"base", "red", 1}}}};
    for (const std::string mode : {"default", "none", "meshes", "nodes"})
        for (const std::string ext : {".gltf", ".glb"}) {
            const std::string label = "box " + mode + ext, out = dir / ("box_" + mode + ext);
            std::vector<std::string> args;
            if (mode != "default") args = {"--groups", mode};
            RunResult r = tessellate(box, out, args);
            CHECK_MSG(!contains(r.err, "warning"), "%s: %s", label.c_str(), r.err.c_str());
            GltfJson g = load(out);
            const std::vector<Prim> prims = primitives(g);
            const std::vector<Expect> &e = expected.at(mode == "default" ? "none" : mode);
            CHECK_MSG(prims.size() == e.size(), "%s: %zu primitives", label.c_str(), prims.size());
            for (size_t p = 0; p < std::min(prims.size(), e.size()); ++p) {
                CHECK_MSG(prims[p].mesh == e[p].mesh && prims[p].material == e[p].material &&
                              prims[p].indices.size() == 3 * kFaceTriangles * e[p].faces,
                          "%s: primitive %zu is %s/%s with %zu indices", label.c_str(), p, prims[p].mesh.c_str(),
                          prims[p].material.c_str(), prims[p].indices.size());
            }
            // Materials: those used, once each, shared by the meshes.
            CHECK_MSG(g.j["materials"].size() == 3, "%s: %zu materials", label.c_str(), g.j["materials"].size());
            CHECK(!material(g, "unused"));
            const json &nodes = g.j["nodes"], &roots = g.j["scenes"][0]["nodes"];
            if (mode == "meshes") {
                CHECK(g.j["meshes"].size() == 2 && nodes.size() == 2 && roots == json({0, 1}));
                CHECK(nodes[0]["name"] == "lid" && nodes[0]["mesh"] == 0 && nodes[1]["name"] == "base");
            } else if (mode == "nodes") {
                CHECK(g.j["meshes"].size() == 2 && nodes.size() == 3 && roots == json({0}));
                CHECK(nodes[0]["name"] == "box" && nodes[0]["children"] == json({1, 2}) && !nodes[0].contains("mesh"));
                CHECK(nodes[1]["name"] == "lid" && nodes[1]["mesh"] == 0 && nodes[2]["name"] == "base");
            } else {
                CHECK(g.j["meshes"].size() == 1 && nodes.size() == 1 && roots == json({0}));
            }
            const size_t across = check_closed(label, g, prims, true);
            CHECK_MSG(across >= 4 * 4, "%s: only %zu edges across primitives", label.c_str(), across);
            check_image(label, g, kFixtures + "/checker 4x4.png");

            const json *red = material(g, "red"), *glass = material(g, "glass"), *checker = material(g, "checker");
            CHECK(red && glass && checker);
            if (!red || !glass || !checker) continue;
            const json &rp = (*red)["pbrMetallicRoughness"];
            CHECK_NEAR(rp["baseColorFactor"][0].get<double>(), 0.8, 1e-6);
            CHECK_NEAR(rp["baseColorFactor"][1].get<double>(), 0.1, 1e-6);
            CHECK_NEAR(rp["baseColorFactor"][3].get<double>(), 1.0, 0);
            CHECK_NEAR(rp["metallicFactor"].get<double>(), 0.0, 0);
            CHECK_NEAR(rp["roughnessFactor"].get<double>(), std::pow(2.0 / 100.0, 0.25), 1e-6);
            CHECK(!red->contains("alphaMode") && !red->contains("emissiveFactor"));
            CHECK(!rp.contains("baseColorTexture"));
            const json &gp = (*glass)["pbrMetallicRoughness"];
            CHECK_NEAR(gp["baseColorFactor"][3].get<double>(), 0.5, 0);
            CHECK((*glass)["alphaMode"] == "BLEND");
            CHECK_NEAR((*glass)["emissiveFactor"][2].get<double>(), 0.3, 1e-6);
            CHECK_NEAR(gp["roughnessFactor"].get<double>(), 1.0, 0);  // Ns 0
            const json &cp = (*checker)["pbrMetallicRoughness"];
            CHECK(cp["baseColorTexture"]["index"] == 0);
            CHECK_NEAR(cp["roughnessFactor"].get<double>(), 1.0, 0);  // Ks 0 0 0
        }
}

// A closed box OBJ: `header`, then each face preceded by its lines.
std::string box_text(const std::string &header, const std::vector<std::string> &before_face, bool vt)
{
    static const char *faces[6] = {"5 6 7 8", "1 2 6 5", "2 3 7 6", "1 4 3 2", "3 4 8 7", "4 1 5 8"};
    std::string s = header;
    s += "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";
    if (vt) s += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    for (int f = 0; f < 6; ++f) {
        if (f < static_cast<int>(before_face.size())) s += before_face[static_cast<size_t>(f)];
        std::string face = faces[f];
        if (vt) {
            std::string t;
            int k = 1;
            for (char c : face) {
                t += c;
                if (c != ' ') t += "/" + std::to_string(k++);
            }
            face = t;
        }
        s += "f " + face + "\n";
    }
    return s;
}

// Runs a case expected to warn: exit 0, each message on stderr, a complete
// output, nothing else left in the folder.
GltfJson expect_warnings(const std::string &label, const std::string &obj, const std::string &out,
                         const std::vector<std::string> &messages, const std::vector<std::string> &args = {})
{
    const std::string folder = out.substr(0, out.find_last_of('/'));
    std::vector<std::string> before = list_dir(folder);
    RunResult r = tessellate(obj, out, args);
    for (const std::string &m : messages)
        CHECK_MSG(contains(r.err, m), "%s: stderr lacks '%s':\n%s", label.c_str(), m.c_str(), r.err.c_str());
    std::printf("  %s:\n%s", label.c_str(), r.err.substr(0, r.err.rfind("ccsmooth: ")).c_str());
    std::set<std::string> now(before.begin(), before.end());
    now.insert(out.substr(out.find_last_of('/') + 1));
    if (out.size() > 5 && out.compare(out.size() - 5, 5, ".gltf") == 0)
        now.insert(out.substr(out.find_last_of('/') + 1, out.size() - out.find_last_of('/') - 6) + ".bin");
    std::vector<std::string> after = list_dir(folder);
    CHECK_MSG(std::set<std::string>(after.begin(), after.end()) == now, "%s: %zu files in the folder, expected %zu",
              label.c_str(), after.size(), now.size());
    GltfJson g = load(out);
    check_closed(label, g, primitives(g), true);
    return g;
}

void test_warnings(const TempDir &dir)
{
    const std::string w = dir / "warn";
    run({"mkdir", "-p", w});
    const std::string png = read_file(kFixtures + "/checker 4x4.png");
    write_file(w + "/tex.png", png);
    write_file(w + "/good.mtl", "newmtl a\nKd 0 0 1\nnewmtl t\nmap_Kd tex.png\n");

    // A missing .mtl: named, with the OBJ line; its materials get defaults.
    write_file(w + "/nomtl.obj", box_text("mtllib nothere.mtl\n", {"usemtl a\n", "", "", "usemtl b\n"}, false));
    GltfJson g = expect_warnings("missing .mtl", w + "/nomtl.obj", w + "/nomtl.glb",
                                 {w + "/nomtl.obj:1: warning: material library " + w +
                                      "/nothere.mtl: No such file or directory",
                                  "material 'a' is not defined in " + w + "/nothere.mtl"});
    CHECK(material(g, "a") && material(g, "b") && primitives(g).size() == 2);
    // Shared vertices across the border, not just positions.
    check_closed("missing .mtl, by index", g, primitives(g), false);

    // A missing image: named with the .mtl's line; the material stays.
    write_file(w + "/noimg.mtl", "# line 1\nnewmtl t\nKd 0.5 0.5 0.5\nmap_Kd -clamp on missing image.png\n");
    write_file(w + "/noimg.obj", box_text("mtllib noimg.mtl\n", {"usemtl t\n"}, true));
    g = expect_warnings("missing image", w + "/noimg.obj", w + "/noimg.gltf",
                        {w + "/noimg.mtl:4: warning: map_Kd image " + w +
                         "/missing image.png: No such file or directory: texture skipped"});
    CHECK(material(g, "t") && !g.j.contains("images") && !g.j.contains("textures"));

    // Bad .mtl lines: file and line each; the good values are kept.
    write_file(w + "/bad.mtl",
               "newmtl m\n"
               "Kd 1 banana 0\n"         // 2
               "Kd 0.25\n"               // 3: one value is grey
               "Ks 1 2\n"                // 4
               "d\n"                     // 5
               "Tr 0.75\n"               // 6
               "Ke 3 0 0\n"              // 7: clamped
               "Ns -5\n"                 // 8
               "map_Kd -s 2 2 1\n"       // 9: no file
               "newmtl\n"                // 10
               "Kd 0 0 0\n"              // 11: ignored with it
               "newmtl m\n"              // 12: again
               "Kd 0 1 0\n"
               "Pm 0.5\nPr 0.125\n"
               "map_Kd -o 0.5 tex.png\n"
               "Kd xyz 1 1 1\n");
    write_file(w + "/early.mtl", "Kd 1 1 1\nnewmtl e\nKd 0 1 0\nPm 0.5\nPr 0.125\nmap_Kd -clamp on tex.png\n");
    write_file(w + "/bad.obj", box_text("mtllib bad.mtl early.mtl\n", {"usemtl m\n", "", "", "usemtl e\n"}, true));
    g = expect_warnings("bad .mtl lines", w + "/bad.obj", w + "/bad.glb",
                        {w + "/bad.mtl:2: warning: bad Kd value 'banana': line ignored",
                         w + "/bad.mtl:4: warning: Ks needs 1 or 3 numbers, got 2",
                         w + "/bad.mtl:5: warning: d needs 1 number, got 0 values",
                         w + "/bad.mtl:7: warning: Ke value 3 outside 0..1: clamped",
                         w + "/bad.mtl:8: warning: Ns is negative",
                         w + "/bad.mtl:9: warning: map_Kd option -s ignored",
                         w + "/bad.mtl:9: warning: map_Kd without a file name",
                         w + "/bad.mtl:10: warning: newmtl without a name",
                         w + "/bad.mtl:12: warning: material 'm' defined again (first at " + w + "/bad.mtl:1)",
                         w + "/early.mtl:1: warning: 'Kd' before any newmtl: ignored"});
    if (const json *m = material(g, "m")) {
        const json &p = (*m)["pbrMetallicRoughness"];
        CHECK(p["baseColorFactor"] == json({0.25, 0.25, 0.25, 0.25}));  // Kd 0.25, 1 - Tr
        CHECK((*m)["alphaMode"] == "BLEND" && (*m)["emissiveFactor"] == json({1, 0, 0}));
        CHECK(p["roughnessFactor"] == 1 && !p.contains("baseColorTexture"));
    } else {
        CHECK_MSG(false, "no material m");
    }
    if (const json *e = material(g, "e")) {
        const json &p = (*e)["pbrMetallicRoughness"];
        CHECK(p["metallicFactor"] == 0.5 && p["roughnessFactor"] == 0.125);
        CHECK(p["baseColorTexture"]["index"] == 0);
        CHECK(g.j["textures"][0]["sampler"] == 0 && g.j["samplers"][0]["wrapS"] == 33071);
        check_image("early.mtl", g, w + "/tex.png");
    } else {
        CHECK_MSG(false, "no material e");
    }

    // usemtl before any mtllib: said once; the later library still serves.
    write_file(w + "/early.obj", box_text("usemtl a\nmtllib good.mtl\n", {"", "", "usemtl nope\n"}, false));
    g = expect_warnings("usemtl before mtllib", w + "/early.obj", w + "/early.gltf",
                        {w + "/early.obj:1: warning: usemtl 'a' before any mtllib: its material is looked up in "
                             "the mtllib files that follow",
                         w + "/early.obj:13: warning: material 'nope' is not defined in " + w + "/good.mtl"});
    if (const json *a = material(g, "a"))
        CHECK((*a)["pbrMetallicRoughness"]["baseColorFactor"] == json({0, 0, 1, 1}));
    else
        CHECK_MSG(false, "no material a");
    write_file(w + "/nolib.obj", box_text("", {"usemtl x\n", "usemtl y\n"}, false));
    g = expect_warnings("usemtl without mtllib", w + "/nolib.obj", w + "/nolib.glb",
                        {w + "/nolib.obj:9: warning: usemtl 'x' with no mtllib in the file: default materials"});
    CHECK(primitives(g).size() == 2 && material(g, "x") && material(g, "y"));

    // An image neither PNG nor JPEG, and a texture without texture
    // coordinates.
    write_file(w + "/img.bmp", "BM\x3a\0\0\0\0\0\0\0\x36\0\0\0");
    write_file(w + "/types.mtl", "newmtl bmp\nmap_Kd img.bmp\nnewmtl t\nmap_Kd tex.png\n");
    write_file(w + "/types.obj", box_text("mtllib types.mtl\n", {"usemtl bmp\n", "usemtl t\n"}, true));
    g = expect_warnings("not PNG", w + "/types.obj", w + "/types.glb",
                        {w + "/types.mtl:2: warning: map_Kd image " + w +
                         "/img.bmp is neither PNG nor JPEG (the image types of glTF): texture skipped"});
    CHECK(g.j["images"].size() == 1);
    write_file(w + "/novt.obj", box_text("mtllib types.mtl\n", {"usemtl t\n"}, false));
    g = expect_warnings("no vt", w + "/novt.obj", w + "/novt.glb",
                        {w + "/types.mtl:4: warning: map_Kd of material 't' needs texture coordinates"});
    CHECK(!g.j.contains("images"));
    // With --ptex-uv the texture has coordinates.
    RunResult r = tessellate(w + "/novt.obj", w + "/novt_ptex.glb", {"--ptex-uv"});
    CHECK_MSG(!contains(r.err, "warning"), "%s", r.err.c_str());
    CHECK(load(w + "/novt_ptex.glb").j["images"].size() == 1);

    // Junk: binary bytes, a NUL, an empty usemtl, an empty mtllib, a name
    // not in UTF-8 (written with U+FFFD).
    std::string junk;
    tu_rng rng = {42};
    for (int i = 0; i < 5000; ++i) junk += static_cast<char>(tu_next(&rng) & 0xff);
    write_file(w + "/junk.mtl", "newmtl j\nKd 0 1 0\n" + junk);
    write_file(w + "/junk.obj",
               box_text("mtllib junk.mtl\nmtllib\n", {"usemtl j\n", "usemtl\n", "usemtl caf\xe9\n"}, true));
    g = expect_warnings("junk", w + "/junk.obj", w + "/junk.glb",
                        {w + "/junk.obj:2: warning: mtllib without a file name",
                         "warning: usemtl without a name: the faces after it get no material"});
    std::vector<Prim> prims = primitives(g);
    CHECK(prims.size() == 3 && prims[0].material == "j" && prims[1].material.empty());
    CHECK(prims.size() == 3 && prims[2].material == "caf\xef\xbf\xbd");
}

// Paths with spaces, two libraries on one line, faces before any usemtl,
// the relative URI beside the output.
void test_paths(const TempDir &dir)
{
    const std::string d = dir / "with space";
    run({"mkdir", "-p", d + "/tex dir"});
    write_file(d + "/tex dir/checker 4x4.png", read_file(kFixtures + "/checker 4x4.png"));
    write_file(d + "/my mats.mtl", "newmtl t\nmap_Kd tex dir/checker 4x4.png\n");
    write_file(d + "/second.mtl", "newmtl s\nKd 0 1 0\n");
    write_file(d + "/first.mtl", "newmtl f\nKd 1 0 0\n");
    write_file(d + "/a b.obj",
               box_text("mtllib my mats.mtl\nmtllib first.mtl second.mtl\n", {"", "", "usemtl t\n", "usemtl s\n",
                                                                           "usemtl f\n"},
                        true));
    RunResult r = tessellate(d + "/a b.obj", d + "/a b.gltf");
    CHECK_MSG(!contains(r.err, "warning"), "%s", r.err.c_str());
    GltfJson g = load(d + "/a b.gltf");
    CHECK(g.j["buffers"][0]["uri"] == "a%20b.bin");
    CHECK(g.j["images"][0]["uri"] == "tex%20dir/checker%204x4.png");
    check_image("spaces", g, kFixtures + "/checker 4x4.png");
    std::vector<Prim> prims = primitives(g);
    CHECK_MSG(prims.size() == 4, "%zu primitives", prims.size());
    if (prims.size() == 4) {
        CHECK(prims[0].material.empty() && prims[0].indices.size() == 3 * 2 * kFaceTriangles);
        CHECK(prims[1].material == "t" && prims[2].material == "s" && prims[3].material == "f");
    }
    CHECK(!g.j["meshes"][0]["primitives"][0].contains("material"));
    check_closed("spaces", g, prims, true);
    // Output elsewhere: the URI climbs out of its folder.
    tessellate(d + "/a b.obj", dir / "elsewhere.gltf", {"--groups", "nodes"});
    check_image("elsewhere", load(dir / "elsewhere.gltf"), kFixtures + "/checker 4x4.png");
}

// One material on a streamed mesh (uint32 indices, no vt).
void test_streamed(const TempDir &dir)
{
    const std::string obj = dir / "cage_mtl.obj";
    write_file(dir / "cage.mtl", "newmtl clay\nKd 0.7 0.5 0.4\nNs 20\n");
    write_file(obj, "mtllib cage.mtl\ng cage\nusemtl clay\n" + read_file(source_path("examples/cage.obj")));
    for (const std::string mode : {"none", "nodes"}) {
        const std::string out = dir / ("cage_" + mode + ".glb");
        tessellate(obj, out, {"--level", "5", "--groups", mode});
        GltfJson g = load(out);
        std::vector<Prim> prims = primitives(g);
        CHECK(prims.size() == 1 && prims[0].material == "clay");
        CHECK(g.j["accessors"][0]["componentType"] == 5125);
        CHECK(g.j["meshes"][0]["name"] == (mode == "none" ? "cage_mtl" : "cage"));
        check_closed("streamed " + mode, g, prims, false, 0);
    }
}

// More option combinations: closed, and for the validator.
void test_combinations(const TempDir &dir)
{
    const std::string box = kFixtures + "/box.obj";
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"box_curv.glb", {"--curvature", "--groups", "meshes"}},
        {"box_tol.gltf", {"--tolerance", "0.01", "--groups", "nodes"}},
        {"box_ptex.glb", {"--ptex-uv", "--groups", "nodes", "--scheme", "tuned"}},
        {"box_l0.gltf", {"--level", "0", "--curvature"}}};
    for (const auto &c : cases) {
        tessellate(box, dir / c.first, c.second);
        GltfJson g = load(dir / c.first);
        const std::vector<Prim> prims = primitives(g);
        CHECK_MSG(prims.size() >= 3, "%s: %zu primitives", c.first.c_str(), prims.size());
        check_closed(c.first, g, prims, true, 0);
    }
    RunResult r = run({g_tool, "tessellate", box, "-o", dir / "x.glb", "--groups", "objects"});
    CHECK(r.status == 2 && contains(r.err, "--groups must be none, meshes or nodes, not 'objects'"));
    CHECK(!file_exists(dir / "x.glb"));
}

int validate(const std::string &script)
{
    int r = validate_outputs(script, g_outputs);
    CHECK_MSG(r != 1, "the glTF validator found problems (above)");
    return r;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    g_tool = argv[1];
    TempDir dir;
    test_box(dir);
    test_warnings(dir);
    test_paths(dir);
    test_streamed(dir);
    test_combinations(dir);
    if (argc > 2 && validate(argv[2]) == 77) return tu_failures ? 1 : 77;
    return TEST_RESULT();
}
