// Golden schedules: small graphs, compiled for hand-written fake devices, compared as text with the
// schedule worked out by hand from the Vulkan synchronization rules. No GPU, no Vulkan driver.
#include "engine/graph/builder.h"
#include "engine/graph/compile.h"
#include "engine/graph/dump.h"
#include "tests/graph/fake_devices.h"

#include <gtest/gtest.h>

namespace phantom::graph {
namespace {

using testing::fakeDiscrete;
using testing::fakeLavapipe;

constexpr VkImageUsageFlags kOutputUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

ImageDesc rgba8(uint32_t size) { return {VK_FORMAT_R8G8B8A8_UNORM, size, size, 1, false}; }

ImageRef importOutput(GraphBuilder& graph) {
    ImportDesc import;
    import.imageUsage = kOutputUsage;
    return graph.importImage("out", rgba8(64), import);
}

ClearValue black() { return ClearValue{{0, 0, 0, 1}}; }

std::string compileToText(const GraphBuilder& graph, const DeviceDesc& device) {
    return dumpText(graph.decl(), compile(graph.decl(), device));
}

TEST(CompileSchedule, CullsAPassNobodyNeeds) {
    GraphBuilder graph;
    ImageRef out = importOutput(graph);
    ImageRef x;
    graph.addPass("shade", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        x = pass.write(pass.createImage("x", rgba8(64)), Access::ColorAttachment, LoadOp::Clear, black());
    });
    graph.addPass("compose", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(x, Access::SampledFragment);
        out = pass.write(out, Access::ColorAttachment, LoadOp::DontCare);
    });
    graph.addPass("unused", QueueClass::Compute, false, [&](PassBuilder& pass) {
        (void)pass.write(pass.createBuffer("y", 1024), Access::StorageWriteCompute);
    });
    graph.markOutput(out);

    EXPECT_EQ(compileToText(graph, fakeLavapipe()),
              "device fake-lavapipe, views 1\n"
              "lanes graphics=family 0 queue 0, async-compute=family 0 queue 0, transfer=family 0 queue 0\n"
              "culled unused\n"
              "batch graphics#1\n"
              "  pass 0 shade (graphics)\n"
              "    before image x UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "  pass 1 compose (graphics)\n"
              "    before image x COLOR_ATTACHMENT -> SHADER_READ_ONLY src COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_WRITE dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
              "    before image out UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "resource out image R8G8B8A8_UNORM 64x64 layers 1 passes 1..1 usage TRANSFER_SRC|COLOR_ATTACHMENT "
              "exclusive imported\n"
              "resource x image R8G8B8A8_UNORM 64x64 layers 1 passes 0..1 usage SAMPLED|COLOR_ATTACHMENT "
              "exclusive heap 0 offset 0 size 16384\n"
              "resource y buffer 1024 unused\n"
              "memory 1 heaps 16384 bytes, unaliased 16384\n");
}

TEST(CompileSchedule, ReadAfterWriteAndWriteAfterRead) {
    GraphBuilder graph;
    ImageRef out = importOutput(graph);
    ImageRef t;
    graph.addPass("draw_t", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        t = pass.write(pass.createImage("t", rgba8(32)), Access::ColorAttachment, LoadOp::Clear, black());
    });
    graph.addPass("read_t", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(t, Access::SampledFragment);
        out = pass.write(out, Access::ColorAttachment, LoadOp::DontCare);
    });
    // Declared after read_t but overwriting what read_t samples: it must wait for read_t (WAR).
    graph.addPass("redraw_t", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        t = pass.write(t, Access::ColorAttachment);
    });
    graph.addPass("read_t_again", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(t, Access::SampledFragment);
        out = pass.write(out, Access::ColorAttachment);
    });
    graph.markOutput(out);

    EXPECT_EQ(compileToText(graph, fakeLavapipe()),
              "device fake-lavapipe, views 1\n"
              "lanes graphics=family 0 queue 0, async-compute=family 0 queue 0, transfer=family 0 queue 0\n"
              "culled none\n"
              "batch graphics#1\n"
              "  pass 0 draw_t (graphics)\n"
              "    before image t UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "  pass 1 read_t (graphics)\n"
              "    before image t COLOR_ATTACHMENT -> SHADER_READ_ONLY src COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_WRITE dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
              "    before image out UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "  pass 2 redraw_t (graphics)\n"
              "    before image t SHADER_READ_ONLY -> COLOR_ATTACHMENT src FRAGMENT_SHADER NONE dst "
              "COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "  pass 3 read_t_again (graphics)\n"
              "    before image t COLOR_ATTACHMENT -> SHADER_READ_ONLY src COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_WRITE dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
              "    before image out COLOR_ATTACHMENT -> COLOR_ATTACHMENT src COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_WRITE dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "resource out image R8G8B8A8_UNORM 64x64 layers 1 passes 1..3 usage TRANSFER_SRC|COLOR_ATTACHMENT "
              "exclusive imported\n"
              "resource t image R8G8B8A8_UNORM 32x32 layers 1 passes 0..3 usage SAMPLED|COLOR_ATTACHMENT "
              "exclusive heap 0 offset 0 size 4096\n"
              "memory 1 heaps 4096 bytes, unaliased 4096\n");
}

GraphBuilder asyncSimulationGraph() {
    GraphBuilder graph;
    ImageRef out = importOutput(graph);
    ImageRef field;
    BufferRef vertices;
    graph.addPass("simulate", QueueClass::Compute, true, [&](PassBuilder& pass) {
        field = pass.write(pass.createImage("field", {VK_FORMAT_R16G16B16A16_SFLOAT, 32, 32, 1, false}),
                           Access::StorageWriteCompute);
        vertices = pass.write(pass.createBuffer("vertices", 4096), Access::StorageWriteCompute);
    });
    graph.addPass("draw", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(vertices, Access::VertexBuffer);
        pass.read(field, Access::SampledFragment);
        out = pass.write(out, Access::ColorAttachment, LoadOp::Clear, black());
    });
    graph.markOutput(out);
    return graph;
}

TEST(CompileSchedule, AsyncComputeOnItsOwnFamilyWaitsBySemaphore) {
    EXPECT_EQ(compileToText(asyncSimulationGraph(), fakeDiscrete()),
              "device fake-discrete, views 1\n"
              "lanes graphics=family 0 queue 0, async-compute=family 1 queue 0, transfer=family 2 queue 0\n"
              "culled none\n"
              "batch async-compute#1\n"
              "  pass 0 simulate (compute)\n"
              "    before image field UNDEFINED -> GENERAL src NONE NONE dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "batch graphics#1 wait async-compute#1 at VERTEX_ATTRIBUTE_INPUT|FRAGMENT_SHADER\n"
              "  pass 1 draw (graphics)\n"
              "    before image field GENERAL -> SHADER_READ_ONLY src FRAGMENT_SHADER NONE dst FRAGMENT_SHADER "
              "SHADER_SAMPLED_READ\n"
              "    before image out UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "resource out image R8G8B8A8_UNORM 64x64 layers 1 passes 1..1 usage TRANSFER_SRC|COLOR_ATTACHMENT "
              "exclusive imported\n"
              "resource field image R16G16B16A16_SFLOAT 32x32 layers 1 passes 0..1 usage SAMPLED|STORAGE "
              "concurrent 0 1 heap 0 offset 0 size 8192\n"
              "resource vertices buffer 4096 passes 0..1 usage STORAGE|VERTEX concurrent 0 1 heap 0 offset 8192 "
              "size 4096\n"
              "memory 1 heaps 12288 bytes, unaliased 12288\n");
}

TEST(CompileSchedule, AsyncComputeOnOneQueueKeepsTheSameShape) {
    EXPECT_EQ(compileToText(asyncSimulationGraph(), fakeLavapipe()),
              "device fake-lavapipe, views 1\n"
              "lanes graphics=family 0 queue 0, async-compute=family 0 queue 0, transfer=family 0 queue 0\n"
              "culled none\n"
              "batch async-compute#1\n"
              "  pass 0 simulate (compute)\n"
              "    before image field UNDEFINED -> GENERAL src NONE NONE dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "batch graphics#1 wait async-compute#1 at VERTEX_ATTRIBUTE_INPUT|FRAGMENT_SHADER\n"
              "  pass 1 draw (graphics)\n"
              "    before image field GENERAL -> SHADER_READ_ONLY src FRAGMENT_SHADER NONE dst FRAGMENT_SHADER "
              "SHADER_SAMPLED_READ\n"
              "    before image out UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "resource out image R8G8B8A8_UNORM 64x64 layers 1 passes 1..1 usage TRANSFER_SRC|COLOR_ATTACHMENT "
              "exclusive imported\n"
              "resource field image R16G16B16A16_SFLOAT 32x32 layers 1 passes 0..1 usage SAMPLED|STORAGE "
              "exclusive heap 0 offset 0 size 8192\n"
              "resource vertices buffer 4096 passes 0..1 usage STORAGE|VERTEX exclusive heap 0 offset 8192 "
              "size 4096\n"
              "memory 1 heaps 12288 bytes, unaliased 12288\n");
}

TEST(CompileSchedule, DepthReadOnlyWithStencilWrite) {
    GraphBuilder graph;
    ImageRef out = importOutput(graph);
    ImageRef depth;
    ClearValue clear{};
    clear.depthStencil = {1.0f, 0};
    graph.addPass("phantom_depth", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        depth = pass.write(pass.createImage("depth", {VK_FORMAT_D32_SFLOAT_S8_UINT, 64, 64, 1, false}),
                           Access::DepthStencilAttachment, LoadOp::Clear, clear);
    });
    graph.addPass("shadow_volumes", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        depth = pass.write(depth, Access::DepthReadStencilWrite, LoadOp::Clear, clear);
    });
    graph.addPass("lighting", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(depth, Access::DepthRead);
        out = pass.write(out, Access::ColorAttachment, LoadOp::Clear, black());
    });
    graph.markOutput(out);

    EXPECT_EQ(compileToText(graph, fakeLavapipe()),
              "device fake-lavapipe, views 1\n"
              "lanes graphics=family 0 queue 0, async-compute=family 0 queue 0, transfer=family 0 queue 0\n"
              "culled none\n"
              "batch graphics#1\n"
              "  pass 0 phantom_depth (graphics)\n"
              "    before image depth UNDEFINED -> DEPTH_STENCIL_ATTACHMENT src NONE NONE dst "
              "EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS "
              "DEPTH_STENCIL_ATTACHMENT_READ|DEPTH_STENCIL_ATTACHMENT_WRITE\n"
              "  pass 1 shadow_volumes (graphics)\n"
              "    before image depth DEPTH_STENCIL_ATTACHMENT -> DEPTH_READ_ONLY_STENCIL_ATTACHMENT src "
              "EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_WRITE dst "
              "EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS "
              "DEPTH_STENCIL_ATTACHMENT_READ|DEPTH_STENCIL_ATTACHMENT_WRITE\n"
              "  pass 2 lighting (graphics)\n"
              "    before image depth DEPTH_READ_ONLY_STENCIL_ATTACHMENT -> DEPTH_STENCIL_READ_ONLY src "
              "EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_WRITE dst "
              "EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_READ\n"
              "    before image out UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "resource out image R8G8B8A8_UNORM 64x64 layers 1 passes 2..2 usage TRANSFER_SRC|COLOR_ATTACHMENT "
              "exclusive imported\n"
              "resource depth image D32_SFLOAT_S8_UINT 64x64 layers 1 passes 0..2 usage DEPTH_STENCIL_ATTACHMENT "
              "exclusive heap 0 offset 0 size 32768\n"
              "memory 1 heaps 32768 bytes, unaliased 32768\n");
}

TEST(CompileSchedule, TwoTransientsWithDisjointLifetimesShareMemory) {
    GraphBuilder graph;
    ImportDesc readback;
    readback.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    BufferRef outA = graph.importBuffer("out_a", 1024, readback);
    BufferRef outB = graph.importBuffer("out_b", 1024, readback);
    ImageRef a, b;
    graph.addPass("fill_a", QueueClass::Compute, false, [&](PassBuilder& pass) {
        a = pass.write(pass.createImage("a", rgba8(16)), Access::StorageWriteCompute);
    });
    graph.addPass("copy_a", QueueClass::Transfer, false, [&](PassBuilder& pass) {
        pass.read(a, Access::TransferSrc);
        outA = pass.write(outA, Access::TransferDst);
    });
    graph.addPass("fill_b", QueueClass::Compute, false, [&](PassBuilder& pass) {
        b = pass.write(pass.createImage("b", rgba8(16)), Access::StorageWriteCompute);
    });
    graph.addPass("copy_b", QueueClass::Transfer, false, [&](PassBuilder& pass) {
        pass.read(b, Access::TransferSrc);
        outB = pass.write(outB, Access::TransferDst);
    });
    graph.markOutput(outA);
    graph.markOutput(outB);

    EXPECT_EQ(compileToText(graph, fakeLavapipe()),
              "device fake-lavapipe, views 1\n"
              "lanes graphics=family 0 queue 0, async-compute=family 0 queue 0, transfer=family 0 queue 0\n"
              "culled none\n"
              "batch graphics#1\n"
              "  pass 0 fill_a (compute)\n"
              "    before image a UNDEFINED -> GENERAL src NONE NONE dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "  pass 1 copy_a (transfer)\n"
              "    before image a GENERAL -> TRANSFER_SRC src COMPUTE_SHADER SHADER_STORAGE_WRITE dst COPY "
              "TRANSFER_READ\n"
              "    after memory src COPY TRANSFER_WRITE dst HOST HOST_READ\n"
              "  pass 2 fill_b (compute)\n"
              "    before image b UNDEFINED -> GENERAL src COPY NONE dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "  pass 3 copy_b (transfer)\n"
              "    before image b GENERAL -> TRANSFER_SRC src COMPUTE_SHADER SHADER_STORAGE_WRITE dst COPY "
              "TRANSFER_READ\n"
              "    after memory src COPY TRANSFER_WRITE dst HOST HOST_READ\n"
              "resource out_a buffer 1024 passes 1..1 usage TRANSFER_DST exclusive imported\n"
              "resource out_b buffer 1024 passes 3..3 usage TRANSFER_DST exclusive imported\n"
              "resource a image R8G8B8A8_UNORM 16x16 layers 1 passes 0..1 usage TRANSFER_SRC|STORAGE exclusive "
              "heap 0 offset 0 size 1024\n"
              "resource b image R8G8B8A8_UNORM 16x16 layers 1 passes 2..3 usage TRANSFER_SRC|STORAGE exclusive "
              "heap 0 offset 0 size 1024 aliases a\n"
              "memory 1 heaps 1024 bytes, unaliased 2048\n");
}

TEST(CompileSchedule, PerViewImagesCarryTheViewCount) {
    GraphBuilder graph(2);
    ImportDesc import;
    import.imageUsage = kOutputUsage;
    ImageRef eyes = graph.importImage("eyes", {VK_FORMAT_R8G8B8A8_UNORM, 64, 64, 1, true}, import);
    graph.addPass("stereo", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        eyes = pass.write(eyes, Access::ColorAttachment, LoadOp::Clear, black());
    });
    graph.markOutput(eyes);
    EXPECT_EQ(compileToText(graph, fakeLavapipe()),
              "device fake-lavapipe, views 2\n"
              "lanes graphics=family 0 queue 0, async-compute=family 0 queue 0, transfer=family 0 queue 0\n"
              "culled none\n"
              "batch graphics#1\n"
              "  pass 0 stereo (graphics)\n"
              "    before image eyes UNDEFINED -> COLOR_ATTACHMENT src NONE NONE dst COLOR_ATTACHMENT_OUTPUT "
              "COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "resource eyes image R8G8B8A8_UNORM 64x64 layers 2 passes 0..0 usage TRANSFER_SRC|COLOR_ATTACHMENT "
              "exclusive imported\n"
              "memory 0 heaps 0 bytes, unaliased 0\n");
}

}  // namespace
}  // namespace phantom::graph

namespace phantom::graph {
namespace {

TEST(CompileSchedule, AReusedRangeDependsOnlyOnItsLatestOccupant) {
    GraphBuilder graph;
    ImportDesc readback;
    readback.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    std::vector<ImageRef> scratch;
    for (int i = 0; i < 3; ++i) {
        BufferRef out = graph.importBuffer("out" + std::to_string(i), 1024, readback);
        ImageRef s = graph.createImage("s" + std::to_string(i), rgba8(16));
        graph.addPass("fill" + std::to_string(i), QueueClass::Compute, false,
                      [&](PassBuilder& pass) { s = pass.write(s, Access::StorageWriteCompute); });
        graph.addPass("copy" + std::to_string(i), QueueClass::Transfer, false, [&](PassBuilder& pass) {
            pass.read(s, Access::TransferSrc);
            out = pass.write(out, Access::TransferDst);
        });
        graph.markOutput(out);
        scratch.push_back(s);
    }
    CompiledGraph compiled = compile(graph.decl(), fakeLavapipe());
    EXPECT_EQ(compiled.resources[scratch[1].id].aliases, std::vector<uint32_t>{scratch[0].id});
    EXPECT_EQ(compiled.resources[scratch[2].id].aliases, std::vector<uint32_t>{scratch[1].id});
    EXPECT_EQ(compiled.heaps.at(0).size, 1024u);
}

}  // namespace
}  // namespace phantom::graph

namespace phantom::graph {
namespace {

TEST(CompileSchedule, APassWithASideEffectIsNeverCulled) {
    GraphBuilder graph;
    ImageRef out = importOutput(graph);
    graph.addPass("draw", QueueClass::Graphics, false,
                  [&](PassBuilder& pass) { out = pass.write(out, Access::ColorAttachment, LoadOp::Clear, black()); });
    graph.addPass("count_pixels", QueueClass::Compute, false, [&](PassBuilder& pass) {
        (void)pass.write(pass.createBuffer("histogram", 1024), Access::StorageWriteCompute);
        pass.sideEffect();
    });
    graph.addPass("unused", QueueClass::Compute, false,
                  [&](PassBuilder& pass) { (void)pass.write(pass.createBuffer("scratch", 64), Access::StorageWriteCompute); });
    graph.markOutput(out);
    const CompiledGraph compiled = compile(graph.decl(), fakeLavapipe());
    EXPECT_EQ(compiled.culled, std::vector<std::string>{"unused"});
    ASSERT_EQ(compiled.passes.size(), 2u);
    EXPECT_EQ(compiled.passes[1].name, "count_pixels");
}

}  // namespace
}  // namespace phantom::graph
