// Every way compile() rejects a graph, each with the message a user would need to fix it.
#include "engine/graph/builder.h"
#include "engine/graph/compile.h"
#include "tests/graph/fake_devices.h"

#include <gtest/gtest.h>

namespace phantom::graph {
namespace {

using testing::fakeDiscrete;
using testing::fakeLavapipe;

std::string compileError(const GraphDecl& graph, const DeviceDesc& device) {
    try {
        compile(graph, device);
    } catch (const CompileError& error) {
        return error.what();
    }
    return "(compiled without error)";
}

ResourceDecl image(std::string name, bool output = false) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.image = {VK_FORMAT_R8G8B8A8_UNORM, 16, 16, 1, false};
    if (output) {
        decl.import = ImportDesc{};
        decl.import->imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
        decl.output = true;
    }
    return decl;
}

PassDecl passUsing(std::string name, std::vector<ResourceUse> uses, QueueClass queue = QueueClass::Graphics) {
    PassDecl pass;
    pass.name = std::move(name);
    pass.queue = queue;
    pass.uses = std::move(uses);
    return pass;
}

TEST(CompileErrors, Cycle) {
    // a samples x as written by b, b samples y as written by a: neither can go first.
    GraphDecl graph;
    graph.resources = {image("x", true), image("y", true)};
    graph.passes = {passUsing("a", {{0, 1, Access::SampledFragment}, {1, 0, Access::ColorAttachment}}),
                    passUsing("b", {{1, 1, Access::SampledFragment}, {0, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()), "the graph has a cycle: 'a' -> 'b' -> 'a'");
}

TEST(CompileErrors, ReadOfAVersionNobodyWrites) {
    GraphDecl graph;
    graph.resources = {image("x", true), image("out", true)};
    graph.passes = {passUsing("a", {{0, 2, Access::SampledFragment}, {1, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()),
              "pass 'a' (resource 'x'): reads version 2, which no pass writes");
}

TEST(CompileErrors, ReadOfATransientBeforeAnyWrite) {
    GraphDecl graph;
    graph.resources = {image("scratch"), image("out", true)};
    graph.passes = {passUsing("a", {{0, 0, Access::SampledFragment}, {1, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()),
              "pass 'a' (resource 'scratch'): reads the transient before any pass writes it");
}

TEST(CompileErrors, AccessTheQueueCannotPerform) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.passes = {passUsing("blur", {{0, 0, Access::ColorAttachment}}, QueueClass::Compute)};
    EXPECT_EQ(compileError(graph, fakeLavapipe()),
              "pass 'blur' (resource 'out'): a compute pass cannot perform color-attachment");
}

TEST(CompileErrors, DeviceWithoutAGraphicsAndComputeFamily) {
    DeviceDesc device = fakeLavapipe();
    device.name = "fake-no-compute";
    device.families = {{kQueueGraphics | kQueueTransfer, 1, 64}};
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.passes = {passUsing("draw", {{0, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, device), "device 'fake-no-compute' has no queue family with graphics and compute");
}

TEST(CompileErrors, TwoWritersOfOneVersion) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.passes = {passUsing("a", {{0, 0, Access::ColorAttachment}}), passUsing("b", {{0, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()), "version 1 of 'out' is written by both pass 'a' and pass 'b'");
}

TEST(CompileErrors, FormatTheDeviceCannotUseThatWay) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.resources[0].image.format = VK_FORMAT_R8G8B8A8_SRGB;
    graph.resources[0].import->imageUsage = VK_IMAGE_USAGE_STORAGE_BIT;
    graph.passes = {passUsing("tonemap", {{0, 0, Access::StorageWriteCompute}}, QueueClass::Compute)};
    EXPECT_EQ(compileError(graph, fakeLavapipe()),
              "pass 'tonemap' (resource 'out'): device 'fake-lavapipe' cannot use format 43 for "
              "storage-write-compute");
}

TEST(CompileErrors, ImportCreatedWithoutTheUsage) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.resources[0].import->imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT;
    graph.passes = {passUsing("draw", {{0, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()),
              "pass 'draw' (resource 'out'): the imported image was not created with the usage color-attachment "
              "needs");
}

TEST(CompileErrors, ExclusiveImportUsedOnTwoFamilies) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.resources[0].import->imageUsage |= VK_IMAGE_USAGE_STORAGE_BIT;
    PassDecl simulate = passUsing("simulate", {{0, 0, Access::StorageWriteCompute}}, QueueClass::Compute);
    simulate.async = true;
    graph.passes = {simulate, passUsing("draw", {{0, 1, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeDiscrete()),
              "imported 'out' is used on queue family 0 but was not created for concurrent use by it");
    graph.resources[0].import->queueFamilies = {0, 1};
    EXPECT_EQ(compileError(graph, fakeDiscrete()), "(compiled without error)");
}

TEST(CompileErrors, MoreViewsThanTheDeviceHas) {
    GraphDecl graph;
    graph.viewCount = 8;
    graph.resources = {image("out", true)};
    graph.passes = {passUsing("draw", {{0, 0, Access::ColorAttachment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()), "the graph has 8 views but device 'fake-lavapipe' supports 6");
}

TEST(CompileErrors, OutputThatIsNeverWritten) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    EXPECT_EQ(compileError(graph, fakeLavapipe()), "output 'out' is never written");
}

TEST(CompileErrors, TwoUsesOfOneImageInDifferentLayouts) {
    GraphDecl graph;
    graph.resources = {image("out", true)};
    graph.passes = {passUsing("draw", {{0, 0, Access::ColorAttachment}, {0, 0, Access::SampledFragment}})};
    EXPECT_EQ(compileError(graph, fakeLavapipe()),
              "pass 'draw' (resource 'out'): the pass uses the image in two layouts");
}

TEST(BuilderErrors, ReadWithAWritingAccessIsRefused) {
    GraphBuilder graph;
    ImportDesc import;
    import.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    ImageRef out = graph.importImage("out", {VK_FORMAT_R8G8B8A8_UNORM, 8, 8, 1, false}, import);
    EXPECT_THROW(graph.addPass("p", QueueClass::Graphics, false,
                               [&](PassBuilder& pass) { pass.read(out, Access::ColorAttachment); }),
                 std::invalid_argument);
}

}  // namespace
}  // namespace phantom::graph
