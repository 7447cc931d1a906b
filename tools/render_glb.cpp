// A small software rasteriser for the README pictures: reads .glb files as
// ccsmooth writes them (one indexed triangle mesh; POSITION, NORMAL,
// optional COLOR_0, float attributes, uint16/uint32 indices), renders each
// with the same perspective camera into its own panel, side by side, and
// writes one PNG (zlib). Nothing is smoothed or retouched: every pixel is
// the z-buffered triangle that covers it, its colour COLOR_0 (linear RGB,
// as written) interpolated across the triangle, times a Lambert term of the
// interpolated NORMAL (a head light plus ambient), 3x3 supersampled, then
// converted to sRGB.
//
// Build: c++ -O2 -std=c++17 tools/render_glb.cpp -lz -o render_glb
// Usage: render_glb OUT.png --size W H --eye X Y Z --target X Y Z
//                   [--up X Y Z] [--fov DEG] [--mark] IN.glb [IN.glb ...]
//   --mark draws a small black ring around the target point.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

// ---------------------------------------------------------------- JSON --
struct Json {
    enum Type { null, boolean, number, string, array, object } type = null;
    double num = 0;
    bool b = false;
    std::string str;
    std::vector<Json> arr;
    std::map<std::string, Json> obj;

    const Json &operator[](const std::string &k) const
    {
        static const Json none;
        auto it = obj.find(k);
        return it == obj.end() ? none : it->second;
    }
    const Json &operator[](size_t i) const
    {
        static const Json none;
        return i < arr.size() ? arr[i] : none;
    }
    bool has(const std::string &k) const { return obj.count(k) != 0; }
};

struct Parser {
    const char *p, *end;
    [[noreturn]] void fail(const char *what)
    {
        std::fprintf(stderr, "render_glb: JSON: %s\n", what);
        std::exit(1);
    }
    void ws()
    {
        while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
    }
    std::string str()
    {
        if (*p != '"') fail("expected a string");
        ++p;
        std::string s;
        while (p < end && *p != '"') {
            if (*p == '\\') {
                ++p;
                if (p >= end) fail("bad escape");
                char c = *p++;
                if (c == 'u') {
                    if (end - p < 4) fail("bad \\u");
                    unsigned v = static_cast<unsigned>(std::strtoul(std::string(p, 4).c_str(), nullptr, 16));
                    p += 4;
                    s += v < 0x80 ? static_cast<char>(v) : '?';
                } else {
                    s += c == 'n' ? '\n' : c == 't' ? '\t' : c;
                }
            } else {
                s += *p++;
            }
        }
        if (p >= end) fail("unterminated string");
        ++p;
        return s;
    }
    Json value()
    {
        ws();
        if (p >= end) fail("unexpected end");
        Json j;
        if (*p == '{') {
            j.type = Json::object;
            ++p;
            ws();
            if (*p == '}') { ++p; return j; }
            for (;;) {
                ws();
                std::string k = str();
                ws();
                if (*p++ != ':') fail("expected ':'");
                j.obj[k] = value();
                ws();
                if (*p == ',') { ++p; continue; }
                if (*p == '}') { ++p; return j; }
                fail("expected ',' or '}'");
            }
        }
        if (*p == '[') {
            j.type = Json::array;
            ++p;
            ws();
            if (*p == ']') { ++p; return j; }
            for (;;) {
                j.arr.push_back(value());
                ws();
                if (*p == ',') { ++p; continue; }
                if (*p == ']') { ++p; return j; }
                fail("expected ',' or ']'");
            }
        }
        if (*p == '"') {
            j.type = Json::string;
            j.str = str();
            return j;
        }
        if (!std::strncmp(p, "true", 4)) { p += 4; j.type = Json::boolean; j.b = true; return j; }
        if (!std::strncmp(p, "false", 5)) { p += 5; j.type = Json::boolean; return j; }
        if (!std::strncmp(p, "null", 4)) { p += 4; return j; }
        char *e;
        j.num = std::strtod(p, &e);
        if (e == p) fail("bad value");
        p = e;
        j.type = Json::number;
        return j;
    }
};

// ----------------------------------------------------------------- GLB --
struct Mesh {
    std::vector<float> pos, nrm, col;  // 3 per vertex
    std::vector<uint32_t> idx;
};

std::vector<unsigned char> read_all(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        std::fprintf(stderr, "render_glb: cannot read %s\n", path.c_str());
        std::exit(1);
    }
    return std::vector<unsigned char>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

uint32_t u32(const unsigned char *p)
{
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

Mesh load_glb(const std::string &path)
{
    std::vector<unsigned char> d = read_all(path);
    if (d.size() < 20 || u32(&d[0]) != 0x46546C67u) {
        std::fprintf(stderr, "render_glb: %s: not a .glb\n", path.c_str());
        std::exit(1);
    }
    uint32_t jlen = u32(&d[12]);
    Parser ps{reinterpret_cast<const char *>(&d[20]), reinterpret_cast<const char *>(&d[20]) + jlen};
    Json g = ps.value();
    size_t bin = 20 + jlen + 8;
    if (bin > d.size()) {
        std::fprintf(stderr, "render_glb: %s: no BIN chunk\n", path.c_str());
        std::exit(1);
    }
    const Json &prim = g["meshes"][0]["primitives"][0];
    auto accessor = [&](const Json &a, int want_components, std::vector<float> *f, std::vector<uint32_t> *u) {
        const Json &view = g["bufferViews"][static_cast<size_t>(a["bufferView"].num)];
        size_t off = bin + static_cast<size_t>(view["byteOffset"].num) + static_cast<size_t>(a["byteOffset"].num);
        size_t count = static_cast<size_t>(a["count"].num);
        int type = static_cast<int>(a["componentType"].num);
        const std::string &t = a["type"].str;
        int nc = t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : 4;
        size_t csize = type == 5126 || type == 5125 ? 4 : type == 5123 ? 2 : 1;
        size_t stride = view.has("byteStride") ? static_cast<size_t>(view["byteStride"].num) : csize * nc;
        if (off + (count ? (count - 1) * stride + csize * nc : 0) > d.size()) {
            std::fprintf(stderr, "render_glb: %s: accessor beyond the buffer\n", path.c_str());
            std::exit(1);
        }
        if (f) {
            if (type != 5126) {
                std::fprintf(stderr, "render_glb: %s: attribute is not float\n", path.c_str());
                std::exit(1);
            }
            f->assign(count * static_cast<size_t>(want_components), 1.0f);
            for (size_t i = 0; i < count; ++i)
                for (int c = 0; c < std::min(nc, want_components); ++c)
                    std::memcpy(&(*f)[i * want_components + c], &d[off + i * stride + 4 * c], 4);
        } else {
            u->resize(count);
            for (size_t i = 0; i < count; ++i) {
                const unsigned char *q = &d[off + i * stride];
                (*u)[i] = type == 5125 ? u32(q) : type == 5123 ? static_cast<uint32_t>(q[0] | q[1] << 8) : q[0];
            }
        }
    };
    Mesh m;
    const Json &at = prim["attributes"];
    accessor(g["accessors"][static_cast<size_t>(at["POSITION"].num)], 3, &m.pos, nullptr);
    if (at.has("NORMAL")) accessor(g["accessors"][static_cast<size_t>(at["NORMAL"].num)], 3, &m.nrm, nullptr);
    if (at.has("COLOR_0")) accessor(g["accessors"][static_cast<size_t>(at["COLOR_0"].num)], 3, &m.col, nullptr);
    accessor(g["accessors"][static_cast<size_t>(prim["indices"].num)], 1, nullptr, &m.idx);
    const size_t V = m.pos.size() / 3;
    if (m.col.empty()) m.col.assign(3 * V, 0.8f);
    for (uint32_t i : m.idx)
        if (i >= V) {
            std::fprintf(stderr, "render_glb: %s: index beyond the vertices\n", path.c_str());
            std::exit(1);
        }
    return m;
}

// ----------------------------------------------------------------- PNG --
void write_png(const std::string &path, int w, int h, const std::vector<unsigned char> &rgb)
{
    // Per row the filter with the smallest sum of |bytes| (the usual
    // heuristic), then zlib at level 9.
    std::vector<unsigned char> raw;
    const size_t row = static_cast<size_t>(w) * 3;
    std::vector<unsigned char> cand(row), best(row);
    for (int y = 0; y < h; ++y) {
        const unsigned char *cur = &rgb[y * row], *up = y ? &rgb[(y - 1) * row] : nullptr;
        long best_score = -1;
        int best_f = 0;
        for (int f = 0; f < 5; ++f) {
            long score = 0;
            for (size_t i = 0; i < row; ++i) {
                int a = i >= 3 ? cur[i - 3] : 0, b = up ? up[i] : 0, c = (up && i >= 3) ? up[i - 3] : 0;
                int pred = 0;
                if (f == 1) pred = a;
                else if (f == 2) pred = b;
                else if (f == 3) pred = (a + b) / 2;
                else if (f == 4) {
                    int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                    pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
                }
                cand[i] = static_cast<unsigned char>(cur[i] - pred);
                score += cand[i] < 128 ? cand[i] : 256 - cand[i];
            }
            if (best_score < 0 || score < best_score) {
                best_score = score;
                best_f = f;
                best = cand;
            }
        }
        raw.push_back(static_cast<unsigned char>(best_f));
        raw.insert(raw.end(), best.begin(), best.end());
    }
    uLongf zlen = compressBound(raw.size());
    std::vector<unsigned char> z(zlen);
    if (compress2(z.data(), &zlen, raw.data(), raw.size(), 9) != Z_OK) {
        std::fprintf(stderr, "render_glb: zlib failed\n");
        std::exit(1);
    }
    z.resize(zlen);
    std::FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) {
        std::fprintf(stderr, "render_glb: cannot write %s\n", path.c_str());
        std::exit(1);
    }
    auto be = [](uint32_t v, unsigned char *o) {
        o[0] = static_cast<unsigned char>(v >> 24);
        o[1] = static_cast<unsigned char>(v >> 16);
        o[2] = static_cast<unsigned char>(v >> 8);
        o[3] = static_cast<unsigned char>(v);
    };
    auto chunk = [&](const char *type, const unsigned char *data, size_t n) {
        unsigned char hdr[8];
        be(static_cast<uint32_t>(n), hdr);
        std::memcpy(hdr + 4, type, 4);
        std::fwrite(hdr, 1, 8, f);
        if (n) std::fwrite(data, 1, n, f);
        uLong crc = crc32(0, reinterpret_cast<const Bytef *>(type), 4);
        if (n) crc = crc32(crc, data, static_cast<uInt>(n));
        unsigned char c[4];
        be(static_cast<uint32_t>(crc), c);
        std::fwrite(c, 1, 4, f);
    };
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    std::fwrite(sig, 1, 8, f);
    unsigned char ihdr[13];
    be(static_cast<uint32_t>(w), ihdr);
    be(static_cast<uint32_t>(h), ihdr + 4);
    ihdr[8] = 8;   // bit depth
    ihdr[9] = 2;   // RGB
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    chunk("IHDR", ihdr, 13);
    chunk("IDAT", z.data(), z.size());
    chunk("IEND", nullptr, 0);
    std::fclose(f);
}

// -------------------------------------------------------------- render --
struct V3 {
    double x, y, z;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 unit(V3 a)
{
    double l = std::sqrt(dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}

struct Camera {
    V3 eye, right, up, fwd;
    double focal;  // pixels
    int w, h;
};

double srgb(double lin)
{
    lin = std::min(1.0, std::max(0.0, lin));
    return lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
}

// Renders one mesh into a w x h linear-RGB image (supersampled s x s).
std::vector<float> render(const Mesh &m, const Camera &cam0, int s)
{
    Camera cam = cam0;
    cam.w *= s;
    cam.h *= s;
    cam.focal *= s;
    const size_t V = m.pos.size() / 3, W = static_cast<size_t>(cam.w), H = static_cast<size_t>(cam.h);
    std::vector<double> sx(V), sy(V), sz(V);
    for (size_t i = 0; i < V; ++i) {
        V3 p = V3{m.pos[3 * i], m.pos[3 * i + 1], m.pos[3 * i + 2]} - cam.eye;
        double z = dot(p, cam.fwd);
        sz[i] = z;
        sx[i] = cam.w / 2.0 + cam.focal * dot(p, cam.right) / z;
        sy[i] = cam.h / 2.0 - cam.focal * dot(p, cam.up) / z;
    }
    std::vector<float> depth(W * H, INFINITY), img(3 * W * H);
    // Background: light grey.
    for (size_t i = 0; i < W * H; ++i) img[3 * i] = img[3 * i + 1] = img[3 * i + 2] = 0.85f;
    const double near = 1e-6;
    for (size_t t = 0; t + 2 < m.idx.size(); t += 3) {
        uint32_t a = m.idx[t], b = m.idx[t + 1], c = m.idx[t + 2];
        if (sz[a] < near || sz[b] < near || sz[c] < near) continue;
        double area = (sx[b] - sx[a]) * (sy[c] - sy[a]) - (sx[c] - sx[a]) * (sy[b] - sy[a]);
        if (area >= 0) continue;  // back-facing (y points down on screen) or degenerate
        int x0 = std::max(0, static_cast<int>(std::floor(std::min({sx[a], sx[b], sx[c]}))));
        int x1 = std::min(cam.w - 1, static_cast<int>(std::ceil(std::max({sx[a], sx[b], sx[c]}))));
        int y0 = std::max(0, static_cast<int>(std::floor(std::min({sy[a], sy[b], sy[c]}))));
        int y1 = std::min(cam.h - 1, static_cast<int>(std::ceil(std::max({sy[a], sy[b], sy[c]}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                double px = x + 0.5, py = y + 0.5;
                double w0 = ((sx[b] - px) * (sy[c] - py) - (sx[c] - px) * (sy[b] - py)) / area;
                double w1 = ((sx[c] - px) * (sy[a] - py) - (sx[a] - px) * (sy[c] - py)) / area;
                double w2 = 1 - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                // Perspective-correct weights.
                double q0 = w0 / sz[a], q1 = w1 / sz[b], q2 = w2 / sz[c], qs = q0 + q1 + q2;
                double z = 1 / qs;
                size_t pix = static_cast<size_t>(y) * W + static_cast<size_t>(x);
                if (z >= depth[pix]) continue;
                depth[pix] = static_cast<float>(z);
                q0 /= qs;
                q1 /= qs;
                q2 /= qs;
                V3 n = {q0 * m.nrm[3 * a] + q1 * m.nrm[3 * b] + q2 * m.nrm[3 * c],
                        q0 * m.nrm[3 * a + 1] + q1 * m.nrm[3 * b + 1] + q2 * m.nrm[3 * c + 1],
                        q0 * m.nrm[3 * a + 2] + q1 * m.nrm[3 * b + 2] + q2 * m.nrm[3 * c + 2]};
                // Head light from slightly above-left of the eye.
                V3 l = unit({-0.3 * cam.right.x + 0.4 * cam.up.x - cam.fwd.x,
                             -0.3 * cam.right.y + 0.4 * cam.up.y - cam.fwd.y,
                             -0.3 * cam.right.z + 0.4 * cam.up.z - cam.fwd.z});
                double lambert = std::max(0.0, dot(unit(n), l));
                double shade = 0.35 + 0.65 * lambert;
                for (int k = 0; k < 3; ++k)
                    img[3 * pix + k] = static_cast<float>(
                        shade * (q0 * m.col[3 * a + k] + q1 * m.col[3 * b + k] + q2 * m.col[3 * c + k]));
            }
    }
    // Box filter down to w x h.
    std::vector<float> out(3 * static_cast<size_t>(cam0.w) * cam0.h, 0.0f);
    for (int y = 0; y < cam.h; ++y)
        for (int x = 0; x < cam.w; ++x)
            for (int k = 0; k < 3; ++k)
                out[3 * (static_cast<size_t>(y / s) * cam0.w + x / s) + k] +=
                    img[3 * (static_cast<size_t>(y) * W + x) + k] / (s * s);
    return out;
}

[[noreturn]] void usage()
{
    std::fprintf(stderr, "usage: render_glb OUT.png --size W H --eye X Y Z --target X Y Z [--up X Y Z] [--fov DEG] "
                         "[--mark] IN.glb [IN.glb ...]\n");
    std::exit(2);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 3) usage();
    std::string out = argv[1];
    int w = 480, h = 400;
    V3 eye = {0, 0, 5}, target = {0, 0, 0}, up = {0, 0, 1};
    double fov = 30;
    bool mark = false;
    std::vector<std::string> inputs;
    for (int i = 2; i < argc; ++i) {
        std::string a = argv[i];
        auto need = [&](int n) {
            if (i + n >= argc) usage();
        };
        auto v3 = [&]() {
            need(3);
            V3 v = {std::atof(argv[i + 1]), std::atof(argv[i + 2]), std::atof(argv[i + 3])};
            i += 3;
            return v;
        };
        if (a == "--size") {
            need(2);
            w = std::atoi(argv[i + 1]);
            h = std::atoi(argv[i + 2]);
            i += 2;
        } else if (a == "--eye") eye = v3();
        else if (a == "--target") target = v3();
        else if (a == "--up") up = v3();
        else if (a == "--fov") {
            need(1);
            fov = std::atof(argv[++i]);
        } else if (a == "--mark") mark = true;
        else if (!a.empty() && a[0] == '-') usage();
        else inputs.push_back(a);
    }
    if (inputs.empty() || w < 8 || h < 8) usage();
    Camera cam;
    cam.eye = eye;
    cam.fwd = unit(target - eye);
    cam.right = unit(cross(cam.fwd, up));
    cam.up = cross(cam.right, cam.fwd);
    cam.focal = (h / 2.0) / std::tan(fov * 3.14159265358979323846 / 360);
    cam.w = w;
    cam.h = h;
    const int gap = 6, total_w = static_cast<int>(inputs.size()) * w + (static_cast<int>(inputs.size()) - 1) * gap;
    std::vector<unsigned char> rgb(3 * static_cast<size_t>(total_w) * h, 255);
    for (size_t k = 0; k < inputs.size(); ++k) {
        Mesh m = load_glb(inputs[k]);
        std::vector<float> img = render(m, cam, 3);
        const int ox = static_cast<int>(k) * (w + gap);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c)
                    rgb[3 * (static_cast<size_t>(y) * total_w + ox + x) + c] = static_cast<unsigned char>(
                        std::lround(255 * srgb(img[3 * (static_cast<size_t>(y) * w + x) + c])));
        if (mark) {  // a thin ring of radius 7 px around the target
            for (int a = 0; a < 720; ++a) {
                double t = a * 3.14159265358979323846 / 360;
                int x = w / 2 + static_cast<int>(std::lround(7 * std::cos(t)));
                int y = h / 2 + static_cast<int>(std::lround(7 * std::sin(t)));
                for (int c = 0; c < 3; ++c) rgb[3 * (static_cast<size_t>(y) * total_w + ox + x) + c] = 0;
            }
        }
        std::fprintf(stderr, "render_glb: %s: %zu vertices, %zu triangles\n", inputs[k].c_str(), m.pos.size() / 3,
                     m.idx.size() / 3);
    }
    write_png(out, total_w, h, rgb);
    return 0;
}
