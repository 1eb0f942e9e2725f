// CurveWriter: the header is exactly the given columns, values read back bit for bit (tolerance
// 0: shortest round-trip formatting loses nothing), and each row is on disk as soon as it is
// written (an unstable run keeps its curve).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/curve_writer.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

std::string scratchFile(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmadem_test_io_curve_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string firstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(CurveWriter, HeaderHasTheContractColumns) {
  const std::string path = scratchFile("header.csv");
  CurveWriter curve(path, curveColumns());
  EXPECT_EQ(firstLine(path),
            "time_s,step,cycle,height_mm,air_voids_pct,gmm_pct,pressure_kPa,kinetic_energy_J");
}

TEST(CurveWriter, ValuesRoundTripExactly) {
  const std::string path = scratchFile("roundtrip.csv");
  std::mt19937_64 random(20110);  // fixed seed: the same awkward doubles every run
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<std::vector<double>> rows;
  {
    CurveWriter curve(path, {"a", "b", "c"});
    curve.row({0.1, 1.0 / 3.0, 6.02214076e23});
    rows.push_back({0.1, 1.0 / 3.0, 6.02214076e23});
    curve.row(
        {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(), -0.0});
    rows.push_back(
        {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(), -0.0});
    for (int i = 0; i < 200; ++i) {
      std::vector<double> r(3);
      for (double& v : r) v = std::ldexp(mantissa(random), exponent(random));
      curve.row(r);
      rows.push_back(r);
    }
    EXPECT_EQ(curve.rows(), rows.size());
  }
  const CsvTable table = CsvTable::read(path);
  ASSERT_EQ(table.rows(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(table.column("a")[i], rows[i][0]) << "row " << i;  // exact, tolerance 0
    EXPECT_EQ(table.column("b")[i], rows[i][1]) << "row " << i;
    EXPECT_EQ(table.column("c")[i], rows[i][2]) << "row " << i;
  }
}

TEST(CurveWriter, EveryRowIsOnDiskBeforeTheWriterCloses) {
  const std::string path = scratchFile("flush.csv");
  CurveWriter curve(path, {"time_s", "height_mm"});
  curve.row({0.0, 120.0});
  curve.row({0.5, 119.25});
  const CsvTable table = CsvTable::read(path);  // read while the writer is still open
  ASSERT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.column("height_mm")[1], 119.25);
}

TEST(CurveWriter, RejectsARowOfTheWrongLength) {
  CurveWriter curve(scratchFile("length.csv"), {"a", "b"});
  EXPECT_THROW(curve.row({1.0}), std::invalid_argument);
  EXPECT_THROW(CurveWriter("/nonexistent-dir/x.csv", {"a"}), std::runtime_error);
}

}  // namespace
}  // namespace hmadem::io
