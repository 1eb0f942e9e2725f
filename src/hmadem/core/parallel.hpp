#pragma once
// Below this many items a kernel runs on one thread: the fork–join cost of an OpenMP region
// (microseconds) exceeds the work of a few thousand contacts. The result is the same either way.

#include <cstddef>

namespace hmadem {

inline constexpr std::ptrdiff_t kParallelThreshold = 2048;

}  // namespace hmadem
