// The camera upload pass's cost per frame: the host's write of a BGR8 camera frame into the
// staging ring (conversion to RGBA8 included), then on the GPU the upload copy on the transfer lane
// and either the linearisation or the undistortion on the async-compute lane, from the executor's
// per-pass timestamps. Medians over 100 frames (after 10 warm-up frames), two frames in flight,
// at 640x480 and 1280x720. Prints a markdown table.
// The undistortion uses OpenCV's reference calibration of its chessboard set (tests/data/calib),
// its camera matrix scaled to each size: a realistic remap table, not a calibration of that size.
// Usage: phantom_camera_upload_bench [--device NAME_OR_INDEX]   (PHANTOM_VALIDATE=1: under validation)
#include "bench/gpu_bench_main.h"
#include "engine/track/calibration.h"
#include "engine/track/undistort_map.h"
#include "passes/camera_linearize.h"
#include "passes/camera_staging_ring.h"
#include "passes/camera_undistort.h"
#include "passes/camera_upload.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace phantom;
using namespace phantom::graph;

constexpr int kWarmupFrames = 10;
constexpr int kMeasuredFrames = 100;
constexpr uint32_t kFramesInFlight = 2;

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t middle = values.size() / 2;
    return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

struct Figures {
    double writeMs = 0, uploadMs = 0, convertMs = 0;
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
    passes::CameraStagingRing ring(context, width, height, kFramesInFlight);
    passes::CameraLinearizePass linearize(context);
    GraphBuilder graph;
    const ResourceRef encoded = passes::addCameraUpload(graph, ring.import(graph), width, height);
    const ResourceRef linear = undistort ? undistort->add(graph, encoded) : linearize.add(graph, encoded, width, height);
    // Stands in for the lighting passes that read camera_linear, so nothing is culled.
    graph.addPass("camera_consumer", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(linear, Access::StorageReadCompute);
        pass.sideEffect();
    });

    Executor executor(context, kFramesInFlight);
    executor.setGraph(graph.take());
    const std::string convertName = undistort ? "camera_undistort" : "camera_linearize";
    std::optional<size_t> uploadPass, convertPass;
    for (size_t i = 0; i < executor.compiled().passes.size(); ++i) {
        if (executor.compiled().passes[i].name == "camera_upload") uploadPass = i;
        if (executor.compiled().passes[i].name == convertName) convertPass = i;
    }
    const std::vector<uint8_t> frame = cameraFrame(width, height);
    std::vector<double> writeMs, uploadMs, convertMs;
    std::vector<FrameTiming> timings;
    for (int f = 0; f < kWarmupFrames + kMeasuredFrames; ++f) {
        const uint32_t slot = executor.beginFrame();
        const auto start = std::chrono::steady_clock::now();
        ring.write(slot, frame.data(), size_t{width} * 3, passes::PixelLayout::BGR8);
        const auto written = std::chrono::steady_clock::now();
        if (f >= kWarmupFrames) writeMs.push_back(std::chrono::duration<double, std::milli>(written - start).count());
        ring.bind(executor, slot);
        executor.submitFrame();
        for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    }
    executor.finish();
    for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    for (const FrameTiming& t : timings) {
        if (t.frameIndex < kWarmupFrames) continue;
        if (uploadPass && t.passGpuMs[*uploadPass]) uploadMs.push_back(*t.passGpuMs[*uploadPass]);
        if (convertPass && t.passGpuMs[*convertPass]) convertMs.push_back(*t.passGpuMs[*convertPass]);
    }
    return {median(writeMs), median(uploadMs), median(convertMs)};
}

}  // namespace

int main(int argc, char** argv) {
    return phantom::bench::runGpuBench(argc, argv, "phantom_camera_upload_bench", [](vk::Context& context) {
        const track::Calibration reference =
            track::readCalibration(std::string(PHANTOM_BENCH_DATA) + "/calib/left_intrinsics.yml");
        std::printf("# Camera upload pass\n\nDevice: %s. Median of %d frames (%d in flight) after %d warm-up frames; "
                    "GPU times from the executor's per-pass timestamps; host write: BGR8 rows into the staging ring "
                    "(converted to RGBA8).\n\n",
                    context.deviceName().c_str(), kMeasuredFrames, kFramesInFlight, kWarmupFrames);
        std::printf("| size | path | host write ms | upload copy ms | linearize / undistort ms | GPU total ms |\n");
        std::printf("|---|---|---|---|---|---|\n");
        for (const auto& [width, height] : {std::pair{640u, 480u}, std::pair{1280u, 720u}}) {
            track::Calibration calibration = reference;
            const double sx = double(width) / reference.width, sy = double(height) / reference.height;
            calibration.cameraMatrix(0, 0) *= sx, calibration.cameraMatrix(0, 2) *= sx;
            calibration.cameraMatrix(1, 1) *= sy, calibration.cameraMatrix(1, 2) *= sy;
            calibration.width = int(width), calibration.height = int(height);
            const track::UndistortMap map = track::computeUndistortMap(calibration);
            passes::CameraUndistortPass undistort(context, width, height, map.sourcePositions);
            for (passes::CameraUndistortPass* path : {static_cast<passes::CameraUndistortPass*>(nullptr), &undistort}) {
                const Figures f = measure(context, width, height, path);
                std::printf("| %ux%u | %s | %.3f | %.3f | %.3f | %.3f |\n", width, height,
                            path ? "upload + undistort" : "upload + linearize", f.writeMs, f.uploadMs, f.convertMs,
                            f.uploadMs + f.convertMs);
            }
        }
    });
}
