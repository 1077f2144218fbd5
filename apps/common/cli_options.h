// What every program's command line shares and can be parsed without a Vulkan device: exit codes
// (0 success, 1 runtime failure with a message naming the input and the problem, 2 usage error),
// the device options, and validators. The fuzz build (tests/fuzz) parses with these alone.
#pragma once

#include <CLI/CLI.hpp>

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

}  // namespace phantom::apps
