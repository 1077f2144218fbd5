#include "passes/camera_upload.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

ResourceRef addCameraUpload(GraphBuilder& graph, ResourceRef staging, uint32_t width, uint32_t height) {
    ResourceRef encoded;
    graph.addPass("camera_upload", QueueClass::Transfer, true, [&](PassBuilder& pass) {
        pass.read(staging, Access::TransferSrc);
        encoded = pass.write(pass.createImage("camera_encoded", {VK_FORMAT_R8G8B8A8_UNORM, width, height, 1, false}),
                             Access::TransferDst);
        return [source = staging.id, target = encoded.id, width, height](PassContext& ctx) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {width, height, 1};
            vkCmdCopyBufferToImage(ctx.cmd, ctx.buffer(source), ctx.image(target), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   1, &region);
        };
    });
    return encoded;
}

}  // namespace phantom::passes
