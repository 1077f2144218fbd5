// Progress of long work (a bake, a run of many frames): one line on stderr, rewritten in place a
// few times a second. Only on a terminal: a log file or a pipe gets none of it, and --quiet turns
// it off on a terminal too.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace phantom::apps {

class ProgressLine {
public:
    explicit ProgressLine(bool quiet);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    bool shown() const { return shown_; }
    // Seconds since the line was made.
    double elapsed() const;
    // Whether the line is due for an update: callers build the text only then.
    bool due() const;
    void show(const std::string& text);
    // Clears the line, so that what is printed next starts on a clean one.
    void clear();

private:
    bool shown_;
    std::chrono::steady_clock::time_point start_, last_{};
    size_t width_ = 0;  // of the text on the line now
};

// "1 h 02 min", "3 min 05 s", "42 s": a time left, in the units a person reads.
std::string formatSeconds(double seconds);

// "frames 120/1000  29.8 fps  31 s left" after `seconds` of rendering.
std::string framesProgress(uint64_t done, uint64_t total, double seconds);

}  // namespace phantom::apps
