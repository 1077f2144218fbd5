#include "tests/fuzz/fuzz_target.h"

PHANTOM_FUZZ_TARGET(phantom::fuzz::readProbeInput(bytes, ".pfm"))
