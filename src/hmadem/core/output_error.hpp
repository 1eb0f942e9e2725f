#pragma once
// A file of the output could not be written (a full disk, a file size limit, a folder removed):
// the run stops with exit code 1, what it wrote before is kept whole, and `--resume` goes on from
// its last checkpoint once there is room. Caught apart from InputError (bad input, exit code 2).
// A folder deleted or moved while the run writes it is one too, but its files are not kept where
// the run wrote them: `filesKept` is false then, and the message says where they went.

#include <stdexcept>
#include <string>

namespace hmadem {

class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what, bool filesKept = true)
      : std::runtime_error(what), filesKept_(filesKept) {}
  bool filesKept() const { return filesKept_; }

 private:
  bool filesKept_;
};

}  // namespace hmadem
