#pragma once
// An advisory lock on a folder that one process writes (issue 17: "a specimen folder is locked by
// the run writing it"): flock(2) on DIR/.hmadem.lock, held for the lifetime of the FolderLock.
// The kernel releases it when the process ends, however it ends (kill -9 included), so a stale
// lock file never blocks anyone; the file itself is left in place (removing it would let two
// processes lock two different files of the same name). The pid of the holder is written into
// the file so that the message of a refused lock can name it.

#include <sys/types.h>
#include <optional>
#include <string>
#include <utility>

namespace hmadem::io {

class FolderLock {
 public:
  // The lock of `dir` (which must exist), or nullopt when another process holds it; throws
  // InputError when the lock file cannot be created.
  static std::optional<FolderLock> tryAcquire(const std::string& dir);
  // Whether a process holds the lock of `dir` now (false when there is no lock file).
  static bool isHeld(const std::string& dir);
  // The pid written by the holder of `dir`'s lock, or 0 when unknown.
  static pid_t holder(const std::string& dir);
  static std::string fileName() { return ".hmadem.lock"; }

  // Whether the folder is still where it was locked: its lock file not unlinked and still the
  // one at DIR/.hmadem.lock. False once the folder was deleted or moved away while the holder
  // writes it (files already open would go on taking writes that nobody can read).
  bool inPlace() const;

  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_), dir_(std::move(other.dir_)) {
    other.fd_ = -1;
  }
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  FolderLock(int fd, std::string dir) : fd_(fd), dir_(std::move(dir)) {}
  int fd_ = -1;
  std::string dir_;
};

}  // namespace hmadem::io
