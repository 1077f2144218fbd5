// The camera path's cost per frame, from OpenCV's BGR8 rows to the linear RGBA16F frame the
// lighting draws on: the host's write into the staging ring (widening to 4-byte texels where the
// device samples no 3-byte format) and the recording and submission of the frame (CPU), then on
// the GPU the upload copy on the transfer lane and the pass that samples the sRGB camera image
// into the frame, either as it is or undistorted, from the executor's per-pass timestamps.
// Medians over 100 frames (after 10 warm-up frames), two frames in flight, at 640x480 and
// 1280x720. Prints a markdown table; "passes" lists the GPU passes, "GPU total" is their sum.
// The undistortion uses OpenCV's reference calibration of its chessboard set (tests/data/calib),
// its camera matrix scaled to each size: a realistic remap table, not a calibration of that size.
// Usage: phantom_camera_upload_bench [--device NAME_OR_INDEX]   (PHANTOM_VALIDATE=1: under validation)
#include "bench/gpu_bench_main.h"
#include "bench/median.h"
#include "engine/track/calibration.h"
#include "engine/track/undistort_map.h"
#include "passes/camera_undistort.h"
#include "passes/camera_upload.h"
#include "passes/fullscreen_image.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using phantom::bench::median;

using namespace phantom;
using namespace phantom::graph;

constexpr int kWarmupFrames = 10;
constexpr int kMeasuredFrames = 100;
constexpr uint32_t kFramesInFlight = 2;
constexpr VkFormat kFrameFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

struct Figures {
    double writeMs = 0, submitMs = 0, gpuMs = 0;
    std::string passes;  // "name ms, ..."
};

// A camera-like BGR8 frame: gradients with texture, so nothing is trivially compressible.
std::vector<uint8_t> cameraFrame(uint32_t width, uint32_t height) {
    std::vector<uint8_t> bgr(size_t{width} * height * 3);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = &bgr[3 * (size_t{y} * width + x)];
            p[0] = static_cast<uint8_t>((x * 255u) / width);
            p[1] = static_cast<uint8_t>((y * 255u) / height);
            p[2] = static_cast<uint8_t>((x * 7u + y * 13u) & 255u);
        }
    }
    return bgr;
}

Figures measure(vk::Context& context, uint32_t width, uint32_t height, passes::CameraUndistortPass* undistort) {
    passes::CameraUpload upload(context, width, height, kFramesInFlight, passes::PixelLayout::BGR8);
    passes::FullscreenImagePass background(context, kFrameFormat, 0, "camera_background");
    GraphBuilder graph;
    const ImageRef camera = upload.add(graph);
    const ImageRef target = graph.createImage("frame_linear", {kFrameFormat, width, height, 1, false});
    const ImageRef frame = undistort ? undistort->add(graph, camera, target) : background.add(graph, camera, target);
    // Stands in for the lighting passes that draw on the frame, so nothing is culled.
    graph.addPass("frame_consumer", QueueClass::Compute, false, [&](PassBuilder& pass) {
        pass.read(frame, Access::SampledCompute);
        pass.sideEffect();
    });

    Executor executor(context, kFramesInFlight);
    executor.setGraph(graph.take());
    const std::vector<uint8_t> bgr = cameraFrame(width, height);
    std::vector<double> writeMs, submitMs;
    std::vector<std::vector<double>> passMs(executor.compiled().passes.size());
    std::vector<FrameTiming> timings;
    for (int f = 0; f < kWarmupFrames + kMeasuredFrames; ++f) {
        const uint32_t slot = executor.beginFrame();
        const auto start = std::chrono::steady_clock::now();
        upload.write(slot, bgr.data(), size_t{width} * 3);
        const auto written = std::chrono::steady_clock::now();
        upload.bind(executor, slot);
        executor.submitFrame();
        const auto submitted = std::chrono::steady_clock::now();
        if (f >= kWarmupFrames) {
            writeMs.push_back(std::chrono::duration<double, std::milli>(written - start).count());
            submitMs.push_back(std::chrono::duration<double, std::milli>(submitted - written).count());
        }
        for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    }
    executor.finish();
    for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    for (const FrameTiming& t : timings) {
        if (t.frameIndex < kWarmupFrames) continue;
        for (size_t p = 0; p < passMs.size(); ++p) {
            if (t.passGpuMs[p]) passMs[p].push_back(*t.passGpuMs[p]);
        }
    }
    Figures figures{median(writeMs), median(submitMs), 0.0, ""};
    for (size_t p = 0; p < passMs.size(); ++p) {
        const std::string& name = executor.compiled().passes[p].name;
        if (passMs[p].empty() || name == "frame_consumer") continue;
        const double ms = median(passMs[p]);
        figures.gpuMs += ms;
        char text[96];
        std::snprintf(text, sizeof(text), "%s%s %.3f", figures.passes.empty() ? "" : ", ", name.c_str(), ms);
        figures.passes += text;
    }
    return figures;
}

}  // namespace

int main(int argc, char** argv) {
    return phantom::bench::runGpuBench(argc, argv, "phantom_camera_upload_bench", [](vk::Context& context) {
        const track::Calibration reference =
            track::readCalibration(std::string(PHANTOM_BENCH_DATA) + "/calib/left_intrinsics.yml");
        std::printf("# Camera path: BGR8 camera frame to the linear frame\n\nDevice: %s. Camera image: %s. Median of %d "
                    "frames (%d in flight) after %d warm-up frames; GPU times from the executor's per-pass timestamps; "
                    "host write: BGR8 rows into the staging ring; submit: recording and submitting the frame.\n\n",
                    context.deviceName().c_str(),
                    passes::chooseCameraImageFormat(passes::PixelLayout::BGR8, context).name, kMeasuredFrames,
                    kFramesInFlight, kWarmupFrames);
        std::printf("| size | path | host write ms | submit ms | CPU total ms | GPU passes ms | GPU total ms |\n");
        std::printf("|---|---|---|---|---|---|---|\n");
        for (const auto& [width, height] : {std::pair{640u, 480u}, std::pair{1280u, 720u}}) {
            track::Calibration calibration = reference;
            const double sx = double(width) / reference.width, sy = double(height) / reference.height;
            calibration.cameraMatrix(0, 0) *= sx, calibration.cameraMatrix(0, 2) *= sx;
            calibration.cameraMatrix(1, 1) *= sy, calibration.cameraMatrix(1, 2) *= sy;
            calibration.width = int(width), calibration.height = int(height);
            const track::UndistortMap map = track::computeUndistortMap(calibration);
            const VkFormat targets[] = {kFrameFormat};
            passes::CameraUndistortPass undistort(context, width, height, map.sourcePositions, targets);
            for (passes::CameraUndistortPass* path : {static_cast<passes::CameraUndistortPass*>(nullptr), &undistort}) {
                const Figures f = measure(context, width, height, path);
                std::printf("| %ux%u | %s | %.3f | %.3f | %.3f | %s | %.3f |\n", width, height,
                            path ? "undistorted" : "as it is", f.writeMs, f.submitMs, f.writeMs + f.submitMs,
                            f.passes.c_str(), f.gpuMs);
            }
        }
    });
}
