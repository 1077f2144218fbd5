// What every program shares on the command line: exit codes (0 success, 1 runtime failure with a
// message naming the input and the problem, 2 usage error) and the Vulkan device options.
#pragma once

#include "engine/vk/context.h"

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

// A number in [low, high] (or (low, high] with lowExclusive): refuses NaN and infinity too, which
// CLI11's ranges let through, and states the bounds in a few digits.
CLI::Validator numberIn(double low, double high, bool lowExclusive = false);

// Throws CLI::ValidationError (exit 2) when an output file's name is a directory, before any work
// is done, so that a long run does not end in an unwritable file.
void checkOutputFile(const std::string& option, const std::string& path);

// The program's Vulkan context options: --device, and validation from --validate or PHANTOM_VALIDATE=1.
vk::ContextOptions contextOptions(const DeviceOptions& options, const std::string& applicationName);
// Prints the device a run is on, and whether validation is on.
void reportDevice(const vk::Context& context);
// kExitRuntimeFailure, with the count on stderr, when validation reported anything; else 0.
int validationVerdict(const vk::Context& context, const std::string& program);

// Parses, then runs `body`, mapping parse errors to exit 2 and exceptions (a lost device, a bad
// input, a validation message) to exit 1 with the message on stderr.
int runMain(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace phantom::apps
