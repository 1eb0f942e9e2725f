#include "hmadem/study/study_plan.hpp"

#include <fmt/core.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "hmadem/core/error.hpp"
#include "hmadem/input/toml_override.hpp"
#include "hmadem/input/toml_path.hpp"
#include "hmadem/input/toml_reader.hpp"

namespace hmadem::study {
namespace {

constexpr std::int64_t kMaxSeed = std::int64_t{1} << 53;

namespace fs = std::filesystem;
using input::IntRange;
using input::Range;
using input::TomlReader;

// A row or grid level (a number or a string) and a row id (an integer or a string). `key` names
// the node in messages.
LevelValue levelValue(const toml::node& node, const std::string& key, const TomlReader& plan) {
  LevelValue v;
  if (node.is_string()) {
    v.label = node.as_string()->get();
  } else if (auto number = node.value<double>();
             number && (node.is_integer() || node.is_floating_point())) {
    v.number = *number;
    v.label = fmt::format("{}", *number);
  } else {
    plan.fail(node, key, "not a number or string", "a number or a string");
  }
  if (v.label.empty()) plan.fail(node, key, "empty", "a non-empty level");
  return v;
}

// TOML text of a level for `--set key=value`: strings quoted so that paths starting with '.' or a
// digit stay strings.
std::string tomlText(const LevelValue& v) {
  if (v.number) return fmt::format("{}", *v.number);
  std::string out = "\"";
  for (char c : v.label) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// `set = ["section.key=value", ...]`, each as `hmadem run --set` would take it. The seed is the
// study's to give ([study] seed and seeds, or a factor keyed scenario.seed): a `set` that names it
// would be overwritten by the seed the study appends, so it is refused.
std::vector<std::string> overrides(TomlReader& t, const std::string& key) {
  std::vector<std::string> set = t.texts(key, {});
  for (std::size_t i = 0; i < set.size(); ++i) {
    const std::string where = fmt::format("{}[{}]", key, i);
    std::string overridden;
    try {
      overridden = input::parseOverride(set[i]).key;
    } catch (const InputError& e) {
      t.fail(where, e.what(), "section.key=value as for hmadem run --set");
    }
    if (overridden == kSeedKey) {
      t.fail(where, "the study gives every specimen its seed",
             "no scenario.seed here: [study] seed and seeds, or a factor with key = "
             "\"scenario.seed\"");
    }
  }
  return set;
}

// A scenario file named relative to the plan's folder.
std::string scenarioPath(TomlReader& t, const std::string& key, const std::string& dir) {
  const fs::path path = fs::path(dir) / t.text(key);
  if (!fs::is_regular_file(path)) {
    t.fail(key, "no such file: " + path.string(), "a scenario file relative to the plan");
  }
  return fs::absolute(path).lexically_normal().string();
}

Factor readFactor(const std::string& name, TomlReader& t, const std::string& dir) {
  Factor f;
  f.name = name;
  f.key = t.text("key", "");
  if (t.has("levels")) {
    TomlReader levels = t.section("levels");
    for (const std::string& label : levels.keys()) {
      TomlReader l = levels.section(input::keyPart(label));
      FactorLevel level;
      if (const auto code = l.optionalNumber("code", Range::any())) level.code = *code;
      if (const toml::node* value = l.raw("value")) {
        level.value = tomlText(levelValue(*value, "value", l));
        if (f.key.empty())
          l.fail("value", "value without a factor key", "factors." + name + ".key");
      }
      level.set = overrides(l, "set");
      if (l.has("base")) level.base = scenarioPath(l, "base", dir);
      l.finish();
      f.levels.emplace(label, level);
    }
    levels.finish();
  }
  t.finish();
  return f;
}

const Factor* findFactor(const StudyPlan& plan, const std::string& name) {
  for (const auto& f : plan.factors)
    if (f.name == name) return &f;
  return nullptr;
}

// [[run]] rows: each names a level of every factor, and an optional id. Rows are numbered from 1
// in messages ("run[1].width"), as a user counts them.
void readRows(StudyPlan& plan, const toml::array& runs, const TomlReader& root) {
  std::set<std::string> ids;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string prefix = fmt::format("run[{}]", i + 1);
    const toml::node& node = *runs.get(i);
    if (!node.is_table()) root.fail(node, prefix, "not a table", "a [[run]] table");
    PlanRow row;
    row.id = std::to_string(i + 1);
    for (const auto& [k, value] : *node.as_table()) {
      const std::string key(k.str());
      if (key == "id") {
        row.id = levelValue(value, prefix + ".id", root).label;
        continue;
      }
      if (!findFactor(plan, key)) {
        root.fail(value, prefix + "." + key, "not a factor", "a factor declared under [factors]");
      }
      row.levels[key] = levelValue(value, prefix + "." + key, root);
    }
    if (!ids.insert(row.id).second)
      root.fail(node, prefix + ".id", "duplicate row id " + row.id, "unique ids");
    plan.rows.push_back(row);
  }
}

// A full factorial over the [grid] arrays, the first factor outermost.
void expandGrid(StudyPlan& plan, TomlReader& grid) {
  std::vector<std::pair<std::string, std::vector<LevelValue>>> axes;
  for (const std::string& name : grid.keys()) {
    const std::string key = input::keyPart(name);
    const toml::node& node = *grid.raw(key);
    if (!findFactor(plan, name)) {
      grid.fail(node, key, "not a factor", "a factor declared under [factors]");
    }
    const toml::array* array = node.as_array();
    if (!array || array->empty())
      grid.fail(node, key, "not a non-empty array", "an array of levels");
    std::vector<LevelValue> values;
    for (std::size_t i = 0; i < array->size(); ++i) {
      values.push_back(levelValue(*array->get(i), fmt::format("{}[{}]", key, i), grid));
    }
    axes.emplace_back(name, values);
  }
  std::size_t total = 1;
  for (const auto& axis : axes) total *= axis.second.size();
  for (std::size_t n = 0; n < total; ++n) {
    PlanRow row;
    row.id = std::to_string(n + 1);
    std::size_t rest = n;
    for (std::size_t a = axes.size(); a-- > 0;) {
      const auto& values = axes[a].second;
      row.levels[axes[a].first] = values[rest % values.size()];
      rest /= values.size();
    }
    plan.rows.push_back(row);
  }
}

// [[correlation]] groups, numbered from 1 in messages.
void readCorrelations(StudyPlan& plan, const toml::array& groups, const TomlReader& root,
                      const std::string& file) {
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string prefix = fmt::format("correlation[{}]", i + 1);
    const toml::node& node = *groups.get(i);
    if (!node.is_table()) root.fail(node, prefix, "not a table", "a [[correlation]] table");
    TomlReader t = TomlReader::fromTable(*node.as_table(), file, prefix + ".");
    CorrelationGroup g;
    g.factor = t.text("factor");
    if (!findFactor(plan, g.factor))
      t.fail("factor", "not a factor", "a factor declared under [factors]");
    g.name = t.text("name", g.factor);
    if (const toml::node* rows = t.raw("rows")) {
      const toml::array* array = rows->as_array();
      if (!array || array->size() < 2) t.fail("rows", "fewer than two rows", "an array of row ids");
      for (std::size_t r = 0; r < array->size(); ++r) {
        const toml::node& item = *array->get(r);
        const std::string id = levelValue(item, "rows", t).label;
        const bool known = std::any_of(plan.rows.begin(), plan.rows.end(),
                                       [&](const PlanRow& row) { return row.id == id; });
        if (!known) t.fail(item, "rows", "no row " + id, "ids of [[run]] rows");
        g.rows.push_back(id);
      }
    }
    t.finish();
    plan.correlations.push_back(g);
  }
}

// Every row names every factor, and every level resolves to its overrides and a code.
void checkRows(const StudyPlan& plan) {
  const auto fail = [&](const std::string& key, const std::string& problem,
                        const std::string& expected) {
    throw InputError({plan.file, key, std::nullopt, expected}, problem);
  };
  // A level that sets nothing is the sweep's control (the base case); a factor all of whose
  // levels set nothing changes nothing.
  for (const auto& f : plan.factors) {
    const bool sets = std::any_of(f.levels.begin(), f.levels.end(),
                                  [](const auto& level) { return !level.second.set.empty(); });
    if (f.key.empty() && !sets)
      fail("factors." + f.name, "the factor changes nothing", "a key, or levels with set");
  }
  for (const auto& row : plan.rows) {
    for (const auto& f : plan.factors) {
      const std::string key = "run " + row.id + "." + f.name;
      const auto it = row.levels.find(f.name);
      if (it == row.levels.end()) fail(key, "missing level", "every factor in every row");
      if (!f.levels.empty() && !f.levels.count(it->second.label)) {
        std::string list;
        for (const auto& [label, level] : f.levels) list += (list.empty() ? "" : ", ") + label;
        fail(key, "unknown level '" + it->second.label + "'", "one of: " + list);
      }
      const FactorLevel* level = f.levels.empty() ? nullptr : &f.levels.at(it->second.label);
      if (!(level && level->code) && !it->second.number) {
        fail(key, "level '" + it->second.label + "' has no number",
             "a numeric level or a code under factors." + f.name + ".levels");
      }
      const std::optional<double> seed = it->second.number;
      if (f.key == kSeedKey && (!seed || (level && level->value) || *seed < 0 ||
                                *seed > double(kMaxSeed) || std::floor(*seed) != *seed)) {
        fail(key, "level '" + it->second.label + "' is not a seed",
             fmt::format("the seed itself, an integer in [0, {}] (no value under levels)",
                         kMaxSeed));
      }
    }
  }
}

StudyPlan readPlan(TomlReader& root, const std::string& dir) {
  const std::string& file = root.file();
  StudyPlan plan;
  plan.file = file;
  {
    TomlReader study = root.section("study");
    plan.baseScenario = scenarioPath(study, "base", dir);
    plan.replicates = static_cast<int>(study.integer("replicates", IntRange::closed(1, 1000), 3));
    plan.seed = study.integer("seed", IntRange::closed(0, kMaxSeed), 1);
    plan.seeds = study.choice("seeds", {"specimen", "replicate"}, "specimen") == "replicate"
                     ? SeedRule::perReplicate
                     : SeedRule::perSpecimen;
    plan.layers = static_cast<int>(study.integer("layers", IntRange::closed(1, 1000), 10));
    plan.regions = static_cast<int>(study.integer("regions", IntRange::closed(1, 1000), 6));
    plan.set = overrides(study, "set");
    plan.takeAt = study.choice("take", {"air_voids", "end"}, "air_voids") == "end"
                      ? TakeAt::end
                      : TakeAt::targetAirVoids;
    plan.targetAirVoids_pct =
        study.number("target_air_voids_pct", Range::open(-100.0, 100.0), plan.targetAirVoids_pct);
    plan.voids = study.choice("air_voids", {"mix", "skeleton"}, "mix") == "skeleton"
                     ? VoidsBasis::skeleton
                     : VoidsBasis::mix;
    study.finish();
  }
  if (root.has("factors")) {
    TomlReader factors = root.section("factors");
    for (const std::string& name : factors.keys()) {
      TomlReader factor = factors.section(input::keyPart(name));
      plan.factors.push_back(readFactor(name, factor, dir));
    }
    factors.finish();
  }
  const bool hasRuns = root.has("run"), hasGrid = root.has("grid");
  if (hasRuns == hasGrid)
    root.fail(hasRuns ? "run" : "grid", "give either [[run]] rows or a [grid]",
              "one of [[run]], [grid]");
  if (hasRuns) {
    const toml::array* runs = root.array("run");
    if (runs->empty()) root.fail("run", "not an array of tables", "[[run]] rows");
    readRows(plan, *runs, root);
  } else {
    TomlReader grid = root.section("grid");
    expandGrid(plan, grid);
    grid.finish();
  }
  checkRows(plan);
  if (root.has("correlation")) readCorrelations(plan, *root.array("correlation"), root, file);
  root.finish();
  return plan;
}

}  // namespace

StudyPlan parseStudyPlan(const std::string& text, const std::string& file, const std::string& dir) {
  TomlReader root = TomlReader::fromString(text, file);
  return readPlan(root, dir);
}

StudyPlan readStudyPlan(const std::string& path) {
  TomlReader root = TomlReader::fromFile(path);
  return readPlan(root, fs::path(path).parent_path().string());
}

std::vector<std::string> baseScenarios(const StudyPlan& plan) {
  std::set<std::string> others;
  for (const auto& f : plan.factors) {
    for (const auto& [label, level] : f.levels) {
      if (!level.base.empty() && level.base != plan.baseScenario) others.insert(level.base);
    }
  }
  std::vector<std::string> out{plan.baseScenario};
  out.insert(out.end(), others.begin(), others.end());
  return out;
}

std::vector<SpecimenSpec> expandSpecimens(const StudyPlan& plan) {
  std::vector<SpecimenSpec> specimens;
  for (const auto& row : plan.rows) {
    for (int r = 1; r <= plan.replicates; ++r) {
      SpecimenSpec s;
      s.number = specimens.size();
      s.name = row.id + "-" + std::to_string(r);
      s.row = &row;
      s.replicate = r;
      s.seed = plan.seeds == SeedRule::perReplicate
                   ? plan.seed + (r - 1)
                   : plan.seed + static_cast<std::int64_t>(s.number);
      s.overrides = plan.set;
      s.baseScenario = plan.baseScenario;
      for (const auto& f : plan.factors) {
        const LevelValue& v = row.levels.at(f.name);
        const FactorLevel* level = f.levels.empty() ? nullptr : &f.levels.at(v.label);
        if (f.key == kSeedKey) {
          s.seed = static_cast<std::int64_t>(*v.number) + (r - 1);  // a packing factor
        } else if (!f.key.empty()) {
          s.overrides.push_back(f.key + "=" +
                                (level && level->value ? *level->value : tomlText(v)));
        }
        if (level) s.overrides.insert(s.overrides.end(), level->set.begin(), level->set.end());
        if (level && !level->base.empty()) s.baseScenario = level->base;
        s.codes[f.name] = level && level->code ? *level->code : *v.number;
      }
      s.overrides.push_back("scenario.seed=" + std::to_string(s.seed));
      specimens.push_back(s);
    }
  }
  return specimens;
}

}  // namespace hmadem::study
