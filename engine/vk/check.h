// Vulkan results as exceptions that say which call failed and why; a lost device is its own type
// so that programs can report it as such and exit cleanly.
#pragma once

#include <vulkan/vulkan_core.h>

#include <stdexcept>
#include <string>

namespace phantom::vk {

class Error : public std::runtime_error {
public:
    Error(const std::string& what, VkResult result) : std::runtime_error(what), result_(result) {}
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

class DeviceLost : public Error {
public:
    using Error::Error;
};

const char* resultName(VkResult result);

// Throws for any result other than VK_SUCCESS.
void check(VkResult result, const char* call);

// Throws `error` again with `where` (what the program was doing: the pass being recorded or
// submitted) ahead of its message; a DeviceLost stays a DeviceLost.
[[noreturn]] void rethrowWhere(const Error& error, const std::string& where);

}  // namespace phantom::vk

#define PHANTOM_VK(call) ::phantom::vk::check((call), #call)
