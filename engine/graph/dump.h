// Human-readable dumps of a compiled graph: plain text (what the golden tests compare) and
// Graphviz (passes as nodes clustered by lane, data flow and semaphore waits as edges).
#pragma once

#include "engine/graph/compiled.h"
#include "engine/graph/desc.h"

#include <string>

namespace phantom::graph {

std::string dumpText(const GraphDecl& graph, const CompiledGraph& compiled);
std::string dumpDot(const GraphDecl& graph, const CompiledGraph& compiled);

std::string stageNames(VkPipelineStageFlags2 stages);
std::string accessNames(VkAccessFlags2 access);
std::string layoutName(VkImageLayout layout);
std::string formatName(VkFormat format);

}  // namespace phantom::graph
