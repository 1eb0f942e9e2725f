#include "hmadem/report/curve_charts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hmadem/io/svg_plot.hpp"
#include "hmadem/mix/superpave_criteria.hpp"
#include "hmadem/report/json_text.hpp"

namespace hmadem::report {
namespace {

// Low and high of the values a chart shows, for marker lines that span it.
std::pair<double, double> spanOf(const std::vector<double>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (hi - lo < 1e-9) return {lo - 1.0, hi + 1.0};
  return {lo, hi};
}

}  // namespace

std::string cycleLabel(const std::string& protocol) {
  if (protocol == "sgc") return "gyrations";
  if (protocol == "vibratory") return "vibration cycles";
  if (protocol == "kneading") return "passes";
  return "cycle";
}

std::string compactionCurveSvg(const io::CsvTable& curve, const nlohmann::json& summary,
                               const io::LabCurve* lab, const std::string& id) {
  const std::string protocol = summary.value("protocol", "");
  const bool sgc = protocol == "sgc";
  io::SvgChart chart;
  chart.clipId(id)
      .title("Compaction curve")
      .xAxis(cycleLabel(protocol), sgc ? io::Scale::Log10 : io::Scale::Linear);
  chart.yAxis("%Gmm (from the height)");
  std::vector<double> shown = curve.column("gmm_pct");
  if (lab) shown.insert(shown.end(), lab->gmm_pct.begin(), lab->gmm_pct.end());
  const nlohmann::json protocolObject = summary.value(protocol, nlohmann::json::object());
  const auto level =
      sgc ? mix::gyratoryLevelOf(static_cast<int>(numberAt(protocolObject, "n_ini").value_or(-1)),
                                 static_cast<int>(numberAt(protocolObject, "n_des").value_or(-1)),
                                 static_cast<int>(numberAt(protocolObject, "n_max").value_or(-1)))
          : std::nullopt;
  if (level) {
    shown.push_back(level->gmmAtNIni_max_pct);
    shown.push_back(level->gmmAtNMax_max_pct);
  }
  const auto [lo, hi] = spanOf(shown);
  const double pad = 0.05 * (hi - lo);
  chart.yRange(lo - pad, hi + pad);
  chart.addLine("virtual specimen", curve.column("cycle"), curve.column("gmm_pct"));
  if (lab) chart.addPoints("laboratory (" + lab->path + ")", lab->gyrations, lab->gmm_pct);
  if (sgc) {
    for (const char* mark : {"n_ini", "n_des", "n_max"}) {
      const auto n = numberAt(protocolObject, mark);
      if (!n || *n < 1) continue;
      std::string name = mark;
      name[0] = 'N';
      chart.addDashedLine(fmt::format("{} = {:g}", name, *n), {*n, *n}, {lo - pad, hi + pad});
    }
  }
  if (level) {
    const double nMax = std::max<double>(level->n_max, curve.column("cycle").back());
    chart.addDashedLine(fmt::format("limit at N_ini: <= {:g} %", level->gmmAtNIni_max_pct),
                        {1.0, static_cast<double>(level->n_ini)},
                        {level->gmmAtNIni_max_pct, level->gmmAtNIni_max_pct});
    chart.addDashedLine(fmt::format("target at N_des: {:g} %", level->gmmAtNDes_pct), {1.0, nMax},
                        {level->gmmAtNDes_pct, level->gmmAtNDes_pct});
    chart.addDashedLine(fmt::format("limit at N_max: <= {:g} %", level->gmmAtNMax_max_pct),
                        {static_cast<double>(level->n_des), nMax},
                        {level->gmmAtNMax_max_pct, level->gmmAtNMax_max_pct});
  }
  return chart.svg();
}

std::string traceSvg(const io::CsvTable& curve, const std::string& x, const std::string& xLabel,
                     const std::vector<std::string>& columns, const std::string& yLabel,
                     const std::string& title, bool logY, const std::string& id) {
  io::SvgChart chart;
  chart.clipId(id).title(title).xAxis(xLabel).yAxis(yLabel,
                                                    logY ? io::Scale::Log10 : io::Scale::Linear);
  for (const std::string& column : columns) {
    if (curve.has(column)) chart.addLine(column, curve.column(x), curve.column(column));
  }
  return chart.svg();
}

}  // namespace hmadem::report
