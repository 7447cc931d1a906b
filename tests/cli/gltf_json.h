// Reads a .glb/.gltf written by the tool as its JSON (nlohmann::json) and
// its one buffer, for outputs with several meshes, primitives, materials
// and images (gltf_load.h reads one primitive through tinygltf).
// Header-only, C++17.
#ifndef CCS_GLTF_JSON_H
#define CCS_GLTF_JSON_H

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace clitest {

struct GltfJson {
    nlohmann::json j;
    std::string bin;     // buffer 0
    std::string folder;  // of the file: .gltf URIs are relative to it

    // The bytes of buffer view v.
    std::string view(int v) const
    {
        const auto &bv = j["bufferViews"][static_cast<size_t>(v)];
        return bin.substr(bv.value("byteOffset", size_t(0)), bv["byteLength"].get<size_t>());
    }
    // An accessor's values: indices widened to uint32, floats as they are.
    std::vector<uint32_t> indices(int a) const
    {
        const auto &ac = j["accessors"][static_cast<size_t>(a)];
        const std::string v = view(ac["bufferView"].get<int>());
        const size_t n = ac["count"].get<size_t>(), off = ac.value("byteOffset", size_t(0));
        const int type = ac["componentType"].get<int>();
        std::vector<uint32_t> out(n);
        for (size_t i = 0; i < n; ++i) {
            if (type == 5123) {
                uint16_t x;
                std::memcpy(&x, v.data() + off + 2 * i, 2);
                out[i] = x;
            } else {
                std::memcpy(&out[i], v.data() + off + 4 * i, 4);
            }
        }
        return out;
    }
    std::vector<float> floats(int a, int components) const
    {
        const auto &ac = j["accessors"][static_cast<size_t>(a)];
        const std::string v = view(ac["bufferView"].get<int>());
        std::vector<float> out(ac["count"].get<size_t>() * static_cast<size_t>(components));
        std::memcpy(out.data(), v.data() + ac.value("byteOffset", size_t(0)), out.size() * 4);
        return out;
    }
};

// %XX decoded.
inline std::string uri_decode(const std::string &u)
{
    std::string o;
    for (size_t i = 0; i < u.size(); ++i) {
        if (u[i] == '%' && i + 2 < u.size()) {
            o += static_cast<char>(std::stoi(u.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            o += u[i];
        }
    }
    return o;
}

inline bool load_gltf_json(const std::string &path, GltfJson &g, std::string &err)
{
    const std::string bytes = read_file(path);
    size_t slash = path.find_last_of('/');
    g.folder = slash == std::string::npos ? "." : path.substr(0, slash);
    try {
        if (path.size() > 4 && path.compare(path.size() - 4, 4, ".glb") == 0) {
            uint32_t head[5];
            if (bytes.size() < 20) throw std::runtime_error("short .glb");
            std::memcpy(head, bytes.data(), 20);
            if (head[0] != 0x46546C67u || head[2] != bytes.size() || head[4] != 0x4E4F534Au)
                throw std::runtime_error("bad .glb header");
            g.j = nlohmann::json::parse(bytes.substr(20, head[3]));
            size_t at = 20 + head[3];
            if (at + 8 <= bytes.size()) {
                uint32_t chunk[2];
                std::memcpy(chunk, bytes.data() + at, 8);
                if (chunk[1] != 0x004E4942u) throw std::runtime_error("second chunk is not BIN");
                g.bin = bytes.substr(at + 8, chunk[0]);
            }
        } else {
            g.j = nlohmann::json::parse(bytes);
            g.bin = read_file(g.folder + "/" + uri_decode(g.j["buffers"][0]["uri"].get<std::string>()));
        }
        if (g.bin.size() < g.j["buffers"][0]["byteLength"].get<size_t>()) throw std::runtime_error("short buffer");
    } catch (const std::exception &e) {
        err = path + ": " + e.what();
        return false;
    }
    return true;
}

}  // namespace clitest

#endif
