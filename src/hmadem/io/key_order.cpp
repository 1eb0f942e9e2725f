#include "hmadem/io/key_order.hpp"

#include <fmt/format.h>

namespace hmadem::io {

void requireOrder(const ScenarioReader& reader, const std::string& lowKey, double low,
                  const std::string& highKey, double high) {
  if (low <= high) return;
  const bool blameHigh =
      reader.context(highKey, "").file == "--set" && reader.context(lowKey, "").file != "--set";
  const std::string& key = blameHigh ? highKey : lowKey;
  // "sgc.n_ini" → "n_ini": the section is the same for both.
  const auto shortName = [](const std::string& k) { return k.substr(k.rfind('.') + 1); };
  throw InputError(
      reader.context(key, fmt::format("{} <= {}", shortName(lowKey), shortName(highKey))),
      fmt::format("{} {:g} must not exceed {} {:g}", shortName(lowKey), low, shortName(highKey),
                  high));
}

}  // namespace hmadem::io
