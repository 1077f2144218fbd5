// What binding through descriptor sets costs against push descriptors (Google Benchmark): CPU time
// to record and submit one frame of N compute passes, each binding one storage buffer and
// dispatching one workgroup, on the local device (lavapipe here) with push descriptors and with
// them turned off, in the same run. The lit demo binds about 50 times a frame. Figures only.
#include "engine/graph/builder.h"
#include "engine/graph/execute.h"
#include "engine/vk/pipelines.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

namespace {

using namespace phantom;
using namespace phantom::graph;

constexpr VkDeviceSize kBufferBytes = 3 * 4 * sizeof(float);

struct SpinPush {
    float center[2];
    float radius;
    float angle;
};

struct Binder {
    explicit Binder(bool pushDescriptors)
        : context(options(pushDescriptors)),
          layout(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}, sizeof(SpinPush),
                 VK_SHADER_STAGE_COMPUTE_BIT, "bench.layout"),
          pipeline(context, layout, "spin_triangle.comp", "bench.spin") {}

    static vk::ContextOptions options(bool pushDescriptors) {
        vk::ContextOptions result;
        result.pushDescriptors = pushDescriptors;
        return result;
    }

    vk::Context context;
    vk::PipelineLayout layout;
    vk::Pipeline pipeline;
};

Binder& binder(bool pushDescriptors) {
    static std::unique_ptr<Binder> binders[2];
    std::unique_ptr<Binder>& chosen = binders[pushDescriptors ? 1 : 0];
    if (!chosen) chosen = std::make_unique<Binder>(pushDescriptors);
    return *chosen;
}

// `count` compute passes, each writing the imported buffer through a descriptor.
GraphDecl bindingGraph(Binder& b, uint32_t count) {
    GraphBuilder graph;
    ImportDesc import;
    import.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    BufferRef output = graph.importBuffer("output", kBufferBytes, import);
    for (uint32_t i = 0; i < count; ++i) {
        graph.addPass("bind" + std::to_string(i), QueueClass::Compute, false, [&](PassBuilder& pass) {
            output = pass.write(output, Access::StorageWriteCompute);
            return [&b, target = output, i](PassContext& ctx) {
                vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, b.pipeline.handle());
                vk::DescriptorPush()
                    .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                    .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, b.layout);
                const SpinPush push{{0.0f, 0.0f}, 1.0f, static_cast<float>(i)};
                vkCmdPushConstants(ctx.cmd, b.layout.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
                vkCmdDispatch(ctx.cmd, 1, 1, 1);
            };
        });
    }
    graph.markOutput(output);
    return graph.take();
}

// Args: push descriptors (1) or descriptor sets (0), passes per frame.
void BM_BindRecordSubmit(benchmark::State& state) {
    const bool push = state.range(0) != 0;
    Binder& b = binder(push);
    Executor executor(b.context, 2);
    executor.setGraph(bindingGraph(b, static_cast<uint32_t>(state.range(1))));
    std::vector<vk::Buffer> outputs;
    for (int i = 0; i < 2; ++i) {
        outputs.emplace_back(b.context, vk::BufferInfo{kBufferBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::None, {}},
                             "output#" + std::to_string(i));
    }
    for (auto _ : state) {
        const uint32_t slot = executor.beginFrame();
        executor.bindBuffer(0, outputs[slot].handle());
        const auto start = std::chrono::steady_clock::now();
        executor.submitFrame();
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        executor.takeTimings();
    }
    executor.finish();
    state.SetLabel(b.context.describeDescriptorBinding());
    state.counters["time_per_bind"] = benchmark::Counter(
        static_cast<double>(state.range(1)), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BindRecordSubmit)
    ->ArgNames({"push", "passes"})
    ->ArgsProduct({{1, 0}, {50, 500}})
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
