// The tinygltf implementation lives in this file only, built without image
// support (Debian's tiny_gltf.h includes <nlohmann/json.hpp> from
// nlohmann-json3-dev).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "gltf_load.h"

namespace clitest {

namespace {

std::string value_to_json(const tinygltf::Value &v)
{
    if (v.IsObject()) {
        std::string s = "{";
        bool first = true;
        for (const std::string &k : v.Keys()) {
            s += (first ? "\"" : ",\"") + k + "\":" + value_to_json(v.Get(k));
            first = false;
        }
        return s + "}";
    }
    if (v.IsArray()) {
        std::string s = "[";
        for (size_t i = 0; i < v.ArrayLen(); ++i) s += (i ? "," : "") + value_to_json(v.Get(static_cast<int>(i)));
        return s + "]";
    }
    if (v.IsString()) return "\"" + v.Get<std::string>() + "\"";
    if (v.IsNumber()) return std::to_string(v.GetNumberAsDouble());
    if (v.IsBool()) return v.Get<bool>() ? "true" : "false";
    return "null";
}

}  // namespace

bool load_gltf(const std::string &path, GltfData &out, std::string &err)
{
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string warn;
    bool binary = path.size() > 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                     : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) {
        err = "tinygltf: " + err;
        return false;
    }
    if (!warn.empty()) {
        err = "tinygltf warning: " + warn;
        return false;
    }
    if (model.meshes.size() != 1 || model.meshes[0].primitives.size() != 1) {
        err = "expected one mesh with one primitive";
        return false;
    }
    const tinygltf::Primitive &prim = model.meshes[0].primitives[0];
    if (prim.mode != TINYGLTF_MODE_TRIANGLES) {
        err = "not a triangle primitive";
        return false;
    }
    out = GltfData();
    out.asset_extras_json = value_to_json(model.asset.extras);
    auto bytes_of = [&](const tinygltf::Accessor &a, size_t elem, const unsigned char **p,
                        size_t *stride) -> bool {
        if (a.bufferView < 0) return false;
        const tinygltf::BufferView &bv = model.bufferViews[static_cast<size_t>(a.bufferView)];
        const tinygltf::Buffer &b = model.buffers[static_cast<size_t>(bv.buffer)];
        *stride = bv.byteStride ? bv.byteStride : elem;
        size_t need = bv.byteOffset + a.byteOffset + (a.count ? (a.count - 1) * *stride + elem : 0);
        if (need > b.data.size()) return false;
        *p = b.data.data() + bv.byteOffset + a.byteOffset;
        return true;
    };
    for (const auto &kv : prim.attributes) {
        const tinygltf::Accessor &a = model.accessors[static_cast<size_t>(kv.second)];
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
            err = kv.first + ": not float";
            return false;
        }
        int nc = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
        const unsigned char *p;
        size_t stride;
        if (!bytes_of(a, 4 * static_cast<size_t>(nc), &p, &stride)) {
            err = kv.first + ": accessor outside its buffer";
            return false;
        }
        std::vector<float> v(a.count * static_cast<size_t>(nc));
        for (size_t i = 0; i < a.count; ++i) std::memcpy(&v[i * static_cast<size_t>(nc)], p + i * stride, 4 * static_cast<size_t>(nc));
        out.attributes[kv.first] = std::move(v);
        out.components[kv.first] = nc;
        if (kv.first == "POSITION") out.vertex_count = a.count;
    }
    const tinygltf::Accessor &ia = model.accessors[static_cast<size_t>(prim.indices)];
    out.index_component_type = ia.componentType;
    size_t isz = ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 4;
    const unsigned char *p;
    size_t stride;
    if (!bytes_of(ia, isz, &p, &stride)) {
        err = "indices outside their buffer";
        return false;
    }
    out.indices.resize(ia.count);
    for (size_t i = 0; i < ia.count; ++i) {
        if (isz == 2) {
            uint16_t x;
            std::memcpy(&x, p + i * stride, 2);
            out.indices[i] = x;
        } else {
            std::memcpy(&out.indices[i], p + i * stride, 4);
        }
    }
    return true;
}

}  // namespace clitest
