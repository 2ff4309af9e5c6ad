#pragma once
// App. A classes of faces, edges and vertices, measured on the exact geometry:
//  - faces: planar / ruled, and convex / concave / convex-concave from the signs of the principal
//    curvatures (differential.h's convention: positive bends away from the outward normal);
//  - edges: straight / curved, hump / valley from how each face leaves the edge relative to the other
//    face's tangent plane, convex / concave curve from the curvature vector against the face normals;
//  - vertices: from the hump / valley of the edges that meet there (or the face, at a singular apex).
#include "topology/object.h"

namespace catlas {

void classifyFaces(Object& object, double tolerance);
void classifyEdges(Object& object, double tolerance);
void classifyVertices(Object& object);

// Does the object bound a convex solid? Every face flat or convex, every edge a hump (a tangent
// seam between convex faces is one), every vertex convex: a closed connected surface convex
// everywhere bounds a convex solid (an object file describes one closed surface). Two convex solids
// touch in one convex region, which is one principal contact.
bool isConvexSolid(const Object& object);

// Used by the classifiers and tested on its own: are the points of a u- or v-isoline family straight?
bool isolinesStraight(const Patch& patch, bool alongV, double tolerance);

}  // namespace catlas
