#pragma once
// Any wall as triangles in world coordinates, for export (STL via writeStl, VTK by the io
// module) and for drawing molds beside the particles. Analytic curved walls are tessellated; an
// infinite plane is drawn as a square patch.

#include "hmadem/geometry/triangle_mesh.hpp"
#include "hmadem/geometry/wall.hpp"

namespace hmadem {

struct WallSurfaceOptions {
  int cylinderSegments = 64;     // around a cylinder mold (the corners lie on the true surface)
  double planeHalfSize_m = 0.5;  // half side of the square drawn for an infinite plane
};

TriangleMesh wallSurfaceMesh(const Wall& wall, const WallSurfaceOptions& options = {});

}  // namespace hmadem
