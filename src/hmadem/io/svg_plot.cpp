#include "hmadem/io/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "hmadem/core/error.hpp"

namespace hmadem::io {
namespace {

// Margins around the plot area, pixels: room for tick labels, axis labels, title and legend.
// The right margin holds the legend: at least kRight, wider for long series names.
constexpr double kLeft = 80, kRight = 200, kTop = 50, kBottom = 60;
// Legend layout: the key starts 15 px right of the plot, its text 26 px further; a character of
// the 13 px sans-serif font is at most about 8 px wide (capitals and digits ~7.2–8.7 px, mean
// ~6.5 px), so 8 px per character keeps the longest name inside the picture.
constexpr double kLegendText = 15 + 26, kCharWidth = 8, kLegendPad = 10;
// Colour-blind safe palette (Okabe–Ito) and marker shapes, cycled per series.
const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr int kMarkers = 3;

double transform(Scale scale, double v) {
  return scale == Scale::Log10 ? std::log10(v) : v;
}

// Ticks of a linear axis at 1, 2 or 5 × 10^k, about six of them.
std::vector<double> linearTicks(double lo, double hi) {
  const double raw = (hi - lo) / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string tickLabel(Scale scale, double t) {
  if (scale == Scale::Log10) {
    const int e = static_cast<int>(std::lround(t));
    if (e >= -2 && e <= 4) return fmt::format("{:g}", std::pow(10.0, e));
    return fmt::format("1e{}", e);
  }
  return fmt::format("{:g}", t);
}

}  // namespace

std::string escapeMarkup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

SvgChart& SvgChart::clipId(std::string id) {
  clipId_ = std::move(id);
  return *this;
}

SvgChart& SvgChart::title(std::string text) {
  title_ = std::move(text);
  return *this;
}
SvgChart& SvgChart::xAxis(std::string label, Scale scale) {
  x_.label = std::move(label);
  x_.scale = scale;
  return *this;
}
SvgChart& SvgChart::yAxis(std::string label, Scale scale) {
  y_.label = std::move(label);
  y_.scale = scale;
  return *this;
}
SvgChart& SvgChart::xRange(double low, double high) {
  x_.range = std::make_pair(low, high);
  return *this;
}
SvgChart& SvgChart::yRange(double low, double high) {
  y_.range = std::make_pair(low, high);
  return *this;
}
SvgChart& SvgChart::size(int width_px, int height_px) {
  width_ = width_px;
  height_ = height_px;
  return *this;
}
SvgChart& SvgChart::addLine(std::string name, std::vector<double> xs, std::vector<double> ys) {
  return add(std::move(name), std::move(xs), std::move(ys), Style::Line);
}
SvgChart& SvgChart::addDashedLine(std::string name, std::vector<double> xs,
                                  std::vector<double> ys) {
  return add(std::move(name), std::move(xs), std::move(ys), Style::Dashed);
}
SvgChart& SvgChart::addPoints(std::string name, std::vector<double> xs, std::vector<double> ys) {
  return add(std::move(name), std::move(xs), std::move(ys), Style::Points);
}

SvgChart& SvgChart::add(std::string name, std::vector<double> xs, std::vector<double> ys,
                        Style style) {
  const std::size_t n = std::min(xs.size(), ys.size());
  xs.resize(n);
  ys.resize(n);
  series_.push_back({std::move(name), std::move(xs), std::move(ys), style});
  return *this;
}

bool SvgChart::drawable(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  if (x_.scale == Scale::Log10 && x <= 0.0) return false;
  if (y_.scale == Scale::Log10 && y <= 0.0) return false;
  return true;
}

// The axis range in transformed units (log10 of the value on a log axis).
std::pair<double, double> SvgChart::range(const Axis& axis, bool isX) const {
  if (axis.range) {
    return {transform(axis.scale, axis.range->first), transform(axis.scale, axis.range->second)};
  }
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : series_) {
    for (std::size_t i = 0; i < s.xs.size(); ++i) {
      if (!drawable(s.xs[i], s.ys[i])) continue;
      const double v = transform(axis.scale, isX ? s.xs[i] : s.ys[i]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (axis.scale == Scale::Log10) {
    lo = std::floor(lo + 1e-9);
    hi = std::ceil(hi - 1e-9);
    if (hi <= lo) hi = lo + 1.0;
    return {lo, hi};
  }
  if (hi == lo) return {lo - 1.0, hi + 1.0};
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

double SvgChart::rightMargin() const {
  std::size_t longest = 0;
  for (const Series& s : series_) longest = std::max(longest, s.name.size());
  return std::max(kRight, kLegendText + kCharWidth * static_cast<double>(longest) + kLegendPad);
}

int SvgChart::width() const {
  // The plot area keeps at least the default share of the picture; a long legend widens it.
  return std::max(width_, static_cast<int>(std::ceil(rightMargin() + kLeft + 400)));
}

std::pair<double, double> SvgChart::toPixel(double x, double y) const {
  const auto [x0, x1] = range(x_, true);
  const auto [y0, y1] = range(y_, false);
  const double plotWidth = width() - kLeft - rightMargin(), plotHeight = height_ - kTop - kBottom;
  return {kLeft + (transform(x_.scale, x) - x0) / (x1 - x0) * plotWidth,
          kTop + plotHeight - (transform(y_.scale, y) - y0) / (y1 - y0) * plotHeight};
}

std::string SvgChart::svg() const {
  const auto [x0, x1] = range(x_, true);
  const auto [y0, y1] = range(y_, false);
  const double plotWidth = width() - kLeft - rightMargin(), plotHeight = height_ - kTop - kBottom;
  const double bottom = kTop + plotHeight, right = kLeft + plotWidth;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      width(), height_, width(), height_);
  out +=
      fmt::format("<text x=\"{:.1f}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">{}</text>\n",
                  kLeft + plotWidth / 2, escapeMarkup(title_));
  // Ticks and grid: decades on a log axis (with minor ticks at 2..9), 1-2-5 steps otherwise.
  const auto ticks = [](Scale scale, double lo, double hi) {
    if (scale == Scale::Linear) return linearTicks(lo, hi);
    std::vector<double> t;
    const int step = std::max(1, static_cast<int>(std::ceil((hi - lo) / 10.0)));
    for (double e = std::ceil(lo - 1e-9); e <= hi + 1e-9; e += step) t.push_back(e);
    return t;
  };
  for (double t : ticks(x_.scale, x0, x1)) {
    const double px = kLeft + (t - x0) / (x1 - x0) * plotWidth;
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
        px, kTop, bottom, bottom + 18, tickLabel(x_.scale, t));
  }
  for (double t : ticks(y_.scale, y0, y1)) {
    const double py = bottom - (t - y0) / (y1 - y0) * plotHeight;
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n"
        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
        kLeft, py, right, kLeft - 6, py + 4, tickLabel(y_.scale, t));
  }
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"black\"/>\n",
      kLeft, kTop, plotWidth, plotHeight);
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                     kLeft + plotWidth / 2, bottom + 42, escapeMarkup(x_.label));
  out += fmt::format(
      "<text x=\"20\" y=\"{0:.1f}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 20 {0:.1f})\">{1}</text>\n",
      kTop + plotHeight / 2, escapeMarkup(y_.label));
  // Series, clipped to the plot area.
  out += fmt::format(
      "<clipPath id=\"{0}\"><rect x=\"{1}\" y=\"{2}\" width=\"{3:.1f}\" "
      "height=\"{4:.1f}\"/></clipPath>\n<g clip-path=\"url(#{0})\">\n",
      clipId_, kLeft, kTop, plotWidth, plotHeight);
  const auto marker = [](int shape, double px, double py, const char* colour) {
    switch (shape % kMarkers) {
      case 0:
        return fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>", px, py,
                           colour);
      case 1:
        return fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"8\" height=\"8\" fill=\"{}\"/>",
                           px - 4, py - 4, colour);
      default:
        return fmt::format("<path d=\"M{:.1f},{:.1f} l5,9 h-10 z\" fill=\"{}\"/>", px, py - 5,
                           colour);
    }
  };
  int points = 0;
  std::string legend;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const Series& s = series_[k];
    const char* colour = kColours[k % std::size(kColours)];
    const double ly = kTop + 10 + 20.0 * static_cast<double>(k), lx = right + 15;
    if (s.style == Style::Points) {
      for (std::size_t i = 0; i < s.xs.size(); ++i) {
        if (!drawable(s.xs[i], s.ys[i])) continue;
        const auto [px, py] = toPixel(s.xs[i], s.ys[i]);
        out += marker(points, px, py, colour) + "\n";
      }
      legend += marker(points, lx + 10, ly, colour);
      ++points;
    } else {
      std::string path;
      for (std::size_t i = 0; i < s.xs.size(); ++i) {
        if (!drawable(s.xs[i], s.ys[i])) continue;
        const auto [px, py] = toPixel(s.xs[i], s.ys[i]);
        path += fmt::format("{:.1f},{:.1f} ", px, py);
      }
      const char* dash = s.style == Style::Dashed ? " stroke-dasharray=\"6 4\"" : "";
      out += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n", path,
          colour, dash);
      legend += fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
          "stroke-width=\"2\"{}/>",
          lx, ly, lx + 20, ly, colour, dash);
    }
    legend += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 26, ly + 4,
                          escapeMarkup(s.name));
  }
  out += "</g>\n" + legend + "</svg>\n";
  return out;
}

void SvgChart::write(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw InputError({path, "", std::nullopt, "a writable file"}, "cannot write plot");
  out << svg();
}

}  // namespace hmadem::io
