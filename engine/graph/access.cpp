#include "engine/graph/access.h"

#include <array>

namespace phantom::graph {
namespace {

constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

struct Entry {
    Access access;
    std::string_view name;
    AccessInfo info;
};

// One row per Access, in enum order (checked below).
constexpr std::array<Entry, 18> kTable{{
    {Access::ColorAttachment, "color-attachment",
     {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, kQueueGraphics,
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0, true, false}},
    {Access::DepthStencilAttachment, "depth-stencil-attachment",
     {kFragmentTests,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
      VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true, kQueueGraphics,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, true, false}},
    {Access::DepthReadStencilWrite, "depth-read-stencil-write",
     {kFragmentTests,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
      VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL, true, kQueueGraphics,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, true, false}},
    {Access::DepthRead, "depth-read",
     {kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
      VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false, kQueueGraphics,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, true, false}},
    {Access::SampledFragment, "sampled-fragment",
     {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, kQueueGraphics, VK_IMAGE_USAGE_SAMPLED_BIT,
      0, true, false}},
    {Access::SampledVertex, "sampled-vertex",
     {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, kQueueGraphics, VK_IMAGE_USAGE_SAMPLED_BIT,
      0, true, false}},
    {Access::SampledCompute, "sampled-compute",
     {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, kQueueCompute, VK_IMAGE_USAGE_SAMPLED_BIT, 0,
      true, false}},
    {Access::StorageReadCompute, "storage-read-compute",
     {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
      VK_IMAGE_LAYOUT_GENERAL, false, kQueueCompute, VK_IMAGE_USAGE_STORAGE_BIT,
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, true}},
    {Access::StorageWriteCompute, "storage-write-compute",
     {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
      VK_IMAGE_LAYOUT_GENERAL, true, kQueueCompute, VK_IMAGE_USAGE_STORAGE_BIT,
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, true}},
    {Access::StorageReadWriteCompute, "storage-read-write-compute",
     {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
      VK_IMAGE_LAYOUT_GENERAL, true, kQueueCompute, VK_IMAGE_USAGE_STORAGE_BIT,
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, true}},
    {Access::StorageReadGraphics, "storage-read-graphics",
     {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
      VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, false, kQueueGraphics, VK_IMAGE_USAGE_STORAGE_BIT,
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, true}},
    {Access::UniformGraphics, "uniform-graphics",
     {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
      VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false, kQueueGraphics, 0,
      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, false, true}},
    {Access::UniformCompute, "uniform-compute",
     {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_UNIFORM_READ_BIT,
      VK_IMAGE_LAYOUT_UNDEFINED, false, kQueueCompute, 0, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, false,
      true}},
    {Access::VertexBuffer, "vertex-buffer",
     {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
      VK_IMAGE_LAYOUT_UNDEFINED, false, kQueueGraphics, 0, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false,
      true}},
    {Access::IndexBuffer, "index-buffer",
     {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
      false, kQueueGraphics, 0, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, false, true}},
    {Access::IndirectBuffer, "indirect-buffer",
     {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
      VK_IMAGE_LAYOUT_UNDEFINED, false, kQueueCompute, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, false, true}},
    {Access::TransferSrc, "transfer-src",
     {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false, kQueueTransfer, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
      VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, true}},
    {Access::TransferDst, "transfer-dst",
     {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true, kQueueTransfer, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
      VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, true}},
}};

constexpr bool tableInEnumOrder() {
    for (size_t i = 0; i < kTable.size(); ++i) {
        if (static_cast<size_t>(kTable[i].access) != i) return false;
    }
    return true;
}
static_assert(tableInEnumOrder(), "kTable rows must follow the Access enum order");

}  // namespace

const AccessInfo& accessInfo(Access access) { return kTable[static_cast<size_t>(access)].info; }

std::string_view accessName(Access access) { return kTable[static_cast<size_t>(access)].name; }

std::string_view queueClassName(QueueClass queue) {
    switch (queue) {
        case QueueClass::Graphics: return "graphics";
        case QueueClass::Compute: return "compute";
        case QueueClass::Transfer: return "transfer";
    }
    return "?";
}

}  // namespace phantom::graph
