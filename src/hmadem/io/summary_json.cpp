#include "hmadem/io/summary_json.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "hmadem/core/error.hpp"

namespace hmadem::io {

void writeJsonFile(const std::string& path, const nlohmann::json& value) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temp + ": " + std::strerror(errno));
    // `replace` keeps a summary with an odd string from aborting the end of a long run.
    out << value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temp + ": " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temp + " to " + path + ": " + ec.message());
}

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, "", std::nullopt, "a readable JSON file"}, "cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError({path, "", std::nullopt, "valid JSON"}, e.what());
  }
}

}  // namespace hmadem::io
