// Clump templates from CSV: the file's spheres give the same shape as the built-in 2:1 template
// whatever the length unit, and bad radii are input errors with file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hmadem/core/error.hpp"
#include "hmadem/io/clump_template_file.hpp"

namespace hmadem {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ClumpTemplateFile, ThreeSpheresInMillimetresMatchTheBuiltInTwoToOne) {
  // 2:1 with three spheres one radius apart, radius 4 mm, along y: any unit, any axis.
  const std::string path =
      writeFile("clump_2to1.csv", "x,y,z,r\n# mm\n0,-4,0,4\n0,0,0,4\n0,4,0,4\n");
  const ClumpShape fromFile = io::readClumpShape(path);
  const ClumpShape builtIn = elongatedClumpShape(2.0);
  ASSERT_EQ(fromFile.members(), builtIn.members());
  // Same union at D_e = 1 (quadrature accuracy 1e-4, both computed on their own grids).
  EXPECT_NEAR(fromFile.radius[0], builtIn.radius[0], 1e-4);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(fromFile.principalInertia[a] / builtIn.principalInertia[a], 1.0, 2e-4);
  }
  EXPECT_NEAR(fromFile.aspectRatio(), 2.0, 1e-3);
  EXPECT_EQ(fromFile.name, "clump_2to1");
}

TEST(ClumpTemplateFile, NonPositiveRadiusIsAnInputErrorWithItsLine) {
  const std::string path = writeFile("clump_bad.csv", "x,y,z,r\n0,0,0,1\n1,0,0,0\n");
  try {
    io::readClumpShape(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().line, 3);
    EXPECT_EQ(e.context().key, "r");
  }
  EXPECT_THROW(io::readClumpShape(writeFile("clump_nor.csv", "x,y,z\n0,0,0\n")), InputError);
}

TEST(ClumpTemplateFile, HeaderWithoutSpheresIsAnInputErrorNamingTheFile) {
  // Found by scripts/fuzz (clump_template, seed 3): it reached the mass integration with no
  // sphere, whose std::invalid_argument ended the program with exit 1 and no file in the message.
  const std::string path = writeFile("clump_empty.csv", "# TA ula.cs\"v.\nx,y,z,r\n\n");
  try {
    io::readClumpShape(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().file, path);
    EXPECT_NE(std::string(e.what()).find("no spheres"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hmadem
