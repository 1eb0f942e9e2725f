#include "hmadem/report/specimen_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace hmadem::report {
namespace {

using analysis::SpecimenShape;

// A perceptually ordered scale (the stops of matplotlib's viridis), small spheres dark.
constexpr std::array<std::array<double, 3>, 5> kViridis = {
    {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};

std::string colourAt(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (kViridis.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(t), kViridis.size() - 2);
  const double f = t - static_cast<double>(i);
  std::array<int, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c) {
    rgb[c] =
        static_cast<int>(std::lround(kViridis[i][c] + f * (kViridis[i + 1][c] - kViridis[i][c])));
  }
  return fmt::format("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2]);
}

// Half-width of the section across u (x) and its extent along v, m.
struct Frame {
  double uHalf = 0.0;
  double vLow = 0.0, vHigh = 0.0;
};

Frame frameOf(const analysis::SpecimenBounds& b, SectionPlane plane) {
  const double uHalf = b.shape == SpecimenShape::cylinder ? b.diameter_m / 2 : b.length_m / 2;
  if (plane == SectionPlane::vertical) return {uHalf, b.bottom_m, b.top_m()};
  const double vHalf = b.shape == SpecimenShape::cylinder ? b.diameter_m / 2 : b.width_m / 2;
  return {uHalf, -vHalf, vHalf};
}

}  // namespace

std::vector<SectionCircle> sectionCircles(const std::vector<analysis::SphereParticle>& particles,
                                          const analysis::SpecimenBounds& bounds,
                                          SectionPlane plane) {
  const double zMid = bounds.bottom_m + bounds.height_m / 2;
  std::vector<SectionCircle> circles;
  for (const auto& p : particles) {
    const double d = plane == SectionPlane::vertical ? p.centre_m.y() : p.centre_m.z() - zMid;
    if (std::abs(d) >= p.radius_m) continue;
    const double v = plane == SectionPlane::vertical ? p.centre_m.z() : p.centre_m.y();
    circles.push_back({p.centre_m.x(), v, std::sqrt(p.radius_m * p.radius_m - d * d), p.radius_m});
  }
  return circles;
}

std::string sectionSvg(const std::vector<analysis::SphereParticle>& particles,
                       const analysis::SpecimenBounds& bounds, SectionPlane plane) {
  const Frame f = frameOf(bounds, plane);
  const double uSpan = 2 * f.uHalf, vSpan = std::max(f.vHigh - f.vLow, 1e-6);
  // The longer side of the section gets 420 px; margins hold the title, scale and key.
  const double scale = 420.0 / std::max(uSpan, vSpan);
  const double left = 30, top = 40, plotW = uSpan * scale, plotH = vSpan * scale;
  const double width = left + plotW + 150, height = top + plotH + 60;
  const auto px = [&](double u) { return left + (u + f.uHalf) * scale; };
  const auto py = [&](double v) { return top + (f.vHigh - v) * scale; };

  double rMin = INFINITY, rMax = 0;
  for (const auto& p : particles) {
    rMin = std::min(rMin, p.radius_m);
    rMax = std::max(rMax, p.radius_m);
  }
  const auto shade = [&](double r) {
    return colourAt(rMax > rMin ? (r - rMin) / (rMax - rMin) : 1.0);
  };

  const bool vertical = plane == SectionPlane::vertical;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">{3}</text>\n",
      width, height, left + plotW / 2,
      vertical ? "Vertical section through the axis (y = 0)"
               : fmt::format("Horizontal section at mid-height (z = {:.1f} mm)",
                             (bounds.bottom_m + bounds.height_m / 2) * 1e3));
  // The mold: a rectangle, or the circle of a cylinder's horizontal section.
  if (!vertical && bounds.shape == SpecimenShape::cylinder) {
    out += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#f4f1ea\" stroke=\"black\"/>\n",
        px(0), py(0), f.uHalf * scale);
  } else {
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#f4f1ea\" "
        "stroke=\"black\"/>\n",
        left, top, plotW, plotH);
  }
  out += "<g stroke=\"#333\" stroke-width=\"0.4\">\n";
  for (const SectionCircle& c : sectionCircles(particles, bounds, plane)) {
    out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\"/>\n",
                       px(c.u_m), py(c.v_m), c.radius_m * scale, shade(c.sphereRadius_m));
  }
  out += "</g>\n";
  // A 10 mm scale bar under the section.
  const double barY = top + plotH + 25;
  out += fmt::format(
      "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\" "
      "stroke-width=\"3\"/>\n<text x=\"{0:.1f}\" y=\"{3:.1f}\">10 mm</text>\n",
      left, barY, left + 0.010 * scale, barY + 16);
  // Colour key of the sphere radii, five steps from the smallest to the largest.
  const double keyX = left + plotW + 20;
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">sphere radius</text>\n", keyX, top + 10);
  if (rMax > 0) {
    for (int k = 0; k < 5; ++k) {
      const double r = rMin + (rMax - rMin) * k / 4.0;
      const double y = top + 30 + 22.0 * k;
      out += fmt::format(
          "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"16\" height=\"16\" fill=\"{}\"/>"
          "<text x=\"{:.1f}\" y=\"{:.1f}\">{:.2f} mm</text>\n",
          keyX, y - 12, shade(r), keyX + 22, y, r * 1e3);
    }
  }
  out += "</svg>\n";
  return out;
}

}  // namespace hmadem::report
