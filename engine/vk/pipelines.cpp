#include "engine/vk/pipelines.h"

#include "engine/vk/debug.h"
#include "engine/vk/descriptors.h"
#include "shaders/embedded.h"

#include <bit>
#include <stdexcept>
#include <utility>

namespace phantom::vk {
namespace {

class ShaderModule {
public:
    ShaderModule(const Context& context, const std::string& name) : device_(context.device()) {
        std::span<const uint32_t> code = shaders::spirv(name);
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = code.size_bytes();
        info.pCode = code.data();
        PHANTOM_VK(vkCreateShaderModule(device_, &info, nullptr, &module_));
        setName(context, VK_OBJECT_TYPE_SHADER_MODULE, module_, name);
    }
    ~ShaderModule() { vkDestroyShaderModule(device_, module_, nullptr); }
    ShaderModule(const ShaderModule&) = delete;
    ShaderModule& operator=(const ShaderModule&) = delete;
    VkShaderModule handle() const { return module_; }

private:
    VkDevice device_;
    VkShaderModule module_ = VK_NULL_HANDLE;
};

uint32_t formatBytes(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R32_SFLOAT: return 4;
        case VK_FORMAT_R32G32_SFLOAT: return 8;
        case VK_FORMAT_R32G32B32_SFLOAT: return 12;
        case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R32_UINT: return 4;
        default: throw Error("vertex attribute format " + std::to_string(format) + " is not supported",
                             VK_ERROR_FORMAT_NOT_SUPPORTED);
    }
}

}  // namespace

PipelineLayout::PipelineLayout(const Context& context, const std::vector<Binding>& bindings,
                               uint32_t pushConstantBytes, VkShaderStageFlags pushConstantStages,
                               const std::string& name)
    : device_(context.device()) {
    std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
    for (uint32_t i = 0; i < bindings.size(); ++i) {
        layoutBindings.push_back({i, bindings[i].type, 1, bindings[i].stages, nullptr});
    }
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = descriptorSetLayoutFlags(context);
    setInfo.bindingCount = static_cast<uint32_t>(layoutBindings.size());
    setInfo.pBindings = layoutBindings.data();
    PHANTOM_VK(vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, &setLayout_));
    setName(context, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, setLayout_, name + ".set");

    VkPushConstantRange range{pushConstantStages, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &setLayout_;
    info.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    PHANTOM_VK(vkCreatePipelineLayout(device_, &info, nullptr, &layout_));
    setName(context, VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout_, name);
}

PipelineLayout::~PipelineLayout() { release(); }

void PipelineLayout::release() {
    if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
    if (setLayout_) vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
    layout_ = VK_NULL_HANDLE;
    setLayout_ = VK_NULL_HANDLE;
}

PipelineLayout& PipelineLayout::operator=(PipelineLayout&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        setLayout_ = std::exchange(other.setLayout_, VK_NULL_HANDLE);
        layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
    }
    return *this;
}

Pipeline::Pipeline(const Context& context, const PipelineLayout& layout, const GraphicsPipelineDesc& desc,
                   const std::string& name)
    : device_(context.device()), viewMask_(desc.viewMask) {
    if (context.multiviewOneViewAtATime() && std::popcount(desc.viewMask) > 1) {
        GraphicsPipelineDesc oneView = desc;
        for (uint32_t mask = desc.viewMask; mask != 0; mask &= mask - 1) {
            oneView.viewMask = mask & (~mask + 1);
            Pipeline variant(context, layout, oneView, name + ".view" + std::to_string(std::countr_zero(mask)));
            oneViewVariants_.emplace_back(oneView.viewMask, std::exchange(variant.pipeline_, VK_NULL_HANDLE));
        }
    }
    ShaderModule vertex(context, desc.vertexShader);
    std::optional<ShaderModule> fragment;
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    stages.push_back({VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT,
                      vertex.handle(), "main", nullptr});
    if (!desc.fragmentShader.empty()) {
        fragment.emplace(context, desc.fragmentShader);
        stages.push_back({VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                          VK_SHADER_STAGE_FRAGMENT_BIT, fragment->handle(), "main", nullptr});
    }

    VkVertexInputBindingDescription binding{0, desc.vertexInput.stride, VK_VERTEX_INPUT_RATE_VERTEX};
    std::vector<VkVertexInputAttributeDescription> attributes;
    uint32_t offset = 0;
    for (uint32_t i = 0; i < desc.vertexInput.attributes.size(); ++i) {
        attributes.push_back({i, 0, desc.vertexInput.attributes[i], offset});
        offset += formatBytes(desc.vertexInput.attributes[i]);
    }
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (!attributes.empty()) {
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &binding;
        vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
        vertexInput.pVertexAttributeDescriptions = attributes.data();
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = desc.topology;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.depthClampEnable = desc.depthClamp ? VK_TRUE : VK_FALSE;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cullMode;
    raster.frontFace = desc.frontFace;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = desc.depthCompare;
    depth.stencilTestEnable = desc.stencilTest ? VK_TRUE : VK_FALSE;
    depth.front = desc.stencilFront;
    depth.back = desc.stencilBack;
    std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorFormats.size());
    for (VkPipelineColorBlendAttachmentState& blend : blends) {
        blend.colorWriteMask = desc.colorWrites ? (VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                   VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT)
                                                : 0;
        if (desc.blend != GraphicsPipelineDesc::Blend::Opaque) {
            const bool multiply = desc.blend == GraphicsPipelineDesc::Blend::Multiply;
            blend.blendEnable = VK_TRUE;
            blend.srcColorBlendFactor = multiply ? VK_BLEND_FACTOR_DST_COLOR : VK_BLEND_FACTOR_ONE;
            blend.dstColorBlendFactor = multiply ? VK_BLEND_FACTOR_ZERO : VK_BLEND_FACTOR_ONE;
            blend.srcAlphaBlendFactor = multiply ? VK_BLEND_FACTOR_ZERO : VK_BLEND_FACTOR_ONE;
            blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
            blend.colorBlendOp = blend.alphaBlendOp = VK_BLEND_OP_ADD;
        }
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<uint32_t>(blends.size());
    blend.pAttachments = blends.data();
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.viewMask = desc.viewMask;
    rendering.colorAttachmentCount = static_cast<uint32_t>(desc.colorFormats.size());
    rendering.pColorAttachmentFormats = desc.colorFormats.data();
    rendering.depthAttachmentFormat = desc.depthFormat;
    rendering.stencilAttachmentFormat = desc.stencilFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = static_cast<uint32_t>(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout.handle();
    PHANTOM_VK(vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_));
    setName(context, VK_OBJECT_TYPE_PIPELINE, pipeline_, name);
}

Pipeline::Pipeline(const Context& context, const PipelineLayout& layout, const std::string& computeShader,
                   const std::string& name)
    : device_(context.device()) {
    ShaderModule module(context, computeShader);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                  module.handle(), "main", nullptr};
    info.layout = layout.handle();
    PHANTOM_VK(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_));
    setName(context, VK_OBJECT_TYPE_PIPELINE, pipeline_, name);
}

VkPipeline Pipeline::handle(uint32_t renderingViewMask) const {
    if (renderingViewMask == viewMask_) return pipeline_;
    for (const auto& [mask, variant] : oneViewVariants_) {
        if (mask == renderingViewMask) return variant;
    }
    throw std::logic_error("pipeline of view mask " + std::to_string(viewMask_) + " bound in a rendering pass of view mask " +
                           std::to_string(renderingViewMask));
}

void Pipeline::destroy() {
    if (pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
    for (const auto& [mask, variant] : oneViewVariants_) vkDestroyPipeline(device_, variant, nullptr);
    oneViewVariants_.clear();
}

Pipeline::~Pipeline() {
    destroy();
}

Pipeline& Pipeline::operator=(Pipeline&& other) noexcept {
    if (this != &other) {
        destroy();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
        viewMask_ = other.viewMask_;
        oneViewVariants_ = std::exchange(other.oneViewVariants_, {});
    }
    return *this;
}

DescriptorPush& DescriptorPush::image(uint32_t binding, VkDescriptorType type, VkImageView view,
                                      VkImageLayout layout, VkSampler sampler) {
    images_.push_back({sampler, view, layout});
    pending_.push_back({binding, type, true, images_.size() - 1});
    return *this;
}

DescriptorPush& DescriptorPush::buffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                                       VkDeviceSize offset, VkDeviceSize range) {
    buffers_.push_back({buffer, offset, range});
    pending_.push_back({binding, type, false, buffers_.size() - 1});
    return *this;
}

void DescriptorPush::push(const Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                          const PipelineLayout& layout) {
    std::vector<VkWriteDescriptorSet> writes;
    for (const Pending& p : pending_) {
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstBinding = p.binding;
        write.descriptorCount = 1;
        write.descriptorType = p.type;
        if (p.isImage) {
            write.pImageInfo = &images_[p.index];
        } else {
            write.pBufferInfo = &buffers_[p.index];
        }
        writes.push_back(write);
    }
    bindDescriptors(context, cmd, bindPoint, layout.handle(), layout.setLayout(), writes);
}

}  // namespace phantom::vk
