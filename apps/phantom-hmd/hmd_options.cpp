#include "apps/phantom-hmd/hmd_options.h"

#include <regex>

namespace phantom::apps {

std::optional<SizeText> parseSizeText(const std::string& text) {
    static const std::regex pattern(R"(([1-9]\d{0,4})x([1-9]\d{0,4}))");
    std::smatch match;
    if (!std::regex_match(text, match, pattern)) return std::nullopt;
    return SizeText{static_cast<uint32_t>(std::stoul(match[1])), static_cast<uint32_t>(std::stoul(match[2]))};
}

void addHmdOptions(CLI::App& app, HmdOptions& options) {
    addDeviceOptions(app, options.device);
    app.add_option("--frames", options.frames, "frames to render, 1 to " + std::to_string(kMaxFrames))
        ->check(CLI::Range(1u, kMaxFrames));
    app.add_option("--frames-in-flight", options.framesInFlight, "frames the CPU may run ahead (at least 2)")
        ->check(CLI::Range(2u, 8u));
    app.add_option("--size", options.size, "output size, WIDTHxHEIGHT")
        ->check(CLI::Validator(
            [](std::string& text) { return parseSizeText(text) ? std::string() : "'" + text + "' is not WIDTHxHEIGHT"; },
            "WIDTHxHEIGHT"));
    app.add_option("--out", options.out, "directory for the output image(s)");
    app.add_option("--stats", options.stats, "write frame and per-pass GPU timings as JSON");
    app.add_option("--dump-graph", options.dumpGraph, "write the compiled frame graph (.dot: Graphviz, else text)");
    app.add_option("--video", options.frameOutput.video, "write every frame into this MP4 (H.264, else MPEG-4)")
        ->check(CLI::Validator(
            [](std::string& text) {
                return text.size() > 4 && text.ends_with(".mp4") ? std::string() : "'" + text + "' does not end in .mp4";
            },
            "FILE.mp4"));
    auto* framesOut = app.add_option("--frames-out", options.frameOutput.framesOut,
                                     "write every frame into this directory as frame_000000.png, ... (or .exr)");
    app.add_option("--frames-format", options.frameOutput.framesFormat,
                   "png: the sRGB 8-bit output; exr: linear half floats (OpenEXR) (default png)")
        ->check(CLI::IsMember({"png", "exr"}))
        ->needs(framesOut);
    app.add_flag("--quiet", options.quiet, "no progress line on stderr (it is shown only when stderr is a terminal)");
    auto* stereo = app.add_flag("--stereo", options.stereo, "two views rendered with multiview");
    app.add_flag("--list-devices", options.listDevices, "list the Vulkan devices (index, name, type) and exit");
    auto* scene = app.add_option("--scene", options.scene, "run a scene file (docs/scene-format.md)");
    app.add_option("--input", options.input,
                   "capture source, instead of the scene's: IMAGE, PATTERN_%04d.png, VIDEO, cam:N, demo[:WxH]")
        ->needs(scene);
    addStereoInputOptions(app, options.stereoInput, stereo, scene);
    app.add_option("--pace", options.paceFps, "play a file input as a live camera at this many frames per second")
        ->needs(scene)
        ->check(numberIn(0, 1000, true));
    app.add_option("--calib", options.calib, "OpenCV calibration (YAML/XML) instead of the scene's camera")
        ->needs(scene)
        ->excludes(app.get_option("--stereo-calibration"));
    app.add_option("--compare", options.compare,
                   "phantom-trace truth's DIR/truth: compare every frame with its truth in linear light; --stats gains error")
        ->needs(scene);
    app.add_option("--quality", options.quality, "speed against accuracy: fast, balanced or reference")
        ->check(CLI::IsMember({"fast", "balanced", "reference"}))
        ->needs(scene);
    app.add_option("--tracking", options.tracking,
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
        ->check(numberIn(0, 3600, true))
        ->needs(scene);
    track::DetectorSettings& d = options.detector;
    app.add_option("--family", d.family, "tag family (scenes)")->needs(scene);
    app.add_option("--decimate", d.decimate, "quad decimation (scenes)")->check(numberIn(1, 16))->needs(scene);
    app.add_option("--sigma", d.sigma, "blur before quad detection, pixels (scenes)")->check(numberIn(0, 100))->needs(scene);
    app.add_option("--refine-edges", d.refineEdges, "refine quad edges, 0 or 1 (scenes)")->needs(scene);
    app.add_option("--sharpening", d.sharpening, "decode sharpening (scenes)")->check(numberIn(0, 1))->needs(scene);
    app.add_option("--threads", d.threads, "detector threads (scenes)")->check(CLI::Range(1, 64))->needs(scene);
}

}  // namespace phantom::apps
