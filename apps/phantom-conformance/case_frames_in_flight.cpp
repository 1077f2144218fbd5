// (d) 100 frames of the demo graph with 2 frames in flight: every frame completes, no validation
// message, and the last frame's output equals the CPU's expectation: the synthetic camera image
// through sRGB decode, half float and sRGB encode (within 1 of the original byte), under the
// virtual triangle at its frame-99 angle in its flat colour (sRGB-encoded on the CPU).
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-hmd/demo_frame.h"
#include "passes/spin_triangle.h"

#include <cmath>
#include <cstdlib>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

int encodeSrgb(double linear) {
    const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(encoded * 255.0));
}

}  // namespace

CaseResult runFramesInFlight(vk::Context& context) {
    const uint32_t frames = 100, width = 160, height = 120;
    apps::DemoFrame demo(context, {width, height, 1}, 2);
    Executor executor(context, 2);
    executor.setGraph(demo.buildGraph());
    uint32_t slot = 0;
    size_t completed = 0;
    for (uint32_t frame = 0; frame < frames; ++frame) {
        slot = executor.beginFrame();
        demo.prepare(executor, slot, frame);
        executor.submitFrame();
        completed += executor.takeTimings().size();
    }
    executor.finish();
    completed += executor.takeTimings().size();

    const passes::SpinTriangle spin{};
    const double angle = spin.radiansPerFrame * static_cast<float>(frames - 1);
    std::array<Vec2, 3> triangle;
    for (int i = 0; i < 3; ++i) {
        const double a = static_cast<float>(angle) + i * 2.0943951023931953;
        triangle[i] = {spin.centerX + spin.radius * std::cos(a), spin.centerY + spin.radius * std::sin(a)};
    }
    const CoverageReference coverage =
        referenceCoverage(triangle, width, height, spinTriangleUncertainPixels(context, spin.radius, width, height));
    std::vector<uint8_t> camera(size_t{width} * height * 4);
    apps::generateCameraFrame(frames - 1, width, height, camera.data());
    const int triangleColor[3] = {encodeSrgb(1.0), encodeSrgb(0.45), encodeSrgb(0.1)};

    const uint8_t* output = demo.readback(slot);
    int maxError = 0;
    size_t triangleSamples = 0;
    for (size_t i = 0; i < size_t{width} * height; ++i) {
        if (coverage.uncertain[i]) continue;
        for (int c = 0; c < 3; ++c) {
            const int want = coverage.covered[i] ? triangleColor[c] : camera[4 * i + c];
            maxError = std::max(maxError, std::abs(output[4 * i + c] - want));
        }
        maxError = std::max(maxError, std::abs(output[4 * i + 3] - 255));
        triangleSamples += coverage.covered[i];
    }
    CaseResult result;
    result.error = maxError;
    result.tolerance = 1;
    result.passed = completed == frames && maxError <= 1 && triangleSamples > 0;
    result.detail = std::to_string(completed) + "/" + std::to_string(frames) + " frames completed, max error " +
                    std::to_string(maxError) + " (8-bit) over " + std::to_string(width * height) + " px";
    return result;
}

}  // namespace phantom::conformance
