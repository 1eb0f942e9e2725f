#include "hmadem/rheology/solver_log.hpp"

#include <glog/logging.h>

#include <fstream>
#include <mutex>

namespace hmadem::rheology {

struct SolverLog::Sink : google::LogSink {
  void send(google::LogSeverity severity, const char* /*fullFilename*/, const char* baseFilename,
            int line, const google::LogMessageTime& /*time*/, const char* message,
            size_t length) override {
    const std::lock_guard<std::mutex> guard(mutex);
    lines.push_back(std::string(1, google::GetLogSeverityName(severity)[0]) + " " + baseFilename +
                    ":" + std::to_string(line) + "] " + std::string(message, length));
  }
  mutable std::mutex mutex;
  std::vector<std::string> lines;
};

SolverLog::SolverLog() : sink_(std::make_unique<Sink>()) {
  // glog is process-wide: initialised once, never to stderr below FATAL, never to its own files
  // (an empty destination turns a severity's file off).
  if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("hmadem");
  FLAGS_logtostderr = false;
  FLAGS_alsologtostderr = false;
  FLAGS_stderrthreshold = google::GLOG_FATAL;
  for (google::LogSeverity s :
       {google::GLOG_INFO, google::GLOG_WARNING, google::GLOG_ERROR, google::GLOG_FATAL}) {
    google::SetLogDestination(s, "");
  }
  google::AddLogSink(sink_.get());
}

SolverLog::~SolverLog() {
  google::RemoveLogSink(sink_.get());
}

std::vector<std::string> SolverLog::lines() const {
  const std::lock_guard<std::mutex> guard(sink_->mutex);
  return sink_->lines;
}

bool SolverLog::write(const std::string& path) const {
  std::ofstream out(path);
  out << "# Messages of Ceres Solver (through Google logging) during this fit; what they mean for "
         "the fit is said in fit.json's warnings.\n";
  for (const auto& line : lines()) out << line << "\n";
  return static_cast<bool>(out);
}

}  // namespace hmadem::rheology
