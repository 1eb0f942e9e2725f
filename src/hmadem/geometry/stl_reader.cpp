#include "hmadem/geometry/stl_reader.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hmadem/core/error.hpp"

namespace hmadem {
namespace {

using Facets = std::vector<std::array<Vec3, 3>>;

[[noreturn]] void fail(const std::filesystem::path& file, std::optional<int> line,
                       const std::string& expected, const std::string& problem) {
  throw InputError({file.string(), "", line, expected}, problem);
}

// Whitespace-separated words with the line each starts on, for messages that point at the text.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}
  std::optional<std::string_view> next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

Facets parseAscii(std::string_view text, const std::filesystem::path& file) {
  Words words(text);
  words.next();  // "solid"
  words.skipLine();
  Facets facets;
  auto expect = [&](std::string_view keyword) {
    const auto w = words.next();
    if (!w || *w != keyword) {
      fail(file, words.line(), fmt::format("'{}'", keyword),
           w ? fmt::format("unexpected '{}' in ASCII STL", *w) : "ASCII STL ends early");
    }
  };
  auto number = [&]() {
    auto w = words.next();
    if (!w) fail(file, words.line(), "a number", "ASCII STL ends early");
    std::string_view s = *w;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
      fail(file, words.line(), "a finite number", fmt::format("'{}' is not a coordinate", *w));
    }
    return value;
  };
  for (;;) {
    const auto w = words.next();
    if (!w || *w == "endsolid") break;
    if (*w != "facet") {
      fail(file, words.line(), "'facet' or 'endsolid'",
           fmt::format("unexpected '{}' in ASCII STL", *w));
    }
    expect("normal");
    for (int k = 0; k < 3; ++k)
      number();  // recomputed from the winding; STL normals are unreliable
    expect("outer");
    expect("loop");
    std::array<Vec3, 3> corners;
    for (auto& corner : corners) {
      expect("vertex");
      const double x = number(), y = number(), z = number();
      corner = Vec3(x, y, z);
    }
    expect("endloop");
    expect("endfacet");
    facets.push_back(corners);
  }
  return facets;
}

float floatAt(const std::string& bytes, std::size_t offset) {
  float value = 0.0f;
  std::memcpy(&value, bytes.data() + offset, 4);  // little-endian, as the format prescribes
  return value;
}

Facets parseBinary(const std::string& bytes, std::uint32_t count,
                   const std::filesystem::path& file) {
  Facets facets(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t record = 84 + 50 * static_cast<std::size_t>(t);
    for (int k = 0; k < 3; ++k) {
      const std::size_t at = record + 12 + 12 * static_cast<std::size_t>(k);
      facets[t][k] = Vec3(floatAt(bytes, at), floatAt(bytes, at + 4), floatAt(bytes, at + 8));
      if (!facets[t][k].allFinite()) {
        fail(file, std::nullopt, "finite coordinates",
             "binary STL triangle " + std::to_string(t) + " has a non-finite vertex");
      }
    }
  }
  return facets;
}

}  // namespace

TriangleMesh readStl(const std::filesystem::path& file, double metresPerUnit) {
  if (!(metresPerUnit > 0.0) || !std::isfinite(metresPerUnit)) {
    throw InputError({file.string(), "scale", std::nullopt, "> 0 metres per file unit"},
                     "unusable STL unit scale " + std::to_string(metresPerUnit));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, std::nullopt, "a readable STL file", "cannot open STL file");
  // The size is checked before anything is read, so that a huge (or sparse) file, or a binary
  // header declaring four billion triangles, cannot exhaust memory.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxStlBytes) {
    fail(file, std::nullopt,
         fmt::format("an STL file of at most {} MB ({} binary triangles)", kMaxStlBytes >> 20,
                     (kMaxStlBytes - 84) / 50),
         ec ? "not a regular file (" + ec.message() + ")"
            : fmt::format("file of {} bytes is too large", size));
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  Facets facets;
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  const bool sizeIsBinary = bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t{count};
  std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const bool saysSolid = first != std::string::npos && bytes.compare(first, 5, "solid") == 0;
  if (sizeIsBinary) {
    facets = parseBinary(bytes, count, file);
  } else if (saysSolid) {
    facets = parseAscii(std::string_view(bytes).substr(first), file);
  } else if (bytes.size() < 84) {
    fail(file, std::nullopt, "ASCII STL ('solid ...') or binary STL (>= 84 bytes)",
         "file is too short to be STL (" + std::to_string(bytes.size()) + " bytes)");
  } else {
    fail(
        file, std::nullopt,
        "binary size 84 + 50 x " + std::to_string(count) + " = " +
            std::to_string(84 + 50 * std::size_t{count}) + " bytes",
        "neither ASCII STL nor a complete binary STL (" + std::to_string(bytes.size()) + " bytes)");
  }
  for (auto& facet : facets) {
    for (Vec3& corner : facet) corner *= metresPerUnit;
  }
  try {
    return TriangleMesh::fromFacets(facets);
  } catch (const InputError& e) {
    fail(file, std::nullopt, e.context().expected, e.what());
  }
}

}  // namespace hmadem
