#include "tests/fuzz/fuzz_input.h"

#include "apps/phantom-bake/bake_cli.h"
#include "apps/phantom-hmd/hmd_options.h"
#include "apps/phantom-trace/trace_cli.h"

#include <vector>

namespace phantom::fuzz {
namespace {

// CLI11 takes the arguments last first.
std::vector<std::string> argumentsOf(Bytes bytes) {
    std::vector<std::string> arguments(1);
    for (uint8_t c : bytes) {
        if (c == '\n') {
            arguments.emplace_back();
        } else {
            arguments.back().push_back(static_cast<char>(c));
        }
    }
    return {arguments.rbegin(), arguments.rend()};
}

Refusal parse(CLI::App& app, std::vector<std::string> arguments) {
    try {
        app.parse(arguments);
    } catch (const CLI::ParseError& error) {
        return app.get_name() + ": " + error.what();
    }
    return std::nullopt;
}

}  // namespace

Refusal parseCommandLineInput(Bytes bytes) {
    if (bytes.empty()) return "no program chosen";
    const std::vector<std::string> arguments = argumentsOf(bytes.subspan(1));
    switch (bytes[0] % 3) {
        case 0: {
            CLI::App app{"", "phantom-hmd"};
            apps::HmdOptions options;
            apps::addHmdOptions(app, options);
            return parse(app, arguments);
        }
        case 1: {
            CLI::App app{"", "phantom-bake"};
            apps::BakeCli cli;
            apps::addBakeCli(app, cli);
            return parse(app, arguments);
        }
        default: {
            CLI::App app{"", "phantom-trace"};
            apps::TraceCli cli;
            apps::addTraceCli(app, cli);
            return parse(app, arguments);
        }
    }
}

}  // namespace phantom::fuzz
