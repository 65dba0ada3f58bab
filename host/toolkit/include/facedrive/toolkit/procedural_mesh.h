#pragma once
/// \file procedural_mesh.h
/// Meshes with known geodesics, for tests and benchmarks.

#include <facedrive/runtime/mesh.h>

namespace fd::toolkit {

/// Flat rectangle in z = 0 centred at the origin, nx x ny quads, alternating diagonals.
Mesh makeGrid(int nx, int ny, double width, double height);

/// Flat annulus in z = 0 centred at the origin (a plane with a circular hole): the
/// hole of `innerRadius` and the outer rim are the two boundary loops.
Mesh makeAnnulus(double innerRadius, double outerRadius, int radialSegments, int angularSegments);

/// Icosphere of `radius` centred at the origin; 10 * 4^subdivisions + 2 vertices.
Mesh makeIcosphere(double radius, int subdivisions);

/// Open cylinder around the z axis, z in [0, height], with both ends as boundaries.
Mesh makeCylinder(double radius, double height, int angularSegments, int heightSegments);

/// makeGrid with a mouth-like slit: quad row ny/2 (between vertex rows ny/2 and
/// ny/2 + 1) removed over the centred run of `slitQuads` columns. Vertices across
/// the slit are one quad apart in space but must be reached around its ends.
Mesh makeSlitGrid(int nx, int ny, double width, double height, int slitQuads);

}  // namespace fd::toolkit
