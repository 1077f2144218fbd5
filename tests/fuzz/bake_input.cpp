#include "tests/fuzz/fuzz_input.h"

#include "engine/bake/transfer_file.h"

namespace phantom::fuzz {

Refusal readBakeInput(Bytes bytes) {
    try {
        bake::describe(bake::readBakeFile(writeInput(bytes, ".bake")));
    } catch (const bake::BakeFileError& error) {
        return error.what();
    }
    return std::nullopt;
}

}  // namespace phantom::fuzz
