#include "passes/real_composite.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

void RealCompositeMode::validate() const {
    if (!std::isfinite(ambient) || ambient < 0.0f || ambient > 1.0f) {
        throw std::invalid_argument("real composite: the darken/restore ambient F must be in [0, 1], got " +
                                    std::to_string(ambient));
    }
}

}  // namespace phantom::passes
