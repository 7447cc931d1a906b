#include "file_paths.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace ccs_cli {

namespace fs = std::filesystem;

std::string folder_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string resolve_path(const std::string &folder, const std::string &text)
{
    auto join = [&](const std::string &t) {
        return !t.empty() && t[0] == '/' ? t : (folder == "/" ? "/" : folder + "/") + t;
    };
    std::string p = join(text);
    std::error_code ec;
    if (text.find('\\') == std::string::npos || fs::exists(p, ec)) return p;
    std::string slashed = text;
    for (char &c : slashed)
        if (c == '\\') c = '/';
    std::string q = join(slashed);
    return fs::exists(q, ec) ? q : p;
}

std::string relative_path(const std::string &target, const std::string &folder)
{
    std::error_code ec;
    fs::path t = fs::weakly_canonical(fs::absolute(target, ec), ec);
    fs::path f = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    fs::path r = t.lexically_relative(f);
    if (ec || r.empty()) return t.string();
    return r.generic_string();
}

bool read_whole_file(const std::string &path, std::string &bytes, std::string &err, size_t limit)
{
    bytes.clear();
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        err = path + ": is a folder";
        return false;
    }
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        err = path + ": " + std::strerror(errno);
        return false;
    }
    char buf[1 << 16];
    size_t got;
    while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) {
        if (bytes.size() + got > limit) {
            err = path + ": larger than " + std::to_string(limit) + " bytes";
            std::fclose(f);
            return false;
        }
        bytes.append(buf, got);
    }
    const bool bad = std::ferror(f) != 0;
    std::fclose(f);
    if (bad) err = path + ": read error";
    return !bad;
}

}  // namespace ccs_cli
