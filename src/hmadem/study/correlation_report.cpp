#include "hmadem/study/correlation_report.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace hmadem::study {
namespace {

using nlohmann::json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// SPSS marks significance at the 0.01 and 0.05 levels (two-tailed).
std::string stars(double p) {
  if (!std::isfinite(p)) return "";
  return p < 0.01 ? "**" : p < 0.05 ? "*" : "";
}

std::string fixed(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

CorrelationReport report(const CorrelationGroup& group, const StudyPlan& plan,
                         const std::vector<SpecimenOutcome>& outcomes) {
  CorrelationReport r;
  r.name = group.name;
  r.factor = group.factor;
  r.rows = group.rows;
  if (r.rows.empty()) {
    for (const auto& row : plan.rows) r.rows.push_back(row.id);
  }
  r.variables = {group.factor, "hi_vertical", "hi_lateral"};
  std::vector<std::vector<double>> values(3);
  for (const auto& o : outcomes) {
    if (std::find(r.rows.begin(), r.rows.end(), o.row) == r.rows.end()) continue;
    values[0].push_back(o.codes.at(group.factor));
    values[1].push_back(o.hi_vertical);
    values[2].push_back(o.hi_lateral);
  }
  r.n = values[0].size();
  if (r.n >= 2) r.table = analysis::correlationTable(values);
  return r;
}

}  // namespace

std::vector<CorrelationReport> correlationReports(const StudyPlan& plan,
                                                  const std::vector<SpecimenOutcome>& outcomes) {
  std::vector<CorrelationGroup> groups = plan.correlations;
  if (groups.empty()) {
    for (const auto& f : plan.factors) groups.push_back({f.name, f.name, {}});
  }
  std::vector<CorrelationReport> reports;
  for (const auto& g : groups) reports.push_back(report(g, plan, outcomes));
  return reports;
}

json correlationsJson(const std::vector<CorrelationReport>& reports) {
  json out = json::array();
  for (const auto& r : reports) {
    json table = json::array();
    for (std::size_t i = 0; i < r.table.size(); ++i) {
      json line = json::array();
      for (const auto& c : r.table[i]) {
        line.push_back({{"pearson_r", number(c.pearson_r)},
                        {"p_two_tailed", number(c.p_two_tailed)},
                        {"sum_of_squares_and_cross_products", c.cross_products},
                        {"covariance", c.covariance},
                        {"n", c.n}});
      }
      table.push_back(line);
    }
    out.push_back({{"name", r.name},
                   {"factor", r.factor},
                   {"rows", r.rows},
                   {"n", r.n},
                   {"variables", r.variables},
                   {"table", table}});
  }
  return out;
}

std::string correlationsCsv(const std::vector<CorrelationReport>& reports) {
  std::string text =
      "group,factor,row_variable,column_variable,pearson_r,p_two_tailed,"
      "sum_of_squares_and_cross_products,covariance,n\n";
  for (const auto& r : reports) {
    for (std::size_t i = 0; i < r.table.size(); ++i) {
      for (std::size_t j = 0; j < r.table[i].size(); ++j) {
        const auto& c = r.table[i][j];
        text += fmt::format("\"{}\",{},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{}\n", r.name,
                            r.factor, r.variables[i], r.variables[j], c.pearson_r, c.p_two_tailed,
                            c.cross_products, c.covariance, c.n);
      }
    }
  }
  return text;
}

std::string correlationsMarkdown(const std::vector<CorrelationReport>& reports) {
  std::string text =
      "| group | factor | N | r vertical HI | p | r lateral HI | p |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& r : reports) {
    if (r.table.empty()) {
      text += fmt::format("| {} | {} | {} | n/a | | n/a | |\n", r.name, r.factor, r.n);
      continue;
    }
    const auto& v = r.table[0][1];
    const auto& l = r.table[0][2];
    text += fmt::format("| {} | {} | {} | {}{} | {} | {}{} | {} |\n", r.name, r.factor, r.n,
                        fixed(v.pearson_r, 3), stars(v.p_two_tailed), fixed(v.p_two_tailed, 3),
                        fixed(l.pearson_r, 3), stars(l.p_two_tailed), fixed(l.p_two_tailed, 3));
  }
  text += "\n** p < 0.01, * p < 0.05 (two-tailed).\n";
  for (const auto& r : reports) {
    if (r.table.empty()) continue;
    text += fmt::format("\n### {} (rows {})\n\n| | | {} | {} | {} |\n|---|---|---|---|---|\n",
                        r.name, fmt::format("{}", fmt::join(r.rows, ", ")), r.variables[0],
                        r.variables[1], r.variables[2]);
    for (std::size_t i = 0; i < r.table.size(); ++i) {
      // SPSS prints r = 1 and no significance on the diagonal.
      const auto cells = [&](auto&& cell) {
        std::string s;
        for (std::size_t j = 0; j < r.table[i].size(); ++j)
          s += " " + cell(r.table[i][j], i == j) + " |";
        return s;
      };
      const std::string& name = r.variables[i];
      text += fmt::format(
          "| {} | Pearson correlation |{}\n", name, cells([&](const auto& c, bool diagonal) {
            return diagonal ? std::string("1") : fixed(c.pearson_r, 3) + stars(c.p_two_tailed);
          }));
      text += fmt::format("| | Sig. (2-tailed) |{}\n", cells([&](const auto& c, bool diagonal) {
                            return diagonal ? std::string() : fixed(c.p_two_tailed, 3);
                          }));
      text += fmt::format(
          "| | Sum of squares and cross-products |{}\n",
          cells([&](const auto& c, bool) { return fmt::format("{:.4g}", c.cross_products); }));
      text += fmt::format("| | Covariance |{}\n", cells([&](const auto& c, bool) {
                            return fmt::format("{:.4g}", c.covariance);
                          }));
      text += fmt::format("| | N |{}\n",
                          cells([&](const auto& c, bool) { return std::to_string(c.n); }));
    }
  }
  return text;
}

}  // namespace hmadem::study
