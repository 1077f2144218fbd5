// Built by ctest, never by the build (tests/CMakeLists.txt, the graph_handle_* tests). PHANTOM_MISUSE
// picks one mistake the typed handles must turn into a compile error; 0 is the same code with the
// right kinds, which must compile, so that the failing builds fail for their mistake and nothing else.
#include "engine/graph/builder.h"
#include "engine/graph/pass_context.h"

namespace phantom::graph {

void declareAndRecord(GraphBuilder& graph, const PassContext& ctx) {
    ImageRef mask = graph.createImage("mask", {VK_FORMAT_R8_UNORM, 8, 8, 1, false});
    BufferRef lights = graph.createBuffer("lights", 256);
    graph.addPass("shade", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(lights, Access::StorageReadGraphics);
#if PHANTOM_MISUSE == 3  // a written buffer's next version kept as an image
        mask = pass.write(lights, Access::ColorAttachment);
#else
        mask = pass.write(mask, Access::ColorAttachment);
#endif
    });
#if PHANTOM_MISUSE == 1  // a buffer handed to what wants an image
    (void)ctx.view(lights);
#elif PHANTOM_MISUSE == 2  // an image handed to what wants a buffer
    (void)ctx.buffer(mask);
#else
    (void)ctx.view(mask);
    (void)ctx.buffer(lights);
#endif
}

}  // namespace phantom::graph
