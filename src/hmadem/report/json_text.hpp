#pragma once
// How the report prints values read from the run's JSON files: numbers to a few significant
// digits, anything missing as "–", nested objects flattened to dotted keys.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hmadem::report {

// `object[key]` when it is a number.
std::optional<double> numberAt(const nlohmann::json& object, const std::string& key);
// A number with `digits` significant digits, or "–" when absent.
std::string formatNumber(std::optional<double> value, int digits = 4);
// Any JSON value as short text: numbers as formatNumber, strings bare, true/false, lists joined.
std::string formatValue(const nlohmann::json& value);
// Every scalar of `object`, nested objects as dotted keys ("film.thickness_um"), in key order.
std::vector<std::pair<std::string, std::string>> flatten(const nlohmann::json& object,
                                                         const std::string& prefix = "");

}  // namespace hmadem::report
