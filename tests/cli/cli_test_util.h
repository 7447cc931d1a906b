// Helpers for the CLI tests: temporary folders, running the tool with its
// output captured, reading files. Header-only, C++17.
#ifndef CCS_CLI_TEST_UTIL_H
#define CCS_CLI_TEST_UTIL_H

#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "testutil.h"

namespace clitest {

struct RunResult {
    int status = -1;  // exit status, or -1 when it did not exit normally
    std::string out, err;
};

inline std::string read_file(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

inline bool write_file(const std::string &path, const std::string &text)
{
    std::ofstream f(path, std::ios::binary);
    f << text;
    return static_cast<bool>(f);
}

inline bool file_exists(const std::string &path)
{
    struct stat st;
    return stat(path.c_str(), &st) == 0;
}

// Names in a folder, without "." and "..".
inline std::vector<std::string> list_dir(const std::string &dir)
{
    std::vector<std::string> names;
    if (DIR *d = opendir(dir.c_str())) {
        while (dirent *e = readdir(d)) {
            std::string n = e->d_name;
            if (n != "." && n != "..") names.push_back(n);
        }
        closedir(d);
    }
    return names;
}

inline std::string quote(const std::string &s)
{
    std::string q = "'";
    for (char c : s) {
        if (c == '\'') q += "'\\''";
        else q += c;
    }
    return q + "'";
}

// A temporary folder, removed (with its files) at exit of scope.
class TempDir {
public:
    TempDir()
    {
        const char *base = std::getenv("TMPDIR");
        std::string t = std::string(base && *base ? base : "/tmp") + "/ccs_cli_test_XXXXXX";
        std::vector<char> buf(t.begin(), t.end());
        buf.push_back('\0');
        if (mkdtemp(buf.data())) path_ = buf.data();
    }
    ~TempDir()
    {
        if (!path_.empty() && !std::getenv("CCS_KEEP_TEMP"))
            std::system(("rm -rf " + quote(path_)).c_str());
    }
    const std::string &path() const { return path_; }
    std::string operator/(const std::string &name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

// Runs `argv` (through /bin/sh, every word quoted) with stdin from
// `stdin_text`, capturing stdout and stderr.
inline RunResult run(const std::vector<std::string> &argv, const std::string &stdin_text = "")
{
    static int counter = 0;
    TempDir io;
    std::string in = io / "stdin", out = io / "stdout", err = io / "stderr";
    write_file(in, stdin_text);
    std::string cmd;
    for (const std::string &a : argv) cmd += quote(a) + " ";
    cmd += "<" + quote(in) + " >" + quote(out) + " 2>" + quote(err);
    int rc = std::system(cmd.c_str());
    ++counter;
    RunResult r;
    r.status = (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

inline bool contains(const std::string &hay, const std::string &needle)
{
    return hay.find(needle) != std::string::npos;
}

/* Runs the glTF validator script (validate_gltf.js) on outputs and prints
 * its report: 77 when node or the validator is not installed (a skip), 1
 * when it fails, finds nothing to validate or a file has errors or
 * warnings (said on stdout), else 0. */
inline int validate_outputs(const std::string &script, const std::vector<std::string> &outputs)
{
    if (run({"node", "--version"}).status != 0) {
        std::printf("SKIP: node not found (install nodejs, then: npm ci --prefix tests/cli)\n");
        return 77;
    }
    std::vector<std::string> argv = {"node", script};
    argv.insert(argv.end(), outputs.begin(), outputs.end());
    RunResult v = run(argv);
    std::fputs(v.out.c_str(), stdout);
    if (v.status == 77) {
        std::printf("SKIP: gltf-validator not installed (run: npm ci --prefix tests/cli)\n");
        return 77;
    }
    size_t clean = 0;
    for (const std::string &f : outputs)
        if (contains(v.out, f + ": errors 0, warnings 0,")) ++clean;
    std::printf("validated %zu files: %zu with 0 errors and 0 warnings (validator exit %d)\n", outputs.size(), clean,
                v.status);
    return v.status == 0 && !outputs.empty() && clean == outputs.size() ? 0 : 1;
}

inline std::string data_mesh(const std::string &name)
{
    return std::string(CCS_DATA_DIR) + "/meshes/" + name + ".obj";
}

inline std::string source_path(const std::string &rel)
{
    return std::string(CCS_SOURCE_DIR) + "/" + rel;
}

// An open test mesh: a 6 x 6 grid of quads over a curved height field with
// the middle 2 x 2 quads cut out (an inner boundary loop whose corners have
// three faces), corner quad (0,0) split into two triangles (so vertex 0 is a
// boundary vertex of one face), quads (5,0) and (5,1) merged into a hexagon
// (vertex (6,1), pushed out to x = 6.35, then has one face),
// corner quad (5,5) a pentagon with an extra vertex 49 bulging out of its
// side x = 6 (a boundary vertex of one face), and two `t corner` tags:
// interior vertex (1,1) and boundary vertex (3,6) of two faces. Vertex
// (i,j) is j * 7 + i (0-based).
inline std::string holed_grid_obj()
{
    std::string s = "# holed grid (tests/cli/cli_test_util.h)\n";
    auto id = [](int i, int j) { return j * 7 + i + 1; };  // 1-based
    char line[160];
    for (int j = 0; j <= 6; ++j)
        for (int i = 0; i <= 6; ++i) {
            double x = i, y = j, z = 0.1 * (x - 3) * (x - 3) - 0.06 * (y - 3) * (y - 3) + 0.03 * x * y;
            if (i == 6 && j == 1) x = 6.35;  // not a straight angle in the hexagon
            std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", x, y, z);
            s += line;
        }
    s += "v 6.4 5.5 0.3\n";  // vertex 49 (1-based 50)
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) {
            if (i >= 2 && i <= 3 && j >= 2 && j <= 3) continue;  // the hole
            if (i == 0 && j == 0) {
                std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", id(0, 0), id(1, 0), id(0, 1),
                              id(1, 0), id(1, 1), id(0, 1));
            } else if (i == 5 && j == 0) {
                std::snprintf(line, sizeof line, "f %d %d %d %d %d %d\n", id(5, 0), id(6, 0), id(6, 1), id(6, 2),
                              id(5, 2), id(5, 1));
            } else if (i == 5 && j == 1) {
                continue;  // in the hexagon
            } else if (i == 5 && j == 5) {
                std::snprintf(line, sizeof line, "f %d %d %d %d %d\n", id(5, 5), id(6, 5), 50, id(6, 6), id(5, 6));
            } else {
                std::snprintf(line, sizeof line, "f %d %d %d %d\n", id(i, j), id(i + 1, j), id(i + 1, j + 1),
                              id(i, j + 1));
            }
            s += line;
        }
    std::snprintf(line, sizeof line, "t corner 1/1/0 %d 10\nt corner 1/1/0 %d 10\n", id(1, 1) - 1, id(3, 6) - 1);
    return s + line;
}

}  // namespace clitest

#endif
