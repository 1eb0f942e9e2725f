// OutputDir: a run never overwrites what is there without --force (DESIGN.md "Bad input and
// failures"), and --force removes the stale snapshots of an earlier run but nothing else.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hmadem/core/error.hpp"
#include "hmadem/io/output_dir.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("hmadem_test_io_output_dir_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(OutputDir, CreatesFolderAndSnapshots) {
  const fs::path dir = scratch("create") / "nested" / "run";
  {
    const OutputDir out = OutputDir::create(dir.string(), false);
    EXPECT_TRUE(fs::is_directory(dir / "snapshots"));
    EXPECT_EQ(out.file("curve.csv"), (dir / "curve.csv").string());
    EXPECT_EQ(out.snapshots(), (dir / "snapshots").string());
  }
  // An empty existing folder is fine without --force (once the first OutputDir let it go).
  EXPECT_NO_THROW(OutputDir::create(dir.string(), false));
  fs::remove_all(scratch("create"));
}

TEST(OutputDir, RefusesANonEmptyFolderWithoutForce) {
  const fs::path dir = scratch("refuse");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine";
  try {
    OutputDir::create(dir.string(), false);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().file, dir.string());
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(OutputDir, RefusesAFile) {
  const fs::path dir = scratch("file");
  fs::create_directories(dir);
  std::ofstream(dir / "taken") << "x";
  EXPECT_THROW(OutputDir::create((dir / "taken").string(), true), InputError);
  fs::remove_all(dir);
}

TEST(OutputDir, ForceRemovesAnEarlierRunOnly) {
  const fs::path dir = scratch("force");
  fs::create_directories(dir / "snapshots");
  for (const char* f : {"curve.csv", "summary.json", "log.txt", "specimen.csv", "notes.txt"}) {
    std::ofstream(dir / f) << "old";
  }
  for (const char* f : {"snapshot_0007.vtp", "specimen_0007.csv", "index.csv", "mine.png"}) {
    std::ofstream(dir / "snapshots" / f) << "old";
  }
  OutputDir::create(dir.string(), true);
  EXPECT_FALSE(fs::exists(dir / "curve.csv"));
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "snapshot_0007.vtp"));
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "index.csv"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // not ours: left alone
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "mine.png"));
  fs::remove_all(dir);
}

// Issue 17: a folder is written by one process at a time. The lock (flock) belongs to an open
// file description, so a second OutputDir in this same process meets it as another run would.
TEST(OutputDir, RefusesAFolderAnotherRunWrites) {
  const fs::path dir = scratch("locked");
  {
    const OutputDir first = OutputDir::create(dir.string(), false);
    std::ofstream(dir / "curve.csv") << "being written";
    EXPECT_TRUE(FolderLock::isHeld(dir.string()));
    EXPECT_EQ(FolderLock::holder(dir.string()), getpid());
    try {
      OutputDir::create(dir.string(), true);  // not even with --force
      FAIL() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("being written by another hmadem process (pid " +
                                           std::to_string(getpid()) + ")"),
                std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(fs::exists(dir / "curve.csv"));  // nothing removed
  }
  // Released with the first OutputDir: the folder can be taken again (with --force, as it holds
  // a run), and the lock file alone does not make a folder "not empty".
  EXPECT_FALSE(FolderLock::isHeld(dir.string()));
  EXPECT_NO_THROW(OutputDir::create(dir.string(), true));
  EXPECT_NO_THROW(OutputDir::create(dir.string(), false));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmadem::io
