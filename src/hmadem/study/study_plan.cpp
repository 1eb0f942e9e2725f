#include "hmadem/study/study_plan.hpp"

#include <fmt/core.h>

#include <toml++/toml.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hmadem/core/error.hpp"
#include "hmadem/io/scenario_override.hpp"

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;

// Errors name the plan file, the dotted key and the line of the offending node.
struct PlanSource {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& problem,
                         const std::string& expected) const {
    std::optional<int> line;
    if (node && node->source().begin.line > 0) line = static_cast<int>(node->source().begin.line);
    throw InputError({file, key, line, expected}, problem);
  }
};

void checkKeys(const toml::table& table, const std::string& prefix,
               const std::set<std::string>& allowed, const PlanSource& src) {
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      src.fail(prefix + key, &node, "unknown key", "one of: " + list);
    }
  }
}

const toml::table& requireTable(const toml::node* node, const std::string& key,
                                const PlanSource& src) {
  if (!node || !node->is_table()) src.fail(key, node, node ? "not a table" : "missing", "a table");
  return *node->as_table();
}

std::string requireString(const toml::node& node, const std::string& key, const PlanSource& src) {
  if (!node.is_string()) src.fail(key, &node, "not a string", "a string");
  return node.as_string()->get();
}

double requireNumber(const toml::node& node, const std::string& key, const PlanSource& src) {
  if (auto v = node.value<double>()) return *v;
  src.fail(key, &node, "not a number", "a number");
}

std::vector<std::string> stringList(const toml::node& node, const std::string& key,
                                    const PlanSource& src) {
  const toml::array* array = node.as_array();
  if (!array) src.fail(key, &node, "not an array", "an array of strings");
  std::vector<std::string> out;
  for (const auto& item : *array) out.push_back(requireString(item, key, src));
  return out;
}

// A row or grid level (a number or a string) and a row id (an integer or a string).
LevelValue levelValue(const toml::node& node, const std::string& key, const PlanSource& src) {
  LevelValue v;
  if (node.is_string()) {
    v.label = node.as_string()->get();
  } else if (auto number = node.value<double>();
             number && (node.is_integer() || node.is_floating_point())) {
    v.number = *number;
    v.label = fmt::format("{}", *number);
  } else {
    src.fail(key, &node, "not a number or string", "a number or a string");
  }
  if (v.label.empty()) src.fail(key, &node, "empty", "a non-empty level");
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

void checkOverride(const std::string& text, const std::string& key, const toml::node* node,
                   const PlanSource& src) {
  try {
    io::parseOverride(text);
  } catch (const InputError& e) {
    src.fail(key, node, e.what(), "section.key=value as for hmadem run --set");
  }
}

Factor readFactor(const std::string& name, const toml::table& t, const std::string& dir,
                  const PlanSource& src) {
  const std::string prefix = "factors." + name + ".";
  checkKeys(t, prefix, {"key", "levels"}, src);
  Factor f;
  f.name = name;
  if (const auto* key = t.get("key")) f.key = requireString(*key, prefix + "key", src);
  if (const auto* levels = t.get("levels")) {
    for (const auto& [label, node] : requireTable(levels, prefix + "levels", src)) {
      const std::string lkey = prefix + "levels." + std::string(label.str());
      const toml::table& lt = requireTable(&node, lkey, src);
      checkKeys(lt, lkey + ".", {"code", "value", "set", "base"}, src);
      FactorLevel level;
      if (const auto* code = lt.get("code")) level.code = requireNumber(*code, lkey + ".code", src);
      if (const auto* value = lt.get("value")) {
        level.value = tomlText(levelValue(*value, lkey + ".value", src));
        if (f.key.empty())
          src.fail(lkey + ".value", value, "value without a factor key", prefix + "key");
      }
      if (const auto* set = lt.get("set")) {
        level.set = stringList(*set, lkey + ".set", src);
        for (const auto& s : level.set) checkOverride(s, lkey + ".set", set, src);
      }
      if (const auto* base = lt.get("base")) {
        const fs::path path = fs::path(dir) / requireString(*base, lkey + ".base", src);
        if (!fs::is_regular_file(path)) {
          src.fail(lkey + ".base", base, "no such file: " + path.string(),
                   "a scenario file relative to the plan");
        }
        level.base = fs::absolute(path).lexically_normal().string();
      }
      f.levels.emplace(std::string(label.str()), level);
    }
  }
  return f;
}

const Factor* findFactor(const StudyPlan& plan, const std::string& name) {
  for (const auto& f : plan.factors)
    if (f.name == name) return &f;
  return nullptr;
}

void readRows(StudyPlan& plan, const toml::array& runs, const PlanSource& src) {
  std::set<std::string> ids;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string prefix = fmt::format("run[{}]", i + 1);
    const toml::table& t = requireTable(runs.get(i), prefix, src);
    PlanRow row;
    row.id = std::to_string(i + 1);
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (key == "id") {
        row.id = levelValue(node, prefix + ".id", src).label;
        continue;
      }
      if (!findFactor(plan, key)) {
        src.fail(prefix + "." + key, &node, "not a factor", "a factor declared under [factors]");
      }
      row.levels[key] = levelValue(node, prefix + "." + key, src);
    }
    if (!ids.insert(row.id).second)
      src.fail(prefix + ".id", &t, "duplicate row id " + row.id, "unique ids");
    plan.rows.push_back(row);
  }
}

// A full factorial over the [grid] arrays, the first factor outermost.
void expandGrid(StudyPlan& plan, const toml::table& grid, const PlanSource& src) {
  std::vector<std::pair<std::string, std::vector<LevelValue>>> axes;
  for (const auto& [k, node] : grid) {
    const std::string key = "grid." + std::string(k.str());
    if (!findFactor(plan, std::string(k.str()))) {
      src.fail(key, &node, "not a factor", "a factor declared under [factors]");
    }
    const toml::array* array = node.as_array();
    if (!array || array->empty())
      src.fail(key, &node, "not a non-empty array", "an array of levels");
    std::vector<LevelValue> values;
    for (const auto& item : *array) values.push_back(levelValue(item, key, src));
    axes.emplace_back(std::string(k.str()), values);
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

void readCorrelations(StudyPlan& plan, const toml::array& groups, const PlanSource& src) {
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string prefix = fmt::format("correlation[{}]", i + 1);
    const toml::table& t = requireTable(groups.get(i), prefix, src);
    checkKeys(t, prefix + ".", {"name", "factor", "rows"}, src);
    CorrelationGroup g;
    const toml::node* factor = t.get("factor");
    if (!factor) src.fail(prefix + ".factor", &t, "missing", "a factor name");
    g.factor = requireString(*factor, prefix + ".factor", src);
    if (!findFactor(plan, g.factor))
      src.fail(prefix + ".factor", factor, "not a factor", "a factor declared under [factors]");
    g.name = t.get("name") ? requireString(*t.get("name"), prefix + ".name", src) : g.factor;
    if (const auto* rows = t.get("rows")) {
      const toml::array* array = rows->as_array();
      if (!array || array->size() < 2)
        src.fail(prefix + ".rows", rows, "fewer than two rows", "an array of row ids");
      for (const auto& item : *array) {
        const std::string id = levelValue(item, prefix + ".rows", src).label;
        const bool known = std::any_of(plan.rows.begin(), plan.rows.end(),
                                       [&](const PlanRow& r) { return r.id == id; });
        if (!known) src.fail(prefix + ".rows", &item, "no row " + id, "ids of [[run]] rows");
        g.rows.push_back(id);
      }
    }
    plan.correlations.push_back(g);
  }
}

// Every row names every factor, and every level resolves to its overrides and a code.
void checkRows(const StudyPlan& plan, const PlanSource& src) {
  for (const auto& row : plan.rows) {
    for (const auto& f : plan.factors) {
      const std::string key = "run " + row.id + "." + f.name;
      const auto it = row.levels.find(f.name);
      if (it == row.levels.end())
        src.fail(key, nullptr, "missing level", "every factor in every row");
      if (!f.levels.empty() && !f.levels.count(it->second.label)) {
        std::string list;
        for (const auto& [label, level] : f.levels) list += (list.empty() ? "" : ", ") + label;
        src.fail(key, nullptr, "unknown level '" + it->second.label + "'", "one of: " + list);
      }
      const FactorLevel* level = f.levels.empty() ? nullptr : &f.levels.at(it->second.label);
      if (!(level && level->code) && !it->second.number) {
        src.fail(key, nullptr, "level '" + it->second.label + "' has no number",
                 "a numeric level or a code under factors." + f.name + ".levels");
      }
      if (f.key.empty() && !(level && !level->set.empty())) {
        src.fail("factors." + f.name, nullptr, "the factor changes nothing",
                 "a key, or levels with set");
      }
    }
  }
}

}  // namespace

StudyPlan parseStudyPlan(const std::string& text, const std::string& file, const std::string& dir) {
  const PlanSource src{file};
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError({file, "", static_cast<int>(e.source().begin.line), "a TOML file"},
                     std::string(e.description()));
  }
  checkKeys(root, "", {"study", "factors", "run", "grid", "correlation"}, src);
  StudyPlan plan;
  plan.file = file;
  const toml::table& study = requireTable(root.get("study"), "study", src);
  checkKeys(study, "study.",
            {"base", "replicates", "seed", "set", "take", "target_air_voids_pct", "air_voids",
             "layers", "regions"},
            src);
  const toml::node* base = study.get("base");
  if (!base) src.fail("study.base", &study, "missing", "the base scenario file");
  const fs::path basePath = fs::path(dir) / requireString(*base, "study.base", src);
  if (!fs::is_regular_file(basePath))
    src.fail("study.base", base, "no such file: " + basePath.string(),
             "a scenario file relative to the plan");
  plan.baseScenario = fs::absolute(basePath).lexically_normal().string();
  const auto integer = [&](const char* key, std::int64_t lo, std::int64_t hi, std::int64_t def) {
    const toml::node* node = study.get(key);
    if (!node) return def;
    const auto v = node->value_exact<std::int64_t>();
    if (!v || *v < lo || *v > hi)
      src.fail(std::string("study.") + key, node, "out of range",
               fmt::format("an integer in [{}, {}]", lo, hi));
    return *v;
  };
  plan.replicates = static_cast<int>(integer("replicates", 1, 1000, 3));
  plan.seed = integer("seed", 0, std::int64_t{1} << 53, 1);
  plan.layers = static_cast<int>(integer("layers", 1, 1000, 10));
  plan.regions = static_cast<int>(integer("regions", 1, 1000, 6));
  if (const auto* set = study.get("set")) {
    plan.set = stringList(*set, "study.set", src);
    for (const auto& s : plan.set) checkOverride(s, "study.set", set, src);
  }
  if (const auto* take = study.get("take")) {
    const std::string t = requireString(*take, "study.take", src);
    if (t != "air_voids" && t != "end")
      src.fail("study.take", take, "is '" + t + "'", "\"air_voids\" or \"end\"");
    plan.takeAt = t == "end" ? TakeAt::end : TakeAt::targetAirVoids;
  }
  if (const auto* target = study.get("target_air_voids_pct")) {
    plan.targetAirVoids_pct = requireNumber(*target, "study.target_air_voids_pct", src);
    if (!(plan.targetAirVoids_pct > -100.0 && plan.targetAirVoids_pct < 100.0))
      src.fail("study.target_air_voids_pct", target, "out of range", "(-100, 100)");
  }
  if (const auto* voids = study.get("air_voids")) {
    const std::string v = requireString(*voids, "study.air_voids", src);
    if (v != "mix" && v != "skeleton")
      src.fail("study.air_voids", voids, "is '" + v + "'", "\"mix\" or \"skeleton\"");
    plan.voids = v == "skeleton" ? VoidsBasis::skeleton : VoidsBasis::mix;
  }
  if (const auto* factors = root.get("factors")) {
    for (const auto& [name, node] : requireTable(factors, "factors", src)) {
      plan.factors.push_back(
          readFactor(std::string(name.str()),
                     requireTable(&node, "factors." + std::string(name.str()), src), dir, src));
    }
  }
  const toml::node* runs = root.get("run");
  const toml::node* grid = root.get("grid");
  if ((runs != nullptr) == (grid != nullptr))
    src.fail("run", runs ? runs : grid, "give either [[run]] rows or a [grid]",
             "one of [[run]], [grid]");
  if (runs) {
    if (!runs->is_array() || runs->as_array()->empty())
      src.fail("run", runs, "not an array of tables", "[[run]] rows");
    readRows(plan, *runs->as_array(), src);
  } else {
    expandGrid(plan, requireTable(grid, "grid", src), src);
  }
  checkRows(plan, src);
  if (const auto* groups = root.get("correlation")) {
    if (!groups->is_array())
      src.fail("correlation", groups, "not an array of tables", "[[correlation]] tables");
    readCorrelations(plan, *groups->as_array(), src);
  }
  return plan;
}

StudyPlan readStudyPlan(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, "", std::nullopt, "a readable plan file"}, "cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return parseStudyPlan(text.str(), path, fs::path(path).parent_path().string());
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
      s.seed = plan.seed + static_cast<std::int64_t>(s.number);
      s.overrides = plan.set;
      s.baseScenario = plan.baseScenario;
      for (const auto& f : plan.factors) {
        const LevelValue& v = row.levels.at(f.name);
        const FactorLevel* level = f.levels.empty() ? nullptr : &f.levels.at(v.label);
        if (!f.key.empty()) {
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
