#include "mtl_reader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "file_paths.h"

namespace ccs_cli {

namespace {

// Past this many warnings a file gets one line saying how many more.
constexpr int kMaxWarnings = 20;

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

struct Token {
    std::string text;
    size_t begin;  // in the line
};

std::vector<Token> split(const std::string &line)
{
    std::vector<Token> t;
    for (size_t i = 0; i < line.size();) {
        while (i < line.size() && blank(line[i])) ++i;
        size_t b = i;
        while (i < line.size() && !blank(line[i])) ++i;
        if (i > b) t.push_back({line.substr(b, i - b), b});
    }
    return t;
}

// The line from `at` on, without surrounding blanks (a path may hold
// spaces).
std::string rest_from(const std::string &line, size_t at)
{
    size_t e = line.size();
    while (e > at && blank(line[e - 1])) --e;
    return line.substr(at, e - at);
}

std::string lower(std::string s)
{
    for (char &c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

bool number(const std::string &t, double *out)
{
    char *end = nullptr;
    double d = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(d)) return false;
    *out = d;
    return true;
}

class Parser {
public:
    Parser(const std::string &path, std::vector<MtlMaterial> &materials, std::string &warnings)
        : path_(path), folder_(folder_of(path)), materials_(materials), warnings_(warnings)
    {
        for (size_t i = 0; i < materials_.size(); ++i) index_.emplace(materials_[i].name, i);
    }

    bool line(int number, const std::string &text);  // false: stop reading
    void finish()
    {
        if (warned_ > kMaxWarnings)
            warnings_ += path_ + ": warning: " + std::to_string(warned_ - kMaxWarnings) + " more warnings not shown\n";
    }
    void warn(const std::string &message)
    {
        if (++warned_ <= kMaxWarnings)
            warnings_ += path_ + ":" + std::to_string(line_) + ": warning: " + message + "\n";
    }

private:
    std::string path_, folder_;
    std::vector<MtlMaterial> &materials_;
    std::map<std::string, size_t> index_;  // name -> into materials_
    std::string &warnings_;
    int line_ = 0, warned_ = 0;
    int current_ = -1;         // material being defined; -1: none yet; -2: ignored (a repeat)

    MtlMaterial *material(const std::string &keyword);
    bool values(const std::string &keyword, const std::vector<Token> &t, size_t most, double *v, size_t *n);
    double unit(const std::string &keyword, double v, const char *why = "");
    void colour(const std::string &keyword, const std::vector<Token> &t, bool *has, double rgb[3]);
    void scalar(const std::string &keyword, const std::vector<Token> &t, bool *has, double *v, bool in_unit);
    void map_kd(const std::vector<Token> &t, const std::string &text);
};

MtlMaterial *Parser::material(const std::string &keyword)
{
    if (current_ == -1) warn("'" + keyword + "' before any newmtl: ignored");
    return current_ >= 0 ? &materials_[static_cast<size_t>(current_)] : nullptr;
}

// Up to `most` numbers after the keyword (at least 1).
bool Parser::values(const std::string &keyword, const std::vector<Token> &t, size_t most, double *v, size_t *n)
{
    *n = t.size() - 1;
    if (*n < 1 || *n > most) {
        warn(keyword + " needs " + (most == 1 ? "1 number" : "1 or 3 numbers") + ", got " + std::to_string(*n) +
             " values: line ignored");
        return false;
    }
    for (size_t k = 0; k < *n; ++k)
        if (!number(t[k + 1].text, &v[k])) {
            warn("bad " + keyword + " value '" + t[k + 1].text.substr(0, 40) + "': line ignored");
            return false;
        }
    return true;
}

double Parser::unit(const std::string &keyword, double v, const char *why)
{
    if (v >= 0 && v <= 1) return v;
    char b[64];
    std::snprintf(b, sizeof b, "%g", v);
    warn(keyword + " value " + b + " outside 0..1: clamped" + why);
    return v < 0 ? 0 : 1;
}

void Parser::colour(const std::string &keyword, const std::vector<Token> &t, bool *has, double rgb[3])
{
    MtlMaterial *m = material(keyword);
    if (!m) return;
    if (t.size() > 1 && (lower(t[1].text) == "spectral" || lower(t[1].text) == "xyz")) {
        warn(keyword + " " + t[1].text + " is not supported (only r g b): line ignored");
        return;
    }
    double v[3];
    size_t n;
    if (!values(keyword, t, 3, v, &n)) return;
    if (n == 2) {
        warn(keyword + " needs 1 or 3 numbers, got 2: line ignored");
        return;
    }
    const char *why = keyword == "Ke" ? " (glTF's emissiveFactor is at most 1)" : "";
    for (int c = 0; c < 3; ++c) rgb[c] = unit(keyword, v[n == 1 ? 0 : c], why);
    *has = true;
}

void Parser::scalar(const std::string &keyword, const std::vector<Token> &t, bool *has, double *v, bool in_unit)
{
    MtlMaterial *m = material(keyword);
    if (!m) return;
    std::vector<Token> u = t;
    if (keyword == "d" && u.size() > 1 && lower(u[1].text) == "-halo") u.erase(u.begin() + 1);
    double x;
    size_t n;
    if (!values(keyword, u, 1, &x, &n)) return;
    if (in_unit) {
        x = unit(keyword, x);
    } else if (x < 0) {
        warn(keyword + " is negative: taken as 0");
        x = 0;
    }
    *v = x;
    *has = true;
}

// map_Kd [-option value...] file name (the rest of the line).
void Parser::map_kd(const std::vector<Token> &t, const std::string &text)
{
    MtlMaterial *m = material("map_Kd");
    if (!m) return;
    bool clamp = false;
    size_t k = 1;
    for (; k < t.size() && t[k].text.size() > 1 && t[k].text[0] == '-'; ) {
        const std::string opt = lower(t[k].text);
        size_t least = 1, most = 1;
        bool shown = true;  // an option that changes the look: say it is ignored
        if (opt == "-o" || opt == "-s" || opt == "-t") most = 3;
        else if (opt == "-mm") least = most = 2;
        else if (opt == "-blendu" || opt == "-blendv" || opt == "-texres" || opt == "-imfchan" || opt == "-type")
            shown = false;
        else if (opt == "-clamp") shown = false;
        else if (opt != "-bm" && opt != "-boost" && opt != "-cc")
            break;  // not an option: the file name starts here
        size_t got = 0;
        double ignored;
        const bool numeric = opt == "-o" || opt == "-s" || opt == "-t" || opt == "-mm" || opt == "-bm" ||
                             opt == "-boost" || opt == "-texres";
        while (got < most && k + 1 + got < t.size() &&
               (!numeric || number(t[k + 1 + got].text, &ignored)))
            ++got;
        if (got < least) {
            warn("map_Kd option " + t[k].text + " needs a value: line ignored");
            return;
        }
        if (opt == "-clamp") {
            const std::string v = lower(t[k + 1].text);
            if (v != "on" && v != "off") {
                warn("map_Kd -clamp must be on or off, not '" + t[k + 1].text.substr(0, 40) + "': line ignored");
                return;
            }
            clamp = v == "on";
        }
        if (shown) warn("map_Kd option " + t[k].text + " ignored (not expressible without glTF extensions)");
        k += 1 + got;
    }
    if (k >= t.size()) {
        warn("map_Kd without a file name: line ignored");
        return;
    }
    m->map_kd = resolve_path(folder_, rest_from(text, t[k].begin));
    m->map_kd_line = line_;
    m->map_kd_clamp = clamp;
}

bool Parser::line(int number, const std::string &text)
{
    line_ = number;
    if (text.find('\0') != std::string::npos) {
        warn("NUL byte (not a .mtl text file?): the rest of the file is ignored");
        return false;
    }
    const std::vector<Token> t = split(text);
    if (t.empty() || t[0].text[0] == '#') return true;
    const std::string kw = lower(t[0].text);
    if (kw == "newmtl") {
        const std::string name = t.size() > 1 ? rest_from(text, t[1].begin) : "";
        if (name.empty()) {
            warn("newmtl without a name: the statements up to the next newmtl are ignored");
            current_ = -2;
            return true;
        }
        auto known = index_.find(name);
        if (known != index_.end()) {
            const MtlMaterial &first = materials_[known->second];
            warn("material '" + name + "' defined again (first at " + first.file + ":" + std::to_string(first.line) +
                 "): this definition is ignored");
            current_ = -2;
            return true;
        }
        index_.emplace(name, materials_.size());
        MtlMaterial m;
        m.name = name;
        m.file = path_;
        m.line = number;
        materials_.push_back(m);
        current_ = static_cast<int>(materials_.size() - 1);
        return true;
    }
    MtlMaterial dummy, *m = current_ >= 0 ? &materials_[static_cast<size_t>(current_)] : &dummy;
    if (kw == "kd") colour("Kd", t, &m->has_kd, m->kd);
    else if (kw == "ks") colour("Ks", t, &m->has_ks, m->ks);
    else if (kw == "ke") colour("Ke", t, &m->has_ke, m->ke);
    else if (kw == "ns") scalar("Ns", t, &m->has_ns, &m->ns, false);
    else if (kw == "d") scalar("d", t, &m->has_d, &m->d, true);
    else if (kw == "tr") scalar("Tr", t, &m->has_tr, &m->tr, true);
    else if (kw == "pr") scalar("Pr", t, &m->has_pr, &m->pr, true);
    else if (kw == "pm") scalar("Pm", t, &m->has_pm, &m->pm, true);
    else if (kw == "map_kd") map_kd(t, text);
    // Ka, Ni, illum, the other maps, ...: no glTF counterpart written.
    return true;
}

}  // namespace

void parse_mtl(const std::string &text, const std::string &path, std::vector<MtlMaterial> &materials,
               std::string &warnings)
{
    Parser p(path, materials, warnings);
    int number = 0;
    for (size_t at = 0; at < text.size();) {
        size_t nl = text.find('\n', at);
        if (nl == std::string::npos) nl = text.size();
        if (!p.line(++number, text.substr(at, nl - at))) break;
        at = nl + 1;
    }
    p.finish();
}

bool load_mtl(const std::string &path, std::vector<MtlMaterial> &materials, std::string &warnings,
              std::string &err)
{
    std::string text;
    if (!read_whole_file(path, text, err, size_t(256) << 20)) return false;
    parse_mtl(text, path, materials, warnings);
    return true;
}

}  // namespace ccs_cli
