#pragma once
// Errors as values with context (STYLE.md habit 12). An InputError names where the bad value
// came from (file, line, key) and what was expected, so the command line can print one clear
// line and exit with code 2 before any long work starts.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace hmadem {

struct InputErrorContext {
  std::string file;         // scenario or data file; empty for command-line values
  std::string key;          // dotted key such as "mold.diameter_mm", or a CSV column
  std::optional<int> line;  // 1-based line in the file, when known
  std::string expected;     // the accepted range or form, e.g. "> 0" or "one of: box, cylinder"
};

class InputError : public std::runtime_error {
 public:
  InputError(InputErrorContext context, const std::string& problem)
      : std::runtime_error(format(context, problem)), context_(std::move(context)) {}
  explicit InputError(const std::string& problem) : std::runtime_error(problem) {}

  const InputErrorContext& context() const { return context_; }

 private:
  static std::string format(const InputErrorContext& c, const std::string& problem) {
    std::string where = c.file;
    if (c.line) where += (where.empty() ? "line " : ":") + std::to_string(*c.line);
    std::string text = where.empty() ? std::string() : where + ": ";
    if (!c.key.empty()) text += "'" + c.key + "': ";
    text += problem;
    if (!c.expected.empty()) text += " (expected " + c.expected + ")";
    return text;
  }
  InputErrorContext context_;
};

// A run that went unstable (NaN, escaping particles, energy blow-up): stops the run, keeps files.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hmadem
