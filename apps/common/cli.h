// What every program shares on the command line: exit codes (0 success, 1 runtime failure with a
// message naming the input and the problem, 2 usage error) and the Vulkan device options.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace phantom::apps {

constexpr int kExitRuntimeFailure = 1;
constexpr int kExitUsage = 2;

struct DeviceOptions {
    std::string device;
    bool validate = false;
};

void addDeviceOptions(CLI::App& app, DeviceOptions& options);

// Parses, then runs `body`, mapping parse errors to exit 2 and exceptions (a lost device, a bad
// input, a validation message) to exit 1 with the message on stderr.
int runMain(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace phantom::apps
