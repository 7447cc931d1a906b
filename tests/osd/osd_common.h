// Shared by the OpenSubdiv oracle test and the benchmark: building a
// Far::TopologyRefiner from a plain face list (Catmark, closed meshes).
#ifndef CCS_OSD_COMMON_H
#define CCS_OSD_COMMON_H

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <vector>

namespace ccs_osd {

using namespace OpenSubdiv;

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

// A point for PrimvarRefiner (double precision).
struct Pt {
    double p[3];
    void Clear(void * = 0) { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(Pt const &s, double w) {
        p[0] += w * s.p[0]; p[1] += w * s.p[1]; p[2] += w * s.p[2];
    }
};

}  // namespace ccs_osd

#endif
