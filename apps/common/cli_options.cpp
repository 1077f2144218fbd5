#include "apps/common/cli_options.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace phantom::apps {

void addDeviceOptions(CLI::App& app, DeviceOptions& options) {
    app.add_option("--device", options.device, "Vulkan device: index or part of its name (default: discrete, "
                                               "else integrated, else any)");
    app.add_flag("--validate", options.validate,
                 "Khronos validation with synchronization validation; any message fails the run "
                 "(also PHANTOM_VALIDATE=1)");
}

CLI::Validator numberIn(double low, double high, bool lowExclusive) {
    std::ostringstream range;
    range << (lowExclusive ? "(" : "[") << low << ", " << high << "]";
    const std::string bounds = range.str();
    return CLI::Validator(
        [=](std::string& text) {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0') return "'" + text + "' is not a number";
            const bool inside = std::isfinite(value) && (lowExclusive ? value > low : value >= low) && value <= high;
            return inside ? std::string() : text + " is not in " + bounds;
        },
        "in " + bounds);
}

void checkOutputFile(const std::string& option, const std::string& path) {
    std::error_code error;
    if (!path.empty() && std::filesystem::is_directory(path, error)) {
        throw CLI::ValidationError(option, "'" + path + "' is a directory; give the name of the file to write");
    }
}

}  // namespace phantom::apps
