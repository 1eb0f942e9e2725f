#include "hmadem/study/study_table.hpp"

#include <fmt/core.h>

namespace hmadem::study {
namespace {

using nlohmann::json;

std::string num(const json* object, const char* key) {
  if (!object || !object->contains(key) || !(*object)[key].is_number()) return "";
  return fmt::format("{:.8g}", (*object)[key].get<double>());
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string studyCsv(const StudyPlan& plan, const std::vector<StudyRow>& rows) {
  std::string text = "specimen,row,replicate,seed";
  for (const auto& f : plan.factors) text += "," + f.name + "," + f.name + "_code";
  text +=
      ",status,particles,take_snapshot,take_cycle,take_height_mm,air_voids_pct,target_air_voids_"
      "pct,"
      "target_bracketed,hi_vertical,hi_lateral,final_air_voids_pct,final_cycle,wall_seconds";
  for (int i = 0; i < plan.layers; ++i) text += fmt::format(",vertical_pct_{}", i);
  for (int i = 0; i < plan.regions; ++i) text += fmt::format(",lateral_pct_{}", i);
  text += "\n";
  for (const auto& r : rows) {
    const SpecimenSpec& s = *r.spec;
    text += fmt::format("{},{},{},{}", s.name, s.row->id, s.replicate, s.seed);
    for (const auto& f : plan.factors) {
      text += "," + quoted(s.row->levels.at(f.name).label) + fmt::format(",{}", s.codes.at(f.name));
    }
    const json* v = r.voids ? &*r.voids : nullptr;
    const json* final =
        r.summary && r.summary->contains("final") ? &(*r.summary)["final"] : nullptr;
    const json* summary = r.summary ? &*r.summary : nullptr;
    text +=
        "," + r.status + "," + num(v, "particles") + "," + num(v, "snapshot") + "," +
        num(v, "cycle") + "," + num(v, "height_mm") + "," + num(v, "air_voids_pct") + "," +
        num(v, "target_air_voids_pct") + "," +
        (v && v->contains("target_bracketed") ? ((*v)["target_bracketed"].get<bool>() ? "1" : "0")
                                              : "") +
        "," + num(v, "hi_vertical") + "," + num(v, "hi_lateral") + "," +
        num(final, "air_voids_pct") + "," + num(final, "cycle") + "," +
        num(summary, "wall_seconds");
    const auto profile = [&](const char* key, int count) {
      for (int i = 0; i < count; ++i) {
        const bool has = v && v->contains(key) && static_cast<int>((*v)[key].size()) > i;
        text += has ? fmt::format(",{:.6g}", (*v)[key][static_cast<std::size_t>(i)].get<double>())
                    : ",";
      }
    };
    profile("vertical_pct", plan.layers);
    profile("lateral_pct", plan.regions);
    text += "\n";
  }
  return text;
}

}  // namespace hmadem::study
