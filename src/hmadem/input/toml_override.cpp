#include "hmadem/input/toml_override.hpp"

#include <algorithm>
#include <cctype>

#include "hmadem/core/error.hpp"
#include "hmadem/input/toml_path.hpp"
#include "hmadem/input/unit_in_value.hpp"

namespace hmadem::input {
namespace {

constexpr const char* kForm =
    "section.key=value, the value a TOML number, true/false, string or array";

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

bool isBareKeyPart(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// A value that starts like a number, string, array or inline table must parse as one; anything
// else (a bare word such as `cylinder`, or a path: `mix.file=../mixes/a.toml`) is taken as a
// string. A dot starts a number only before a digit (`.5`, which TOML refuses, and so says so).
bool looksLikeTomlValue(const std::string& value) {
  const char c = value.front();
  const bool dotNumber =
      c == '.' && value.size() > 1 && std::isdigit(static_cast<unsigned char>(value[1]));
  return std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || dotNumber ||
         c == '"' || c == '\'' || c == '[' || c == '{';
}

}  // namespace

ScenarioOverride parseOverride(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) {
    throw InputError({"--set", text, std::nullopt, kForm}, "missing '='");
  }
  ScenarioOverride result;
  result.key = trim(text.substr(0, equals));
  const std::string value = trim(text.substr(equals + 1));
  const std::vector<std::string> parts = splitKey(result.key);
  if (result.key.empty() || !std::all_of(parts.begin(), parts.end(), isBareKeyPart)) {
    throw InputError({"--set", result.key, std::nullopt, kForm}, "malformed key in '" + text + "'");
  }
  if (value.empty() || value.find('\n') != std::string::npos) {
    throw InputError({"--set", result.key, std::nullopt, kForm}, "missing value");
  }
  try {
    result.holder = toml::parse("value = " + value, std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    if (const auto hint = unitInValueHint(result.key, value)) {
      throw InputError({"--set", result.key, std::nullopt, "a number"},
                       "cannot read value '" + value + "': " + *hint);
    }
    if (looksLikeTomlValue(value)) {
      throw InputError({"--set", result.key, std::nullopt, kForm},
                       "cannot read value '" + value + "': " + std::string(e.description()));
    }
    result.holder = toml::table{{"value", value}};
  }
  if (result.holder.size() != 1) {
    throw InputError({"--set", result.key, std::nullopt, kForm}, "more than one value");
  }
  return result;
}

void applyOverride(toml::table& root, ScenarioOverride&& override_) {
  const std::vector<std::string> parts = splitKey(override_.key);
  toml::table* target = &root;
  std::string path;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (i ? "." : "") + parts[i];
    toml::node* child = target->get(parts[i]);
    if (child == nullptr) {
      target = target->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
    } else if (child->is_table()) {
      target = child->as_table();
    } else {
      throw InputError({"--set", override_.key, std::nullopt, "'" + path + "' to be a table"},
                       "'" + path + "' is " + describeType(*child) + ", not a table");
    }
  }
  toml::node* value = override_.holder.get("value");
  value->visit([&](auto&& v) { target->insert_or_assign(parts.back(), std::move(v)); });
}

}  // namespace hmadem::input
