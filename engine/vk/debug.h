// Debug-utils names and labels: every object the engine creates is named, every pass is labelled,
// so validation messages and captures say which pass and resource they are about.
#pragma once

#include "engine/vk/context.h"

#include <string>

namespace phantom::vk {

void setName(const Context& context, VkObjectType type, uint64_t handle, const std::string& name);

template <typename Handle>
void setName(const Context& context, VkObjectType type, Handle handle, const std::string& name) {
    setName(context, type, reinterpret_cast<uint64_t>(handle), name);
}

class ScopedLabel {
public:
    ScopedLabel(const Context& context, VkCommandBuffer cmd, const std::string& name);
    ~ScopedLabel();
    ScopedLabel(const ScopedLabel&) = delete;
    ScopedLabel& operator=(const ScopedLabel&) = delete;

private:
    const Context& context_;
    VkCommandBuffer cmd_;
};

}  // namespace phantom::vk
