// What a pass's record function sees: its command buffer and the physical resources of this frame.
//
// A pass gets only the resources it declared (read, wrote or created in its setup): the compiler
// placed barriers for exactly those, so handing out any other would let the pass touch memory with
// no synchronization. Asking for an undeclared one throws, naming the pass and the resource. An
// image is asked for by an ImageRef and a buffer by a BufferRef, so the kind is checked at compile
// time; a handle made up from a raw index of the wrong kind is still refused at run time.
#pragma once

#include "engine/graph/desc.h"
#include "engine/graph/handles.h"
#include "engine/vk/resources.h"

#include <stdexcept>
#include <vector>

namespace phantom::vk {
class Context;
}

namespace phantom::graph {

// A record function asked for a resource its pass did not declare, or for one of the wrong kind.
class UndeclaredResourceError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

class PassContext {
public:
    // This frame's physical resource behind each declared resource (indexed like GraphDecl::resources).
    struct Bound {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        VkBuffer buffer = VK_NULL_HANDLE;
        vk::ImageInfo info;
    };

    PassContext(const PassDecl& pass, const std::vector<ResourceDecl>& resources, const std::vector<Bound>& bound)
        : pass_(&pass), resources_(&resources), bound_(&bound) {}

    VkCommandBuffer cmd = VK_NULL_HANDLE;
    const vk::Context* context = nullptr;
    uint64_t frameIndex = 0;
    uint32_t slot = 0;
    uint32_t viewCount = 1;
    VkExtent2D renderArea{};  // graphics passes: the attachments' extent
    // Graphics passes: the view mask the rendering pass began with, for vk::Pipeline::handle. A
    // multiview pass on a driver that renders one view at a time is recorded once per view, each
    // with that view's bit.
    uint32_t viewMask = 0;

    VkImage image(ImageRef resource) const;
    VkImageView view(ImageRef resource) const;
    VkBuffer buffer(BufferRef resource) const;
    const vk::ImageInfo& imageInfo(ImageRef resource) const;

private:
    const Bound& declared(uint32_t resource, ResourceKind kind) const;

    const PassDecl* pass_;
    const std::vector<ResourceDecl>* resources_;
    const std::vector<Bound>* bound_;
};

}  // namespace phantom::graph
