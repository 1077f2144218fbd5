// A conformance case: one GPU behaviour checked against an independent expectation (analytic
// geometry, CPU reference math), run on whatever Vulkan device is chosen, under validation with
// synchronization validation. A validation message fails the case whatever it measured.
#pragma once

#include "engine/graph/execute.h"
#include "engine/vk/context.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace phantom::conformance {

struct CaseResult {
    bool passed = false;
    double error = 0.0;      // what was measured against the expectation
    double tolerance = 0.0;  // what was allowed
    std::string detail;
};

struct ConformanceCase {
    std::string name;
    std::function<CaseResult(vk::Context&)> run;
    bool expectsValidationMessages = false;  // only the case that checks validation itself
};

std::vector<ConformanceCase> foundationCases();
std::vector<ConformanceCase> environmentLightingCases();
std::vector<ConformanceCase> virtualLightCases();
std::vector<ConformanceCase> virtualLightingCases();
std::vector<ConformanceCase> realWorldCases();
std::vector<ConformanceCase> fireCases();

// Where cases find their data (meshes, probes): --data, by default the source tree's tests/data.
const std::filesystem::path& caseDataDirectory();
void setCaseDataDirectory(const std::filesystem::path& directory);

// Compiles `graph`, runs it for one frame (after `bind` binds the imports) and waits for it.
graph::CompiledGraph runOneFrame(vk::Context& context, graph::GraphDecl graph,
                                 const std::function<void(graph::Executor&)>& bind);

// A host-visible buffer imported for readback: left in HOST_READ when the frame ends.
graph::ImportDesc readbackImport();

}  // namespace phantom::conformance
