// A program run in the background so that a test can signal it mid-run, as a user's Ctrl-C would.
#pragma once

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace phantom::testing {

// Starts `arguments` (the program first) in `directory`, stdout and stderr into `log`.
inline pid_t startInBackground(std::vector<std::string> arguments, const std::filesystem::path& directory,
                               const std::filesystem::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, STDOUT_FILENO);
        dup2(out, STDERR_FILENO);
        if (chdir(directory.c_str()) != 0) _exit(127);
        std::vector<char*> argv;
        for (std::string& argument : arguments) argv.push_back(argument.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Waits until `log` holds `text` or `limit` has passed since `start`.
inline void waitForText(const std::filesystem::path& log, const std::string& text, std::chrono::steady_clock::time_point start,
                        std::chrono::seconds limit) {
    while (readText(log).find(text) == std::string::npos && std::chrono::steady_clock::now() - start < limit) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

// Sends `signal` to `pid` and returns its wait status; -1 (after SIGKILL) when it has not ended
// `limit` after `start`.
inline int signalAndWait(pid_t pid, int signal, std::chrono::steady_clock::time_point start, std::chrono::seconds limit) {
    kill(pid, signal);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() - start > limit) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return status;
}

}  // namespace phantom::testing
