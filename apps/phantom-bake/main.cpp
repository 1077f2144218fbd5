// phantom-bake: offline precomputation for environment lighting. This build has the `probe`
// command (SH coefficients of a light probe); transfer baking with Embree follows.
#include "apps/common/cli.h"
#include "apps/phantom-bake/probe_command.h"

int main(int argc, char** argv) {
    CLI::App app{"phantom-bake: SH coefficients of light probes (and, to come, per-vertex transfer baked with Embree).",
                 "phantom-bake"};
    app.require_subcommand(1, 1);
    phantom::apps::ProbeCommandOptions probe;
    phantom::apps::addProbeCommand(app, probe);
    return phantom::apps::runMain(app, argc, argv, [&] { return phantom::apps::runProbeCommand(probe); });
}
