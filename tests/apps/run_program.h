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

struct SplitRun {
    int exitCode;  // 124: killed by the time limit (a hang)
    std::string out, err;
};

// Like runProgram, with stdout and stderr apart, under `timeout` so that a hang fails instead of
// blocking the suite.
inline SplitRun runProgramSplit(const std::string& program, const std::string& arguments,
                                const std::filesystem::path& directory, int timeoutSeconds = 60) {
    const std::filesystem::path out = directory / "stdout.txt", err = directory / "stderr.txt";
    const std::string command = "cd '" + directory.string() + "' && timeout " + std::to_string(timeoutSeconds) + " '" +
                                program + "' " + arguments + " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    auto read = [](const std::filesystem::path& path) {
        std::ifstream in(path);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    SplitRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return run;
}

inline std::filesystem::path freshDirectory(const std::string& name) {
    std::filesystem::path directory = std::filesystem::temp_directory_path() / ("phantom-test-" + name);
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
    return directory;
}

}  // namespace phantom::testing
