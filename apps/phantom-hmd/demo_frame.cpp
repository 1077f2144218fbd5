#include "apps/phantom-hmd/demo_frame.h"

#include "passes/camera_upload.h"
#include "passes/readback.h"

#include <algorithm>
#include <cmath>

namespace phantom::apps {

using namespace phantom::graph;

namespace {
constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;
}

void generateCameraFrame(uint64_t frameIndex, uint32_t width, uint32_t height, uint8_t* rgba) {
    const uint32_t bar = static_cast<uint32_t>((frameIndex * 7) % std::max(width, 1u));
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
      linearize_(context),
      spin_(context),
      composite_(context, kOutputFormat, size.views > 1 ? (1u << size.views) - 1 : 0),
      camera_(context, size.width, size.height, framesInFlight),
      cameraFrame_(size_t{size.width} * size.height * 4) {
    const VkDeviceSize frameBytes = VkDeviceSize{size.width} * size.height * 4;
    for (uint32_t i = 0; i < framesInFlight; ++i) {
        const std::string suffix = "#" + std::to_string(i);
        SlotResources slot;
        vk::ImageInfo output{kOutputFormat, size.width, size.height, size.views, 1,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, {}};
        slot.output = vk::Image(context, output, "output" + suffix);
        slot.readback = vk::Buffer(
            context, {frameBytes * size.views, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
            "readback" + suffix);
        slots_.push_back(std::move(slot));
    }
}

GraphDecl DemoFrame::buildGraph() {
    GraphBuilder graph(size_.views);
    // Every import is owned by one frame slot; the slot is reused only after the host saw its last
    // frame complete. The initial states chain each frame after the same slot's previous one.
    ImportDesc output;
    output.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    output.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE};
    ImportDesc readback;
    readback.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    readback.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
    readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};

    ResourceRef stagingRef = camera_.import(graph);
    ResourceRef outputRef =
        graph.importImage("output", {kOutputFormat, size_.width, size_.height, 1, size_.views > 1}, output);
    ResourceRef readbackRef = graph.importBuffer("readback", slots_[0].readback.size(), readback);
    outputId_ = outputRef.id;
    readbackId_ = readbackRef.id;

    ResourceRef encoded = passes::addCameraUpload(graph, stagingRef, size_.width, size_.height);
    ResourceRef linear = linearize_.add(graph, encoded, size_.width, size_.height);
    ResourceRef triangle = spin_.add(graph, passes::SpinTriangle{});
    ResourceRef composited = composite_.add(graph, linear, triangle, outputRef);
    ResourceRef read = passes::addReadback(graph, "readback", composited, readbackRef);
    graph.markOutput(read);
    return graph.take();
}

std::chrono::steady_clock::time_point DemoFrame::prepare(Executor& executor, uint32_t slot, uint64_t frameIndex) {
    SlotResources& resources = slots_[slot];
    generateCameraFrame(frameIndex, size_.width, size_.height, cameraFrame_.data());
    const auto captured = std::chrono::steady_clock::now();
    camera_.write(slot, cameraFrame_.data(), size_t{size_.width} * 4, passes::PixelLayout::RGBA8);
    camera_.bind(executor, slot);
    executor.bindImage(outputId_, {resources.output.handle(), resources.output.view(), resources.output.info()});
    executor.bindBuffer(readbackId_, resources.readback.handle());
    return captured;
}

const uint8_t* DemoFrame::readback(uint32_t slot) const {
    return static_cast<const uint8_t*>(slots_[slot].readback.mapped());
}

}  // namespace phantom::apps
