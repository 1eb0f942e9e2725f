// specimen.csv and the snapshots/ folder: exact header rows (a contract with `hmadem voids` and
// users' scripts), metres turned into millimetres at the edge (relative tolerance 1e-15, one
// rounding of the division), one index row per snapshot naming files that exist.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/snapshot_series.hpp"
#include "hmadem/io/specimen_writer.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmadem_test_io_snap_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

struct Pack {
  std::vector<Vec3> position = {{0.0, 0.0, 0.005}, {0.0123, -0.0456, 0.0789}, {-0.075, 0.0, 0.17}};
  std::vector<Vec3> velocity = std::vector<Vec3>(3, Vec3::Zero());
  std::vector<double> radius = {2.375e-3, 6.25e-3, 1.18e-3};
  std::vector<std::int32_t> body = {-1, 4, 4};
  ParticleView view() const { return {position, velocity, radius, body}; }
};

TEST(SpecimenCsv, MillimetresWithTheContractHeader) {
  const fs::path dir = scratch("specimen");
  const Pack pack;
  writeSpecimenCsv((dir / "specimen.csv").string(), pack.view());
  EXPECT_EQ(lines(dir / "specimen.csv").front(), "x_mm,y_mm,z_mm,radius_mm,body");
  const CsvTable table = CsvTable::read((dir / "specimen.csv").string());
  ASSERT_EQ(table.rows(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(table.column("x_mm")[i], 1e3 * pack.position[i].x(), 1e-15 * 75.0);
    EXPECT_NEAR(table.column("y_mm")[i], 1e3 * pack.position[i].y(), 1e-15 * 75.0);
    EXPECT_NEAR(table.column("z_mm")[i], 1e3 * pack.position[i].z(), 1e-15 * 170.0);
    EXPECT_NEAR(table.column("radius_mm")[i], 1e3 * pack.radius[i], 1e-15 * 6.25);
    EXPECT_EQ(table.column("body")[i], pack.body[i]);
  }
  ParticleView noRadius = pack.view();
  noRadius.radius = {};
  EXPECT_THROW(writeSpecimenCsv((dir / "bad.csv").string(), noRadius), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(SnapshotSeries, IndexRowsNameTheFilesWritten) {
  const fs::path dir = scratch("series");
  const Pack pack;
  SnapshotSeries series(dir.string());
  EXPECT_EQ(series.write(pack.view(), {0.0, 0.0, 170.0}), 0);
  EXPECT_EQ(series.write(pack.view(), {0.125, 3.0, 150.5}), 1);
  EXPECT_EQ(series.write(pack.view(), {0.25, 8.0, 141.0625}), 2);
  EXPECT_EQ(series.count(), 3);

  const std::vector<std::string> index = lines(dir / "index.csv");
  ASSERT_EQ(index.size(), 4u);
  EXPECT_EQ(index[0], "index,time_s,cycle,height_mm,vtp,specimen");
  EXPECT_EQ(index[2], "1,0.125,3,150.5,snapshot_0001.vtp,specimen_0001.csv");
  EXPECT_EQ(index[3], "2,0.25,8,141.0625,snapshot_0002.vtp,specimen_0002.csv");
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(fs::exists(dir / SnapshotSeries::vtpName(i)));
    EXPECT_EQ(CsvTable::read((dir / SnapshotSeries::specimenName(i)).string()).rows(), 3u);
  }
  // The ParaView collection lists every snapshot with its time, and no temporary is left.
  std::ifstream pvd(dir / "snapshots.pvd");
  const std::string collection((std::istreambuf_iterator<char>(pvd)), {});
  EXPECT_NE(collection.find("timestep=\"0.25\" part=\"0\" file=\"snapshot_0002.vtp\""),
            std::string::npos)
      << collection;
  EXPECT_FALSE(fs::exists(dir / "snapshots.pvd.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmadem::io
