// Defines libFuzzer's entry point for one reader of tests/fuzz/fuzz_input.h.
#pragma once

#include "tests/fuzz/fuzz_input.h"

#define PHANTOM_FUZZ_TARGET(call)                                                 \
    extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {     \
        const phantom::fuzz::Bytes bytes(data, size);                             \
        (void)(call);                                                             \
        return 0;                                                                 \
    }
