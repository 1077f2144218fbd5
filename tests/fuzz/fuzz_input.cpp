#include "tests/fuzz/fuzz_input.h"

#include <fstream>
#include <unistd.h>

namespace phantom::fuzz {

std::filesystem::path inputFile(const std::string& extension) {
    return std::filesystem::temp_directory_path() / ("phantom-fuzz-" + std::to_string(getpid()) + extension);
}

std::filesystem::path writeInput(Bytes bytes, const std::string& extension) {
    const std::filesystem::path path = inputFile(extension);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw std::runtime_error("fuzz: cannot write " + path.string());
    return path;
}

}  // namespace phantom::fuzz
