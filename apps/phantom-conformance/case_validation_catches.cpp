// The harness itself: a copy that reads a buffer right after a fill wrote it, with no barrier
// between them, must draw a synchronization-validation message. If it does not, validation is not
// really on and every other case's "no message" proves nothing.
#include "apps/phantom-conformance/cases.h"
#include "engine/vk/one_shot.h"
#include "engine/vk/resources.h"

namespace phantom::conformance {

CaseResult runValidationCatchesAMissingBarrier(vk::Context& context) {
    vk::Buffer source(context, {4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                vk::HostAccess::None, {}},
                      "hazard_source");
    vk::Buffer target(context, {4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::None, {}}, "hazard_target");
    vk::submitOnce(context, [&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, source.handle(), 0, VK_WHOLE_SIZE, 0x12345678u);
        VkBufferCopy region{0, 0, 4096};
        vkCmdCopyBuffer(cmd, source.handle(), target.handle(), 1, &region);  // deliberately no barrier
    });

    CaseResult result;
    bool hazardReported = false;
    for (const std::string& message : context.validationMessages()) {
        hazardReported = hazardReported || message.find("SYNC-HAZARD-READ") != std::string::npos;
    }
    result.error = static_cast<double>(context.validationMessageCount());
    result.tolerance = 1;  // at least one message is required here
    result.passed = hazardReported;
    result.detail = hazardReported ? "synchronization validation reported the planted read-after-write hazard"
                                   : "the planted hazard went unreported: validation is not effective";
    return result;
}

}  // namespace phantom::conformance
