// The median the benches report: of an even count, the mean of the middle two; 0 for none.
#pragma once

#include <algorithm>
#include <vector>

namespace phantom::bench {

inline double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t middle = values.size() / 2;
    return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

}  // namespace phantom::bench
