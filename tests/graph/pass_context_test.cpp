// PassContext hands a record function only what its pass declared. Checked without any device: the
// bound table is filled with made-up handles, which are compared, never used.
#include "engine/graph/builder.h"
#include "engine/graph/pass_context.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace phantom::graph {
namespace {

template <typename Handle>
Handle fakeHandle(uintptr_t value) {
    return reinterpret_cast<Handle>(value);
}

struct TwoPassGraph {
    GraphDecl decl;
    std::vector<PassContext::Bound> bound;

    TwoPassGraph() {
        GraphBuilder graph;
        BufferRef lights = graph.createBuffer("lights", 256);
        ImageRef shadow = graph.createImage("shadow_mask", {VK_FORMAT_R8_UNORM, 8, 8, 1, false});
        graph.addPass("fill_lights", QueueClass::Compute, false, [&](PassBuilder& pass) {
            lights = pass.write(lights, Access::StorageWriteCompute);
        });
        graph.addPass("draw_mask", QueueClass::Graphics, false, [&](PassBuilder& pass) {
            shadow = pass.write(shadow, Access::ColorAttachment, LoadOp::Clear);
        });
        decl = graph.take();
        bound.resize(2);
        bound[0].buffer = fakeHandle<VkBuffer>(0x100);
        bound[1].image = fakeHandle<VkImage>(0x200);
        bound[1].view = fakeHandle<VkImageView>(0x300);
        bound[1].info.width = 8;
    }
};

std::string messageOf(const std::function<void()>& call) {
    try {
        call();
    } catch (const UndeclaredResourceError& error) {
        return error.what();
    }
    return "(no error)";
}

TEST(PassContext, HandsOutWhatThePassDeclared) {
    TwoPassGraph graph;
    PassContext fill(graph.decl.passes[0], graph.decl.resources, graph.bound);
    EXPECT_EQ(fill.buffer(BufferRef{0}), fakeHandle<VkBuffer>(0x100));
    PassContext draw(graph.decl.passes[1], graph.decl.resources, graph.bound);
    EXPECT_EQ(draw.image(ImageRef{1}), fakeHandle<VkImage>(0x200));
    EXPECT_EQ(draw.view(ImageRef{1}), fakeHandle<VkImageView>(0x300));
    EXPECT_EQ(draw.imageInfo(ImageRef{1}).width, 8u);
}

TEST(PassContext, RefusesAResourceThePassDidNotDeclareNamingBoth) {
    TwoPassGraph graph;
    PassContext fill(graph.decl.passes[0], graph.decl.resources, graph.bound);
    const std::string image = messageOf([&] { fill.view(ImageRef{1}); });
    EXPECT_NE(image.find("pass 'fill_lights'"), std::string::npos) << image;
    EXPECT_NE(image.find("'shadow_mask'"), std::string::npos) << image;
    EXPECT_NE(image.find("did not declare"), std::string::npos) << image;

    PassContext draw(graph.decl.passes[1], graph.decl.resources, graph.bound);
    const std::string buffer = messageOf([&] { draw.buffer(BufferRef{0}); });
    EXPECT_NE(buffer.find("pass 'draw_mask'"), std::string::npos) << buffer;
    EXPECT_NE(buffer.find("'lights'"), std::string::npos) << buffer;
}

// The kinds are also checked by the compiler (tests/graph/handle_kind/use_handle.cpp); this is the run-time check
// behind it, for a handle made up from a raw index.
TEST(PassContext, RefusesAHandleOfTheWrongKindNamingTheResource) {
    TwoPassGraph graph;
    PassContext fill(graph.decl.passes[0], graph.decl.resources, graph.bound);
    const std::string message = messageOf([&] { fill.view(ImageRef{0}); });
    EXPECT_NE(message.find("pass 'fill_lights'"), std::string::npos) << message;
    EXPECT_NE(message.find("buffer 'lights' as an image"), std::string::npos) << message;
}

TEST(PassContext, RefusesAResourceTheGraphDoesNotHave) {
    TwoPassGraph graph;
    PassContext fill(graph.decl.passes[0], graph.decl.resources, graph.bound);
    const std::string message = messageOf([&] { fill.buffer(BufferRef{7}); });
    EXPECT_NE(message.find("pass 'fill_lights'"), std::string::npos) << message;
    EXPECT_NE(message.find("#7"), std::string::npos) << message;
}

}  // namespace
}  // namespace phantom::graph
