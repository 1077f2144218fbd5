// A test hook for the faults a driver gives rarely and on its own terms: a lost device and
// exhausted memory. PHANTOM_INJECT_VK_ERROR=RESULT@SITE[:frame=N][:pass=NAME] makes the checked
// call at SITE fail with RESULT, once, in frame N (default 0), as the driver would:
//   RESULT  device_lost | out_of_device_memory | out_of_host_memory
//   SITE    record  (a pass's recording; with pass=NAME that pass, else the frame's first)
//           submit  (the queue submission of the batch holding the frame's first pass, or pass=NAME's)
//           wait    (waiting for the frame to complete)
// The real call is not made in its place. Unset: no fault, at the cost of one branch a call.
// docs/faults.md lists the faults and what each program then does.
#pragma once

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <optional>
#include <string>

namespace phantom::vk {

enum class FaultSite { Record, Submit, Wait };

// The result to fail with at `site` in `frame` for `pass` (empty where the site has no single
// pass), or nullopt. Throws std::invalid_argument naming the variable when its value is malformed.
std::optional<VkResult> injectedFault(FaultSite site, uint64_t frame, const std::string& pass);

}  // namespace phantom::vk
