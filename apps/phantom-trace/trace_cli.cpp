#include "apps/phantom-trace/trace_cli.h"

#include "engine/track/phantom_trace.h"

#include <filesystem>
#include <regex>

namespace phantom::apps {
namespace {

void addCameraOptions(CLI::App& command, CameraOptions& camera) {
    auto* calib = command.add_option("--calib", camera.calib, "OpenCV calibration file (YAML or XML)");
    auto* fx = command.add_option("--fx", camera.fx, "focal length x, pixels (instead of --calib)")
                   ->check(numberIn(0, kMaxPixels, true));
    command.add_option("--fy", camera.fy, "focal length y, pixels")->check(numberIn(0, kMaxPixels, true));
    command.add_option("--cx", camera.cx, "principal point x, pixels")->check(numberIn(-kMaxPixels, kMaxPixels));
    command.add_option("--cy", camera.cy, "principal point y, pixels")->check(numberIn(-kMaxPixels, kMaxPixels));
    calib->excludes(fx);
}

void addDetectorOptions(CLI::App& command, track::DetectorSettings& settings) {
    command.add_option("--family", settings.family, "tag family");
    command.add_option("--decimate", settings.decimate, "quad decimation (speed against accuracy)")->check(numberIn(1, 16));
    command.add_option("--sigma", settings.sigma, "Gaussian blur before quad detection, pixels")->check(numberIn(0, 100));
    command.add_option("--refine-edges", settings.refineEdges, "refine quad edges (0 or 1)");
    command.add_option("--sharpening", settings.sharpening, "decode sharpening")->check(numberIn(0, 1));
    command.add_option("--threads", settings.threads, "detector threads")->check(CLI::Range(1, 64));
}

}  // namespace

void addTraceCli(CLI::App& app, TraceCli& cli) {
    app.require_subcommand(1, 1);

    CLI::App* detect = cli.detect = app.add_subcommand("detect", "detect tags; print JSON: id, corners (OpenCV pixels, apriltag order), "
                                                    "decision margin, the chosen pose and the other candidate");
    detect->add_option("--image", cli.image, "the photo")->required();
    detect->add_option("--tag-size", cli.tagSize, "edge of the black square, metres")->required()->check(numberIn(0, kMaxTagSize, true));
    addCameraOptions(*detect, cli.camera);
    addDetectorOptions(*detect, cli.detector);

    CLI::App* calibrate = cli.calibrate = app.add_subcommand("calibrate", "calibrate a camera from chessboard photos");
    calibrate->add_option("--board", cli.board, "inner corners, COLUMNSxROWS")->check(CLI::Validator(
        [](std::string& text) { return std::regex_match(text, std::regex(R"([1-9]\d?x[1-9]\d?)")) ? "" : "expected COLUMNSxROWS"; },
        "COLUMNSxROWS"));
    calibrate->add_option("--square", cli.square, "square edge, metres")->check(numberIn(0, kMaxSquare, true));
    auto* monoImages = calibrate->add_option("IMAGES", cli.images, "the chessboard photos (one camera)");
    auto* stereoFlag = calibrate->add_flag("--stereo", cli.stereo, "calibrate a camera pair from --left/--right pairs (OpenCV's stereo format)")
                           ->excludes(monoImages);
    calibrate->add_option("--left", cli.leftImages, "with --stereo: the left camera's photos, in pair order")->needs(stereoFlag);
    calibrate->add_option("--right", cli.rightImages, "with --stereo: the right camera's photos, the same count and order")->needs(stereoFlag);
    calibrate->add_option("--out", cli.out, "calibration file to write (.yml or .xml)")->required();

    CLI::App* trace = cli.trace = app.add_subcommand("phantom", "back-project a traced polygon onto the marker plane and write a mesh");
    trace->add_option("--image", cli.image, "the photo with the marker")->required();
    trace->add_option("--tag-size", cli.tagSize, "edge of the black square, metres")->required()->check(numberIn(0, kMaxTagSize, true));
    auto* polygonOption = trace->add_option("--polygon", cli.polygon, "pixels \"x1,y1 x2,y2 ...\" around the real surface");
    trace->add_flag("--interactive", cli.interactive, "click the polygon in a window instead (needs a display)")
        ->excludes(polygonOption);
    trace->add_option("--subdivide", cli.subdivide,
                      "split triangles until no edge is longer (metres; 0: off), into at most " +
                          std::to_string(track::kMaxTracedTriangles) + " triangles")
        ->check(numberIn(0, kMaxTagSize * 1000));
    trace->add_option("--out", cli.out, "the mesh (.obj)")->required();
    addCameraOptions(*trace, cli.camera);
    addDetectorOptions(*trace, cli.detector);

    TruthOptions& t = cli.truthOptions;
    CLI::App* truth = cli.truth = app.add_subcommand(
        "truth", "path-trace a scene's synthetic real world: DIR/captured/%04d.png (8-bit sRGB, what the camera films), "
                 "DIR/truth/%04d.exr (linear, with the virtual objects and lights really there), DIR/poses.json");
    truth->add_option("SCENE", t.scene, "the scene file (docs/scene-format.md, its truth section)")->required();
    truth->add_option("--out", t.out, "the output directory")->required();
    truth->add_option("--frames", t.frames, "frames along the camera path")->check(CLI::Range(1, 100000));
    truth->add_option("--samples", t.samples, "paths per pixel")->check(CLI::Range(1, 1 << 20));
    truth->add_option("--seed", t.seed, "the path tracer's seed (the same seed, the same images)");
    truth->add_option("--size", t.size, "image size WxH instead of the calibration's (its intrinsics scaled)")
        ->check(CLI::Validator(
            [](std::string& text) {
                return std::regex_match(text, std::regex(R"([1-9]\d{0,4}x[1-9]\d{0,4})")) ? "" : "expected WxH, such as 640x480";
            },
            "WxH"));
    truth->add_option("--threads", t.threads, "threads (0: every core)")->check(CLI::Range(0, 1024));

    DisparityOptions& d = cli.disparityOptions;
    CLI::App* disparity = cli.disparity = app.add_subcommand(
        "disparity", "the left view's disparity of a rectified pair, pixels, as a float EXR (channel Y, 0 where invalid)");
    disparity->add_option("--left", d.left, "the rectified left image")->required();
    disparity->add_option("--right", d.right, "the rectified right image (a left pixel (x, y) matches (x - d, y) here)")->required();
    disparity->add_option("--max-disparity", d.maxDisparity, "disparities searched: 0..N-1, N a positive multiple of 16")
        ->required()
        ->check(CLI::Validator(
            [](std::string& text) {
                return std::regex_match(text, std::regex(R"(\d{1,4})")) && std::stoi(text) > 0 && std::stoi(text) % 16 == 0
                           ? ""
                           : "expected a positive multiple of 16 (up to 9984)";
            },
            "N"));
    disparity->add_option("--matcher", d.matcher, "sgbm: OpenCV's StereoSGBM on the CPU")->check(CLI::IsMember({"sgbm"}));
    disparity->add_option("--block-size", d.blockSize, "matching block edge, pixels (odd)")->check(CLI::Validator(
        [](std::string& text) {
            return std::regex_match(text, std::regex(R"(\d{1,2})")) && std::stoi(text) % 2 == 1 && std::stoi(text) <= 31
                       ? ""
                       : "expected an odd number from 1 to 31";
        },
        "ODD"));
    disparity->add_option("--out", d.out, "the disparity image (.exr)")->required()->check(CLI::Validator(
        [](std::string& text) { return std::filesystem::path(text).extension() == ".exr" ? "" : "expected a .exr file"; }, "FILE.exr"));
}

}  // namespace phantom::apps
