#include "hmadem/io/run_warnings.hpp"

#include <fmt/format.h>

namespace hmadem::io {

bool RunWarnings::add(std::string_view kind, std::string_view key, std::string_view message) {
  for (Kind& k : kinds_) {
    if (k.kind == kind) {
      ++k.count;
      return false;
    }
  }
  kinds_.push_back({std::string(kind), std::string(key), std::string(message), 1});
  return true;
}

int RunWarnings::count() const {
  int total = 0;
  for (const Kind& k : kinds_) total += k.count;
  return total;
}

int RunWarnings::count(std::string_view kind) const {
  for (const Kind& k : kinds_) {
    if (k.kind == kind) return k.count;
  }
  return 0;
}

nlohmann::json RunWarnings::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Kind& k : kinds_) {
    list.push_back({{"kind", k.kind}, {"key", k.key}, {"count", k.count}, {"first", k.first}});
  }
  return {{"count", count()}, {"kinds", list}};
}

std::string RunWarnings::summaryLine() const {
  const int total = count();
  if (total == 0) return "no warnings";
  std::string line = fmt::format("{} warning{}:", total, total == 1 ? "" : "s");
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    const Kind& k = kinds_[i];
    line += fmt::format("{} {} x{} (change {})", i == 0 ? "" : ",", k.kind, k.count, k.key);
  }
  return line;
}

}  // namespace hmadem::io
