#include "passes/readback.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

BufferRef addReadback(GraphBuilder& graph, const std::string& name, ImageRef image, BufferRef buffer,
                        VkImageAspectFlagBits aspect) {
    graph.addPass(name, QueueClass::Transfer, false, [&](PassBuilder& pass) {
        pass.read(image, Access::TransferSrc);
        buffer = pass.write(buffer, Access::TransferDst);
        return [source = image, target = buffer, aspect](PassContext& ctx) {
            const vk::ImageInfo& info = ctx.imageInfo(source);
            VkBufferImageCopy region{};
            region.imageSubresource = {static_cast<VkImageAspectFlags>(aspect), 0, 0, info.layers};
            region.imageExtent = {info.width, info.height, 1};
            vkCmdCopyImageToBuffer(ctx.cmd, ctx.image(source), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, ctx.buffer(target),
                                   1, &region);
        };
    });
    return buffer;
}

}  // namespace phantom::passes
