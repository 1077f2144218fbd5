#include "engine/graph/pass_context.h"

#include <algorithm>
#include <string>

namespace phantom::graph {
namespace {

std::string_view kindName(ResourceKind kind) { return kind == ResourceKind::Image ? "image" : "buffer"; }

}  // namespace

const PassContext::Bound& PassContext::declared(uint32_t resource, ResourceKind kind) const {
    const std::string pass = "pass '" + pass_->name + "'";
    if (resource >= resources_->size() || resource >= bound_->size()) {
        throw UndeclaredResourceError(pass + " asks for resource #" + std::to_string(resource) +
                                      ", which the graph does not have");
    }
    const ResourceDecl& decl = (*resources_)[resource];
    const bool declaredByPass = std::any_of(pass_->uses.begin(), pass_->uses.end(),
                                            [&](const ResourceUse& use) { return use.resource == resource; });
    if (!declaredByPass) {
        throw UndeclaredResourceError(pass + " touches " + std::string(kindName(decl.kind)) + " '" + decl.name +
                                      "', which it did not declare: read or write it in the pass's setup");
    }
    if (decl.kind != kind) {
        throw UndeclaredResourceError(pass + " asks for " + std::string(kindName(decl.kind)) + " '" + decl.name +
                                      "' as " + (kind == ResourceKind::Image ? "an image" : "a buffer"));
    }
    return (*bound_)[resource];
}

VkImage PassContext::image(ImageRef resource) const { return declared(resource.id, ResourceKind::Image).image; }
VkImageView PassContext::view(ImageRef resource) const { return declared(resource.id, ResourceKind::Image).view; }
VkBuffer PassContext::buffer(BufferRef resource) const {
    return declared(resource.id, ResourceKind::Buffer).buffer;
}
const vk::ImageInfo& PassContext::imageInfo(ImageRef resource) const {
    return declared(resource.id, ResourceKind::Image).info;
}

}  // namespace phantom::graph
