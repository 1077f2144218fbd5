// Frame-graph overhead (Google Benchmark): compile time for graphs of 10 to 10000 passes (with the
// transient heap bytes the memory plan needs), CPU record+submit time per frame for 10 to 1000 passes, and the GPU time of the demo passthrough frame on the local
// Vulkan device (lavapipe here). Figures only: nothing here fails on time.
#include "apps/phantom-hmd/demo_frame.h"
#include "engine/graph/builder.h"
#include "engine/graph/compile.h"
#include "engine/graph/execute.h"
#include "tests/graph/fake_devices.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

namespace {

using namespace phantom;
using namespace phantom::graph;

constexpr VkDeviceSize kBufferBytes = 256;

// A chain of `count` transfer passes, each copying its predecessor's buffer into a new one, every
// fourth on the async lane (as compute) so that the schedule has cross-lane semaphores; the last
// writes an imported output. Every pass is needed, none is culled.
GraphDecl chainGraph(uint32_t count, bool recordCopies) {
    GraphBuilder graph;
    ImportDesc outputImport;
    outputImport.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    BufferRef output = graph.importBuffer("output", kBufferBytes, outputImport);
    BufferRef previous;
    for (uint32_t i = 0; i < count; ++i) {
        const bool async = i % 4 == 3;
        const bool last = i + 1 == count;
        graph.addPass("pass" + std::to_string(i), async ? QueueClass::Compute : QueueClass::Transfer, async,
                      [&](PassBuilder& pass) -> std::function<void(PassContext&)> {
                          const bool hasSource = i > 0;
                          if (hasSource) pass.read(previous, Access::TransferSrc);
                          BufferRef target = last ? output : pass.createBuffer("buffer" + std::to_string(i), kBufferBytes);
                          BufferRef written = pass.write(target, Access::TransferDst);
                          const BufferRef source = hasSource ? previous : BufferRef{};
                          previous = written;
                          if (last) output = written;
                          if (!recordCopies) return nullptr;
                          return [hasSource, source, destination = written](PassContext& ctx) {
                              if (hasSource) {
                                  VkBufferCopy region{0, 0, kBufferBytes};
                                  vkCmdCopyBuffer(ctx.cmd, ctx.buffer(source), ctx.buffer(destination), 1, &region);
                              } else {
                                  vkCmdFillBuffer(ctx.cmd, ctx.buffer(destination), 0, kBufferBytes, 1u);
                              }
                          };
                      });
    }
    graph.markOutput(output);
    return graph.take();
}

// A wider graph with longer lifetimes: pass i draws image i (three sizes, in turn) while sampling
// the images of passes i-1, i-3 and i-8, so up to nine transients of mixed sizes are live at once
// and the memory plan has real choices; the last pass draws into an imported output.
GraphDecl layeredGraph(uint32_t count) {
    GraphBuilder graph;
    ImportDesc outputImport;
    outputImport.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    const ImageDesc outputDesc{VK_FORMAT_R8G8B8A8_UNORM, 256, 256, 1, false};
    ImageRef output = graph.importImage("output", outputDesc, outputImport);
    std::vector<ImageRef> drawn;
    for (uint32_t i = 0; i < count; ++i) {
        const bool last = i + 1 == count;
        graph.addPass("pass" + std::to_string(i), QueueClass::Graphics, false, [&](PassBuilder& pass) {
            for (uint32_t distance : {1u, 3u, 8u}) {
                if (i >= distance) pass.read(drawn[i - distance], Access::SampledFragment);
            }
            const uint32_t side = 64u << (i % 3);
            ImageRef target =
                last ? output : pass.createImage("image" + std::to_string(i), {VK_FORMAT_R8G8B8A8_UNORM, side, side, 1, false});
            ImageRef written = pass.write(target, Access::ColorAttachment, LoadOp::DontCare);
            if (last) output = written;
            drawn.push_back(written);
        });
    }
    graph.markOutput(output);
    return graph.take();
}

void compileBench(benchmark::State& state, const GraphDecl& graph) {
    const DeviceDesc device = graph::testing::fakeDiscrete();
    VkDeviceSize heapBytes = 0, unaliasedBytes = 0;
    for (auto _ : state) {
        CompiledGraph compiled = compile(graph, device);
        benchmark::DoNotOptimize(compiled.passes.data());
        heapBytes = 0;
        for (const Heap& heap : compiled.heaps) heapBytes += heap.size;
        unaliasedBytes = compiled.unaliasedBytes;
    }
    state.counters["heap_bytes"] = static_cast<double>(heapBytes);
    state.counters["unaliased_bytes"] = static_cast<double>(unaliasedBytes);
    // Seconds per pass, so the sizes compare directly (the ratio shows how compile scales).
    state.counters["time_per_pass"] = benchmark::Counter(
        static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Compile(benchmark::State& state) {
    compileBench(state, chainGraph(static_cast<uint32_t>(state.range(0)), false));
}
BENCHMARK(BM_Compile)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_CompileLayered(benchmark::State& state) {
    compileBench(state, layeredGraph(static_cast<uint32_t>(state.range(0))));
}
BENCHMARK(BM_CompileLayered)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

std::unique_ptr<vk::Context>& sharedContext() {
    static std::unique_ptr<vk::Context> context = std::make_unique<vk::Context>(vk::ContextOptions{});
    return context;
}

// CPU time of recording and submitting one frame (the wait for a free frame slot is excluded).
void BM_RecordSubmit(benchmark::State& state) {
    vk::Context& context = *sharedContext();
    Executor executor(context, 2);
    executor.setGraph(chainGraph(static_cast<uint32_t>(state.range(0)), true));
    std::vector<vk::Buffer> outputs;
    for (int i = 0; i < 2; ++i) {
        outputs.emplace_back(context, vk::BufferInfo{kBufferBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                     vk::HostAccess::None, {}},
                             "output#" + std::to_string(i));
    }
    const uint32_t outputId = 0;
    for (auto _ : state) {
        const uint32_t slot = executor.beginFrame();
        executor.bindBuffer(outputId, outputs[slot].handle());
        const auto start = std::chrono::steady_clock::now();
        executor.submitFrame();
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        executor.takeTimings();
    }
    executor.finish();
    state.counters["batches"] = static_cast<double>(executor.compiled().batches.size());
    state.counters["time_per_pass"] = benchmark::Counter(
        static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RecordSubmit)->Arg(10)->Arg(100)->Arg(1000)->UseManualTime()->Unit(benchmark::kMicrosecond);

// The demo passthrough frame: wall time per frame with 2 in flight, and the GPU time summed over
// its passes (timestamps), at two resolutions.
void BM_PassthroughFrame(benchmark::State& state) {
    vk::Context& context = *sharedContext();
    const apps::DemoSize size{static_cast<uint32_t>(state.range(0)), static_cast<uint32_t>(state.range(1)), 1};
    apps::DemoFrame demo(context, size, 2);
    Executor executor(context, 2);
    executor.setGraph(demo.buildGraph());
    double gpuMs = 0;
    size_t timedFrames = 0;
    for (auto _ : state) {
        const uint32_t slot = executor.beginFrame();
        for (const FrameTiming& timing : executor.takeTimings()) {
            for (const auto& pass : timing.passGpuMs) gpuMs += pass.value_or(0.0);
            ++timedFrames;
        }
        demo.prepare(executor, slot, executor.frameIndex());
        executor.submitFrame();
    }
    executor.finish();
    for (const FrameTiming& timing : executor.takeTimings()) {
        for (const auto& pass : timing.passGpuMs) gpuMs += pass.value_or(0.0);
        ++timedFrames;
    }
    state.counters["gpu_ms_per_frame"] = timedFrames ? gpuMs / static_cast<double>(timedFrames) : 0.0;
    state.counters["megapixels"] = static_cast<double>(size.width) * size.height / 1e6;
}
BENCHMARK(BM_PassthroughFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
