// Handles to one version of a declared resource. Images and buffers are different types, so a pass
// that hands a buffer to something wanting an image (or the other way round) does not compile.
#pragma once

#include "engine/graph/desc.h"

#include <cstdint>

namespace phantom::graph {

template <ResourceKind Kind>
struct ResourceHandle {
    uint32_t id = ~0u;     // index into GraphDecl::resources
    uint32_t version = 0;  // the version this handle reads; a write hands back version + 1
};

using ImageRef = ResourceHandle<ResourceKind::Image>;
using BufferRef = ResourceHandle<ResourceKind::Buffer>;

}  // namespace phantom::graph
