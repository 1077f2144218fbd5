// The built-in demo: a generated camera image goes through the whole frame path (upload into an
// sRGB image on the transfer lane, a GPU-animated triangle on the async-compute lane, composite on
// the graphics lane sampling the camera image, which its view decodes to linear, and readback),
// frame after frame, with its capture time stamped.
#pragma once

#include "apps/phantom-hmd/output_slots.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"
#include "passes/camera_upload.h"
#include "passes/composite.h"
#include "passes/spin_triangle.h"

#include <chrono>
#include <memory>
#include <vector>

namespace phantom::apps {

struct DemoSize {
    uint32_t width = 640;
    uint32_t height = 480;
    uint32_t views = 1;
};

// The synthetic camera: a checkerboard under a slow colour gradient with a bar sweeping across,
// as sRGB-encoded RGBA8, the bar `barDisparity` pixels further left (the right eye's image in
// stereo). Pure, so tests can compare against it.
void generateCameraFrame(uint64_t frameIndex, uint32_t width, uint32_t height, uint8_t* rgba, uint32_t barDisparity = 0);

class DemoFrame {
public:
    DemoFrame(vk::Context& context, const DemoSize& size, uint32_t framesInFlight);

    graph::GraphDecl buildGraph();
    // Fills this slot's staging buffer with the next camera frame and binds the slot's imports.
    std::chrono::steady_clock::time_point prepare(graph::Executor& executor, uint32_t slot, uint64_t frameIndex);
    // The slot's readback (sRGB RGBA8, view after view); valid once the slot's frame completed.
    const uint8_t* readback(uint32_t slot) const;
    const DemoSize& size() const { return size_; }

private:
    vk::Context& context_;
    DemoSize size_;
    passes::SpinTrianglePass spin_;
    passes::CompositePass composite_;
    passes::CameraUpload camera_;
    std::vector<uint8_t> cameraFrame_;
    OutputSlots outputs_;
};

}  // namespace phantom::apps
