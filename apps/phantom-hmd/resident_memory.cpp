#include "apps/phantom-hmd/resident_memory.h"

#include <fstream>
#include <unistd.h>

namespace phantom::apps {

size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    size_t totalPages = 0, residentPages = 0;
    if (!(statm >> totalPages >> residentPages)) return 0;
    return residentPages * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace phantom::apps
