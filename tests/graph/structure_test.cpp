// sameStructure: two declarations built by the same code with other record functions (a moved
// camera) have the same structure; any change the compiler would see makes them differ.
#include "engine/graph/builder.h"
#include "engine/graph/structure.h"

#include <gtest/gtest.h>

#include <functional>

namespace phantom::graph {
namespace {

struct Variant {
    uint32_t width = 64;
    LoadOp load = LoadOp::Clear;
    float clearRed = 0.0f;
    Access read = Access::SampledFragment;
    std::string passName = "compose";
    bool extraPass = false;
};

GraphDecl build(const Variant& v, float recordedValue) {
    GraphBuilder graph;
    ImageRef x;
    graph.addPass("shade", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        ClearValue clear{};
        clear.color[0] = v.clearRed;
        x = pass.write(pass.createImage("x", {VK_FORMAT_R8G8B8A8_UNORM, v.width, 64, 1, false}), Access::ColorAttachment, v.load,
                       clear);
        return [recordedValue](PassContext&) { (void)recordedValue; };
    });
    ImageRef out;
    graph.addPass(v.passName, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(x, v.read);
        out = pass.write(pass.createImage("out", {VK_FORMAT_R8G8B8A8_UNORM, 64, 64, 1, false}), Access::ColorAttachment,
                         LoadOp::DontCare);
        return [recordedValue](PassContext&) { (void)recordedValue; };
    });
    if (v.extraPass) {
        graph.addPass("extra", QueueClass::Graphics, false, [&](PassBuilder& pass) {
            out = pass.write(out, Access::ColorAttachment);
            return [](PassContext&) {};
        });
    }
    graph.markOutput(out);
    return graph.take();
}

TEST(GraphStructure, OtherRecordFunctionsKeepTheStructure) {
    EXPECT_TRUE(sameStructure(build({}, 1.0f), build({}, 2.0f)));
}

TEST(GraphStructure, AnythingTheCompilerSeesChangesIt) {
    const GraphDecl base = build({}, 1.0f);
    std::vector<Variant> changed(6);
    changed[0].width = 32;
    changed[1].load = LoadOp::DontCare;
    changed[2].clearRed = 1.0f;
    changed[3].read = Access::SampledCompute;
    changed[4].passName = "composite";
    changed[5].extraPass = true;
    for (size_t i = 0; i < changed.size(); ++i) EXPECT_FALSE(sameStructure(base, build(changed[i], 1.0f))) << "variant " << i;
}

}  // namespace
}  // namespace phantom::graph
