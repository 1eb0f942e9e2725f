#include "hmadem/report/json_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace hmadem::report {

std::optional<double> numberAt(const nlohmann::json& object, const std::string& key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return std::nullopt;
  return object[key].get<double>();
}

std::string formatNumber(std::optional<double> value, int digits) {
  if (!value) return "–";
  if (!std::isfinite(*value)) return fmt::format("{}", *value);
  if (*value == std::round(*value) && std::abs(*value) < 1e9) return fmt::format("{:.0f}", *value);
  return fmt::format("{:.{}g}", *value, digits);
}

std::string formatValue(const nlohmann::json& value) {
  if (value.is_number()) return formatNumber(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_null()) return "–";
  if (value.is_array()) {
    std::string text;
    for (const auto& item : value) text += (text.empty() ? "" : ", ") + formatValue(item);
    return text;
  }
  return value.dump();
}

std::vector<std::pair<std::string, std::string>> flatten(const nlohmann::json& object,
                                                         const std::string& prefix) {
  std::vector<std::pair<std::string, std::string>> rows;
  if (!object.is_object()) return rows;
  for (const auto& [key, value] : object.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      auto inner = flatten(value, name);
      rows.insert(rows.end(), inner.begin(), inner.end());
    } else {
      rows.emplace_back(name, formatValue(value));
    }
  }
  return rows;
}

}  // namespace hmadem::report
