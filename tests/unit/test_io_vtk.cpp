// VTK PolyData writer. Two checks of one sample: here the appended raw block is parsed back
// and must hold the same bits (tolerance 0: doubles are copied, not formatted); and CTest's
// io.vtk_readback (tests/CMakeLists.txt) runs this test with HMADEM_VTK_SAMPLE_DIR set, so the
// sample files stay there, then reads them with VTK's own vtkXMLPolyDataReader
// (tests/unit/test_io_vtk_readback.py) against the values in expected.json.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "hmadem/io/snapshot_series.hpp"
#include "hmadem/io/vtk_writer.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

// A small polydisperse sample with awkward doubles (not exactly representable in decimal).
struct Sample {
  std::vector<Vec3> position, velocity;
  std::vector<double> radius, contacts;
  std::vector<std::int32_t> body;
  explicit Sample(int n) {
    for (int i = 0; i < n; ++i) {
      const double t = 0.1 * i + 1.0 / 3.0;
      position.emplace_back(0.075 * std::cos(t), 0.075 * std::sin(t), 1e-3 * i / 7.0);
      velocity.emplace_back(-0.01 * i, 0.5 / (i + 1.0), 1e-9 * i);
      radius.push_back(2.36e-3 / 2 + 1e-4 * i / 3.0);
      contacts.push_back(i % 7);
      body.push_back(i % 3 == 0 ? -1 : i / 3);
    }
  }
  ParticleView view() const { return {position, velocity, radius, body}; }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The bytes of the appended array at `offset` (after its UInt64 byte count).
std::string appended(const std::string& file, std::uint64_t offset) {
  const std::size_t start = file.find("<AppendedData encoding=\"raw\">");
  const std::size_t base = file.find('_', start) + 1;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, file.data() + base + offset, sizeof bytes);
  return file.substr(base + offset + sizeof bytes, bytes);
}

std::uint64_t offsetOf(const std::string& file, const std::string& tagPattern) {
  std::smatch m;
  const std::regex re(tagPattern + "[^>]*offset=\"([0-9]+)\"");
  EXPECT_TRUE(std::regex_search(file, m, re)) << tagPattern;
  return std::stoull(m[1].str());
}

fs::path sampleDir() {
  if (const char* dir = std::getenv("HMADEM_VTK_SAMPLE_DIR")) return dir;
  return fs::temp_directory_path() / ("hmadem_test_io_vtk_" + std::to_string(getpid()));
}

TEST(VtkWriter, SampleReadsBackBitForBit) {
  const fs::path dir = sampleDir();
  fs::create_directories(dir / "snapshots");
  const Sample s(257);
  const std::vector<ScalarArray> extra = {{"contacts", s.contacts}};
  writeParticlesVtp((dir / "particles.vtp").string(), s.view(), extra);

  const std::string file = slurp((dir / "particles.vtp").string());
  EXPECT_NE(file.find("NumberOfPoints=\"257\" NumberOfVerts=\"257\""), std::string::npos);
  const std::string points = appended(file, offsetOf(file, "<Points>\\s*<DataArray"));
  ASSERT_EQ(points.size(), s.position.size() * sizeof(Vec3));
  EXPECT_EQ(std::memcmp(points.data(), s.position.data(), points.size()), 0);
  const std::string radius = appended(file, offsetOf(file, "Name=\"radius\""));
  ASSERT_EQ(radius.size(), s.radius.size() * sizeof(double));
  EXPECT_EQ(std::memcmp(radius.data(), s.radius.data(), radius.size()), 0);
  const std::string body = appended(file, offsetOf(file, "Name=\"body\""));
  ASSERT_EQ(body.size(), s.body.size() * sizeof(std::int32_t));
  EXPECT_EQ(std::memcmp(body.data(), s.body.data(), body.size()), 0);

  // A wall mesh: the open-top box of a 0.1 m cube (5 faces, 10 triangles).
  const std::vector<Vec3> corners = {{0, 0, 0},   {0.1, 0, 0},   {0.1, 0.1, 0},   {0, 0.1, 0},
                                     {0, 0, 0.1}, {0.1, 0, 0.1}, {0.1, 0.1, 0.1}, {0, 0.1, 0.1}};
  const std::vector<std::array<std::uint32_t, 3>> triangles = {
      {0, 2, 1}, {0, 3, 2}, {0, 1, 5}, {0, 5, 4}, {1, 2, 6},
      {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const std::vector<double> wallId = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4};
  const std::vector<ScalarArray> cellData = {{"wall", wallId}};
  writeTrianglesVtp((dir / "walls.vtp").string(), {corners, triangles}, cellData);
  EXPECT_NE(slurp((dir / "walls.vtp").string()).find("NumberOfPolys=\"10\""), std::string::npos);

  // Two snapshots of a series, for the .pvd collection and the index.
  SnapshotSeries series((dir / "snapshots").string());
  EXPECT_EQ(series.write(s.view(), {0.0, 0.0, 120.0}), 0);
  const TriangleMeshView walls{corners, triangles};
  EXPECT_EQ(series.write(s.view(), {0.25, 1.0, 118.5}, extra, &walls), 1);

  // What VTK must read: positions etc. as JSON doubles (nlohmann writes round-trip digits).
  nlohmann::json expected;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    expected["position"].push_back({s.position[i].x(), s.position[i].y(), s.position[i].z()});
    expected["velocity"].push_back({s.velocity[i].x(), s.velocity[i].y(), s.velocity[i].z()});
  }
  expected["radius"] = s.radius;
  expected["body"] = s.body;
  expected["contacts"] = s.contacts;
  for (const auto& c : corners) expected["corners"].push_back({c.x(), c.y(), c.z()});
  expected["triangles"] = triangles;
  expected["wall"] = wallId;
  expected["snapshot_times"] = {0.0, 0.25};
  std::ofstream(dir / "expected.json") << expected.dump(1);

  if (std::getenv("HMADEM_VTK_SAMPLE_DIR") == nullptr) fs::remove_all(dir);
}

TEST(VtkWriter, RejectsMismatchedArrays) {
  const Sample s(4);
  ParticleView view = s.view();
  view.radius = view.radius.first(3);
  EXPECT_THROW(writeParticlesVtp("unused.vtp", view), std::invalid_argument);
  const std::vector<Vec3> corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::array<std::uint32_t, 3>> bad = {{0, 1, 3}};
  EXPECT_THROW(writeTrianglesVtp("unused.vtp", {corners, bad}), std::invalid_argument);
}

}  // namespace
}  // namespace hmadem::io
