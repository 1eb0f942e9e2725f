#pragma once
// Ceres Solver reports through Google logging (glog), which by default prints to the terminal
// ("WARNING: Logging before InitGoogleLogging()", "covariance_impl.cc:772] Error: Covariance
// matrix is near rank deficient ..."): raw library lines a user cannot act on (issue 17, item 5).
// While a SolverLog lives, glog writes neither to the terminal nor to files of its own; every
// message is kept here, for the caller to write into its output folder and to turn what it means
// into words of its own.

#include <memory>
#include <string>
#include <vector>

namespace hmadem::rheology {

class SolverLog {
 public:
  SolverLog();
  ~SolverLog();
  SolverLog(const SolverLog&) = delete;
  SolverLog& operator=(const SolverLog&) = delete;

  // The messages received so far, one line each ("E covariance_impl.cc:772] ...").
  std::vector<std::string> lines() const;
  // Writes lines() to `path`, with a header saying what the file is. Returns false when it
  // cannot be written.
  bool write(const std::string& path) const;

 private:
  struct Sink;
  std::unique_ptr<Sink> sink_;
};

}  // namespace hmadem::rheology
