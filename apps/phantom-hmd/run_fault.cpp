#include "apps/phantom-hmd/run_fault.h"

#include "apps/common/cli.h"

#include <cstdio>

namespace phantom::apps {

RunFault faultOf(const vk::Error& error) { return {error.what(), error.result()}; }

void finishFrames(graph::Executor& executor, std::optional<RunFault>& fault) {
    try {
        executor.finish();
    } catch (const vk::Error& error) {
        if (!fault) fault = faultOf(error);
    }
}

nlohmann::json faultJson(const RunFault& fault, uint32_t framesRendered) {
    return {{"error", fault.message},
            {"result", vk::resultName(fault.result)},
            {"device_lost", fault.deviceLost()},
            {"frames_submitted", framesRendered}};
}

int reportFault(const RunFault& fault, uint32_t framesRendered, bool frameWritten, bool statsWritten) {
    std::fprintf(stderr, "phantom-hmd: %s\n", fault.message.c_str());
    std::fprintf(stderr, "phantom-hmd: the run stopped after %u frame(s); %s%s\n", framesRendered,
                 frameWritten ? "the last completed frame is written"
                              : (fault.deviceLost() ? "no frame is written (a lost device cannot be read back)" : "no frame is written"),
                 statsWritten ? ", and the stats with the fault" : "");
    return kExitRuntimeFailure;
}

}  // namespace phantom::apps
