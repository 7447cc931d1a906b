#include "gltf_materials.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "file_paths.h"

namespace ccs_cli {

namespace {

// "image/png", "image/jpeg" from the file's first bytes, else "".
std::string mime_type(const std::string &head)
{
    if (head.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
    if (head.size() >= 3 && head.compare(0, 3, "\xff\xd8\xff", 3) == 0) return "image/jpeg";
    return "";
}

bool read_head(const std::string &path, std::string &bytes, std::string &err)
{
    std::string all;
    if (std::FILE *f = std::fopen(path.c_str(), "rb")) {
        char b[16];
        bytes.assign(b, std::fread(b, 1, sizeof b, f));
        std::fclose(f);
        return true;
    }
    return read_whole_file(path, all, err, 0);  // says why
}

std::string base_of(const std::string &path)
{
    size_t s = path.find_last_of('/');
    return s == std::string::npos ? path : path.substr(s + 1);
}

}  // namespace

GltfMaterial gltf_material(const ObjMaterial &om)
{
    const MtlMaterial &m = om.mtl;
    GltfMaterial g;
    g.name = om.name;
    if (!om.defined) return g;  // white, dielectric, rough
    for (int c = 0; c < 3; ++c) {
        g.base_color[c] = static_cast<float>(m.kd[c]);
        g.emissive[c] = static_cast<float>(m.ke[c]);
    }
    // d is opacity, Tr its complement; d wins when both are given.
    double alpha = m.has_d ? m.d : m.has_tr ? 1.0 - m.tr : 1.0;
    g.base_color[3] = static_cast<float>(alpha);
    g.blend = g.base_color[3] < 1.0f;
    // Ks/Ns describe a Phong highlight on a dielectric: metallic 0. The
    // exponent gives the microfacet width alpha = sqrt(2 / (Ns + 2))
    // (Walter et al. 2007), and glTF's roughness is sqrt(alpha); no
    // highlight (Ks 0 0 0, or no Ns) is fully rough. Pr/Pm (the PBR
    // extension of MTL) are taken as they are.
    g.metallic = m.has_pm ? static_cast<float>(m.pm) : 0.0f;
    const bool no_highlight = m.has_ks && m.ks[0] == 0 && m.ks[1] == 0 && m.ks[2] == 0;
    if (m.has_pr) g.roughness = static_cast<float>(m.pr);
    else if (m.has_ns && !no_highlight) g.roughness = static_cast<float>(std::pow(2.0 / (m.ns + 2.0), 0.25));
    else g.roughness = 1.0f;
    return g;
}

void add_materials(const std::vector<ObjMaterial> &materials, bool texcoords, const std::string &output_path,
                   GltfScene &scene, std::string &warnings)
{
    bool binary = true;
    gltf_name_ok(output_path, &binary);
    const std::string out_folder = folder_of(output_path);
    std::map<std::string, int> image_of;  // resolved path -> image
    std::map<std::pair<int, bool>, int> texture_of;
    for (const ObjMaterial &om : materials) {
        GltfMaterial g = gltf_material(om);
        const MtlMaterial &m = om.mtl;
        if (om.defined && !m.map_kd.empty()) {
            const std::string at = m.file + ":" + std::to_string(m.map_kd_line) + ": warning: ";
            int image = -1;
            auto known = image_of.find(m.map_kd);
            if (!texcoords) {
                warnings += at + "map_Kd of material '" + om.name +
                            "' needs texture coordinates (vt in the OBJ, or --ptex-uv): texture skipped\n";
            } else if (known != image_of.end()) {
                image = known->second;
            } else {
                std::string bytes, err;
                // A .gltf refers to the file: only its first bytes are needed.
                const bool read = binary ? read_whole_file(m.map_kd, bytes, err) : read_head(m.map_kd, bytes, err);
                if (!read) {
                    warnings += at + "map_Kd image " + err + ": texture skipped\n";
                } else if (mime_type(bytes).empty()) {
                    warnings += at + "map_Kd image " + m.map_kd +
                                " is neither PNG nor JPEG (the image types of glTF): texture skipped\n";
                } else {
                    GltfImage im;
                    im.name = base_of(m.map_kd);
                    im.mime_type = mime_type(bytes);
                    if (binary) im.bytes.assign(bytes.begin(), bytes.end());
                    else im.uri = uri_encode(relative_path(m.map_kd, out_folder));
                    image = static_cast<int>(scene.images.size());
                    scene.images.push_back(std::move(im));
                }
                image_of[m.map_kd] = image;  // a failure is reported once
            }
            if (image >= 0) {
                auto t = texture_of.find({image, m.map_kd_clamp});
                if (t == texture_of.end()) {
                    t = texture_of.emplace(std::make_pair(image, m.map_kd_clamp),
                                           static_cast<int>(scene.textures.size())).first;
                    scene.textures.push_back({image, m.map_kd_clamp});
                }
                g.texture = t->second;
            }
        }
        scene.materials.push_back(g);
    }
}

}  // namespace ccs_cli
