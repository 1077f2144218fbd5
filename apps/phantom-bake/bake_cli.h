// phantom-bake's command line: the bake options and the probe, merge and info subcommands, set up
// apart from running them, so that the fuzz build (tests/fuzz) parses argv exactly as the program
// does.
#pragma once

#include "apps/phantom-bake/bake_command.h"
#include "apps/phantom-bake/probe_command.h"

#include <CLI/CLI.hpp>

#include <string>

namespace phantom::apps {

struct BakeCli {
    BakeCommandOptions bake;
    ProbeCommandOptions probe;
    MergeCommandOptions merge;
    std::string infoFile;
    CLI::App* probeCommand = nullptr;
    CLI::App* mergeCommand = nullptr;
    CLI::App* infoCommand = nullptr;
};

void addBakeCli(CLI::App& app, BakeCli& cli);

}  // namespace phantom::apps
