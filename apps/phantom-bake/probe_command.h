// `phantom-bake probe ENVMAP`: a light probe's SH coefficients, as text or JSON that states the
// conventions next to the numbers.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace phantom::apps {

struct ProbeCommandOptions {
    std::string envmap;
    int order = 3;
    std::string window = "none";
    double sunThreshold = 0.0;  // 0: no sun extraction
    bool clampNonFinite = false;
    std::string layout;      // empty: from the file
    std::string convention;  // lat-long pixels; empty: from the file
    bool json = false;
};

void addProbeCommand(CLI::App& app, ProbeCommandOptions& options);
int runProbeCommand(const ProbeCommandOptions& options);

}  // namespace phantom::apps
