// STL import and export: round trips in both encodings, unit scale, detection of binary files
// whose header begins with "solid", and clear InputErrors for bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/geometry/stl_reader.hpp"
#include "hmadem/geometry/stl_writer.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

namespace fs = std::filesystem;

class Stl : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hmadem_stl_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(const std::string& name) const { return dir_ / name; }
  fs::path writeText(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }
  fs::path dir_;
};

// The 150 mm faceted mold of chapter 7, in metres.
TriangleMesh mold() {
  return facetedCylinderMesh(0.075, 0.15, 32);
}

void expectSameTopology(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.vertices().size(), b.vertices().size());  // corners welded back together
  for (std::uint32_t t = 0; t < a.size(); ++t) {
    for (int e = 0; e < 3; ++e) EXPECT_EQ(a.edgeNeighbour(t, e), b.edgeNeighbour(t, e));
  }
}

TEST_F(Stl, AsciiRoundTripIsExact) {
  const TriangleMesh original = mold();
  writeStl(original, file("mold.stl"), StlFormat::Ascii);
  const TriangleMesh back = readStl(file("mold.stl"), 1.0);
  expectSameTopology(original, back);
  for (std::size_t t = 0; t < original.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      // 17 significant digits print a double exactly.
      EXPECT_EQ(original.vertices()[original.triangles()[t][k]],
                back.vertices()[back.triangles()[t][k]]);
    }
    EXPECT_NEAR((original.normals()[t] - back.normals()[t]).norm(), 0.0, 1e-15);
  }
}

TEST_F(Stl, BinaryRoundTripKeepsSinglePrecision) {
  const TriangleMesh original = mold();
  writeStl(original, file("mold.stl"), StlFormat::Binary);
  EXPECT_EQ(fs::file_size(file("mold.stl")), 84u + 50u * original.size());
  const TriangleMesh back = readStl(file("mold.stl"), 1.0);
  expectSameTopology(original, back);
  for (std::size_t t = 0; t < original.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = original.vertices()[original.triangles()[t][k]];
      const Vec3& b = back.vertices()[back.triangles()[t][k]];
      // float keeps 24 bits: relative error ≤ 2^-24 ≈ 6e-8 of a coordinate of at most 0.15 m.
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 0.15 * 6e-8);
    }
  }
}

TEST_F(Stl, MillimetreFileScalesToMetres) {
  const TriangleMesh original = mold();
  writeStl(original, file("mm.stl"), StlFormat::Ascii, 1e-3);  // coordinates written in mm
  const TriangleMesh back = readStl(file("mm.stl"), 1e-3);
  ASSERT_EQ(back.size(), original.size());
  EXPECT_NEAR((back.boxMax() - original.boxMax()).norm(), 0.0, 1e-15);  // m
  EXPECT_NEAR((back.boxMin() - original.boxMin()).norm(), 0.0, 1e-15);  // m
  EXPECT_NEAR(back.boxMax().z(), 0.15, 1e-15);
}

TEST_F(Stl, BinaryFileWhoseHeaderSaysSolidIsStillReadAsBinary) {
  writeStl(mold(), file("mold.stl"), StlFormat::Binary);
  {
    std::fstream f(file("mold.stl"), std::ios::in | std::ios::out | std::ios::binary);
    f.write("solid exported by a CAD program", 31);
  }
  EXPECT_EQ(readStl(file("mold.stl"), 1.0).size(), 64u);
}

TEST_F(Stl, ImportedMeshWallPushesLikeTheMold) {
  writeStl(mold(), file("mold.stl"), StlFormat::Ascii, 1e-3);
  const Wall wall = makeMeshFromStl(file("mold.stl"), 1e-3, "imported mold");
  int n = 0;
  double overlap = 0.0;
  wall.forEachContact(Vec3(0.072, 0.0, 0.05), 0.005, [&](const WallContactPoint& p) {
    ++n;
    overlap = p.overlap;
  });
  ASSERT_EQ(n, 1);
  EXPECT_NEAR(overlap, 0.005 - 0.003, 1e-12);  // m: facet centre line at x = R
}

TEST_F(Stl, BadFilesAreInputErrorsNamingTheFileAndLine) {
  EXPECT_THROW(readStl(file("missing.stl"), 1e-3), InputError);
  try {
    readStl(file("missing.stl"), 1e-3);
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().file, file("missing.stl").string());
  }

  const auto bad = writeText("bad.stl",
                             "solid part\n"
                             " facet normal 0 0 1\n"
                             "  outer loop\n"
                             "   vertex 0 0 0\n"
                             "   vertex 1 0 x\n"
                             "   vertex 0 1 0\n"
                             "  endloop\n"
                             " endfacet\n"
                             "endsolid part\n");
  try {
    readStl(bad, 1e-3);
    ADD_FAILURE() << "malformed coordinate accepted";
  } catch (const InputError& e) {
    ASSERT_TRUE(e.context().line.has_value());
    EXPECT_EQ(*e.context().line, 5);
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }

  EXPECT_THROW(readStl(writeText("empty.stl", "solid nothing\nendsolid nothing\n"), 1e-3),
               InputError);
  EXPECT_THROW(readStl(writeText("short.stl", "hello"), 1e-3), InputError);
  EXPECT_THROW(readStl(writeText("early.stl", "solid a\n facet normal 0 0 1\n outer loop\n"), 1.0),
               InputError);

  // A binary file cut short: its size no longer matches the triangle count of its header.
  writeStl(mold(), file("cut.stl"), StlFormat::Binary);
  fs::resize_file(file("cut.stl"), fs::file_size(file("cut.stl")) - 10);
  EXPECT_THROW(readStl(file("cut.stl"), 1e-3), InputError);

  writeStl(mold(), file("ok.stl"), StlFormat::Binary);
  EXPECT_THROW(readStl(file("ok.stl"), 0.0), InputError);
  EXPECT_THROW(readStl(file("ok.stl"), -1e-3), InputError);
}

// Issue 17: a binary STL that declares four billion triangles must not exhaust memory, whether
// the file is short (a lying header) or really that long (a sparse file of 200 GB, which costs no
// disk): both are refused from their size, before anything is allocated.
TEST_F(Stl, FourBillionTrianglesAreRefusedWithoutReading) {
  std::string header(80, ' ');
  const std::uint32_t count = 4'000'000'000u;
  header.append(reinterpret_cast<const char*>(&count), 4);
  const auto lying = writeText("lying.stl", header + std::string(50, '\0'));
  try {
    readStl(lying, 1e-3);
    ADD_FAILURE() << "a header declaring 4e9 triangles was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("4000000000"), std::string::npos) << e.what();
  }
  const auto sparse = writeText("sparse.stl", header);
  std::error_code ec;
  fs::resize_file(sparse, 84 + 50 * std::uintmax_t{count}, ec);
  if (ec) GTEST_SKIP() << "no sparse 200 GB file on this file system: " << ec.message();
  try {
    readStl(sparse, 1e-3);
    ADD_FAILURE() << "a 200 GB STL was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
  fs::remove(sparse);
}

}  // namespace
}  // namespace hmadem
