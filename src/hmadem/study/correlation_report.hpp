#pragma once
// The correlation tables of a study, one per group of rows, laid out like the SPSS tables
// 7.2–7.6 of the founding document: a factor (its numeric code: CA ratio, height, mold size,
// shape rectangular = 1, method vibration = 2) against the vertical and the lateral
// heterogeneity index (eq. 7.1), with Pearson r, two-tailed p, sums of squares and
// cross-products, covariance and N (analysis/statistics.hpp).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hmadem/analysis/statistics.hpp"
#include "hmadem/study/study_plan.hpp"

namespace hmadem::study {

// What the tables need of one finished specimen.
struct SpecimenOutcome {
  std::string row;                      // row id
  std::map<std::string, double> codes;  // factor → number
  double hi_vertical = 0.0;
  double hi_lateral = 0.0;
};

struct CorrelationReport {
  std::string name;
  std::string factor;
  std::vector<std::string> rows;       // the group's rows (all rows when the plan names none)
  std::vector<std::string> variables;  // factor, "hi_vertical", "hi_lateral"
  std::vector<std::vector<analysis::Correlation>> table;  // empty when fewer than 2 specimens
  std::size_t n = 0;
};

// One report per group of the plan (or per factor over every row when the plan names no group),
// over the finished specimens of the group's rows.
std::vector<CorrelationReport> correlationReports(const StudyPlan& plan,
                                                  const std::vector<SpecimenOutcome>& outcomes);

nlohmann::json correlationsJson(const std::vector<CorrelationReport>& reports);
// Long form: one line per group, row variable and column variable.
std::string correlationsCsv(const std::vector<CorrelationReport>& reports);
// A summary table (factor, N, r and p against both indices, ** p < 0.01, * p < 0.05) and one
// SPSS-like block per group.
std::string correlationsMarkdown(const std::vector<CorrelationReport>& reports);

}  // namespace hmadem::study
