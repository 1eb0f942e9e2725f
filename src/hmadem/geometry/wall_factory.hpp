#pragma once
// Walls as the molds and platens of the laboratory: each factory places a shape in the world.
// Lengths in metres (the scenario reader converts from mm at the edge). Bad sizes throw
// InputError naming the argument.

#include <filesystem>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/core/types.hpp"
#include "hmadem/geometry/triangle_mesh.hpp"
#include "hmadem/geometry/wall.hpp"

namespace hmadem {

// Infinite plane through `point`, solid on the side opposite to `normal`.
Wall makePlane(const Vec3& point, const Vec3& normal, std::string name = "plane");

// Rectangle of half extents halfX × halfY centred on `centre`, pushing along `normal`. The
// first form lets the rectangle's x axis follow the shortest rotation from +z to `normal`; the
// second puts it along `xAxis` (projected into the plate).
Wall makePlate(const Vec3& centre, const Vec3& normal, double halfX, double halfY,
               std::string name = "plate");
Wall makePlate(const Vec3& centre, const Vec3& normal, const Vec3& xAxis, double halfX,
               double halfY, bool twoSided = false, std::string name = "plate");

// Analytic cylinder mold: inner radius and height, base centre `base`, axis +z (or `axis`).
Wall makeCylinderMold(double radius, double height, const Vec3& base, std::string name = "mold");
Wall makeCylinderMold(double radius, double height, const Vec3& base, const Vec3& axis,
                      std::string name = "mold");

// Open-top box mold, bottom centred on `baseCentre`, sides along world x and y.
Wall makeBox(double lengthX, double widthY, double height, const Vec3& baseCentre = Vec3::Zero(),
             std::string name = "box");

// The mold of chapter 7 of the founding document: `facets` flat plates (32 there) around the
// axis, each tangent to the circle of `radius` (so the faceted mold is never narrower than the
// analytic one; its corners lie at radius / cos(π / facets)), two triangles a plate, normals
// toward the axis. Base at `base`, axis +z.
TriangleMesh facetedCylinderMesh(double radius, double height, int facets);
Wall makeFacetedCylinder(double radius, double height, int facets);
Wall makeFacetedCylinder(double radius, double height, int facets, const Vec3& base,
                         std::string name = "faceted mold");

Wall makeMesh(TriangleMesh mesh, std::string name = "mesh");
// An imported mold or funnel: STL coordinates times metresPerUnit (1e-3 for a file in mm).
Wall makeMeshFromStl(const std::filesystem::path& file, double metresPerUnit,
                     std::string name = "mesh");

}  // namespace hmadem
