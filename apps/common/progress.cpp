#include "apps/common/progress.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace phantom::apps {

namespace {

constexpr auto kInterval = std::chrono::milliseconds(250);

}  // namespace

ProgressLine::ProgressLine(bool quiet)
    : shown_(!quiet && ::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() { clear(); }

double ProgressLine::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ProgressLine::due() const { return shown_ && std::chrono::steady_clock::now() - last_ >= kInterval; }

void ProgressLine::show(const std::string& text) {
    if (!shown_) return;
    last_ = std::chrono::steady_clock::now();
    // Spaces over what a longer line before left behind.
    const int pad = width_ > text.size() ? static_cast<int>(width_ - text.size()) : 0;
    std::fprintf(stderr, "\r%s%*s", text.c_str(), pad, "");
    std::fflush(stderr);
    width_ = text.size();
}

void ProgressLine::clear() {
    if (!shown_ || width_ == 0) return;
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(width_), "");
    std::fflush(stderr);
    width_ = 0;
}

std::string formatSeconds(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    const long total = std::lround(seconds);
    char text[32];
    if (total >= 3600) {
        std::snprintf(text, sizeof text, "%ld h %02ld min", total / 3600, total % 3600 / 60);
    } else if (total >= 60) {
        std::snprintf(text, sizeof text, "%ld min %02ld s", total / 60, total % 60);
    } else {
        std::snprintf(text, sizeof text, "%ld s", total);
    }
    return text;
}

std::string framesProgress(uint64_t done, uint64_t total, double seconds) {
    const double fps = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
    char text[96];
    std::snprintf(text, sizeof text, "frames %llu/%llu  %.1f fps  %s left", static_cast<unsigned long long>(done),
                  static_cast<unsigned long long>(total), fps,
                  formatSeconds(fps > 0 ? static_cast<double>(total - done) / fps : -1).c_str());
    return text;
}

}  // namespace phantom::apps
