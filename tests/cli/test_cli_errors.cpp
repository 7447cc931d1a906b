// Suite 'cli': bad inputs and bad arguments. Each must print the error
// (file:line where it has one), exit non-zero, and leave no file (not even a
// temporary one) in the output folder.
// Usage: test_cli_errors PATH/TO/ccsmooth
#include <algorithm>

#include "cli_test_util.h"

using namespace clitest;

namespace {

std::string g_tool;

void expect_failure(const std::string &label, const std::vector<std::string> &args, int status,
                    const std::vector<std::string> &messages, const TempDir &out_dir)
{
    std::vector<std::string> argv = {g_tool};
    argv.insert(argv.end(), args.begin(), args.end());
    RunResult r = run(argv);
    CHECK_MSG(r.status == status, "%s: exit %d, expected %d (stderr: %s)", label.c_str(), r.status, status,
              r.err.c_str());
    for (const std::string &m : messages)
        CHECK_MSG(contains(r.err, m), "%s: stderr lacks '%s': %s", label.c_str(), m.c_str(), r.err.c_str());
    std::vector<std::string> left = list_dir(out_dir.path());
    CHECK_MSG(left.empty(), "%s: %zu file(s) left in the output folder (first: %s)", label.c_str(), left.size(),
              left.empty() ? "" : left[0].c_str());
    std::printf("  %s: exit %d: %s", label.c_str(), r.status, r.err.substr(0, r.err.find('\n') + 1).c_str());
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    g_tool = argv[1];
    TempDir in, out;
    const std::string cage = source_path("examples/cage.obj");
    const std::string glb = out / "out.glb";

    // Missing input.
    expect_failure("missing file", {"tessellate", in / "nope.obj", "-o", glb}, 1,
                   {"nope.obj: No such file or directory"}, out);
    // Malformed OBJ: the message names the line.
    write_file(in / "bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n# comment\nf 1 2 3 x\n");
    expect_failure("malformed obj", {"tessellate", in / "bad.obj", "-o", glb}, 1, {"bad.obj:6:", "bad face index"},
                   out);
    write_file(in / "range.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n\nf 1 2 3\nf 1 3 7\n");
    expect_failure("index beyond vertices", {"tessellate", in / "range.obj", "-o", glb}, 1,
                   {"range.obj:6: face index 7 beyond 3 vertices"}, out);
    write_file(in / "binary.obj", std::string("v 0 0 0\n\x7f\x45\x4c\x46\0\0\x01", 15));
    expect_failure("binary junk", {"tessellate", in / "binary.obj", "-o", glb}, 1, {"binary.obj:2:"}, out);
    // Non-manifold: three quads on one edge (a cube with an extra fin).
    write_file(in / "fin.obj",
               "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
               "v 3 -1 1\nv 3 -1 -1\n"
               "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
               "f 2 10 9 6\n");
    expect_failure("non-manifold edge", {"tessellate", in / "fin.obj", "-o", glb}, 1, {"fin.obj:", "non_manifold"},
                   out);
    // Open meshes are accepted; non-manifold ones still are not, the
    // element named.
    expect_failure("edge of 100 faces", {"tessellate", data_mesh("catmark_nonman_edge100"), "-o", glb}, 1,
                   {"catmark_nonman_edge100.obj:410:", "non_manifold_edge", "edge (200,201) is used by 100 faces"},
                   out);
    expect_failure("two fans at a vertex", {"tessellate", data_mesh("catmark_nonman_verts"), "-o", glb}, 1,
                   {"catmark_nonman_verts.obj:", "non_manifold_vertex", "vertex 1 is non-manifold"}, out);
    expect_failure("eval non-manifold", {"eval", data_mesh("catmark_nonman_edge100")}, 1,
                   {"catmark_nonman_edge100.obj:410:", "non_manifold_edge"}, out);
    // `t interpolateboundary 0` (none) on an open mesh: refused unless
    // --boundary says otherwise; so is a value OpenSubdiv does not have.
    for (const char *c : {"tessellate", "eval", "curvature"}) {
        std::vector<std::string> args = {c, data_mesh("catmark_edgenone")};
        if (std::string(c) == "tessellate") args.insert(args.end(), {"-o", glb});
        expect_failure(std::string(c) + " boundary none", args, 1,
                       {"catmark_edgenone.obj:4: t interpolateboundary 0 (none) is not supported", "--boundary"}, out);
    }
    write_file(in / "ib3.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n# next\nt interpolateboundary 1/0/0 3\n");
    expect_failure("boundary tag 3", {"tessellate", in / "ib3.obj", "-o", glb}, 1,
                   {"ib3.obj:7: t interpolateboundary 3 is not a boundary interpolation"}, out);
    expect_failure("bad --boundary", {"tessellate", cage, "-o", glb, "--boundary", "none"}, 2,
                   {"--boundary must be edge-and-corner or edge-only, not 'none'"}, out);
    expect_failure("--boundary without value", {"eval", cage, "--boundary"}, 2, {"--boundary needs a value"}, out);
    expect_failure("info bad --boundary", {"info", cage, "--boundary", "corner"}, 2, {"--boundary"}, out);
    expect_failure("curvature bad --boundary", {"curvature", cage, "--boundary", "EDGE-ONLY"}, 2, {"--boundary"},
                   out);
    // Unwritable output: a folder that does not exist, a "folder" that is a
    // file, and the output folder itself as the name.
    expect_failure("missing output folder", {"tessellate", cage, "-o", out / "no/such/dir/x.glb"}, 1,
                   {"No such file or directory"}, out);
    write_file(in / "plain", "x");
    expect_failure("output under a file", {"tessellate", cage, "-o", in / "plain/x.glb"}, 1, {"Not a directory"},
                   out);
    {
        std::string sub = out / "sub.glb";
        mkdir(sub.c_str(), 0755);
        RunResult r = run({g_tool, "tessellate", cage, "-o", sub, "--quiet"});
        CHECK_MSG(r.status == 1 && contains(r.err, "sub.glb"), "output is a folder: exit %d: %s", r.status,
                  r.err.c_str());
        std::vector<std::string> left = list_dir(out.path());
        CHECK_MSG(left.size() == 1, "output is a folder: %zu entries left", left.size());
        rmdir(sub.c_str());
    }
    // Bad arguments: usage errors, status 2.
    expect_failure("no command", {}, 2, {"Usage"}, out);
    expect_failure("unknown command", {"frobnicate"}, 2, {"unknown command"}, out);
    expect_failure("no -o", {"tessellate", cage}, 2, {"no output file"}, out);
    expect_failure("bad extension", {"tessellate", cage, "-o", out / "x.obj"}, 2, {".glb or .gltf"}, out);
    expect_failure("bad level", {"tessellate", cage, "-o", glb, "--level", "99"}, 2, {"--level"}, out);
    expect_failure("level junk", {"tessellate", cage, "-o", glb, "--level", "3x"}, 2, {"--level"}, out);
    expect_failure("bad tolerance", {"tessellate", cage, "-o", glb, "--tolerance", "-1"}, 2, {"--tolerance"}, out);
    expect_failure("level and tolerance", {"tessellate", cage, "-o", glb, "--level", "2", "--tolerance", "0.1"}, 2,
                   {"exclude"}, out);
    expect_failure("bad scheme", {"tessellate", cage, "-o", glb, "--scheme", "loop"}, 2, {"--scheme"}, out);
    expect_failure("bad delta", {"tessellate", cage, "-o", glb, "--delta", "1.5"}, 2, {"--delta"}, out);
    expect_failure("delta with cc", {"tessellate", cage, "-o", glb, "--scheme", "cc", "--delta", "0.5"}, 2,
                   {"--delta"}, out);
    expect_failure("delta with tuned", {"tessellate", cage, "-o", glb, "--scheme", "tuned", "--delta", "0.5"}, 2,
                   {"--delta"}, out);
    expect_failure("eval delta with tuned", {"eval", cage, "--delta", "0.5", "--scheme", "tuned"}, 2, {"--delta"},
                   out);
    expect_failure("info bad scheme", {"info", cage, "--scheme", "tuned2"}, 2, {"cc, paper or tuned"}, out);
    expect_failure("bad threads", {"tessellate", cage, "-o", glb, "--threads", "0"}, 2, {"--threads"}, out);
    expect_failure("unknown option", {"tessellate", cage, "-o", glb, "--frob"}, 2, {"unknown option"}, out);
    expect_failure("missing value", {"tessellate", cage, "-o"}, 2, {"needs a value"}, out);
    expect_failure("eval without mesh", {"eval"}, 2, {"no input"}, out);
    expect_failure("info missing file", {"info", in / "nope.obj"}, 1, {"No such file or directory"}, out);
    expect_failure("info unsupported", {"info", data_mesh("catmark_nonman_edge100")}, 1, {}, out);

    // Help and info succeed.
    RunResult h = run({g_tool, "tessellate", "--help"});
    CHECK(h.status == 0 && contains(h.out, "TEXCOORD_0") && contains(h.out, "bilinear"));
    RunResult i = run({g_tool, "info", cage});
    CHECK_MSG(i.status == 0 && contains(i.out, "supported: yes") && contains(i.out, "valence histogram: 3:11 4:137 5:1 6:1"),
              "info: %s", i.out.c_str());
    for (const char *sch : {"cc", "paper", "tuned"}) {
        RunResult it = run({g_tool, "info", cage, "--scheme", sch});
        std::string want = std::string("scheme: ") + sch;
        CHECK_MSG(it.status == 0 && contains(it.out, want) && contains(it.out, "supported: yes"), "info --scheme %s: %s",
                  sch, it.out.c_str());
    }
    RunResult ht = run({g_tool, "curvature", "--help"});
    CHECK(ht.status == 0 && contains(ht.out, "tuned") && contains(ht.out, "--levels"));
    for (const char *c : {"tessellate", "eval", "info", "curvature"}) {
        RunResult hc = run({g_tool, c, "--help"});
        CHECK_MSG(hc.status == 0 && contains(hc.out, "cc|paper|tuned") &&
                      contains(hc.out, "--boundary edge-and-corner|edge-only"),
                  "%s --help: %s", c, hc.out.c_str());
    }
    // With --boundary the tag 0 is overridden, and a warning says so; info
    // reports "supported: no" with the tag's line when it is not.
    {
        RunResult ok0 = run({g_tool, "tessellate", data_mesh("catmark_edgenone"), "-o", glb, "--level", "1",
                             "--boundary", "edge-only"});
        CHECK_MSG(ok0.status == 0 &&
                      contains(ok0.err, "catmark_edgenone.obj:4: warning: --boundary edge-only overrides t "
                                        "interpolateboundary 0 (none, not supported)"),
                  "edgenone --boundary edge-only: exit %d: %s", ok0.status, ok0.err.c_str());
        std::remove(glb.c_str());
        RunResult in0 = run({g_tool, "info", data_mesh("catmark_edgenone")});
        CHECK_MSG(in0.status == 1 && contains(in0.out, "supported: no (boundary interpolation)") &&
                      contains(in0.out, "reason: " + data_mesh("catmark_edgenone") + ":4: t interpolateboundary 0"),
                  "info edgenone: %s", in0.out.c_str());
    }
    // Faces repeating a vertex are counted as faces (one face of 100 000
    // corners cycling through 3 vertices, and one square naming a vertex
    // twice), in time linear in the face size.
    {
        std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf";
        for (int k = 0; k < 100000; ++k) text += " " + std::to_string(1 + k % 3);
        text += "\nf 1 2 4 1\nf 1 2 4 3\n";
        write_file(in / "cycle.obj", text);
        RunResult rc = run({g_tool, "info", in / "cycle.obj"});
        CHECK_MSG(contains(rc.out, "faces repeating a vertex: 2\n"), "info cycle: exit %d: %s", rc.status,
                  rc.out.c_str());
    }
    RunResult nm = run({g_tool, "info", in / "fin.obj"});
    CHECK_MSG(nm.status == 1 && contains(nm.out, "non-manifold edges (more than two faces): 1") &&
                  contains(nm.out, "supported: no"),
              "info fin: %s", nm.out.c_str());

    // A successful run next to failed ones leaves exactly its own file.
    RunResult ok = run({g_tool, "tessellate", cage, "-o", glb, "--level", "1", "--quiet"});
    CHECK(ok.status == 0);
    std::vector<std::string> left = list_dir(out.path());
    CHECK_MSG(left.size() == 1 && left[0] == "out.glb", "after success: %zu entries", left.size());
    return TEST_RESULT();
}
