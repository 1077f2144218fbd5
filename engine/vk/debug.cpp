#include "engine/vk/debug.h"

namespace phantom::vk {

void setName(const Context& context, VkObjectType type, uint64_t handle, const std::string& name) {
    if (!context.setObjectName || handle == 0) return;
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name.c_str();
    PHANTOM_VK(context.setObjectName(context.device(), &info));
}

ScopedLabel::ScopedLabel(const Context& context, VkCommandBuffer cmd, const std::string& name)
    : context_(context), cmd_(cmd) {
    if (!context_.cmdBeginLabel) return;
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name.c_str();
    context_.cmdBeginLabel(cmd_, &label);
}

ScopedLabel::~ScopedLabel() {
    if (context_.cmdEndLabel) context_.cmdEndLabel(cmd_);
}

}  // namespace phantom::vk
