// phantom-trace truth: renders a scene's synthetic real world along its camera path, twice per
// frame with the same seed: as the camera films it (the real world alone, 8-bit sRGB) and as the
// truth (the virtual objects and lights physically present, linear). Then measures the truth's own
// noise by rendering its first frame again with the next seed.
#pragma once

#include "apps/phantom-trace/trace_cli.h"

namespace phantom::apps {

int runTruth(const TruthOptions& options);

}  // namespace phantom::apps
