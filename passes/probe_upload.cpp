#include "passes/probe_upload.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

BufferRef importProbeStaging(GraphBuilder& graph, uint32_t width, uint32_t height) {
    ImportDesc desc;
    desc.bufferUsage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    // Written by the host before the submit that reads it (a submit makes host writes visible).
    desc.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    return graph.importBuffer("probe_staging", VkDeviceSize{width} * height * 16, desc);
}

ImageRef addProbeUpload(GraphBuilder& graph, BufferRef staging, uint32_t width, uint32_t height, bool upload) {
    ImageRef image;
    graph.addPass("probe_upload", QueueClass::Transfer, true, [&](PassBuilder& pass) {
        pass.read(staging, Access::TransferSrc);
        image = pass.write(pass.createImage("live_probe_latlong", {kProbeUploadFormat, width, height, 1, false}), Access::TransferDst);
        return [source = staging, target = image, width, height, upload](PassContext& ctx) {
            if (!upload) return;
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {width, height, 1};
            vkCmdCopyBufferToImage(ctx.cmd, ctx.buffer(source), ctx.image(target), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        };
    });
    return image;
}

}  // namespace phantom::passes
