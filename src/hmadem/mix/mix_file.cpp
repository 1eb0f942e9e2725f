#include "hmadem/mix/mix_file.hpp"

#include <cmath>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "hmadem/core/error.hpp"
#include "hmadem/mix/bailey.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {

namespace {

std::optional<int> lineOf(const toml::node* node) {
  if (node == nullptr || node->source().begin.line == 0) return std::nullopt;
  return static_cast<int>(node->source().begin.line);
}

// Where the table came from; builds the InputErrors.
struct Source {
  std::string file;
  std::string prefix;  // "" or ending in '.'

  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& problem,
                         const std::string& expected) const {
    throw InputError(InputErrorContext{file, prefix + key, lineOf(node), expected}, problem);
  }
};

std::string joined(std::initializer_list<std::string_view> names) {
  std::string text;
  for (std::string_view n : names) text += (text.empty() ? "" : ", ") + std::string(n);
  return text;
}

// Rejects any key of `table` not in `allowed` (a typo must not fall back to a default).
void checkKeys(const toml::table& table, const std::string& section,
               std::initializer_list<std::string_view> allowed, const Source& src) {
  for (const auto& [key, node] : table) {
    bool known = false;
    for (std::string_view a : allowed) known = known || key.str() == a;
    if (!known)
      src.fail(section + std::string(key.str()), &node, "unknown key",
               "one of: " + joined(allowed));
  }
}

// G_mm and G_se agree when G_se gives G_mm to this (reports round G_mm to three decimals).
constexpr double kGravityTolerance = 0.003;

struct Bounds {
  double min, max;
  bool minInclusive, maxInclusive;
  std::string describe() const {
    return std::string("in ") + (minInclusive ? "[" : "(") + fmtNumber(min) + ", " +
           fmtNumber(max) + (maxInclusive ? "]" : ")");
  }
  bool contains(double v) const {
    return std::isfinite(v) && (minInclusive ? v >= min : v > min) &&
           (maxInclusive ? v <= max : v < max);
  }
  static std::string fmtNumber(double v) {
    std::string s = std::to_string(v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
};

double toNumber(const toml::node& node, const std::string& key, const Bounds& bounds,
                const Source& src) {
  const std::optional<double> v = node.value<double>();  // integers convert too
  if (!v || !(node.is_floating_point() || node.is_integer()))
    src.fail(key, &node, "must be a number", bounds.describe());
  if (!bounds.contains(*v))
    src.fail(key, &node, "value " + Bounds::fmtNumber(*v) + " out of range", bounds.describe());
  return *v;
}

std::optional<double> optionalNumber(const toml::table& t, const std::string& section,
                                     std::string_view key, const Bounds& bounds,
                                     const Source& src) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return std::nullopt;
  return toNumber(*node, section + std::string(key), bounds, src);
}

double requiredNumber(const toml::table& t, const std::string& section, std::string_view key,
                      const Bounds& bounds, const Source& src) {
  const auto v = optionalNumber(t, section, key, bounds, src);
  if (!v) src.fail(section + std::string(key), &t, "missing key", bounds.describe());
  return *v;
}

// An array of numbers, each in bounds; also returns the element nodes for later messages.
std::vector<double> requiredNumbers(const toml::table& t, const std::string& section,
                                    std::string_view key, const Bounds& bounds, const Source& src,
                                    std::vector<const toml::node*>& nodes) {
  const std::string name = section + std::string(key);
  const toml::node* node = t.get(key);
  if (node == nullptr) src.fail(name, &t, "missing key", "an array of numbers");
  const toml::array* array = node->as_array();
  if (array == nullptr) src.fail(name, node, "must be an array of numbers", bounds.describe());
  std::vector<double> values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    values.push_back(toNumber(element, name + "[" + std::to_string(i) + "]", bounds, src));
    nodes.push_back(&element);
  }
  return values;
}

const toml::table* subTable(const toml::table& t, std::string_view key, const Source& src,
                            bool required) {
  const toml::node* node = t.get(key);
  if (node == nullptr) {
    if (required)
      src.fail(std::string(key), &t, "missing table",
               "a [" + src.prefix + std::string(key) + "] table");
    return nullptr;
  }
  if (!node->is_table()) src.fail(std::string(key), node, "must be a table", "a table");
  return node->as_table();
}

Gradation readGradation(const toml::table& t, const Source& src, std::vector<std::string>& notes) {
  checkKeys(t, "gradation.", {"sieves_mm", "passing_pct", "target_ca_ratio"}, src);
  std::vector<const toml::node*> sieveNodes, passingNodes;
  auto sieves =
      requiredNumbers(t, "gradation.", "sieves_mm", {0, 200, false, true}, src, sieveNodes);
  auto passing =
      requiredNumbers(t, "gradation.", "passing_pct", {0, 100, true, true}, src, passingNodes);
  std::size_t added = 0;  // sieves put in front of the file's own (completeLargestSieve)
  if (sieves.size() == passing.size()) {
    if (auto note = completeLargestSieve(sieves, passing)) {
      notes.push_back(std::move(*note));
      added = 1;
    }
  }
  if (const auto bad = checkGradation(sieves, passing)) {
    const auto& nodes = bad->key == "sieves_mm" ? sieveNodes : passingNodes;
    // An added sieve has no line of its own: its problems are the file's first entry's.
    const std::size_t index = bad->index >= added ? bad->index - added : 0;
    const toml::node* at = index < nodes.size() ? nodes[index] : t.get(bad->key);
    src.fail("gradation." + bad->key + "[" + std::to_string(index) + "]", at, bad->problem,
             bad->expected);
  }
  Gradation gradation(std::move(sieves), std::move(passing));
  if (const auto target =
          optionalNumber(t, "gradation.", "target_ca_ratio", {0, 10, true, true}, src)) {
    try {
      gradation = gradationForCaRatio(gradation, *target);
    } catch (const InputError& e) {
      src.fail("gradation.target_ca_ratio", t.get("target_ca_ratio"), "CA ratio cannot be reached",
               e.context().expected);
    }
  }
  return gradation;
}

SpecimenTarget readSpecimen(const toml::table& t, double maxSize_mm, const Source& src) {
  SpecimenTarget s;
  const toml::node* shapeNode = t.get("shape");
  std::string shape = "cylinder";
  if (shapeNode != nullptr) {
    const auto text = shapeNode->value<std::string>();
    if (!text || (*text != "cylinder" && *text != "box"))
      src.fail("specimen.shape", shapeNode, "unknown mold shape", "one of: cylinder, box");
    shape = *text;
  }
  const Bounds size{0, 2000, false, true};
  if (shape == "cylinder") {
    checkKeys(t, "specimen.", {"shape", "diameter_mm", "mass_g", "height_mm", "air_voids_pct"},
              src);
    s.shape = SpecimenShape::Cylinder;
    s.diameter_m = 1e-3 * optionalNumber(t, "specimen.", "diameter_mm", size, src).value_or(150.0);
  } else {
    checkKeys(t, "specimen.",
              {"shape", "length_mm", "width_mm", "mass_g", "height_mm", "air_voids_pct"}, src);
    s.shape = SpecimenShape::Box;
    s.length_m = 1e-3 * requiredNumber(t, "specimen.", "length_mm", size, src);
    s.width_m = 1e-3 * requiredNumber(t, "specimen.", "width_mm", size, src);
  }
  const std::string widthKey = shape == "cylinder"       ? "diameter_mm"
                               : s.width_m <= s.length_m ? "width_mm"
                                                         : "length_mm";
  if (1e3 * moldWidth_m(s) <= maxSize_mm)
    src.fail("specimen." + widthKey, t.get(widthKey) ? t.get(widthKey) : &t,
             "mold too small for the largest particle (" + Bounds::fmtNumber(maxSize_mm) + " mm)",
             "> " + Bounds::fmtNumber(maxSize_mm) + " mm");
  const auto mass = optionalNumber(t, "specimen.", "mass_g", {0, 1e6, false, true}, src);
  const auto height = optionalNumber(t, "specimen.", "height_mm", size, src);
  const auto voids = optionalNumber(t, "specimen.", "air_voids_pct", {0, 30, true, false}, src);
  if (mass.has_value() == height.has_value())
    src.fail(mass ? "specimen.height_mm" : "specimen.mass_g", mass ? t.get("height_mm") : &t,
             mass ? "give either mass_g or height_mm, not both" : "no specimen target",
             "mass_g, or height_mm with air_voids_pct");
  if (mass && voids)
    src.fail("specimen.air_voids_pct", t.get("air_voids_pct"),
             "air voids go with height_mm, not mass_g", "height_mm with air_voids_pct");
  if (height && !voids)
    src.fail("specimen.air_voids_pct", &t, "missing key (needed with height_mm)", "in [0, 30)");
  if (mass) s.mass_kg = 1e-3 * *mass;
  if (height) s.height_m = 1e-3 * *height;
  if (voids) s.airVoids_pct = *voids;
  return s;
}

// G_sb, G_se and G_mm as mix design reports give them: G_sb with or without G_mm (and G_se), or,
// where G_sb is unknown, G_se or G_mm; then G_sb is taken equal to G_se (no absorbed binder).
// Returns the note to report when G_sb had to be assumed, empty otherwise.
std::string readSpecificGravities(const toml::table& table, MixDesign& d, const Source& src) {
  const Bounds gravity{1.0, 5.0, false, true};
  const auto gsb = optionalNumber(table, "", "gsb", gravity, src);
  d.gse = optionalNumber(table, "", "gse", gravity, src);
  d.gmm = optionalNumber(table, "", "gmm", gravity, src);
  const double ps = 100.0 - d.binderContent_pct, pb = d.binderContent_pct;
  if (d.gmm && 100.0 / *d.gmm <= pb / d.gb)
    src.fail("gmm", table.get("gmm"), "G_mm too high for the binder content and G_b",
             "< " + Bounds::fmtNumber(100.0 * d.gb / pb));
  if (d.gse && d.gmm) {
    const double gmmFromGse = 100.0 / (ps / *d.gse + pb / d.gb);
    if (std::abs(gmmFromGse - *d.gmm) > kGravityTolerance)
      src.fail("gmm", table.get("gmm"),
               "gmm " + Bounds::fmtNumber(*d.gmm) + " and gse " + Bounds::fmtNumber(*d.gse) +
                   " disagree: G_se " + Bounds::fmtNumber(*d.gse) + " gives G_mm " +
                   Bounds::fmtNumber(std::round(gmmFromGse * 1e4) / 1e4) + " at P_b " +
                   Bounds::fmtNumber(pb) + " % and G_b " + Bounds::fmtNumber(d.gb),
               "G_mm within " + Bounds::fmtNumber(kGravityTolerance) +
                   " of 100/(P_s/G_se + P_b/G_b), or only one of gse and gmm");
  }
  if (gsb) {
    d.gsb = *gsb;
    return {};
  }
  if (!d.gse && !d.gmm)
    src.fail("gsb", &table, "missing key",
             "gsb in (1, 5]; where G_sb is unknown, gse or gmm (then no absorption is assumed)");
  d.gsbKnown = false;
  if (!d.gse) d.gse = ps / (100.0 / *d.gmm - pb / d.gb);
  d.gsb = *d.gse;
  return "G_sb not given: the aggregate's bulk specific gravity is taken equal to G_se " +
         Bounds::fmtNumber(std::round(*d.gse * 1e4) / 1e4) +
         " (no absorbed binder), which sets the particles' volume; VMA, VFA, the absorbed and "
         "effective binder and the dust proportion need G_sb and are not computed (add gsb)";
}

}  // namespace

Mix parseMix(const toml::table& table, const std::string& file, const std::string& prefix) {
  Source src{file, prefix.empty() || prefix.back() == '.' ? prefix : prefix + "."};
  checkKeys(table, "",
            {"name", "binder_content_pct", "gsb", "gse", "gb", "gmm", "cutoff_mm",
             "particle_density_kg_m3", "gradation", "specimen"},
            src);
  Mix mix;
  if (const toml::node* name = table.get("name")) {
    if (!name->is_string()) src.fail("name", name, "must be a string", "a quoted name");
    mix.name = *name->value<std::string>();
  }
  MixDesign& d = mix.design;
  d.gradation = readGradation(*subTable(table, "gradation", src, true), src, mix.notes);
  d.binderContent_pct = requiredNumber(table, "", "binder_content_pct", {0, 15, true, true}, src);
  if (d.binderContent_pct > 0.0 && d.binderContent_pct < 1.0)
    src.fail("binder_content_pct", table.get("binder_content_pct"),
             "value " + Bounds::fmtNumber(d.binderContent_pct) +
                 " looks like a fraction: binder_content_pct is in percent of the mix mass "
                 "(write " +
                 Bounds::fmtNumber(100.0 * d.binderContent_pct) + ")",
             "in [1, 15] % (hot-mix asphalt has 3 to 10 %)");
  d.gb = requiredNumber(table, "", "gb", {0.8, 1.5, true, true}, src);
  if (std::string note = readSpecificGravities(table, d, src); !note.empty())
    mix.notes.push_back(std::move(note));
  const Gradation& g = d.gradation;
  const std::string inside = "in [" + Bounds::fmtNumber(g.smallestSieve_mm()) + ", " +
                             Bounds::fmtNumber(g.maximumSize_mm()) + ") mm (inside the gradation)";
  d.cutoff_mm = requiredNumber(table, "", "cutoff_mm", {0, 200, false, true}, src);
  if (d.cutoff_mm < g.smallestSieve_mm() * (1.0 - 1e-9) || d.cutoff_mm >= g.maximumSize_mm())
    src.fail("cutoff_mm", table.get("cutoff_mm"), "cut-off outside the gradation", inside);
  d.particleDensity_kg_m3 =
      optionalNumber(table, "", "particle_density_kg_m3", {100, 20000, true, true}, src)
          .value_or(d.gsb * kWaterDensity_kg_m3);
  try {
    specificGravities(d);  // a G_mm or G_se below the no-absorption value is rejected here
  } catch (const InputError& e) {
    const std::string& key = e.context().key;
    src.fail(key, table.get(key),
             (key == "gse" ? "G_se" : "G_mm implies G_se") + std::string(" < G_sb ") +
                 Bounds::fmtNumber(d.gsb) + " (negative absorption)",
             e.context().expected);
  }
  if (const toml::table* specimen = subTable(table, "specimen", src, false))
    mix.specimen = readSpecimen(*specimen, g.maximumSize_mm(), src);
  return mix;
}

Mix readMixFile(const std::string& path) {
  try {
    const toml::table table = toml::parse_file(path);
    return parseMix(table, path, "");
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;
    throw InputError(
        InputErrorContext{path, "",
                          line ? std::optional<int>(static_cast<int>(line)) : std::nullopt,
                          "a valid TOML file"},
        std::string(e.description()));
  }
}

}  // namespace hmadem::mix
