// phantom-bake: offline precomputation for environment lighting: per-vertex SH transfer and
// receiver shadow ratios baked with Embree, shard merging, bake file inspection, and the SH
// coefficients of light probes.
#include "apps/common/cli.h"
#include "apps/phantom-bake/bake_command.h"
#include "apps/phantom-bake/probe_command.h"

int main(int argc, char** argv) {
    using namespace phantom::apps;
    CLI::App app{"phantom-bake: per-vertex SH transfer (Embree), receiver shadow ratios, shards, light probes.\n"
                 "  phantom-bake MESH --out FILE [options]   bake transfer (or --receiver RECEIVER ratios)\n"
                 "  phantom-bake merge SHARDS... --out FILE  join shards\n"
                 "  phantom-bake info FILE                   describe a bake file\n"
                 "  phantom-bake probe ENVMAP [options]      SH coefficients of a light probe",
                 "phantom-bake"};
    app.require_subcommand(0, 1);
    BakeCommandOptions bake;
    addBakeOptions(app, bake);
    ProbeCommandOptions probe;
    addProbeCommand(app, probe);
    MergeCommandOptions merge;
    CLI::App* mergeCommand = addMergeCommand(app, merge);
    std::string infoFile;
    CLI::App* infoCommand = addInfoCommand(app, infoFile);
    return runMain(app, argc, argv, [&] {
        if (app.got_subcommand("probe")) return runProbeCommand(probe);
        if (mergeCommand->parsed()) return runMerge(merge);
        if (infoCommand->parsed()) return runInfo(infoFile);
        return runBake(bake);
    });
}
