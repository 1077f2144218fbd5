#include "apps/phantom-hmd/demo_frame.h"

#include "passes/multiview.h"
#include "passes/readback.h"

#include <algorithm>
#include <cmath>

namespace phantom::apps {

using namespace phantom::graph;

namespace {

// In stereo the right eye sees the bar this many pixels further left, as both eyes would see a bar
// nearer than the background: the two layers differ, so a swapped or duplicated eye shows.
constexpr uint32_t kRightEyeBarDisparity = 12;

}  // namespace

void generateCameraFrame(uint64_t frameIndex, uint32_t width, uint32_t height, uint8_t* rgba, uint32_t barDisparity) {
    const uint32_t columns = std::max(width, 1u);
    const uint32_t bar = static_cast<uint32_t>((frameIndex * 7 + columns - barDisparity % columns) % columns);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const bool dark = ((x / 32) + (y / 32)) % 2 == 0;
            uint8_t* p = rgba + 4 * (static_cast<size_t>(y) * width + x);
            const uint32_t base = dark ? 60 : 170;
            p[0] = static_cast<uint8_t>(std::min<uint32_t>(255, base + 80 * x / std::max(width, 1u)));
            p[1] = static_cast<uint8_t>(std::min<uint32_t>(255, base + 60 * y / std::max(height, 1u)));
            p[2] = static_cast<uint8_t>(x >= bar && x < bar + 8 ? 255 : base);
            p[3] = 255;
        }
    }
}

DemoFrame::DemoFrame(vk::Context& context, const DemoSize& size, uint32_t framesInFlight)
    : context_(context),
      size_(size),
      spin_(context),
      composite_(context, kOutputFormat, passes::viewMaskOf(size.views)),
      camera_(context, size.width, size.height, framesInFlight, passes::PixelLayout::RGBA8, size.views),
      cameraFrame_(size_t{size.width} * size.height * 4),
      outputs_(context, size.width, size.height, size.views, framesInFlight) {}

GraphDecl DemoFrame::buildGraph() {
    GraphBuilder graph(size_.views);
    ImageRef outputRef = outputs_.importOutput(graph);
    BufferRef readbackRef = outputs_.importReadback(graph);

    ImageRef camera = camera_.add(graph);
    BufferRef triangle = spin_.add(graph, passes::SpinTriangle{});
    ImageRef composited = composite_.add(graph, camera, triangle, outputRef);
    BufferRef read = passes::addReadback(graph, "readback", composited, readbackRef);
    graph.markOutput(read);
    return graph.take();
}

std::chrono::steady_clock::time_point DemoFrame::prepare(Executor& executor, uint32_t slot, uint64_t frameIndex) {
    const auto captured = std::chrono::steady_clock::now();
    for (uint32_t view = 0; view < size_.views; ++view) {
        generateCameraFrame(frameIndex, size_.width, size_.height, cameraFrame_.data(), view * kRightEyeBarDisparity);
        camera_.write(slot, cameraFrame_.data(), size_t{size_.width} * 4, view);
    }
    camera_.bind(executor, slot);
    outputs_.bind(executor, slot);
    return captured;
}

const uint8_t* DemoFrame::readback(uint32_t slot) const {
    return outputs_.readback(slot);
}

}  // namespace phantom::apps
