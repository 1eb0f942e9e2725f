#include "hmadem/io/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hmadem/core/error.hpp"
#include "hmadem/core/output_error.hpp"
#include "hmadem/core/state_archive.hpp"

namespace hmadem::io {
namespace {

constexpr char kMagic[8] = {'H', 'M', 'A', 'D', 'E', 'M', 'C', 'K'};
constexpr std::uint32_t kByteOrder = 0x01020304u;

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t byteOrder;
  std::uint64_t length;  // payload bytes
  std::uint64_t hash;    // FNV-1a of the payload
};
static_assert(sizeof(Header) == 32);

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

void persistPayload(StateArchive& a, Checkpoint& c) {
  a.text(c.identity.scenarioFile);
  a.text(c.identity.scenarioText);
  a.each(c.identity.overrides, [](StateArchive& x, std::string& s) { x.text(s); });
  a.each(c.identity.inputs, [](StateArchive& x, InputFile& f) {
    x.text(f.key);
    x.text(f.path);
    x.text(f.text);
  });
  a.value(c.step);
  a.value(c.time_s);
  a.array(c.state);
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw OutputError(fmt::format("cannot write the checkpoint {}: {}", path, what));
}

void writeAll(int fd, const void* data, std::size_t n, const std::string& path) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail(path, std::strerror(errno));
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

InputError refused(const std::string& path, const std::string& problem) {
  return InputError({path, "--resume", std::nullopt, "the checkpoint of a run of this version"},
                    problem);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint) {
  StateArchive archive = StateArchive::writer();
  Checkpoint copy = checkpoint;  // persist takes a mutable reference (one function both ways)
  persistPayload(archive, copy);
  const std::vector<std::uint8_t>& payload = archive.bytes();
  Header header{};
  std::memcpy(header.magic, kMagic, sizeof kMagic);
  header.version = kCheckpointVersion;
  header.byteOrder = kByteOrder;
  header.length = payload.size();
  header.hash = fnv1a(payload);

  const std::string temp = path + ".tmp";
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(temp, std::strerror(errno));
  try {
    writeAll(fd, &header, sizeof header, temp);
    writeAll(fd, payload.data(), payload.size(), temp);
    if (::fsync(fd) != 0) fail(temp, std::strerror(errno));
  } catch (...) {
    ::close(fd);
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  if (::close(fd) != 0) fail(temp, std::strerror(errno));
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail(path, std::strerror(errno));
  // The rename itself reaches the disk with the folder's entry.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

Checkpoint readCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw refused(path,
                  "there is no checkpoint to resume from: the run finished, or it stopped before "
                  "its first checkpoint ([output] checkpoint_interval_s); run it again without "
                  "--resume");
  }
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  Header header{};
  if (bytes.size() < sizeof header || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw refused(path, "not an hmadem checkpoint (its first bytes are not HMADEMCK)");
  }
  std::memcpy(&header, bytes.data(), sizeof header);
  if (header.byteOrder != kByteOrder) {
    throw refused(path, "a checkpoint written on a machine of another byte order");
  }
  if (header.version != kCheckpointVersion) {
    throw refused(path, fmt::format("a checkpoint of format version {}; this hmadem reads version "
                                    "{} only: resume it with the hmadem that wrote it",
                                    header.version, kCheckpointVersion));
  }
  if (header.length != bytes.size() - sizeof header) {
    throw refused(path, fmt::format("truncated or padded: the header says {} bytes of state, the "
                                    "file holds {}",
                                    header.length, bytes.size() - sizeof header));
  }
  std::vector<std::uint8_t> payload(bytes.begin() + sizeof header, bytes.end());
  if (fnv1a(payload) != header.hash) {
    throw refused(path, "corrupted: its contents do not match the checksum in its header");
  }
  Checkpoint checkpoint;
  StateArchive archive = StateArchive::reader(std::move(payload));
  try {
    persistPayload(archive, checkpoint);
  } catch (const StateArchiveError& e) {
    throw refused(path, std::string("unreadable: ") + e.what());
  }
  if (!archive.atEnd()) throw refused(path, "unreadable: bytes after the state");
  return checkpoint;
}

std::string identityChange(const RunIdentity& recorded, const RunIdentity& now) {
  std::vector<std::string> changes;
  for (const std::string& s : recorded.overrides) {
    if (std::find(now.overrides.begin(), now.overrides.end(), s) == now.overrides.end()) {
      changes.push_back(fmt::format("--set {} was given when the run started, not now", s));
    }
  }
  for (const std::string& s : now.overrides) {
    if (std::find(recorded.overrides.begin(), recorded.overrides.end(), s) ==
        recorded.overrides.end()) {
      changes.push_back(fmt::format("--set {} is new (the run started without it)", s));
    }
  }
  if (changes.empty() && recorded.overrides != now.overrides) {
    changes.push_back("the --set overrides are given in another order");
  }
  if (recorded.scenarioText != now.scenarioText) {
    const std::vector<std::string> a = lines(recorded.scenarioText), b = lines(now.scenarioText);
    std::size_t k = 0;
    while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
    changes.push_back(fmt::format(
        "the scenario file {} changed since the run started: line {} was \"{}\", is now \"{}\"",
        now.scenarioFile, k + 1, k < a.size() ? a[k] : "(end of file)",
        k < b.size() ? b[k] : "(end of file)"));
  }
  for (const InputFile& f : recorded.inputs) {
    const auto same = std::find_if(now.inputs.begin(), now.inputs.end(),
                                   [&](const InputFile& g) { return g.key == f.key; });
    if (same == now.inputs.end()) {
      changes.push_back(
          fmt::format("{} = \"{}\" was read when the run started, not now", f.key, f.path));
    } else if (same->path != f.path || same->text != f.text) {
      changes.push_back(
          fmt::format("the file {} ({}) changed since the run started", same->path, f.key));
    }
  }
  for (const InputFile& g : now.inputs) {
    if (std::none_of(recorded.inputs.begin(), recorded.inputs.end(),
                     [&](const InputFile& f) { return f.key == g.key; })) {
      changes.push_back(
          fmt::format("{} = \"{}\" is new (the run started without it)", g.key, g.path));
    }
  }
  std::string out;
  for (const std::string& c : changes) out += (out.empty() ? "" : "; ") + c;
  return out;
}

}  // namespace hmadem::io
