#include "apps/common/cli.h"

#include "engine/vk/check.h"
#include "engine/vk/context.h"

#include <cstdio>
#include <exception>

namespace phantom::apps {

vk::ContextOptions contextOptions(const DeviceOptions& options, const std::string& applicationName) {
    vk::ContextOptions context;
    context.validate = options.validate || vk::validationRequestedByEnvironment();
    context.device = options.device;
    context.applicationName = applicationName;
    return context;
}

void reportDevice(const vk::Context& context) {
    std::printf("device: %s%s, %s\n", context.deviceName().c_str(), context.validating() ? " (validation on)" : "",
                context.describeDescriptorBinding().c_str());
    std::fflush(stdout);  // a log or a supervisor sees that the run is up
}

int validationVerdict(const vk::Context& context, const std::string& program) {
    if (context.validationMessageCount() == 0) return 0;
    std::fprintf(stderr, "%s: %zu validation message(s); failing the run\n", program.c_str(), context.validationMessageCount());
    return kExitRuntimeFailure;
}

int runMain(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", app.help().c_str());
        return 0;
    } catch (const CLI::ParseError& error) {
        std::fprintf(stderr, "%s: %s\nRun with --help for the options.\n", app.get_name().c_str(), error.what());
        return kExitUsage;
    }
    try {
        return body();
    } catch (const CLI::Error& error) {
        std::fprintf(stderr, "%s: %s\nRun with --help for the options.\n", app.get_name().c_str(), error.what());
        return kExitUsage;
    } catch (const vk::DeviceLost& error) {
        std::fprintf(stderr, "%s: device lost: %s\n", app.get_name().c_str(), error.what());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), error.what());
    }
    return kExitRuntimeFailure;
}

}  // namespace phantom::apps
