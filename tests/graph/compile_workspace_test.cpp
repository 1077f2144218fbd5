// A compile workspace makes a second compile allocate nothing, and reusing one never changes a
// schedule. Allocations are counted by replacing the global operator new in this test binary (its
// own executable, so no other test runs with it).
#include "engine/graph/builder.h"
#include "engine/graph/compile.h"
#include "engine/graph/dump.h"
#include "tests/graph/fake_devices.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

namespace {

std::atomic<size_t> allocations{0};

void* counted(std::size_t size) {
    ++allocations;
    if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
    throw std::bad_alloc();
}

void* countedAligned(std::size_t size, std::align_val_t alignment) {
    ++allocations;
    const auto align = static_cast<std::size_t>(alignment);
    if (void* memory = std::aligned_alloc(align, (size + align - 1) / align * align)) return memory;
    throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return counted(size); }
void* operator new[](std::size_t size) { return counted(size); }
void* operator new(std::size_t size, std::align_val_t alignment) { return countedAligned(size, alignment); }
void* operator new[](std::size_t size, std::align_val_t alignment) { return countedAligned(size, alignment); }
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete(void* memory, std::align_val_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::align_val_t) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t, std::align_val_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t, std::align_val_t) noexcept { std::free(memory); }

namespace phantom::graph {
namespace {

// Everything the compiler plans: images of three sizes drawn and sampled over long lifetimes (the
// memory plan and aliases), a buffer chain on the async compute lane (semaphore waits), imports
// exported to a final state, and one pass nothing needs (culled). Names are longer than a short
// string's inline buffer, so that reusing their storage counts.
GraphDecl mixedGraph(uint32_t count, const std::string& prefix) {
    GraphBuilder graph;
    ImportDesc output;
    output.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    output.final = ExternalState{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    ImageRef frame = graph.importImage(prefix + "_output_image", {VK_FORMAT_R8G8B8A8_UNORM, 256, 256, 1, false}, output);
    std::vector<ImageRef> drawn;
    BufferRef simulated;
    for (uint32_t i = 0; i < count; ++i) {
        const std::string name = prefix + "_pass_number_" + std::to_string(i);
        if (i % 5 == 4) {
            graph.addPass(name, QueueClass::Compute, true, [&](PassBuilder& pass) {
                if (i > 4) pass.read(simulated, Access::StorageReadCompute);
                simulated = pass.write(pass.createBuffer(name + "_buffer", 4096), Access::StorageWriteCompute);
            });
            continue;
        }
        graph.addPass(name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
            for (size_t distance : {1u, 3u, 8u}) {
                if (drawn.size() >= distance) pass.read(drawn[drawn.size() - distance], Access::SampledFragment);
            }
            if (i > 4) pass.read(simulated, Access::VertexBuffer);
            const uint32_t side = 64u << (i % 3);
            drawn.push_back(pass.write(pass.createImage(name + "_image", {VK_FORMAT_R8G8B8A8_UNORM, side, side, 1, false}),
                                       Access::ColorAttachment, LoadOp::DontCare));
        });
    }
    graph.addPass(prefix + "_nobody_needs_this", QueueClass::Compute, false, [&](PassBuilder& pass) {
        (void)pass.write(pass.createBuffer(prefix + "_unused_buffer", 64), Access::StorageWriteCompute);
    });
    graph.addPass(prefix + "_compose", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(drawn.back(), Access::SampledFragment);
        frame = pass.write(frame, Access::ColorAttachment, LoadOp::DontCare);
    });
    graph.markOutput(frame);
    return graph.take();
}

TEST(CompileWorkspace, ASecondCompileOfTheGraphAllocatesNothing) {
    const GraphDecl graph = mixedGraph(302, "workspace_test_graph");
    const DeviceDesc device = testing::fakeDiscrete();
    CompileWorkspace workspace;
    CompiledGraph compiled;
    const size_t beforeFirst = allocations;
    compile(graph, device, workspace, compiled);
    const size_t first = allocations - beforeFirst;
    EXPECT_GT(first, 300u) << "the counting operator new is not in use";
    ASSERT_EQ(compiled.passes.size(), 303u);  // every pass but the unneeded one, and the compose
    ASSERT_EQ(compiled.culled.size(), 1u);

    const size_t beforeSecond = allocations;
    compile(graph, device, workspace, compiled);
    EXPECT_EQ(allocations - beforeSecond, 0u) << "the first compile made " << first;
}

TEST(CompileWorkspace, AReusedWorkspaceGivesTheScheduleOfAFreshOne) {
    const DeviceDesc device = testing::fakeDiscrete();
    const GraphDecl large = mixedGraph(120, "large");
    const GraphDecl small = mixedGraph(17, "small");
    CompileWorkspace workspace;
    CompiledGraph compiled;
    compile(large, device, workspace, compiled);
    compile(small, device, workspace, compiled);
    EXPECT_EQ(dumpText(small, compiled), dumpText(small, compile(small, device)));
    compile(large, device, workspace, compiled);
    EXPECT_EQ(dumpText(large, compiled), dumpText(large, compile(large, device)));
}

}  // namespace
}  // namespace phantom::graph
