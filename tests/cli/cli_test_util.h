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

inline std::string shared_mesh(const std::string &name)
{
    return std::string(CCS_SHARED_DIR) + "/meshes/" + name + ".obj";
}

inline std::string source_path(const std::string &rel)
{
    return std::string(CCS_SOURCE_DIR) + "/" + rel;
}

}  // namespace clitest

#endif
