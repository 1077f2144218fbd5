// Pipelines from embedded SPIR-V, for dynamic rendering (no VkRenderPass objects).
//
// Descriptors: every pipeline layout has one set, and passes bind it while recording, through
// DescriptorPush. The frame graph resolves resources per frame and per frame slot (transients alias,
// imports change), so descriptors are only known at record time. Whether they are pushed
// (VK_KHR_push_descriptor) or written into a set from the frame slot's pool is decided in
// engine/vk/descriptors.h; passes see the same builder either way. Large static tables (bindless
// textures) would get a classic set of their own later.
#pragma once

#include "engine/vk/context.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phantom::vk {

struct Binding {
    VkDescriptorType type;
    VkShaderStageFlags stages;
};

class PipelineLayout {
public:
    PipelineLayout() = default;
    PipelineLayout(const Context& context, const std::vector<Binding>& bindings, uint32_t pushConstantBytes,
                   VkShaderStageFlags pushConstantStages, const std::string& name);
    ~PipelineLayout();
    PipelineLayout(PipelineLayout&& other) noexcept { *this = std::move(other); }
    PipelineLayout& operator=(PipelineLayout&& other) noexcept;

    VkPipelineLayout handle() const { return layout_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }

private:
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
};

struct VertexInput {
    uint32_t stride = 0;
    std::vector<VkFormat> attributes;  // locations 0.., packed in order
};

struct GraphicsPipelineDesc {
    std::string vertexShader;
    std::string fragmentShader;  // empty: depth/stencil only
    VertexInput vertexInput;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool depthClamp = false;
    bool stencilTest = false;
    VkStencilOpState stencilFront{};
    VkStencilOpState stencilBack{};
    std::vector<VkFormat> colorFormats;
    bool colorWrites = true;
    enum class Blend { Opaque, Additive, Multiply } blend = Blend::Opaque;  // Multiply: destination x source
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkFormat stencilFormat = VK_FORMAT_UNDEFINED;
    uint32_t viewMask = 0;
};

class Pipeline {
public:
    Pipeline() = default;
    Pipeline(const Context& context, const PipelineLayout& layout, const GraphicsPipelineDesc& desc,
             const std::string& name);
    Pipeline(const Context& context, const PipelineLayout& layout, const std::string& computeShader,
             const std::string& name);
    ~Pipeline();
    Pipeline(Pipeline&& other) noexcept { *this = std::move(other); }
    Pipeline& operator=(Pipeline&& other) noexcept;

    VkPipeline handle() const { return pipeline_; }
    // The pipeline for a rendering pass begun with `renderingViewMask`: this one, or on a driver
    // that renders multiview one view at a time (Context::multiviewOneViewAtATime) the variant for
    // that view. Throws std::logic_error for a mask it was not built for.
    VkPipeline handle(uint32_t renderingViewMask) const;

private:
    void destroy();

    VkDevice device_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    uint32_t viewMask_ = 0;
    std::vector<std::pair<uint32_t, VkPipeline>> oneViewVariants_;  // (one-bit view mask, pipeline)
};

// Descriptor writes, collected while recording and bound in one call (pushed, or as one set).
class DescriptorPush {
public:
    DescriptorPush& image(uint32_t binding, VkDescriptorType type, VkImageView view, VkImageLayout layout,
                          VkSampler sampler = VK_NULL_HANDLE);
    DescriptorPush& buffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                           VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
    void push(const Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
              const PipelineLayout& layout);

private:
    std::vector<VkDescriptorImageInfo> images_;
    std::vector<VkDescriptorBufferInfo> buffers_;
    struct Pending {
        uint32_t binding;
        VkDescriptorType type;
        bool isImage;
        size_t index;
    };
    std::vector<Pending> pending_;
};

}  // namespace phantom::vk
