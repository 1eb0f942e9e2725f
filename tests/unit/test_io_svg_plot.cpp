// The SVG chart writer maps data to pixels as its axes say (linear or log10), skips what a log
// axis cannot show, and writes one element per series and per point.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hmadem/io/svg_plot.hpp"

namespace hmadem::io {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(SvgChart, LogAxisPutsTheGeometricMeanInTheMiddle) {
  // On log10 axes over [1, 100] × [0.1, 1000], x = 10 lies half-way and y = 10 at 1/2 of the 4
  // decades from the bottom; exact to the pixel arithmetic (1e-9).
  SvgChart chart;
  chart.size(800, 560).xAxis("f (Hz)", Scale::Log10).yAxis("|E*| (MPa)", Scale::Log10);
  chart.xRange(1.0, 100.0).yRange(0.1, 1000.0);
  const auto [x1, y1] = chart.toPixel(1.0, 0.1);
  const auto [x100, y1000] = chart.toPixel(100.0, 1000.0);
  const auto [xm, ym] = chart.toPixel(10.0, 10.0);
  EXPECT_NEAR(xm, 0.5 * (x1 + x100), 1e-9);
  EXPECT_NEAR(ym, y1 + 0.5 * (y1000 - y1), 1e-9);
  EXPECT_LT(y1000, y1);  // up is smaller y in SVG
}

TEST(SvgChart, LinearAxisIsAffine) {
  SvgChart chart;
  chart.xRange(-1.0, 3.0).yRange(0.0, 10.0);
  const auto [xa, ya] = chart.toPixel(-1.0, 0.0);
  const auto [xb, yb] = chart.toPixel(3.0, 10.0);
  const auto [xc, yc] = chart.toPixel(0.0, 2.5);
  EXPECT_NEAR((xc - xa) / (xb - xa), 0.25, 1e-12);
  EXPECT_NEAR((yc - ya) / (yb - ya), 0.25, 1e-12);
}

TEST(SvgChart, SeriesPointsAndLegend) {
  SvgChart chart;
  chart.title("A <test> & more").xAxis("x", Scale::Log10).yAxis("y");
  // Two of the four points cannot be drawn on a log x axis (x ≤ 0), one is NaN.
  chart.addPoints("data", {1.0, 0.0, -2.0, 10.0}, {1.0, 2.0, 3.0, 4.0});
  chart.addPoints("more", {1.0, 2.0}, {1.0, NAN});
  chart.addLine("model", {1.0, 10.0, 100.0}, {1.0, 2.0, 3.0});
  chart.addDashedLine("extrapolated", {100.0, 1000.0}, {3.0, 4.0});
  const std::string svg = chart.svg();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("A &lt;test&gt; &amp; more"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 2 + 1);       // 2 drawable points + the legend marker
  EXPECT_EQ(count(svg, "<rect x=") - 2, 1 + 1);  // frame and clip rect, then 1 point + legend
  EXPECT_EQ(count(svg, "<polyline"), 2);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 2);  // the dashed series and its legend line
  for (const char* name : {">data<", ">more<", ">model<", ">extrapolated<"}) {
    EXPECT_NE(svg.find(name), std::string::npos) << name;
  }
  // Decade ticks of the automatic log range [1, 1000]: 1, 10, 100, 1000.
  for (const char* tick : {">1<", ">10<", ">100<", ">1000<"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
}

TEST(SvgChart, LongLegendNamesStayInsideThePicture) {
  // voids.svg cut off "lateral (regions, centre to wall)" (issue 15): every legend text must end
  // inside the picture's width, at a generous 8 px per character of the 13 px font.
  SvgChart chart;
  chart.xAxis("x").yAxis("y");
  const std::string longName = "lateral (regions, centre to wall), a long legend entry";
  chart.addLine("vertical (layers, bottom to top)", {0.0, 1.0}, {1.0, 2.0});
  chart.addLine(longName, {0.0, 1.0}, {2.0, 1.0});
  const std::string svg = chart.svg();
  const auto at = svg.find(">" + longName + "<");
  ASSERT_NE(at, std::string::npos);
  const auto xAt = svg.rfind("<text x=\"", at);
  const double textX = std::stod(svg.substr(xAt + 9));
  const double width = std::stod(svg.substr(svg.find("width=\"") + 7));
  EXPECT_LE(textX + 8.0 * static_cast<double>(longName.size()), width);
  EXPECT_EQ(width, chart.width());
  // The plot area still ends left of the legend.
  EXPECT_LT(chart.toPixel(1.0, 1.0).first, textX);
}

}  // namespace
}  // namespace hmadem::io
