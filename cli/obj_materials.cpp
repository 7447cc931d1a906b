#include "obj_materials.h"

#include <filesystem>
#include <map>
#include <system_error>

#include "file_paths.h"

namespace ccs_cli {

namespace {

bool exists(const std::string &path)
{
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

std::vector<std::string> words(const std::string &s)
{
    std::vector<std::string> w;
    for (size_t i = 0; i < s.size();) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        size_t b = i;
        while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
        if (i > b) w.push_back(s.substr(b, i - b));
    }
    return w;
}

// The files of a mtllib line: the whole rest of the line (a name with
// spaces) when it names a file, else its words (several libraries) when
// any of them does, else the whole (reported missing).
std::vector<std::string> library_files(const std::string &folder, const std::string &text)
{
    const std::string whole = resolve_path(folder, text);
    const std::vector<std::string> w = words(text);
    if (exists(whole) || w.size() < 2) return {whole};
    std::vector<std::string> files;
    bool any = false;
    for (const std::string &x : w) {
        files.push_back(resolve_path(folder, x));
        any |= exists(files.back());
    }
    return any ? files : std::vector<std::string>{whole};
}

}  // namespace

ObjParts read_obj_parts(const ccs_obj &obj, const std::string &obj_path, const std::string &default_group)
{
    ObjParts p;
    const std::string folder = folder_of(obj_path);
    auto at = [&](int line) { return obj_path + ":" + std::to_string(line) + ": warning: "; };

    // The libraries, all read first: a usemtl may come before its mtllib.
    std::vector<MtlMaterial> library;
    std::string library_names;
    int first_mtllib = -1;
    for (int r = 0; r < obj.record_count; ++r) {
        const ccs_obj_record &rec = obj.records[r];
        if (rec.kind != CCS_OBJ_MTLLIB) continue;
        if (first_mtllib < 0) first_mtllib = r;
        if (!*rec.text) {
            p.warnings += at(rec.line) + "mtllib without a file name: ignored\n";
            continue;
        }
        for (const std::string &file : library_files(folder, rec.text)) {
            std::string err;
            library_names += (library_names.empty() ? "" : ", ") + file;
            if (!load_mtl(file, library, p.warnings, err))
                p.warnings += at(rec.line) + "material library " + err + "; its materials get defaults\n";
        }
    }

    std::map<std::string, size_t> defined;  // name -> into library
    for (size_t i = 0; i < library.size(); ++i) defined.emplace(library[i].name, i);

    // Faces in order, with the records before each.
    std::map<std::string, int> material_index, group_index;
    std::map<std::string, bool> reported;
    bool early_reported = false;
    int material = -1;  // into p.materials once used; -2: a name not yet used
    std::string material_name, group = default_group;
    p.face_material.resize(static_cast<size_t>(obj.face_count));
    p.face_group.resize(static_cast<size_t>(obj.face_count));
    int r = 0;
    for (int f = 0; f < obj.face_count; ++f) {
        for (; r < obj.record_count && obj.records[r].face <= f; ++r) {
            const ccs_obj_record &rec = obj.records[r];
            if (rec.kind == CCS_OBJ_GROUP || rec.kind == CCS_OBJ_OBJECT) {
                group = *rec.text ? rec.text : default_group;
            } else if (rec.kind == CCS_OBJ_USEMTL) {
                material_name = rec.text;
                material = material_name.empty() ? -1 : -2;
                if (material_name.empty())
                    p.warnings += at(rec.line) + "usemtl without a name: the faces after it get no material\n";
            }
        }
        if (material == -2) {
            auto it = material_index.find(material_name);
            if (it == material_index.end()) {
                ObjMaterial m;
                m.name = material_name;
                auto d = defined.find(material_name);
                if (d != defined.end()) {
                    m.defined = true;
                    m.mtl = library[d->second];
                }
                it = material_index.emplace(material_name, static_cast<int>(p.materials.size())).first;
                p.materials.push_back(m);
            }
            material = it->second;
        }
        auto g = group_index.find(group);
        if (g == group_index.end()) {
            g = group_index.emplace(group, static_cast<int>(p.groups.size())).first;
            p.groups.push_back(group);
        }
        p.face_material[static_cast<size_t>(f)] = material;
        p.face_group[static_cast<size_t>(f)] = g->second;
    }

    // usemtl lines that name no material, and one before any mtllib.
    for (int k = 0; k < obj.record_count; ++k) {
        const ccs_obj_record &rec = obj.records[k];
        if (rec.kind != CCS_OBJ_USEMTL || !*rec.text) continue;
        if (!early_reported && (first_mtllib < 0 || k < first_mtllib)) {
            early_reported = true;
            p.warnings += at(rec.line) + "usemtl '" + rec.text + "' " +
                          (first_mtllib < 0 ? "with no mtllib in the file: default materials are used\n"
                                            : "before any mtllib: its material is looked up in the mtllib "
                                              "files that follow\n");
            if (first_mtllib < 0) break;  // one warning says it for every usemtl
        }
        if (!defined.count(rec.text) && !reported[rec.text]) {
            reported[rec.text] = true;
            p.warnings += at(rec.line) + "material '" + rec.text + "' is not defined in " +
                          (library_names.empty() ? std::string("any material library") : library_names) +
                          ": a default material is used\n";
        }
    }
    return p;
}

}  // namespace ccs_cli
