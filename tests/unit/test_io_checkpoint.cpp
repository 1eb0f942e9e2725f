// The checkpoint file (io/checkpoint.hpp) and the archive its state is written with
// (core/state_archive.hpp): a round trip gives back every byte, and a truncated, corrupted,
// foreign or other-version file is refused with an InputError naming the file.

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hmadem/core/error.hpp"
#include "hmadem/core/particles.hpp"
#include "hmadem/io/checkpoint.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmadem_test_io_checkpoint_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

Checkpoint sample() {
  Checkpoint c;
  c.identity = {"s.toml",
                "[scenario]\nprotocol = \"settle\"\nseed = 3\n",
                {"a.b=1", "c.d=2"},
                {{"mix.file", "mix.toml", "[gradation]\n"}}};
  c.step = 12345;
  c.time_s = 0.1 + 0.2;  // not a round number: the bits must come back
  for (int i = 0; i < 1000; ++i) c.state.push_back(static_cast<std::uint8_t>(i * 7));
  return c;
}

std::vector<char> bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string refusal(const std::string& path) {
  try {
    readCheckpoint(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, RoundTripGivesBackEveryByte) {
  const std::string path = scratch("round.bin");
  writeCheckpoint(path, sample());
  EXPECT_FALSE(fs::exists(path + ".tmp"));  // renamed into place
  const Checkpoint back = readCheckpoint(path);
  const Checkpoint want = sample();
  EXPECT_EQ(back.identity.scenarioText, want.identity.scenarioText);
  EXPECT_EQ(back.identity.overrides, want.identity.overrides);
  EXPECT_EQ(back.step, want.step);
  EXPECT_EQ(back.time_s, want.time_s);
  EXPECT_EQ(back.state, want.state);
}

TEST(Checkpoint, RefusesDamagedForeignAndOtherVersions) {
  const std::string path = scratch("damaged.bin");
  writeCheckpoint(path, sample());
  const std::vector<char> good = bytesOf(path);

  std::vector<char> flipped = good;
  flipped[good.size() / 2] ^= 0x01;
  writeBytes(path, flipped);
  EXPECT_NE(refusal(path).find("corrupted"), std::string::npos) << refusal(path);
  EXPECT_NE(refusal(path).find(path), std::string::npos);

  writeBytes(path, std::vector<char>(good.begin(), good.end() - 1));
  EXPECT_NE(refusal(path).find("truncated"), std::string::npos) << refusal(path);

  writeBytes(path, std::vector<char>(40, 'x'));
  EXPECT_NE(refusal(path).find("not an hmadem checkpoint"), std::string::npos);

  std::vector<char> version = good;
  version[8] = static_cast<char>(kCheckpointVersion + 1);  // the field after the 8-byte magic
  writeBytes(path, version);
  const std::string other = fmt::format("format version {}", kCheckpointVersion + 1);
  EXPECT_NE(refusal(path).find(other), std::string::npos) << refusal(path);
  version[8] = 1;  // the first format (the mix file alone in the identity)
  writeBytes(path, version);
  EXPECT_NE(refusal(path).find("format version 1"), std::string::npos) << refusal(path);

  EXPECT_NE(refusal(scratch("missing.bin")).find("no checkpoint"), std::string::npos);
}

TEST(Checkpoint, IdentityChangeNamesWhatChanged) {
  const RunIdentity was{"s.toml", "a = 1\nb = 2\n", {"x.y=1"}, {}};
  EXPECT_EQ(identityChange(was, was), "");
  RunIdentity now = was;
  now.overrides = {"x.y=2"};
  const std::string sets = identityChange(was, now);
  EXPECT_NE(sets.find("--set x.y=1 was given"), std::string::npos) << sets;
  EXPECT_NE(sets.find("--set x.y=2 is new"), std::string::npos) << sets;
  now = was;
  now.scenarioText = "a = 1\nb = 3\n";
  const std::string text = identityChange(was, now);
  EXPECT_NE(text.find("line 2 was \"b = 2\", is now \"b = 3\""), std::string::npos) << text;
  now = was;
  now.inputs = {{"mix.file", "mix.toml", "[gradation]\n"}};
  EXPECT_NE(identityChange(was, now).find("mix.file = \"mix.toml\" is new"), std::string::npos);
  RunIdentity shaped = now;
  shaped.inputs.push_back({"particles.shape_file", "clump.csv", "x,y,z,r\n0,0,0,0.5\n"});
  RunIdentity edited = shaped;
  edited.inputs[1].text = "x,y,z,r\n0,0,0,0.4\n";
  const std::string clump = identityChange(shaped, edited);
  EXPECT_NE(clump.find("the file clump.csv (particles.shape_file) changed"), std::string::npos)
      << clump;
  EXPECT_NE(identityChange(shaped, now).find("particles.shape_file = \"clump.csv\" was read"),
            std::string::npos);
  EXPECT_EQ(identityChange(shaped, shaped), "");
}

TEST(StateArchive, ParticlesComeBackWithEveryArray) {
  Particles p;
  p.addSphere(Vec3(0.1, 0.2, 0.3), 0.004, 2650.0);
  p.addSphere(Vec3(-0.1, 0.0, 1.0 / 3.0), 0.005, 2650.0);
  p.velocity[1] = Vec3(1e-300, -0.0, 7.0);
  p.externalForce[0] = Vec3(1.0, 2.0, 3.0);
  p.body[1] = 4;
  p.flags[0] = kFixed;
  StateArchive out = StateArchive::writer();
  p.persist(out);
  Particles q;
  StateArchive in = StateArchive::reader(out.bytes());
  q.persist(in);
  EXPECT_TRUE(in.atEnd());
  // Every array of the store, through the one list: each equal, bit for bit.
  std::vector<std::vector<std::uint8_t>> a, b;
  auto bytes = [](std::vector<std::vector<std::uint8_t>>& all) {
    return [&all](const auto& v) {
      const auto* d = reinterpret_cast<const std::uint8_t*>(v.data());
      all.emplace_back(d, d + v.size() * sizeof(v[0]));
    };
  };
  p.forEachArray(bytes(a));
  q.forEachArray(bytes(b));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << "array " << k;
}

TEST(StateArchive, ReadingPastTheEndThrows) {
  StateArchive out = StateArchive::writer();
  std::vector<double> v{1.0, 2.0, 3.0};
  out.array(v);
  std::vector<std::uint8_t> cut = out.bytes();
  cut.pop_back();
  StateArchive in = StateArchive::reader(cut);
  std::vector<double> w;
  EXPECT_THROW(in.array(w), StateArchiveError);
}

}  // namespace
}  // namespace hmadem::io
