// phantom-bake: offline precomputation for environment lighting: per-vertex SH transfer and
// receiver shadow ratios baked with Embree, shard merging, bake file inspection, and the SH
// coefficients of light probes.
#include "apps/common/cli.h"
#include "apps/phantom-bake/bake_cli.h"

int main(int argc, char** argv) {
    using namespace phantom::apps;
    CLI::App app{"phantom-bake: per-vertex SH transfer (Embree), receiver shadow ratios, shards, light probes.\n"
                 "  phantom-bake MESH --out FILE [options]   bake transfer (or --receiver RECEIVER ratios)\n"
                 "  phantom-bake merge SHARDS... --out FILE  join shards\n"
                 "  phantom-bake info FILE                   describe a bake file\n"
                 "  phantom-bake probe ENVMAP [options]      SH coefficients of a light probe",
                 "phantom-bake"};
    BakeCli cli;
    addBakeCli(app, cli);
    return runMain(app, argc, argv, [&] {
        if (cli.probeCommand->parsed()) return runProbeCommand(cli.probe);
        if (cli.mergeCommand->parsed()) return runMerge(cli.merge);
        if (cli.infoCommand->parsed()) return runInfo(cli.infoFile);
        return runBake(cli.bake);
    });
}
