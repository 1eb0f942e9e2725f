#pragma once
// Exact volumes of a sphere inside the pieces a specimen is cut into (chapter 7 of the founding
// document: horizontal layers and concentric regions), so that air voids come from particle
// volumes and not from counting centres.
//
// Slabs have a closed form (spherical caps). A coaxial cylinder or a rectangular prism has none in
// general: the volume is the integral over z of the closed-form area of a horizontal section
// (circle_sections.hpp), by adaptive Gauss–Kronrod quadrature (Boost.Math) on pieces split where
// the section area has a kink (the section circle touching the boundary), so each piece is smooth.
// Lengths in any one unit (the analysis uses metres); the z axis is vertical.

#include "hmadem/analysis/circle_sections.hpp"
#include "hmadem/core/types.hpp"

namespace hmadem::analysis {

struct QuadratureOptions {
  // Requested error of each piece relative to πR²·(its height), the scale of the sphere's volume
  // over that piece; 1e-10 leaves the achieved error far below the 1e-6 of the sphere volume the
  // analysis needs (issue 7).
  double relative_tolerance = 1e-10;
  // Bisection depth of the adaptive Gauss–Kronrod rule.
  unsigned max_depth = 15;
};

double sphereVolume(double radius);

// Volume of the sphere (centre height zc, radius R) below the plane at height z: a spherical cap
// π·h²·(3R − h)/3 with h the height of the part below the plane.
double sphereVolumeBelow(double zc, double radius, double z);

// Volume of the sphere between the planes z_lo ≤ z ≤ z_hi (difference of two caps).
double sphereSlabVolume(double zc, double radius, double z_lo, double z_hi);

// Volume of the sphere inside the infinite cylinder of radius `rho` about the z axis (x = y = 0)
// and between z_lo and z_hi. Closed form when the sphere lies wholly inside or outside the
// cylinder or is centred on its axis; quadrature otherwise. `error_estimate`, when given, receives
// the quadrature's own error estimate (0 for closed forms).
double sphereCylinderSlabVolume(const Vec3& centre, double radius, double rho, double z_lo,
                                double z_hi, const QuadratureOptions& options = {},
                                double* error_estimate = nullptr);

// Volume of the sphere inside the prism `section` × [z_lo, z_hi] (axis-aligned).
double sphereBoxVolume(const Vec3& centre, double radius, const Rectangle& section, double z_lo,
                       double z_hi, const QuadratureOptions& options = {},
                       double* error_estimate = nullptr);

}  // namespace hmadem::analysis
