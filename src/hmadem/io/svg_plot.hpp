#pragma once
// A small SVG chart writer, so that every command can leave a plot without Python at run time.
// One chart: a title, an x and a y axis (linear or log10, with ticks and labels), any number of
// series drawn as lines or as points, and a legend. Colours and markers cycle through a fixed
// palette in the order the series are added.
//
//   io::SvgChart chart;
//   chart.title("Dynamic modulus master curve");
//   chart.xAxis("frequency (Hz)", io::Scale::Log10);
//   chart.yAxis("|E*| (MPa)", io::Scale::Log10);
//   chart.addPoints("5 °C", freqs, moduli);
//   chart.addLine("master curve", xs, ys);
//   chart.write("fit.svg");  // throws InputError when the file cannot be written
//
// Points that a log axis cannot show (x or y ≤ 0) and non-finite points are skipped. Axis ranges
// come from the data (padded to whole decades on a log axis) unless set with xRange / yRange.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hmadem::io {

enum class Scale { Linear, Log10 };

// `text` with &, <, > and " replaced by their entities: text and attribute values of SVG and
// HTML (hmadem report's pages) written with double quotes.
std::string escapeMarkup(std::string_view text);

class SvgChart {
 public:
  SvgChart& title(std::string text);
  // The id of the chart's clip path ("plot"): charts shown inline in one HTML page need their own.
  SvgChart& clipId(std::string id);
  SvgChart& xAxis(std::string label, Scale scale = Scale::Linear);
  SvgChart& yAxis(std::string label, Scale scale = Scale::Linear);
  SvgChart& xRange(double low, double high);
  SvgChart& yRange(double low, double high);
  // Drawing area in pixels, margins included (default 800 × 560).
  SvgChart& size(int width_px, int height_px);

  SvgChart& addLine(std::string name, std::vector<double> xs, std::vector<double> ys);
  SvgChart& addPoints(std::string name, std::vector<double> xs, std::vector<double> ys);
  // A dashed line, e.g. for a model drawn outside the range where it was fitted.
  SvgChart& addDashedLine(std::string name, std::vector<double> xs, std::vector<double> ys);

  // The whole document as text.
  std::string svg() const;
  void write(const std::string& path) const;

  // Pixel coordinates of a data point inside the chart (for tests and annotations).
  std::pair<double, double> toPixel(double x, double y) const;
  // Width of the picture: the size asked for, widened so the legend's longest name fits.
  int width() const;
  // Room right of the plot for the legend, pixels.
  double rightMargin() const;

 private:
  enum class Style { Line, Dashed, Points };
  struct Series {
    std::string name;
    std::vector<double> xs, ys;
    Style style;
  };
  struct Axis {
    std::string label;
    Scale scale = Scale::Linear;
    std::optional<std::pair<double, double>> range;
  };
  SvgChart& add(std::string name, std::vector<double> xs, std::vector<double> ys, Style style);
  std::pair<double, double> range(const Axis& axis, bool isX) const;
  bool drawable(double x, double y) const;

  std::string title_;
  std::string clipId_ = "plot";
  Axis x_, y_;
  int width_ = 800, height_ = 560;
  std::vector<Series> series_;
};

}  // namespace hmadem::io
