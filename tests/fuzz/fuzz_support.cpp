#include "fuzz_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace hmadem::fuzz {

namespace fs = std::filesystem;

const std::string& workspace() {
  static const std::string dir = [] {
    const fs::path root = fs::temp_directory_path() / ("hmadem-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(fs::path(HMADEM_SOURCE_DIR) / "examples", root, fs::copy_options::recursive);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("hmadem-fuzz-" + std::to_string(::getpid())), ec);
    });
    return root.string();
  }();
  return dir;
}

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = (fs::path(workspace()) / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace hmadem::fuzz
