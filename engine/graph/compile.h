// compile(): declared graph + device description -> schedule. Pure: no Vulkan call, no global
// state, the same inputs always give the same schedule (ties are broken by declaration order).
#pragma once

#include "engine/graph/compiled.h"
#include "engine/graph/desc.h"

#include <stdexcept>
#include <string>

namespace phantom::graph {

// Every rejection of a declared graph: a cycle, a read nobody writes, an access the pass's queue
// cannot perform, a format the device cannot use that way, ... The message names the pass and the
// resource.
class CompileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

CompiledGraph compile(const GraphDecl& graph, const DeviceDesc& device);

}  // namespace phantom::graph
