#include "passes/camera_upload.h"

#include "engine/vk/check.h"
#include "engine/vk/debug.h"

#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;

}  // namespace

CameraUpload::CameraUpload(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots,
                           PixelLayout layout, const CameraImageFormat& format, uint32_t views)
    : device_(context.device()),
      format_(format),
      staging_(context, width, height, slots, layout, format.bytesPerTexel, views) {
    if (context.queueFamilies().size() > 1) {
        for (uint32_t f = 0; f < context.queueFamilies().size(); ++f) families_.push_back(f);
    }
    for (uint32_t i = 0; i < slots; ++i) {
        const std::string name = "camera_image#" + std::to_string(i);
        images_.emplace_back(context, vk::ImageInfo{format.format, width, height, views, 1, kUsage, families_}, name);
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = images_.back().handle();
        info.viewType = views > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
        info.format = format.format;
        info.components = format.components;
        info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, views};
        VkImageView view = VK_NULL_HANDLE;
        PHANTOM_VK(vkCreateImageView(device_, &info, nullptr, &view));
        views_.push_back(view);
        vk::setName(context, VK_OBJECT_TYPE_IMAGE_VIEW, view, name + ".rgba_view");
    }
}

CameraUpload::CameraUpload(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots,
                           PixelLayout layout, uint32_t views)
    : CameraUpload(context, width, height, slots, layout, chooseCameraImageFormat(layout, context), views) {}

CameraUpload::~CameraUpload() {
    for (VkImageView view : views_) vkDestroyImageView(device_, view, nullptr);
}

ImageRef CameraUpload::add(GraphBuilder& graph) {
    const BufferRef staging = staging_.import(graph);
    ImportDesc import;
    import.imageUsage = kUsage;
    import.queueFamilies = families_;
    // Each frame overwrites the whole image, and the slot's last frame has completed (the host
    // waited for it) before this one is recorded: its earlier content is never needed.
    import.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    ImageRef image = graph.importImage("camera_image", {format_.format, width(), height(), 1, staging_.views() > 1}, import);
    imageId_ = image.id;
    graph.addPass("camera_upload", QueueClass::Transfer, true, [&](PassBuilder& pass) {
        pass.read(staging, Access::TransferSrc);
        image = pass.write(image, Access::TransferDst);
        return [source = staging, target = image, w = width(), h = height(), views = staging_.views()](PassContext& ctx) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, views};
            region.imageExtent = {w, h, 1};
            vkCmdCopyBufferToImage(ctx.cmd, ctx.buffer(source), ctx.image(target), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   1, &region);
        };
    });
    return image;
}

void CameraUpload::bind(Executor& executor, uint32_t slot) const {
    if (imageId_ == ~0u) throw std::logic_error("camera upload: bind() before add()");
    if (slot >= images_.size()) {
        throw std::invalid_argument("camera upload: slot " + std::to_string(slot) + " out of range (" +
                                    std::to_string(images_.size()) + " slots)");
    }
    staging_.bind(executor, slot);
    executor.bindImage(imageId_, {images_[slot].handle(), views_[slot], images_[slot].info()});
}

}  // namespace phantom::passes
