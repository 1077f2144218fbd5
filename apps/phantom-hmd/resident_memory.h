// The process's resident memory (RSS), for the soak's leak check (docs/bench/soak.md).
#pragma once

#include <cstddef>

namespace phantom::apps {

// Bytes resident now, from /proc/self/statm; 0 where that cannot be read.
size_t residentBytes();

}  // namespace phantom::apps
