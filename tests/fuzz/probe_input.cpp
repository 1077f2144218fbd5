#include "tests/fuzz/fuzz_input.h"

#include "engine/sh/probe_io.h"

namespace phantom::fuzz {

Refusal readProbeInput(Bytes bytes, const std::string& extension) {
    try {
        sh::loadProbe(writeInput(bytes, extension));
    } catch (const sh::ProbeError& error) {
        return error.what();
    }
    return std::nullopt;
}

}  // namespace phantom::fuzz
