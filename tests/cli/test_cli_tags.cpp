// Suite 'cli': OpenSubdiv tags and open meshes through the tool.
//   - `t interpolateboundary` sets the boundary interpolation when there is
//     no --boundary; --boundary wins over it, with a warning; `info` says
//     which is in effect and where it came from, and reports boundary edges
//     and vertices, boundary vertices of other than two faces and corners;
//   - `t corner` vertices of sharpness 10 or more are interpolated (their
//     limit point is the control point); semi-sharp ones (0 < s < 10) reach
//     the library as they are: their limit point lies between the corner's
//     and the smooth vertex's; sharpness 0 is smooth, with a warning;
//   - `t crease` and `t creasemethod` are honoured (test_cli_creases), with
//     no warning for semi-sharp values;
//   - every other tag is named in one warning line, once per run, by every
//     command; `smoothtriangles catmark` (the default rule) is not.
// Usage: test_cli_tags PATH/TO/ccsmooth
#include <cmath>
#include <cstring>
#include <sstream>

#include "cli_test_util.h"
#include "obj_reader.h"

using namespace clitest;

namespace {

std::string g_tool;

size_t count(const std::string &hay, const std::string &needle)
{
    size_t n = 0;
    for (size_t at = hay.find(needle); at != std::string::npos; at = hay.find(needle, at + 1)) ++n;
    return n;
}

void expect_info(const std::string &label, const std::vector<std::string> &args,
                 const std::vector<std::string> &lines)
{
    std::vector<std::string> argv = {g_tool, "info"};
    argv.insert(argv.end(), args.begin(), args.end());
    RunResult r = run(argv);
    CHECK_MSG(r.status == 0, "%s: exit %d: %s", label.c_str(), r.status, r.err.c_str());
    for (const std::string &l : lines)
        CHECK_MSG(contains(r.out, l + "\n"), "%s: no line '%s' in:\n%s", label.c_str(), l.c_str(), r.out.c_str());
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    g_tool = argv[1];
    TempDir dir;
    const std::string edgeonly = data_mesh("catmark_edgeonly");

    // 1. info: the boundary and where its interpolation came from.
    expect_info("edgeonly", {edgeonly},
                {"boundary edges: 32 (32 boundary vertices)",
                 "boundary extraordinary vertices (faces != 2): 16, by faces: 1:16",
                 "corners (interpolated vertices): 4: 4 tagged (t corner), 0 boundary vertices of one face "
                 "(edge-only keeps 12 smooth)",
                 "boundary interpolation: edge-only (t interpolateboundary 2 at " + edgeonly + ":4)",
                 "sharp vertices (t corner): 6: 4 infinitely sharp (corners), 2 semi-sharp (largest sharpness 2)",
                 "supported: yes"});
    expect_info("edgeonly --boundary edge-and-corner", {edgeonly, "--boundary", "edge-and-corner"},
                {"corners (interpolated vertices): 16: 4 tagged (t corner), 12 boundary vertices of one face",
                 "boundary interpolation: edge-and-corner (--boundary)", "supported: yes"});
    expect_info("edgecorner", {data_mesh("catmark_edgecorner")},
                {"boundary interpolation: edge-and-corner (t interpolateboundary 1 at " +
                 data_mesh("catmark_edgecorner") + ":4)"});
    const std::string holed = dir / "holed.obj";
    write_file(holed, holed_grid_obj());
    expect_info("holed grid", {holed},
                {"boundary edges: 33 (33 boundary vertices)",
                 "boundary extraordinary vertices (faces != 2): 12, by faces: 1:6 3:6",
                 "corners (interpolated vertices): 8: 2 tagged (t corner), 6 boundary vertices of one face",
                 "boundary interpolation: edge-and-corner (default)", "supported: yes"});
    expect_info("holed grid edge-only", {holed, "--boundary", "edge-only"},
                {"corners (interpolated vertices): 2: 2 tagged (t corner), 0 boundary vertices of one face "
                 "(edge-only keeps 6 smooth)",
                 "boundary interpolation: edge-only (--boundary)"});
    expect_info("flap (no tags)", {data_mesh("catmark_flap")},
                {"boundary edges: 8 (8 boundary vertices)",
                 "corners (interpolated vertices): 4: 0 tagged (t corner), 4 boundary vertices of one face",
                 "boundary interpolation: edge-and-corner (default)"});
    expect_info("closed cube", {data_mesh("catmark_cube")},
                {"boundary edges: 0 (0 boundary vertices)",
                 "boundary extraordinary vertices (faces != 2): 0, by faces: -"});
    // On a closed mesh `t interpolateboundary 0` has nothing to do.
    write_file(dir / "closed0.obj", read_file(data_mesh("catmark_cube")) + "t interpolateboundary 1/0/0 0\n");
    expect_info("closed with tag 0", {dir / "closed0.obj"}, {"supported: yes"});

    // 2. The override warning: once, naming the tag's line; none when the
    // flag agrees with the tag.
    {
        RunResult r = run({g_tool, "eval", edgeonly, "--boundary", "edge-and-corner"}, "0 0.5 0.5\n");
        CHECK_MSG(r.status == 0 &&
                      count(r.err, edgeonly + ":4: warning: --boundary edge-and-corner overrides t interpolateboundary "
                                              "2 (edge-only)\n") == 1,
                  "eval override: %s", r.err.c_str());
        RunResult same = run({g_tool, "eval", edgeonly, "--boundary", "edge-only"}, "0 0.5 0.5\n");
        CHECK_MSG(same.status == 0 && !contains(same.err, "overrides"), "eval same: %s", same.err.c_str());
    }

    // 3. Ignored tags: one line, every command, once; smooth corners: one
    // line; semi-sharp creases and corners: none (they are evaluated).
    const std::string tagged = dir / "tagged.obj";
    write_file(tagged, read_file(data_mesh("catmark_cube")) +
                           "t crease 2/1/0 0 1 2.0\nt crease 2/1/0 1 3 10.0\nt hole 1/0/0 2\n"
                           "t vertexedit 0/0/0\nt creasemethod 0/0/1 chaikin\n"
                           "t facevaryinginterpolateboundary 1/0/0 1\nt smoothtriangles 0/0/1 smooth\n"
                           "t vertexedit 0/0/0\nt corner 1/1/0 3 2.0\nt corner 1/1/0 5 0\nt corner 1/1/0 6 10\n");
    const std::string ignored_line =
        tagged + ": warning: tags ignored (not supported yet): vertexedit, facevaryinginterpolateboundary, "
                 "smoothtriangles, hole\n";
    const int cube_lines = static_cast<int>(count(read_file(data_mesh("catmark_cube")), "\n"));
    const std::string corner_line = tagged + ": warning: 1 corner tag vertex has sharpness 0: ignored (smooth)\n";
    const std::string glb = dir / "t.glb";
    const std::vector<std::vector<std::string>> commands = {
        {"tessellate", tagged, "-o", glb, "--level", "1"}, {"eval", tagged}, {"info", tagged}, {"curvature", tagged,
                                                                                                "--levels", "2"}};
    for (const auto &c : commands) {
        std::vector<std::string> argv = {g_tool};
        argv.insert(argv.end(), c.begin(), c.end());
        RunResult r = run(argv, "0 0.5 0.5\n");
        CHECK_MSG(r.status == 0 && count(r.err, ignored_line) == 1 && count(r.err, corner_line) == 1 &&
                      count(r.err, "warning:") == 2 && !contains(r.err, "semi-sharp") &&
                      !contains(r.err, "infinitely sharp"),
                  "%s: exit %d: %s", c[0].c_str(), r.status, r.err.c_str());
        if (c[0] == "info")
            CHECK_MSG(contains(r.out, "tags not honoured: vertexedit, facevaryinginterpolateboundary, "
                                      "smoothtriangles, hole\n") &&
                          contains(r.out, "crease edges: 2: 1 infinitely sharp, 1 semi-sharp (largest sharpness 2)\n") &&
                          contains(r.out, "corners (interpolated vertices): 1: 1 tagged (t corner)") &&
                          contains(r.out, "sharp vertices (t corner): 2: 1 infinitely sharp (corners), 1 semi-sharp "
                                          "(largest sharpness 2)\n") &&
                          contains(r.out, "corner tags: 3 vertex entries: 0 repeated (the later holds), 1 sharpness 0 "
                                          "(smooth)\n") &&
                          contains(r.out, "crease method: chaikin (t creasemethod at " + tagged + ":" +
                                              std::to_string(cube_lines + 5) + ")\n"),
                      "info tagged: %s", r.out.c_str());
    }
    {
        RunResult q = run({g_tool, "tessellate", tagged, "-o", glb, "--level", "1", "--quiet"});
        CHECK_MSG(q.status == 0 && q.err.empty(), "--quiet: %s", q.err.c_str());
    }
    // The default triangle rule needs no warning.
    {
        RunResult r = run({g_tool, "tessellate", data_mesh("catmark_smoothtris0"), "-o", glb, "--level", "1"});
        CHECK_MSG(r.status == 0 && !contains(r.err, "warning"), "smoothtris0: %s", r.err.c_str());
        RunResult i = run({g_tool, "info", data_mesh("catmark_smoothtris0")});
        CHECK_MSG(i.status == 0 && !contains(i.out, "tags not honoured"), "info smoothtris0: %s", i.out.c_str());
    }

    // 4. Corners are interpolated: on the cube, tagged vertex 6 (sharpness
    // 10) is its control point in the limit, vertex 5 (sharpness 0) is not;
    // vertex 3 (sharpness 2, semi-sharp) lies between: off its control
    // point, but nearer than when a later tag makes it smooth (0), and a
    // later tag of 10 makes it a corner (the cube's face 0 is (0, 1, 3, 2),
    // face 2 (4, 5, 7, 6), catmark_cube.obj).
    {
        ccs_obj o;
        char msg[256];
        CHECK(ccs_obj_load(tagged.c_str(), &o, msg, sizeof msg) == 0);
        auto off = [&](const double *x, int v) {
            const double *c = &o.positions[3 * v];
            return std::fabs(x[0] - c[0]) + std::fabs(x[1] - c[1]) + std::fabs(x[2] - c[2]);
        };
        // The points at vertices 3, 6 and 5 of `path`.
        auto corners = [&](const std::string &path, double (*p)[9]) {
            RunResult r = run({g_tool, "eval", path}, "0 1 1\n2 0 1\n2 1 0\n");
            std::istringstream in(r.out);
            bool ok = r.status == 0;
            for (int s = 0; s < 3 && ok; ++s)
                for (int k = 0; k < 9 && ok; ++k) ok = static_cast<bool>(in >> p[s][k]);
            CHECK_MSG(ok, "eval corners %s: exit %d: %s", path.c_str(), r.status, r.err.c_str());
            return ok;
        };
        const std::string sharp3 = dir / "sharp3.obj", smooth3 = dir / "smooth3.obj";
        write_file(sharp3, read_file(tagged) + "t corner 1/1/0 3 10\n");
        write_file(smooth3, read_file(tagged) + "t corner 1/1/0 3 -1\n");
        double p[3][9], q[3][9], z[3][9];
        if (corners(tagged, p) && corners(sharp3, q) && corners(smooth3, z)) {
            CHECK(o.face_vertices[2] == 3 && o.face_vertices[11] == 6 && o.face_vertices[9] == 5);
            const double semi = off(p[0], 3), inf = off(q[0], 3), smooth = off(z[0], 3);
            CHECK_MSG(off(p[1], 6) < 1e-14, "vertex 6 off by %.3g", off(p[1], 6));
            CHECK_MSG(off(p[2], 5) > 0.1, "vertex 5 (smooth) off by %.3g", off(p[2], 5));
            CHECK_MSG(inf < 1e-14, "vertex 3 at sharpness 10 off by %.3g", inf);
            CHECK_MSG(semi > 1e-6 && semi < smooth, "vertex 3 at sharpness 2 off by %.3g (smooth: %.3g)", semi, smooth);
            std::printf("  cube: corners at their control points (%.2g, %.2g), sharpness 0 smooth (%.2g); vertex 3 "
                        "off by %.3g at sharpness 2, %.3g at 0, %.2g at 10\n",
                        off(p[1], 6), inf, off(p[2], 5), semi, smooth, inf);
        }
        ccs_obj_free(&o);
    }
    return TEST_RESULT();
}
