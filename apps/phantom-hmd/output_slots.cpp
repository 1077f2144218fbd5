#include "apps/phantom-hmd/output_slots.h"

#include "engine/graph/dump.h"
#include "engine/io/atomic_file.h"

#include <cstdio>

namespace phantom::apps {

using namespace phantom::graph;

OutputSlots::OutputSlots(const vk::Context& context, uint32_t width, uint32_t height, uint32_t views, uint32_t slots)
    : width_(width), height_(height), views_(views) {
    const VkDeviceSize bytes = VkDeviceSize{width} * height * 4 * views;
    for (uint32_t i = 0; i < slots; ++i) {
        const std::string suffix = "#" + std::to_string(i);
        Slot slot;
        slot.output = vk::Image(context,
                                {kOutputFormat, width, height, views, 1,
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, {}},
                                "output" + suffix);
        slot.readback =
            vk::Buffer(context, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "readback" + suffix);
        slots_.push_back(std::move(slot));
    }
}

ImageRef OutputSlots::importOutput(GraphBuilder& graph) {
    ImportDesc output;
    output.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    output.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE};
    const ImageRef ref = graph.importImage("output", {kOutputFormat, width_, height_, 1, views_ > 1}, output);
    outputId_ = ref.id;
    return ref;
}

BufferRef OutputSlots::importReadback(GraphBuilder& graph) {
    ImportDesc readback;
    readback.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    readback.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
    readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    const BufferRef ref = graph.importBuffer("readback", slots_[0].readback.size(), readback);
    readbackId_ = ref.id;
    return ref;
}

void OutputSlots::bind(Executor& executor, uint32_t slot) const {
    const Slot& s = slots_[slot];
    executor.bindImage(outputId_, {s.output.handle(), s.output.view(), s.output.info()});
    executor.bindBuffer(readbackId_, s.readback.handle());
}

const uint8_t* OutputSlots::readback(uint32_t slot) const {
    return static_cast<const uint8_t*>(slots_[slot].readback.mapped());
}

void writeGraphDump(const std::filesystem::path& path, const Executor& executor) {
    const bool dot = path.extension() == ".dot" || path.extension() == ".gv";
    io::writeFileAtomically(path, dot ? dumpDot(executor.graph(), executor.compiled()) : dumpText(executor.graph(), executor.compiled()));
    std::printf("graph written to %s\n", path.c_str());
}

}  // namespace phantom::apps
