#include "apps/phantom-conformance/conformance_case.h"

#include "engine/graph/compile.h"

namespace phantom::conformance {

graph::CompiledGraph runOneFrame(vk::Context& context, graph::GraphDecl graph,
                                 const std::function<void(graph::Executor&)>& bind) {
    graph::Executor executor(context, 2);
    executor.setGraph(std::move(graph));
    executor.beginFrame();
    bind(executor);
    executor.submitFrame();
    executor.finish();
    return executor.compiled();
}

namespace {
std::filesystem::path gDataDirectory = PHANTOM_DEFAULT_DATA_DIR;
}

const std::filesystem::path& caseDataDirectory() { return gDataDirectory; }
void setCaseDataDirectory(const std::filesystem::path& directory) { gDataDirectory = directory; }

graph::ImportDesc readbackImport() {
    graph::ImportDesc import;
    import.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    import.final = graph::ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    return import;
}

}  // namespace phantom::conformance
