// Device descriptions written by hand, so the graph compiler is tested without any GPU or driver.
#pragma once

#include "engine/graph/desc.h"

namespace phantom::graph::testing {

// One family that does everything with one queue, like Mesa's lavapipe.
DeviceDesc fakeLavapipe();
// Graphics + compute-only + transfer-only families, like a discrete GPU (the transfer family has
// no timestamps, as on several real ones).
DeviceDesc fakeDiscrete();

}  // namespace phantom::graph::testing
