// Shared by the OpenSubdiv oracle tests and the benchmark: building a
// Far::TopologyRefiner from a plain face list (Catmark; closed meshes, or
// open ones with a boundary mode and corner vertices), and the ptex
// location of refined vertices.
#ifndef CCS_OSD_COMMON_H
#define CCS_OSD_COMMON_H

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/far/topologyLevel.h>
#include <opensubdiv/sdc/crease.h>

#include <dirent.h>

#include <cstdio>
#include <cstdlib>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace ccs_osd {

using namespace OpenSubdiv;

// The names (without .obj) of the OBJ files in dir, sorted.
inline std::vector<std::string> obj_names(const std::string &dir) {
    std::vector<std::string> names;
    if (DIR *d = opendir(dir.c_str())) {
        while (dirent *e = readdir(d)) {
            std::string n = e->d_name;
            if (n.size() > 4 && n.compare(n.size() - 4, 4, ".obj") == 0) names.push_back(n.substr(0, n.size() - 4));
        }
        closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

// OpenSubdiv tags of an OBJ file, read as OpenSubdiv's regression harness
// does: `crease` takes vertex pairs (one sharpness for all, or one per
// pair), `corner` vertices; negative sharpness becomes 0. flags: 1 hole,
// 2 hierarchical edit.
inline bool read_sharpness_tags(const std::string &path, std::vector<int> &cverts, std::vector<float> &csharp,
                                std::vector<int> &corners, std::vector<float> &vsharp, unsigned &flags) {
    FILE *fp = std::fopen(path.c_str(), "r");
    if (!fp) return false;
    char line[8192];
    flags = 0;
    while (std::fgets(line, sizeof line, fp)) {
        const char *p = line;
        while (*p == ' ' || *p == '\t') ++p;
        if (p[0] != 't' || (p[1] != ' ' && p[1] != '\t')) continue;
        char name[64];
        int ni = 0, nfl = 0, ns = 0, n = 0;
        if (std::sscanf(p + 2, "%63s %d/%d/%d%n", name, &ni, &nfl, &ns, &n) < 4) continue;
        p += 2 + n;
        std::vector<int> ints;
        std::vector<float> fl;
        for (int i = 0; i < ni; ++i) {
            char *end;
            long x = std::strtol(p, &end, 10);
            if (end == p) break;
            ints.push_back((int)x);
            p = end;
        }
        for (int i = 0; i < nfl; ++i) {
            char *end;
            float x = std::strtof(p, &end);
            if (end == p) break;
            fl.push_back(x);
            p = end;
        }
        std::string nm = name;
        if (nm == "crease" && !fl.empty()) {
            for (size_t j = 0; j + 1 < ints.size(); j += 2) {
                cverts.push_back(ints[j]);
                cverts.push_back(ints[j + 1]);
                csharp.push_back(std::max(0.0f, fl.size() > 1 ? fl[std::min(j / 2, fl.size() - 1)] : fl[0]));
            }
        } else if (nm == "corner" && !fl.empty()) {
            for (size_t j = 0; j < ints.size(); ++j) {
                corners.push_back(ints[j]);
                vsharp.push_back(std::max(0.0f, fl.size() > 1 ? fl[std::min(j, fl.size() - 1)] : fl[0]));
            }
        } else if (nm == "hole") {
            flags |= 1;
        } else if (nm == "vertexedit" || nm == "edgeedit" || nm == "faceedit") {
            flags |= 2;
        }
    }
    std::fclose(fp);
    return true;
}

// Catmark with OpenSubdiv's defaults (Catmark triangle rule, edge-only
// boundary interpolation: irrelevant for the closed meshes used here).
inline Far::TopologyRefiner *make_refiner(int nverts, int nfaces, const int *sizes, const int *verts) {
    Sdc::Options opts;
    opts.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    Far::TopologyDescriptor desc;
    desc.numVertices = nverts;
    desc.numFaces = nfaces;
    desc.numVertsPerFace = sizes;
    desc.vertIndicesPerFace = verts;
    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    return Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, opts));
}

// Catmark for open meshes: boundary interpolation EDGE_ONLY or
// EDGE_AND_CORNER, and the given vertices infinitely sharp
// (Sdc::Crease::SHARPNESS_INFINITE; their edges stay smooth).
inline Far::TopologyRefiner *make_refiner_open(int nverts, int nfaces, const int *sizes,
                                               const int *verts, bool edge_and_corner,
                                               int ncorners, const int *corners) {
    Sdc::Options opts;
    opts.SetVtxBoundaryInterpolation(edge_and_corner ? Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                                     : Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    std::vector<float> weights(ncorners > 0 ? ncorners : 1, Sdc::Crease::SHARPNESS_INFINITE);
    Far::TopologyDescriptor desc;
    desc.numVertices = nverts;
    desc.numFaces = nfaces;
    desc.numVertsPerFace = sizes;
    desc.vertIndicesPerFace = verts;
    desc.numCorners = ncorners;
    desc.cornerVertexIndices = corners;
    desc.cornerWeights = ncorners > 0 ? &weights[0] : 0;
    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    return Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, opts));
}

// (ptex face, u, v) of a vertex (ccsmooth.h's ptex convention).
struct PtexLoc { int ptex; double u, v; };

// (ptex, u, v) of every vertex of the refiner's last level, through the
// parent/child relations only (GetFaceChildFaces, GetFaceChildVertex,
// GetEdgeChildVertex, GetVertexChildVertex): the corners, edge midpoints and
// centre of each parent face carry their (u,v) to the children, without
// any assumption about child ordering; an input n-gon's child k is ptex
// sub-face k. Vertices in no face get ptex -1. Returns false when the
// relations do not fit.
// face_corners (optional): the location of every corner of every face of
// the last level, in the face's vertex order.
inline bool map_vertices_ptex(const Far::TopologyRefiner &ref, int nfaces, const int *sizes,
                              std::vector<PtexLoc> &out,
                              std::vector<std::vector<PtexLoc> > *face_corners = 0) {
    int L = ref.GetMaxLevel();
    std::vector<int> ptex_first(nfaces);
    int ptex = 0;
    for (int f = 0; f < nfaces; ++f) {
        ptex_first[f] = ptex;
        ptex += sizes[f] == 4 ? 1 : sizes[f];
    }
    std::vector<std::vector<PtexLoc> > corners, next;
    for (int lev = 0; lev < L; ++lev) {
        const Far::TopologyLevel &pl = ref.GetLevel(lev);
        const Far::TopologyLevel &cl = ref.GetLevel(lev + 1);
        next.assign(cl.GetNumFaces(), std::vector<PtexLoc>());
        for (int f = 0; f < pl.GetNumFaces(); ++f) {
            Far::ConstIndexArray fv = pl.GetFaceVertices(f);
            int n = fv.size();
            Far::ConstIndexArray kids = pl.GetFaceChildFaces(f);
            Far::Index fc = pl.GetFaceChildVertex(f);
            if (lev == 0 && n != 4) {
                for (int c = 0; c < kids.size(); ++c) {
                    Far::ConstIndexArray cv = cl.GetFaceVertices(kids[c]);
                    int k = -1;
                    for (int j = 0; j < n && k < 0; ++j)
                        for (int q = 0; q < cv.size(); ++q)
                            if (cv[q] == pl.GetVertexChildVertex(fv[j])) k = j;
                    if (k < 0) return false;
                    Far::Index en = pl.GetEdgeChildVertex(pl.FindEdge(fv[k], fv[(k + 1) % n]));
                    Far::Index ep = pl.GetEdgeChildVertex(pl.FindEdge(fv[(k + n - 1) % n], fv[k]));
                    Far::Index vc = pl.GetVertexChildVertex(fv[k]);
                    std::vector<PtexLoc> cc(cv.size());
                    for (int q = 0; q < cv.size(); ++q) {
                        PtexLoc lc = {ptex_first[f] + k, -1, -1};
                        if (cv[q] == vc) { lc.u = 0; lc.v = 0; }
                        else if (cv[q] == en) { lc.u = 1; lc.v = 0; }
                        else if (cv[q] == fc) { lc.u = 1; lc.v = 1; }
                        else if (cv[q] == ep) { lc.u = 0; lc.v = 1; }
                        else return false;
                        cc[q] = lc;
                    }
                    next[kids[c]] = cc;
                }
                continue;
            }
            std::vector<PtexLoc> pc;
            if (lev == 0) {
                static const double cu[4] = {0, 1, 1, 0}, cvv[4] = {0, 0, 1, 1};
                for (int k = 0; k < 4; ++k) { PtexLoc lc = {ptex_first[f], cu[k], cvv[k]}; pc.push_back(lc); }
            } else {
                pc = corners[f];
            }
            if ((int)pc.size() != n) return false;
            std::vector<std::pair<int, PtexLoc> > known;
            PtexLoc centre = {pc[0].ptex, 0, 0};
            for (int k = 0; k < n; ++k) {
                centre.u += pc[k].u / n; centre.v += pc[k].v / n;
                known.push_back(std::make_pair((int)pl.GetVertexChildVertex(fv[k]), pc[k]));
                PtexLoc mid = {pc[0].ptex, 0.5 * (pc[k].u + pc[(k + 1) % n].u), 0.5 * (pc[k].v + pc[(k + 1) % n].v)};
                known.push_back(std::make_pair((int)pl.GetEdgeChildVertex(pl.FindEdge(fv[k], fv[(k + 1) % n])), mid));
            }
            known.push_back(std::make_pair((int)fc, centre));
            for (int c = 0; c < kids.size(); ++c) {
                Far::ConstIndexArray cv = cl.GetFaceVertices(kids[c]);
                std::vector<PtexLoc> cc;
                for (int q = 0; q < cv.size(); ++q) {
                    bool found = false;
                    for (size_t t = 0; t < known.size(); ++t)
                        if (known[t].first == cv[q]) { cc.push_back(known[t].second); found = true; break; }
                    if (!found) return false;
                }
                next[kids[c]] = cc;
            }
        }
        corners.swap(next);
    }
    const Far::TopologyLevel &ll = ref.GetLevel(L);
    PtexLoc none = {-1, 0, 0};
    out.assign(ll.GetNumVertices(), none);
    for (int f = 0; f < ll.GetNumFaces(); ++f) {
        Far::ConstIndexArray fv = ll.GetFaceVertices(f);
        for (int q = 0; q < fv.size(); ++q)
            if (out[fv[q]].ptex < 0) out[fv[q]] = corners[f][q];
    }
    if (face_corners) face_corners->swap(corners);
    return true;
}

// A point for PrimvarRefiner (double precision).
struct Pt {
    double p[3];
    void Clear(void * = 0) { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(Pt const &s, double w) {
        p[0] += w * s.p[0]; p[1] += w * s.p[1]; p[2] += w * s.p[2];
    }
};

// Refines uniformly to `level` (full topology there), interpolates the
// nv input positions (xyz) to it and takes OpenSubdiv's exact limit:
// refined = the last level's points, lp/ldu/ldv = Limit's positions and
// tangents there.
inline void refine_and_limit(Far::TopologyRefiner &ref, int level, int nv, const double *pos,
                             std::vector<Pt> &refined, std::vector<Pt> &lp, std::vector<Pt> &ldu,
                             std::vector<Pt> &ldv) {
    Far::TopologyRefiner::UniformOptions uo(level);
    uo.fullTopologyInLastLevel = true;
    ref.RefineUniform(uo);
    std::vector<Pt> verts(ref.GetNumVerticesTotal());
    for (int i = 0; i < nv; ++i) for (int c = 0; c < 3; ++c) verts[i].p[c] = pos[3 * i + c];
    Far::PrimvarRefinerReal<double> pr(ref);
    Pt *src = &verts[0];
    for (int lev = 1; lev <= level; ++lev) {
        Pt *dst = src + ref.GetLevel(lev - 1).GetNumVertices();
        pr.Interpolate(lev, src, dst);
        src = dst;
    }
    int nl = ref.GetLevel(level).GetNumVertices();
    refined.assign(src, src + nl);
    lp.resize(nl); ldu.resize(nl); ldv.resize(nl);
    pr.Limit(src, lp, ldu, ldv);
}

}  // namespace ccs_osd

#endif
