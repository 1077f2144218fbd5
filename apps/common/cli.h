// What every program shares on the command line: the options and exit codes of cli_options.h,
// and the Vulkan context they select.
#pragma once

#include "apps/common/cli_options.h"
#include "engine/vk/context.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace phantom::apps {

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
