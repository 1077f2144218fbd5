#include "engine/graph/dump.h"

#include <sstream>
#include <utility>
#include <vector>

namespace phantom::graph {
namespace {

template <typename Flags>
std::string flagNames(Flags flags, const std::vector<std::pair<Flags, const char*>>& table) {
    if (flags == 0) return "NONE";
    std::string text;
    for (const auto& [bit, name] : table) {
        if ((flags & bit) != bit) continue;
        if (!text.empty()) text += "|";
        text += name;
        flags &= ~bit;
    }
    if (flags != 0) {
        std::ostringstream rest;
        rest << std::hex << "0x" << static_cast<unsigned long long>(flags);
        text += (text.empty() ? "" : "|") + rest.str();
    }
    return text;
}

std::string usageNames(const CompiledResource& res, ResourceKind kind) {
    if (kind == ResourceKind::Image) {
        return flagNames<VkImageUsageFlags>(
            res.imageUsage, {{VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC"},
                             {VK_IMAGE_USAGE_TRANSFER_DST_BIT, "TRANSFER_DST"},
                             {VK_IMAGE_USAGE_SAMPLED_BIT, "SAMPLED"},
                             {VK_IMAGE_USAGE_STORAGE_BIT, "STORAGE"},
                             {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, "COLOR_ATTACHMENT"},
                             {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, "DEPTH_STENCIL_ATTACHMENT"}});
    }
    return flagNames<VkBufferUsageFlags>(
        res.bufferUsage, {{VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC"},
                          {VK_BUFFER_USAGE_TRANSFER_DST_BIT, "TRANSFER_DST"},
                          {VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "UNIFORM"},
                          {VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "STORAGE"},
                          {VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "INDEX"},
                          {VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "VERTEX"},
                          {VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, "INDIRECT"}});
}

std::string laneLabel(const CompiledGraph& compiled, Lane lane) {
    const LaneQueue& queue = compiled.lanes[static_cast<size_t>(lane)];
    return std::string(laneName(lane)) + "=family " + std::to_string(queue.family) + " queue " +
           std::to_string(queue.queueIndex);
}

void dumpBarriers(std::ostringstream& out, const char* when, const Barriers& barriers,
                  const CompiledGraph& compiled) {
    for (const ImageBarrier& b : barriers.images) {
        out << "    " << when << " image " << compiled.resources[b.resource].name << " "
            << layoutName(b.oldLayout) << " -> " << layoutName(b.newLayout) << " src "
            << stageNames(b.srcStages) << " " << accessNames(b.srcAccess) << " dst "
            << stageNames(b.dstStages) << " " << accessNames(b.dstAccess) << "\n";
    }
    if (!barriers.memory.empty()) {
        const MemoryBarrier& m = barriers.memory;
        out << "    " << when << " memory src " << stageNames(m.srcStages) << " " << accessNames(m.srcAccess)
            << " dst " << stageNames(m.dstStages) << " " << accessNames(m.dstAccess) << "\n";
    }
}

}  // namespace

std::string stageNames(VkPipelineStageFlags2 stages) {
    return flagNames<VkPipelineStageFlags2>(
        stages, {{VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, "DRAW_INDIRECT"},
                 {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, "INDEX_INPUT"},
                 {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, "VERTEX_ATTRIBUTE_INPUT"},
                 {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, "VERTEX_SHADER"},
                 {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, "EARLY_FRAGMENT_TESTS"},
                 {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, "FRAGMENT_SHADER"},
                 {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, "LATE_FRAGMENT_TESTS"},
                 {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, "COLOR_ATTACHMENT_OUTPUT"},
                 {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, "COMPUTE_SHADER"},
                 {VK_PIPELINE_STAGE_2_COPY_BIT, "COPY"},
                 {VK_PIPELINE_STAGE_2_HOST_BIT, "HOST"},
                 {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, "ALL_COMMANDS"}});
}

std::string accessNames(VkAccessFlags2 access) {
    return flagNames<VkAccessFlags2>(
        access, {{VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, "INDIRECT_COMMAND_READ"},
                 {VK_ACCESS_2_INDEX_READ_BIT, "INDEX_READ"},
                 {VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, "VERTEX_ATTRIBUTE_READ"},
                 {VK_ACCESS_2_UNIFORM_READ_BIT, "UNIFORM_READ"},
                 {VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, "COLOR_ATTACHMENT_READ"},
                 {VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, "COLOR_ATTACHMENT_WRITE"},
                 {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, "DEPTH_STENCIL_ATTACHMENT_READ"},
                 {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, "DEPTH_STENCIL_ATTACHMENT_WRITE"},
                 {VK_ACCESS_2_TRANSFER_READ_BIT, "TRANSFER_READ"},
                 {VK_ACCESS_2_TRANSFER_WRITE_BIT, "TRANSFER_WRITE"},
                 {VK_ACCESS_2_HOST_READ_BIT, "HOST_READ"},
                 {VK_ACCESS_2_HOST_WRITE_BIT, "HOST_WRITE"},
                 {VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, "SHADER_SAMPLED_READ"},
                 {VK_ACCESS_2_SHADER_STORAGE_READ_BIT, "SHADER_STORAGE_READ"},
                 {VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, "SHADER_STORAGE_WRITE"}});
}

std::string layoutName(VkImageLayout layout) {
    switch (layout) {
        case VK_IMAGE_LAYOUT_UNDEFINED: return "UNDEFINED";
        case VK_IMAGE_LAYOUT_GENERAL: return "GENERAL";
        case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL: return "COLOR_ATTACHMENT";
        case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL: return "DEPTH_STENCIL_ATTACHMENT";
        case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL: return "DEPTH_STENCIL_READ_ONLY";
        case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL: return "DEPTH_READ_ONLY_STENCIL_ATTACHMENT";
        case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL: return "SHADER_READ_ONLY";
        case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL: return "TRANSFER_SRC";
        case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL: return "TRANSFER_DST";
        case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR: return "PRESENT_SRC";
        default: return "layout " + std::to_string(layout);
    }
}

std::string formatName(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8_UNORM: return "R8_UNORM";
        case VK_FORMAT_R8G8B8A8_UNORM: return "R8G8B8A8_UNORM";
        case VK_FORMAT_R8G8B8A8_SRGB: return "R8G8B8A8_SRGB";
        case VK_FORMAT_R16G16B16A16_SFLOAT: return "R16G16B16A16_SFLOAT";
        case VK_FORMAT_R32_UINT: return "R32_UINT";
        case VK_FORMAT_R32_SFLOAT: return "R32_SFLOAT";
        case VK_FORMAT_R32G32B32A32_SFLOAT: return "R32G32B32A32_SFLOAT";
        case VK_FORMAT_D32_SFLOAT: return "D32_SFLOAT";
        case VK_FORMAT_D24_UNORM_S8_UINT: return "D24_UNORM_S8_UINT";
        case VK_FORMAT_D32_SFLOAT_S8_UINT: return "D32_SFLOAT_S8_UINT";
        default: return "format " + std::to_string(format);
    }
}

std::string dumpText(const GraphDecl& graph, const CompiledGraph& compiled) {
    std::ostringstream out;
    out << "device " << compiled.deviceName << ", views " << compiled.viewCount << "\n";
    out << "lanes " << laneLabel(compiled, Lane::Graphics) << ", " << laneLabel(compiled, Lane::AsyncCompute)
        << ", " << laneLabel(compiled, Lane::Transfer) << "\n";
    out << "culled";
    if (compiled.culled.empty()) out << " none";
    for (const std::string& name : compiled.culled) out << " " << name;
    out << "\n";
    for (const Batch& batch : compiled.batches) {
        out << "batch " << laneName(batch.lane) << "#" << batch.value;
        for (const SemaphoreWait& wait : batch.waits) {
            out << " wait " << laneName(wait.lane) << "#" << wait.value << " at " << stageNames(wait.stages);
        }
        out << "\n";
        for (uint32_t index : batch.passes) {
            const CompiledPass& pass = compiled.passes[index];
            out << "  pass " << index << " " << pass.name << " ("
                << queueClassName(graph.passes[pass.decl].queue) << ")\n";
            dumpBarriers(out, "before", pass.before, compiled);
            dumpBarriers(out, "after", pass.after, compiled);
        }
    }
    for (const CompiledResource& res : compiled.resources) {
        const ResourceDecl& decl = graph.resources[res.decl];
        out << "resource " << res.name << " ";
        if (decl.kind == ResourceKind::Image) {
            out << "image " << formatName(decl.image.format) << " " << decl.image.width << "x" << decl.image.height
                << " layers " << res.layers;
        } else {
            out << "buffer " << decl.buffer.size;
        }
        if (!res.used) {
            out << " unused\n";
            continue;
        }
        out << " passes " << res.firstPass << ".." << res.lastPass << " usage " << usageNames(res, decl.kind);
        out << (res.sharing == Sharing::Concurrent ? " concurrent" : " exclusive");
        for (uint32_t family : res.families) out << " " << family;
        if (res.transient) {
            out << " heap " << res.heap << " offset " << res.offset << " size " << res.size;
            for (uint32_t alias : res.aliases) out << " aliases " << compiled.resources[alias].name;
        } else {
            out << " imported";
        }
        out << "\n";
    }
    VkDeviceSize total = 0;
    for (const Heap& heap : compiled.heaps) total += heap.size;
    out << "memory " << compiled.heaps.size() << " heaps " << total << " bytes, unaliased "
        << compiled.unaliasedBytes << "\n";
    return out.str();
}

std::string dumpDot(const GraphDecl& graph, const CompiledGraph& compiled) {
    std::ostringstream out;
    out << "digraph frame_graph {\n  rankdir=LR;\n  node [shape=box, fontname=\"monospace\"];\n";
    for (size_t lane = 0; lane < kLaneCount; ++lane) {
        out << "  subgraph cluster_" << lane << " {\n    label=\"" << laneName(static_cast<Lane>(lane)) << "\";\n";
        for (size_t i = 0; i < compiled.passes.size(); ++i) {
            if (static_cast<size_t>(compiled.passes[i].lane) == lane) {
                out << "    p" << i << " [label=\"" << i << " " << compiled.passes[i].name << "\"];\n";
            }
        }
        out << "  }\n";
    }
    for (const std::string& name : compiled.culled) {
        out << "  \"culled " << name << "\" [style=dashed, color=gray];\n";
    }
    for (size_t i = 0; i < compiled.passes.size(); ++i) {
        for (const ResourceUse& use : graph.passes[compiled.passes[i].decl].uses) {
            if (use.version == 0) continue;
            for (size_t j = 0; j < compiled.passes.size(); ++j) {
                for (const ResourceUse& w : graph.passes[compiled.passes[j].decl].uses) {
                    if (w.resource == use.resource && w.version + 1 == use.version && accessInfo(w.access).writes &&
                        j != i) {
                        out << "  p" << j << " -> p" << i << " [label=\"" << compiled.resources[use.resource].name
                            << "\"];\n";
                    }
                }
            }
        }
    }
    for (const Batch& batch : compiled.batches) {
        for (const SemaphoreWait& wait : batch.waits) {
            for (const Batch& signal : compiled.batches) {
                if (signal.lane == wait.lane && signal.value == wait.value) {
                    out << "  p" << signal.passes.back() << " -> p" << batch.passes.front()
                        << " [style=dotted, color=red, label=\"semaphore\"];\n";
                }
            }
        }
    }
    out << "}\n";
    return out.str();
}

}  // namespace phantom::graph
