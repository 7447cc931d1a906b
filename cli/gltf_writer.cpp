#include "gltf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace ccs_cli {

namespace {

constexpr int kFloat = 5126, kUShort = 5123, kUInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string lower(std::string s)
{
    for (char &c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool ends_with(const std::string &s, const std::string &suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const char *type_name(int components)
{
    switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    default: return "VEC4";
    }
}

struct View {
    uint64_t offset, length;
};

// Streams attribute values: straight from the caller's array when there is
// no remap (one call), else gathered through a buffer of a few MB.
template <class Sink>
bool stream_attribute(const GltfAttribute &a, size_t count, Sink &&sink)
{
    const size_t nc = static_cast<size_t>(a.components);
    if (!a.remap) return count == 0 || sink(a.data, count * nc * sizeof(float));
    constexpr size_t kChunk = 1 << 18;
    std::vector<float> buf(std::min(kChunk, count) * nc);
    for (size_t at = 0; at < count; at += kChunk) {
        size_t n = std::min(kChunk, count - at);
        for (size_t i = 0; i < n; ++i) {
            const float *src = a.data + static_cast<size_t>(a.remap[at + i]) * nc;
            for (size_t c = 0; c < nc; ++c) buf[i * nc + c] = src[c];
        }
        if (!sink(buf.data(), n * nc * sizeof(float))) return false;
    }
    return true;
}

// Per-component min and max of n values of nc components (all finite?).
bool min_max(const float *p, size_t n, size_t nc, float *lo, float *hi)
{
    bool finite = true;
    if (nc == 3) {
        float l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
        for (size_t i = 0; i < n; ++i) {
            float x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
            finite &= std::isfinite(x) & std::isfinite(y) & std::isfinite(z);
            l0 = x < l0 ? x : l0; h0 = x > h0 ? x : h0;
            l1 = y < l1 ? y : l1; h1 = y > h1 ? y : h1;
            l2 = z < l2 ? z : l2; h2 = z > h2 ? z : h2;
        }
        lo[0] = l0; lo[1] = l1; lo[2] = l2;
        hi[0] = h0; hi[1] = h1; hi[2] = h2;
        return finite;
    }
    for (size_t c = 0; c < nc; ++c) {
        float l = std::numeric_limits<float>::infinity(), h = -l;
        for (size_t i = 0; i < n; ++i) {
            float x = p[i * nc + c];
            finite &= std::isfinite(x);
            l = x < l ? x : l;
            h = x > h ? x : h;
        }
        lo[c] = std::min(lo[c], l);
        hi[c] = std::max(hi[c], h);
    }
    return finite;
}

}  // namespace

bool gltf_name_ok(const std::string &path, bool *binary)
{
    std::string l = lower(path);
    if (ends_with(l, ".glb")) { *binary = true; return true; }
    if (ends_with(l, ".gltf")) { *binary = false; return true; }
    return false;
}

std::string json_string(const std::string &s)
{
    std::string o = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') { o += '\\'; o += static_cast<char>(c); }
        else if (c < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else o += static_cast<char>(c);
    }
    return o + "\"";
}

std::string json_float(float f)
{
    // The exact decimal value of the float's double: parses back to the
    // same double, so a validator comparing in double sees no mismatch.
    char b[40];
    if (f == 0) return "0";
    std::snprintf(b, sizeof b, "%.17g", static_cast<double>(f));
    return b;
}

bool GltfOutput::open(const std::string &path, std::string &err)
{
    if (!gltf_name_ok(path, &binary_)) {
        err = path + ": output name must end in .glb or .gltf";
        return false;
    }
    path_ = path;
    if (!main_.open(path, err)) return false;
    if (!binary_) {
        std::string bin_path = path.substr(0, path.size() - 5) + ".bin";
        size_t slash = bin_path.find_last_of('/');
        bin_name_ = slash == std::string::npos ? bin_path : bin_path.substr(slash + 1);
        if (!bin_.open(bin_path, err)) {
            main_.discard();
            return false;
        }
    }
    return true;
}

bool GltfOutput::write(const GltfMesh &m, std::string &err)
{
    const size_t V = m.vertex_count;
    for (const GltfAttribute &a : m.attributes)
        if (a.components < 1 || a.components > 4 || (!a.data && V)) {
            err = "internal error: bad attribute " + a.semantic;
            return false;
        }
    const bool short_indices = V <= 65535;  // 65535 is the restart value
    const uint64_t index_size = short_indices ? 2 : 4;

    // Layout: one buffer view per attribute, then the indices; all offsets
    // multiples of 4.
    std::vector<View> views;
    uint64_t offset = 0;
    for (const GltfAttribute &a : m.attributes) {
        uint64_t len = static_cast<uint64_t>(V) * static_cast<uint64_t>(a.components) * 4;
        views.push_back({offset, len});
        offset += len;
    }
    View index_view = {offset, static_cast<uint64_t>(m.index_count) * index_size};
    uint64_t buffer_length = offset + index_view.length;
    if (buffer_length > 0xffffffffull - 64 && binary_) {
        err = path_ + ": the mesh needs " + std::to_string(buffer_length) +
              " bytes, more than a .glb can hold (write .gltf instead)";
        return false;
    }

    // min/max per attribute component, from the values as written.
    std::string accessors, buffer_views, attributes;
    for (size_t k = 0; k < m.attributes.size(); ++k) {
        const GltfAttribute &a = m.attributes[k];
        float lo[4], hi[4];
        for (int c = 0; c < 4; ++c) {
            lo[c] = std::numeric_limits<float>::infinity();
            hi[c] = -std::numeric_limits<float>::infinity();
        }
        bool finite = true;
        const size_t nc = static_cast<size_t>(a.components);
        stream_attribute(a, V, [&](const float *p, size_t bytes) {
            finite &= min_max(p, bytes / (sizeof(float) * nc), nc, lo, hi);
            return true;
        });
        if (!finite) {
            err = "non-finite value in attribute " + a.semantic;
            return false;
        }
        std::string mn, mx;
        for (int c = 0; c < a.components; ++c) {
            mn += (c ? "," : "") + json_float(V ? lo[c] : 0.0f);
            mx += (c ? "," : "") + json_float(V ? hi[c] : 0.0f);
        }
        char head[256];
        std::snprintf(head, sizeof head,
                      "{\"bufferView\":%zu,\"componentType\":%d,\"count\":%zu,\"type\":\"%s\",",
                      k, kFloat, V, type_name(a.components));
        accessors += std::string(k ? "," : "") + head + "\"min\":[" + mn + "],\"max\":[" + mx + "]}";
        std::snprintf(head, sizeof head,
                      "{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"target\":%d}",
                      static_cast<unsigned long long>(views[k].offset),
                      static_cast<unsigned long long>(views[k].length), kArrayBuffer);
        buffer_views += std::string(k ? "," : "") + head;
        attributes += std::string(k ? "," : "") + json_string(a.semantic) + ":" + std::to_string(k);
    }
    uint32_t imin = std::numeric_limits<uint32_t>::max(), imax = 0;
    for (size_t i = 0; i < m.index_count; ++i) {
        imin = std::min(imin, m.indices[i]);
        imax = std::max(imax, m.indices[i]);
    }
    if (m.index_count == 0) imin = imax = 0;
    if (m.index_count && imax >= V) {
        err = "internal error: index beyond the vertices";
        return false;
    }
    const size_t ia = m.attributes.size();
    {
        char head[320];
        std::snprintf(head, sizeof head,
                      "%s{\"bufferView\":%zu,\"componentType\":%d,\"count\":%zu,\"type\":\"SCALAR\","
                      "\"min\":[%u],\"max\":[%u]}",
                      ia ? "," : "", ia, short_indices ? kUShort : kUInt, m.index_count, imin, imax);
        accessors += head;
        std::snprintf(head, sizeof head,
                      "%s{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"target\":%d}",
                      ia ? "," : "", static_cast<unsigned long long>(index_view.offset),
                      static_cast<unsigned long long>(index_view.length), kElementArrayBuffer);
        buffer_views += head;
    }

    std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":" + json_string(m.generator);
    if (!m.asset_extras_json.empty()) json += ",\"extras\":" + m.asset_extras_json;
    json += "},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"name\":" +
            json_string(m.name) + "}],\"meshes\":[{\"name\":" + json_string(m.name) +
            ",\"primitives\":[{\"attributes\":{" + attributes + "},\"indices\":" +
            std::to_string(ia) + ",\"mode\":4}]}],\"accessors\":[" + accessors +
            "],\"bufferViews\":[" + buffer_views + "],\"buffers\":[{\"byteLength\":" +
            std::to_string(buffer_length);
    if (!binary_) json += ",\"uri\":" + json_string(bin_name_);
    json += "}]}";

    AtomicFile &data = binary_ ? main_ : bin_;
    bytes_ = 0;
    auto put = [&](AtomicFile &f, const void *p, size_t n) {
        bytes_ += n;
        return f.write(p, n);
    };
    uint64_t bin_padded = (buffer_length + 3) & ~uint64_t(3);
    if (binary_) {
        while (json.size() % 4) json += ' ';
        uint64_t total = 12 + 8 + json.size() + (buffer_length ? 8 + bin_padded : 0);
        uint32_t header[5] = {0x46546C67u, 2u, static_cast<uint32_t>(total),
                              static_cast<uint32_t>(json.size()), 0x4E4F534Au};
        put(main_, header, sizeof header);
        put(main_, json.data(), json.size());
        if (buffer_length) {
            uint32_t chunk[2] = {static_cast<uint32_t>(bin_padded), 0x004E4942u};
            put(main_, chunk, sizeof chunk);
        }
    } else {
        json += "\n";
        put(main_, json.data(), json.size());
    }
    // Binary data, in the layout above.
    for (const GltfAttribute &a : m.attributes)
        stream_attribute(a, V, [&](const float *p, size_t bytes) { return put(data, p, bytes); });
    {
        constexpr size_t kChunk = 1 << 15;
        std::vector<uint16_t> s16;
        if (short_indices) {
            s16.resize(kChunk);
            for (size_t at = 0; at < m.index_count; at += kChunk) {
                size_t n = std::min(kChunk, m.index_count - at);
                for (size_t i = 0; i < n; ++i) s16[i] = static_cast<uint16_t>(m.indices[at + i]);
                put(data, s16.data(), n * 2);
            }
        } else {
            put(data, m.indices, m.index_count * 4);
        }
    }
    if (binary_) {
        static const unsigned char zeros[4] = {0, 0, 0, 0};
        put(main_, zeros, static_cast<size_t>(bin_padded - buffer_length));
    }
    // The .bin first: a .gltf never refers to a missing buffer.
    if (!binary_ && !bin_.commit(err)) {
        main_.discard();
        return false;
    }
    if (!main_.commit(err)) return false;
    return true;
}

}  // namespace ccs_cli
