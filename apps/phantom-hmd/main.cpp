// phantom-hmd: the mixed-reality runtime. With no arguments it runs the built-in demo through the
// frame graph and writes the last frame under ./phantom-out/.
#include "apps/common/png.h"
#include "apps/common/cli.h"
#include "apps/common/frame_bounds.h"
#include "apps/common/progress.h"
#include "apps/phantom-hmd/demo_frame.h"
#include "apps/phantom-hmd/frame_output.h"
#include "apps/phantom-hmd/run_fault.h"
#include "apps/phantom-hmd/hmd_options.h"
#include "apps/phantom-hmd/run_stats.h"
#include "apps/phantom-hmd/scene_run.h"
#include "apps/phantom-hmd/stereo_input.h"
#include "apps/phantom-hmd/stop_signal.h"
#include "engine/track/tag_detector.h"
#include "engine/io/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <map>

namespace {

using namespace phantom;

constexpr double kDemoFps = 30.0;  // the frame rate of the demo's --video

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

int listDevices() {
    for (const vk::PhysicalDeviceInfo& device : vk::Context::listDevices()) {
        std::printf("%u  %-40s %-10s Vulkan %u.%u\n", device.index, device.name.c_str(), deviceTypeName(device.type),
                    VK_API_VERSION_MAJOR(device.apiVersion), VK_API_VERSION_MINOR(device.apiVersion));
    }
    return 0;
}

// --size was validated by the parser, so this cannot fail.
apps::DemoSize parseSize(const std::string& text, bool stereo) {
    const apps::SizeText size = *apps::parseSizeText(text);
    return {size.width, size.height, stereo ? 2u : 1u};
}

void writeOutputImages(const std::filesystem::path& directory, const apps::DemoSize& size, const uint8_t* pixels) {
    std::filesystem::create_directories(directory);
    const size_t viewBytes = static_cast<size_t>(size.width) * size.height * 4;
    for (uint32_t view = 0; view < size.views; ++view) {
        std::string name = size.views == 1 ? "frame.png" : "frame_view" + std::to_string(view) + ".png";
        apps::writePng(directory / name, size.width, size.height, pixels + view * viewBytes);
        std::printf("wrote %s\n", (directory / name).c_str());
    }
}

int run(const apps::HmdOptions& options, const apps::DemoSize& size) {
    const std::string what = "--size " + options.size;
    apps::checkFramePixels(what, size.width, size.height, size.views);
    vk::Context context(apps::contextOptions(options.device, "phantom-hmd"));
    apps::reportDevice(context);
    apps::checkFrameFitsDevice(context, what, size.width, size.height, size.views, options.framesInFlight);

    apps::DemoFrame demo(context, size, options.framesInFlight);
    graph::Executor executor(context, options.framesInFlight);
    executor.setGraph(demo.buildGraph());
    if (!options.dumpGraph.empty()) apps::writeGraphDump(options.dumpGraph, executor);

    apps::FrameOutput frameOutput(options.frameOutput, size.width, size.height, size.views, kDemoFps, options.framesInFlight);
    apps::RunStats stats(options.frames);
    std::map<uint64_t, std::chrono::steady_clock::time_point> captured;
    auto collect = [&] {
        for (const graph::FrameTiming& timing : executor.takeTimings()) {
            stats.addFrame(timing, captured.at(timing.frameIndex));
            captured.erase(timing.frameIndex);
        }
    };
    uint32_t lastSlot = 0, rendered = 0;
    std::optional<apps::RunFault> fault;
    apps::catchStopSignals();
    apps::ProgressLine progress(options.quiet);
    for (; rendered < options.frames && (rendered == 0 || !apps::stopSignal()); ++rendered) {
        try {
            const uint32_t slot = executor.beginFrame();
            frameOutput.slotBegun(slot, demo.readback(slot));
            collect();
            captured[executor.frameIndex()] = demo.prepare(executor, slot, executor.frameIndex());
            executor.submitFrame();
            frameOutput.slotSubmitted(slot);
            lastSlot = slot;
            if (progress.due()) progress.show(apps::framesProgress(rendered + 1, options.frames, progress.elapsed()));
        } catch (const vk::Error& error) {
            fault = apps::faultOf(error);
            break;
        }
    }
    apps::finishFrames(executor, fault);
    collect();
    progress.clear();
    frameOutput.finish([&](uint32_t slot) { return demo.readback(slot); }, !(fault && fault->deviceLost()));

    const bool frameWritten = rendered > 0 && !(fault && fault->deviceLost());
    if (frameWritten) writeOutputImages(options.out, size, demo.readback(lastSlot));
    if (!options.stats.empty()) {
        nlohmann::json json = stats.toJson(context.deviceName(), size.width, size.height, size.views, executor);
        if (fault) json["fault"] = apps::faultJson(*fault, rendered);
        if (const nlohmann::json written = frameOutput.stats(); !written.is_null()) json["frame_output"] = written;
        io::writeFileAtomically(options.stats, json.dump(2) + "\n");
        std::printf("stats written to %s\n", options.stats.c_str());
    }
    if (fault) return apps::reportFault(*fault, rendered, frameWritten, !options.stats.empty());
    if (const int failed = apps::validationVerdict(context, "phantom-hmd")) return failed;
    if (const int stopped = apps::reportStop(rendered, options.frames)) return stopped;
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"phantom-hmd: mixed-reality lighting and shadows, rendered through the Phantom frame graph.\n"
                 "With no arguments, runs the built-in demo and writes its last frame under ./phantom-out/.",
                 "phantom-hmd"};
    apps::HmdOptions options;
    apps::addHmdOptions(app, options);
    const track::DetectorSettings& d = options.detector;
    return apps::runMain(app, argc, argv, [&] {
        if (options.listDevices) return listDevices();
        apps::checkOutputFile("--stats", options.stats);
        apps::checkOutputFile("--dump-graph", options.dumpGraph);
        apps::checkOutputFile("--video", options.frameOutput.video);
        if (!options.scene.empty()) {
            apps::SceneRunOptions run{options.device, options.scene, options.input, options.frames, options.framesInFlight,
                                      options.paceFps, options.out, options.stats, options.dumpGraph, {}, std::nullopt};
            run.frameOutput = options.frameOutput;
            run.quiet = options.quiet;
            apps::SceneOverrides& o = run.overrides;
            o.calib = options.calib;
            if (options.stereo) run.stereo = options.stereoInput;
            if (app.count("--quality")) o.quality = options.quality;
            if (app.count("--size")) o.size = options.size;
            if (app.count("--family")) o.family = d.family;
            if (app.count("--decimate")) o.decimate = d.decimate;
            if (app.count("--sigma")) o.sigma = d.sigma;
            if (app.count("--refine-edges")) o.refineEdges = d.refineEdges;
            if (app.count("--sharpening")) o.sharpening = d.sharpening;
            if (app.count("--threads")) o.threads = d.threads;
            run.trackingNice = options.trackingNice;
            run.compare = options.compare;
            run.inputLoss = {options.onInputLoss == "wait" ? apps::OnInputLoss::Wait : apps::OnInputLoss::End, options.inputWait};
            if (app.count("--tracking")) {
                run.trackingWait = options.tracking == "wait" ? apps::TrackingWait::EachFrame : apps::TrackingWait::Latest;
            }
            return apps::runScene(run);
        }
        return run(options, parseSize(options.size, options.stereo));
    });
}
