#include "apps/phantom-bake/bake_cli.h"

namespace phantom::apps {

void addBakeCli(CLI::App& app, BakeCli& cli) {
    app.require_subcommand(0, 1);
    addBakeOptions(app, cli.bake);
    addProbeCommand(app, cli.probe);
    cli.probeCommand = app.get_subcommand("probe");
    cli.mergeCommand = addMergeCommand(app, cli.merge);
    cli.infoCommand = addInfoCommand(app, cli.infoFile);
}

}  // namespace phantom::apps
