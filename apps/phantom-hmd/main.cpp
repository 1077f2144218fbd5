// phantom-hmd: the mixed-reality runtime. With no arguments it runs the built-in demo through the
// frame graph and writes the last frame under ./phantom-out/.
#include "apps/common/png.h"
#include "apps/common/cli.h"
#include "apps/common/frame_bounds.h"
#include "apps/phantom-hmd/demo_frame.h"
#include "apps/phantom-hmd/run_fault.h"
#include "apps/phantom-hmd/run_stats.h"
#include "apps/phantom-hmd/scene_run.h"
#include "apps/phantom-hmd/stereo_input.h"
#include "apps/phantom-hmd/stop_signal.h"
#include "engine/track/tag_detector.h"
#include "engine/io/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>

namespace {

using namespace phantom;

struct Options {
    apps::DeviceOptions device;
    uint32_t frames = 30;
    uint32_t framesInFlight = 2;
    std::string size = "640x480";
    std::string out = "phantom-out";
    std::string stats;
    std::string dumpGraph;
    bool stereo = false;
    apps::StereoInputOptions stereoInput;
    bool listDevices = false;
    std::string scene;
    std::string input;
    double paceFps = 0;
    std::string calib;
    std::string quality;
    std::string tracking;
    int trackingNice = 10;
    std::string onInputLoss = "end";
    double inputWait = 10;
    track::DetectorSettings detector;
};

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

// A soak runs 10,000 frames; a count past this is a typo, not a run.
constexpr uint32_t kMaxFrames = 100'000'000;

const std::regex kSizePattern(R"(([1-9]\d{0,4})x([1-9]\d{0,4}))");

// --size was validated by the parser, so this cannot fail.
apps::DemoSize parseSize(const std::string& text, bool stereo) {
    std::smatch match;
    std::regex_match(text, match, kSizePattern);
    return {static_cast<uint32_t>(std::stoul(match[1])), static_cast<uint32_t>(std::stoul(match[2])),
            stereo ? 2u : 1u};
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

int run(const Options& options, const apps::DemoSize& size) {
    const std::string what = "--size " + options.size;
    apps::checkFramePixels(what, size.width, size.height, size.views);
    vk::Context context(apps::contextOptions(options.device, "phantom-hmd"));
    apps::reportDevice(context);
    apps::checkFrameFitsDevice(context, what, size.width, size.height, size.views, options.framesInFlight);

    apps::DemoFrame demo(context, size, options.framesInFlight);
    graph::Executor executor(context, options.framesInFlight);
    executor.setGraph(demo.buildGraph());
    if (!options.dumpGraph.empty()) apps::writeGraphDump(options.dumpGraph, executor);

    apps::RunStats stats;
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
    for (; rendered < options.frames && (rendered == 0 || !apps::stopSignal()); ++rendered) {
        try {
            const uint32_t slot = executor.beginFrame();
            collect();
            captured[executor.frameIndex()] = demo.prepare(executor, slot, executor.frameIndex());
            executor.submitFrame();
            lastSlot = slot;
        } catch (const vk::Error& error) {
            fault = apps::faultOf(error);
            break;
        }
    }
    apps::finishFrames(executor, fault);
    collect();

    const bool frameWritten = rendered > 0 && !(fault && fault->deviceLost());
    if (frameWritten) writeOutputImages(options.out, size, demo.readback(lastSlot));
    if (!options.stats.empty()) {
        nlohmann::json json = stats.toJson(context.deviceName(), size.width, size.height, size.views, executor);
        if (fault) json["fault"] = apps::faultJson(*fault, rendered);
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
    Options options;
    apps::addDeviceOptions(app, options.device);
    app.add_option("--frames", options.frames, "frames to render, 1 to " + std::to_string(kMaxFrames))
        ->check(CLI::Range(1u, kMaxFrames));
    app.add_option("--frames-in-flight", options.framesInFlight, "frames the CPU may run ahead (at least 2)")
        ->check(CLI::Range(2u, 8u));
    app.add_option("--size", options.size, "output size, WIDTHxHEIGHT")
        ->check(CLI::Validator(
            [](std::string& text) {
                return std::regex_match(text, kSizePattern) ? std::string() : "'" + text + "' is not WIDTHxHEIGHT";
            },
            "WIDTHxHEIGHT"));
    app.add_option("--out", options.out, "directory for the output image(s)");
    app.add_option("--stats", options.stats, "write frame and per-pass GPU timings as JSON");
    app.add_option("--dump-graph", options.dumpGraph, "write the compiled frame graph (.dot: Graphviz, else text)");
    auto* stereo = app.add_flag("--stereo", options.stereo, "two views rendered with multiview");
    app.add_flag("--list-devices", options.listDevices, "list the Vulkan devices (index, name, type) and exit");
    auto* scene = app.add_option("--scene", options.scene, "run a scene file (docs/scene-format.md)");
    app.add_option("--input", options.input,
                   "capture source, instead of the scene's: IMAGE, PATTERN_%04d.png, VIDEO, cam:N, demo[:WxH]")
        ->needs(scene);
    apps::addStereoInputOptions(app, options.stereoInput, stereo, scene);
    app.add_option("--pace", options.paceFps, "play a file input as a live camera at this many frames per second")
        ->needs(scene)
        ->check(apps::numberIn(0, 1000, true));
    app.add_option("--calib", options.calib, "OpenCV calibration (YAML/XML) instead of the scene's camera")
        ->needs(scene)
        ->excludes(app.get_option("--stereo-calibration"));
    auto* quality = app.add_option("--quality", options.quality, "speed against accuracy: fast, balanced or reference")
                        ->check(CLI::IsMember({"fast", "balanced", "reference"}))
                        ->needs(scene);
    auto* tracking = app.add_option("--tracking", options.tracking,
                                    "wait: each frame waits for the tracking of its camera image (repeatable runs); latest: "
                                    "frames take the newest pose and never wait. Default: wait for a file or demo input, "
                                    "latest for a camera or --pace")
                         ->check(CLI::IsMember({"wait", "latest"}))
                         ->needs(scene);
    app.add_option("--tracking-nice", options.trackingNice,
                   "with --tracking latest, the tracking thread's nice value above the renderer's: higher leaves the renderer more CPU (default 10)")
        ->check(CLI::Range(0, 19))
        ->needs(scene);
    app.add_option("--on-input-loss", options.onInputLoss,
                   "when the input goes away mid-run (a camera unplugged, a video cut short, a frame missing from a sequence) "
                   "and the tracking is lost: end the run (exit 1), or wait up to --input-wait seconds for it (default end)")
        ->check(CLI::IsMember({"end", "wait"}))
        ->needs(scene);
    app.add_option("--input-wait", options.inputWait,
                   "with --on-input-loss wait, how long a loss may last, in seconds of the run's clock (default 10)")
        ->check(apps::numberIn(0, 3600, true))
        ->needs(scene);
    track::DetectorSettings& d = options.detector;
    auto* family = app.add_option("--family", d.family, "tag family (scenes)")->needs(scene);
    auto* decimate = app.add_option("--decimate", d.decimate, "quad decimation (scenes)")->check(apps::numberIn(1, 16))->needs(scene);
    auto* sigma = app.add_option("--sigma", d.sigma, "blur before quad detection, pixels (scenes)")->check(apps::numberIn(0, 100))->needs(scene);
    auto* refine = app.add_option("--refine-edges", d.refineEdges, "refine quad edges, 0 or 1 (scenes)")->needs(scene);
    auto* sharpening = app.add_option("--sharpening", d.sharpening, "decode sharpening (scenes)")->check(apps::numberIn(0, 1))->needs(scene);
    auto* threads = app.add_option("--threads", d.threads, "detector threads (scenes)")->check(CLI::Range(1, 64))->needs(scene);
    auto* size = app.get_option("--size");
    return apps::runMain(app, argc, argv, [&] {
        if (options.listDevices) return listDevices();
        apps::checkOutputFile("--stats", options.stats);
        apps::checkOutputFile("--dump-graph", options.dumpGraph);
        if (!options.scene.empty()) {
            if (options.stereo) {
                // The stereo input is opened and checked against its calibration before the refusal.
                if (!options.input.empty()) apps::openStereoInput(apps::resolveStereoInput(options.stereoInput, options.input));
                throw CLI::ValidationError("--stereo", "scenes render one view for now");
            }
            apps::SceneRunOptions run{options.device, options.scene, options.input, options.frames, options.framesInFlight,
                                      options.paceFps, options.out, options.stats, options.dumpGraph, {}, std::nullopt};
            apps::SceneOverrides& o = run.overrides;
            o.calib = options.calib;
            if (quality->count()) o.quality = options.quality;
            if (size->count()) o.size = options.size;
            if (family->count()) o.family = d.family;
            if (decimate->count()) o.decimate = d.decimate;
            if (sigma->count()) o.sigma = d.sigma;
            if (refine->count()) o.refineEdges = d.refineEdges;
            if (sharpening->count()) o.sharpening = d.sharpening;
            if (threads->count()) o.threads = d.threads;
            run.trackingNice = options.trackingNice;
            run.inputLoss = {options.onInputLoss == "wait" ? apps::OnInputLoss::Wait : apps::OnInputLoss::End, options.inputWait};
            if (tracking->count()) {
                run.trackingWait = options.tracking == "wait" ? apps::TrackingWait::EachFrame : apps::TrackingWait::Latest;
            }
            return apps::runScene(run);
        }
        return run(options, parseSize(options.size, options.stereo));
    });
}
