// Runs one of the project's programs as a user would, capturing its exit code and output.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace phantom::testing {

struct ProgramRun {
    int exitCode;
    std::string output;
};

inline ProgramRun runProgram(const std::string& program, const std::string& arguments,
                             const std::filesystem::path& directory) {
    const std::filesystem::path log = directory / "log.txt";
    const std::string command =
        "cd '" + directory.string() + "' && '" + program + "' " + arguments + " > '" + log.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

inline std::filesystem::path freshDirectory(const std::string& name) {
    std::filesystem::path directory = std::filesystem::temp_directory_path() / ("phantom-test-" + name);
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
    return directory;
}

}  // namespace phantom::testing
