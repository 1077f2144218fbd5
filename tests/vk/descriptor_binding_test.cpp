// Both ways of binding descriptors (engine/vk/descriptors.h), on lavapipe under validation with
// synchronization validation: push descriptors, and descriptor sets from an arena, forced by
// ContextOptions::pushDescriptors = false. Results are checked against the shader's formula on the CPU.
#include "engine/vk/descriptors.h"
#include "engine/vk/one_shot.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace phantom::vk {
namespace {

struct SpinPush {
    float center[2];
    float radius;
    float angle;
};

ContextOptions lavapipe(bool pushDescriptors) {
    ContextOptions options;
    options.validate = true;
    options.device = "llvmpipe";
    options.applicationName = "descriptor_binding_test";
    options.pushDescriptors = pushDescriptors;
    return options;
}

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) { return (value + alignment - 1) / alignment * alignment; }

class DescriptorBindingTest : public ::testing::TestWithParam<bool> {};

TEST(DescriptorBinding, PushDescriptorsCanBeTurnedOff) {
    Context pushing(lavapipe(true));
    ASSERT_TRUE(pushing.hasPushDescriptorExtension()) << "lavapipe is expected to have VK_KHR_push_descriptor";
    EXPECT_EQ(pushing.descriptorBinding(), DescriptorBinding::Push);
    EXPECT_EQ(descriptorSetLayoutFlags(pushing), VkDescriptorSetLayoutCreateFlags{VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR});
    EXPECT_EQ(pushing.describeDescriptorBinding(), "push descriptors");

    Context sets(lavapipe(false));
    EXPECT_EQ(sets.descriptorBinding(), DescriptorBinding::Sets);
    EXPECT_EQ(descriptorSetLayoutFlags(sets), VkDescriptorSetLayoutCreateFlags{0});
    EXPECT_EQ(sets.describeDescriptorBinding(), "descriptor sets (push descriptors turned off)");
    EXPECT_EQ(sets.cmdPushDescriptorSet, nullptr);
}

// 300 binds in one command buffer, each to its own slice of one buffer: more sets than one pool
// holds, so the arena must grow, and every dispatch must see its own slice.
TEST_P(DescriptorBindingTest, EveryBindSeesItsOwnDescriptors) {
    Context context(lavapipe(GetParam()));
    const uint32_t draws = 300;
    const VkDeviceSize triangleBytes = 3 * 4 * sizeof(float);
    const VkDeviceSize stride = alignUp(triangleBytes, context.properties().limits.minStorageBufferOffsetAlignment);
    Buffer out(context, {stride * draws, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, HostAccess::Readback, {}}, "out");
    PipelineLayout layout(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                          sizeof(SpinPush), VK_SHADER_STAGE_COMPUTE_BIT, "spin.layout");
    Pipeline pipeline(context, layout, "spin_triangle.comp", "spin");
    submitOnce(context, [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
        for (uint32_t i = 0; i < draws; ++i) {
            DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out.handle(), stride * i, triangleBytes)
                .push(context, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout);
            const SpinPush push{{0.0f, 0.0f}, 1.0f + static_cast<float>(i), 0.0f};
            vkCmdPushConstants(cmd, layout.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(cmd, 1, 1, 1);
        }
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = 1;
        dependency.pMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(cmd, &dependency);
    });
    const auto* bytes = static_cast<const std::byte*>(out.mapped());
    for (uint32_t i = 0; i < draws; ++i) {
        const auto* vertex = reinterpret_cast<const float*>(bytes + stride * i);
        const double radius = 1.0 + i;
        for (int v = 0; v < 3; ++v) {
            const double angle = 2.0 * M_PI * v / 3.0;  // spin_triangle.comp with angle 0 about the origin
            ASSERT_NEAR(vertex[4 * v + 0], radius * std::cos(angle), 1e-4 * radius) << "dispatch " << i << " vertex " << v;
            ASSERT_NEAR(vertex[4 * v + 1], radius * std::sin(angle), 1e-4 * radius) << "dispatch " << i << " vertex " << v;
        }
    }
    EXPECT_EQ(context.validationMessageCount(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, DescriptorBindingTest, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& param) { return param.param ? "Push" : "Sets"; });

TEST(DescriptorArena, GrowsOnDemandAndKeepsItsPoolsAcrossResets) {
    Context context(lavapipe(false));
    PipelineLayout layout(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
                          0, 0, "two.layout");
    DescriptorArena arena(context, "arena");
    EXPECT_EQ(arena.poolCount(), 0u);
    for (int i = 0; i < 300; ++i) ASSERT_NE(arena.allocate(layout.setLayout()), VK_NULL_HANDLE);
    const size_t pools = arena.poolCount();
    EXPECT_GT(pools, 1u);
    EXPECT_EQ(arena.setsSinceReset(), 300u);
    arena.reset();
    EXPECT_EQ(arena.setsSinceReset(), 0u);
    for (int i = 0; i < 300; ++i) ASSERT_NE(arena.allocate(layout.setLayout()), VK_NULL_HANDLE);
    EXPECT_EQ(arena.poolCount(), pools) << "a reset arena reuses its pools";
    EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(DescriptorArena, BindingWithoutAnArenaIsAnError) {
    Context context(lavapipe(false));
    PipelineLayout layout(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}, 0, 0, "l");
    Buffer buffer(context, {256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, HostAccess::None, {}}, "b");
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    VkCommandPool pool = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool), VK_SUCCESS);
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool;
    allocate.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    ASSERT_EQ(vkAllocateCommandBuffers(context.device(), &allocate, &cmd), VK_SUCCESS);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    ASSERT_EQ(vkBeginCommandBuffer(cmd, &begin), VK_SUCCESS);
    DescriptorPush bind;
    bind.buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer.handle());
    try {
        bind.push(context, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout);
        ADD_FAILURE() << "binding into a command buffer without an arena did not throw";
    } catch (const std::logic_error& error) {
        EXPECT_NE(std::string(error.what()).find("no descriptor arena"), std::string::npos) << error.what();
    }
    {
        DescriptorArena arena(context, "arena");
        ScopedDescriptorArena attach(context, cmd, arena);
        EXPECT_NO_THROW(bind.push(context, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout));
        EXPECT_EQ(arena.setsSinceReset(), 1u);
        vkEndCommandBuffer(cmd);
        vkResetCommandPool(context.device(), pool, 0);  // the set dies with the arena; the buffer forgets it first
    }
    EXPECT_EQ(context.descriptorArena(cmd), nullptr) << "the scope detaches the arena";
    vkDestroyCommandPool(context.device(), pool, nullptr);
    EXPECT_EQ(context.validationMessageCount(), 0u);
}

}  // namespace
}  // namespace phantom::vk
