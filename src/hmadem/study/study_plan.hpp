#pragma once
// A study plan (docs/formats/study.md): a base scenario, factors that change it through scenario
// key overrides (`hmadem run --set`), the specimens to run (explicit `[[run]]` rows, as table 7.1
// of the founding document, or a full factorial `[grid]`), replicates and their seeds, where
// each specimen is taken (at a target air-void content, chapter 7: about 5 %) and the groups of
// rows that the correlation tables 7.2–7.6 compare.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hmadem::study {

// One level of a factor: what it sets and its number in the correlations.
struct FactorLevel {
  std::optional<double> code;        // e.g. method SGC = 1, vibration = 2 (chapter 7)
  std::optional<std::string> value;  // TOML text written to the factor's key; the label's own
  std::vector<std::string> set;      // further `key=value` overrides
  std::string base;                  // another base scenario for this level (absolute path)
};

struct Factor {
  std::string name;                           // column of study.csv
  std::string key;                            // scenario key the level's value goes to (optional)
  std::map<std::string, FactorLevel> levels;  // by label; empty: any value, numeric = its code
};

// A level as written in a row or in the grid: a number or a string.
struct LevelValue {
  std::string label;             // the string, or the number as written by {:g}
  std::optional<double> number;  // when the TOML value was a number
};

struct PlanRow {
  std::string id;                            // row name ("1" … "12" for table 7.1)
  std::map<std::string, LevelValue> levels;  // factor name → level
};

// How each specimen is taken from its run (chapter 7 analyses specimens at about 5 % air voids).
enum class TakeAt { targetAirVoids, end };
// Which air voids the analysis reports: eq. 4-1 with the run's mix ratios, or the voids of the
// simulated (coarse) skeleton alone (ratios 0), for cut-offs where eq. 4-1 has no meaning.
enum class VoidsBasis { mix, skeleton };

struct CorrelationGroup {
  std::string name;               // e.g. "CA ratio" (table 7.2)
  std::string factor;             // factor correlated with the heterogeneity indices
  std::vector<std::string> rows;  // row ids; empty: every row
};

// Which seed a specimen runs with. perSpecimen: specimen k (0-based over the study) gets seed + k,
// every specimen its own packing (chapter 7). perReplicate: replicate r of every row gets
// seed + r − 1, so that the rows are compared on the same packings (common random numbers: a
// one-factor sweep then shows the factor, not the packing-to-packing scatter). A factor keyed
// `scenario.seed` (a packing factor) sets the first seed of its rows under either rule.
enum class SeedRule { perSpecimen, perReplicate };
inline constexpr const char* kSeedKey = "scenario.seed";

struct StudyPlan {
  std::string file;          // the plan's path
  std::string baseScenario;  // absolute path of the base scenario
  int replicates = 3;        // chapter 7: three specimens per condition
  std::int64_t seed = 1;     // the first seed (SeedRule says which specimen gets which)
  SeedRule seeds = SeedRule::perSpecimen;
  std::vector<std::string> set;  // overrides for every specimen
  TakeAt takeAt = TakeAt::targetAirVoids;
  double targetAirVoids_pct = 5.0;
  VoidsBasis voids = VoidsBasis::mix;
  int layers = 10, regions = 6;
  std::vector<Factor> factors;                 // in file order
  std::vector<PlanRow> rows;                   // [[run]] rows, or the expanded [grid]
  std::vector<CorrelationGroup> correlations;  // empty: one table over all rows, every factor
};

// One specimen to run: a row, a replicate, its seed and every override.
struct SpecimenSpec {
  std::size_t number = 0;  // 0-based over the study
  std::string name;        // folder name, "<row>-<replicate>" (1-based replicate)
  const PlanRow* row = nullptr;
  int replicate = 1;
  std::int64_t seed = 0;
  std::string baseScenario;             // the plan's, or the one a level names
  std::vector<std::string> overrides;   // plan's set, factor levels, then scenario.seed
  std::map<std::string, double> codes;  // factor name → number for the correlations
};

// Reads and checks the plan; every error is an InputError naming the plan file and the key.
StudyPlan readStudyPlan(const std::string& path);
// The same from text; `file` names it in messages and relative paths resolve against `dir`.
StudyPlan parseStudyPlan(const std::string& text, const std::string& file, const std::string& dir);

// Every base scenario the plan uses: the study's first, then those levels name, sorted.
std::vector<std::string> baseScenarios(const StudyPlan& plan);

// Rows × replicates in row order, replicates innermost; seeds by the plan's SeedRule.
std::vector<SpecimenSpec> expandSpecimens(const StudyPlan& plan);

}  // namespace hmadem::study
