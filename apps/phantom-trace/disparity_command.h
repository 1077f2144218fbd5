// phantom-trace disparity: the left view's disparity of a rectified pair in pixels, as a one-channel
// 32-bit float OpenEXR (channel Y, rows top to bottom, 0 where invalid), written through a
// temporary name renamed when whole, so that any pair can be measured against its ground truth.
#pragma once

#include "apps/phantom-trace/trace_cli.h"

namespace phantom::apps {

int runDisparity(const DisparityOptions& options);

}  // namespace phantom::apps
