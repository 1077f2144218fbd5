// compile(): declared graph + device description -> schedule. Pure: no Vulkan call, no global
// state, the same inputs always give the same schedule (ties are broken by declaration order).
#pragma once

#include "engine/graph/compiled.h"
#include "engine/graph/desc.h"

#include <memory>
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

// The compiler's working storage, kept by whoever compiles again and again (the executor, the
// benches). Compiling into the same workspace and the same CompiledGraph reuses both's storage, so
// that a second compile of a graph no larger than the first allocates nothing: large scratch
// vectors freed and allocated on every compile cost more in the allocator than the compile itself.
class CompileWorkspace {
public:
    CompileWorkspace();
    ~CompileWorkspace();
    CompileWorkspace(const CompileWorkspace&) = delete;
    CompileWorkspace& operator=(const CompileWorkspace&) = delete;

    struct Scratch;

private:
    friend void compile(const GraphDecl&, const DeviceDesc&, CompileWorkspace&, CompiledGraph&);
    std::unique_ptr<Scratch> scratch_;
};

// compile() into `out`, reusing its storage and the workspace's. The schedule is the one compile()
// returns. After a CompileError, `out` holds a partial schedule: compile into a spare and swap it in
// where the previous schedule must survive a failure.
void compile(const GraphDecl& graph, const DeviceDesc& device, CompileWorkspace& workspace, CompiledGraph& out);

}  // namespace phantom::graph
