#include "engine/vk/fault_injection.h"

#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace phantom::vk {
namespace {

constexpr const char* kVariable = "PHANTOM_INJECT_VK_ERROR";

struct Injection {
    VkResult result = VK_SUCCESS;
    FaultSite site = FaultSite::Submit;
    uint64_t frame = 0;
    std::string pass;  // empty: the first the site meets
    bool fired = false;
};

[[noreturn]] void malformed(const std::string& value, const std::string& problem) {
    throw std::invalid_argument(std::string(kVariable) + "='" + value + "': " + problem +
                                " (expected RESULT@SITE[:frame=N][:pass=NAME], RESULT device_lost, out_of_device_memory or "
                                "out_of_host_memory, SITE record, submit or wait)");
}

std::optional<Injection> parse(const std::string& value) {
    if (value.empty()) return std::nullopt;
    Injection injection;
    const size_t at = value.find('@');
    if (at == std::string::npos) malformed(value, "no '@'");
    const std::string result = value.substr(0, at);
    if (result == "device_lost") {
        injection.result = VK_ERROR_DEVICE_LOST;
    } else if (result == "out_of_device_memory") {
        injection.result = VK_ERROR_OUT_OF_DEVICE_MEMORY;
    } else if (result == "out_of_host_memory") {
        injection.result = VK_ERROR_OUT_OF_HOST_MEMORY;
    } else {
        malformed(value, "unknown result '" + result + "'");
    }
    std::string rest = value.substr(at + 1);
    const size_t colon = rest.find(':');
    const std::string site = rest.substr(0, colon);
    if (site == "record") {
        injection.site = FaultSite::Record;
    } else if (site == "submit") {
        injection.site = FaultSite::Submit;
    } else if (site == "wait") {
        injection.site = FaultSite::Wait;
    } else {
        malformed(value, "unknown site '" + site + "'");
    }
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    while (!rest.empty()) {
        const size_t next = rest.find(':');
        const std::string field = rest.substr(0, next);
        rest = next == std::string::npos ? "" : rest.substr(next + 1);
        if (field.rfind("frame=", 0) == 0) {
            const std::string digits = field.substr(6);
            if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
                malformed(value, "frame must be a frame index");
            }
            injection.frame = std::stoull(digits);
        } else if (field.rfind("pass=", 0) == 0 && field.size() > 5) {
            injection.pass = field.substr(5);
        } else {
            malformed(value, "unknown field '" + field + "'");
        }
    }
    return injection;
}

}  // namespace

std::optional<VkResult> injectedFault(FaultSite site, uint64_t frame, const std::string& pass) {
    static const char* const value = std::getenv(kVariable);
    if (!value) return std::nullopt;
    static std::mutex mutex;
    static std::optional<Injection> injection = parse(value);
    std::lock_guard lock(mutex);
    if (!injection || injection->fired || injection->site != site || injection->frame != frame) return std::nullopt;
    if (!injection->pass.empty() && injection->pass != pass) return std::nullopt;
    injection->fired = true;
    return injection->result;
}

}  // namespace phantom::vk
