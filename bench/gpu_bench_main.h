// What every device bench's main does: `NAME [--device NAME_OR_INDEX]`, the Khronos validation
// layer when PHANTOM_VALIDATE=1 (any message then fails the run), exit 2 on a usage error and 1
// with the message on a failure.
#pragma once

#include "engine/vk/context.h"

#include <cstdio>
#include <exception>
#include <functional>
#include <string>

namespace phantom::bench {

inline int runGpuBench(int argc, char** argv, const char* name, const std::function<void(vk::Context&)>& body) {
    vk::ContextOptions options;
    options.applicationName = name;
    options.validate = vk::validationRequestedByEnvironment();
    if (argc == 3 && std::string(argv[1]) == "--device") {
        options.device = argv[2];
    } else if (argc != 1) {
        std::fprintf(stderr, "usage: %s [--device NAME_OR_INDEX]\n", name);
        return 2;
    }
    try {
        vk::Context context(options);
        body(context);
        if (context.validationMessageCount() > 0) {
            std::fprintf(stderr, "%s: %zu validation message(s)\n", name, context.validationMessageCount());
            return 1;
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s: %s\n", name, error.what());
        return 1;
    }
    return 0;
}

}  // namespace phantom::bench
