// phantom-trace: the real world in, from the command line.
//   detect     AprilTags in a photo, with both pose candidates, as JSON
//   calibrate  a camera from chessboard photos, into OpenCV's YAML/XML format; with --stereo a
//              camera pair from left/right pairs, into OpenCV's stereo format (M1 D1 M2 D2 R T)
//   phantom    a phantom mesh traced as a polygon on the marker's plane
//   truth      the captured video and the ground truth of a scene's synthetic real world
//   disparity  the left view's disparity of a rectified stereo pair, as a float EXR
#include "apps/common/cli.h"
#include "apps/phantom-trace/disparity_command.h"
#include "apps/phantom-trace/polygon_window.h"
#include "apps/phantom-trace/trace_cli.h"
#include "apps/phantom-trace/truth_command.h"
#include "engine/track/calibration.h"
#include "engine/track/phantom_trace.h"
#include "engine/track/stereo_chessboard.h"
#include "engine/track/tag_pose.h"

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <regex>

namespace {

using namespace phantom;
using nlohmann::json;

track::Calibration cameraFor(const apps::CameraOptions& camera, const cv::Mat& image, const std::string& imageName) {
    track::Calibration calibration;
    if (!camera.calib.empty()) {
        calibration = track::readCalibration(camera.calib);
    } else {
        calibration.cameraMatrix = cv::Matx33d(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
        calibration.width = image.cols;
        calibration.height = image.rows;
    }
    track::checkFrameSize(calibration, imageName, image.cols, image.rows);
    return calibration;
}

cv::Mat readGray(const std::string& path, const track::DetectorSettings& detector) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw std::runtime_error("image '" + path + "' is a directory, not an image");
    cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw std::runtime_error("cannot read image '" + path + "'");
    track::checkDetectableSize(detector, "image '" + path + "'", image.cols, image.rows);
    return image;
}

json poseJson(const track::Pose& pose) {
    json rotation = json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({pose.rotation(r, 0), pose.rotation(r, 1), pose.rotation(r, 2)});
    return {{"rotation", rotation},
            {"translation", {pose.translation[0], pose.translation[1], pose.translation[2]}},
            {"reprojection_error_px", pose.reprojectionError}};
}

int calibrateStereo(const std::vector<std::string>& left, const std::vector<std::string>& right, const track::ChessboardSpec& board,
                    const std::string& out) {
    if (left.empty() || right.empty()) throw CLI::ValidationError("--stereo", "give the pairs' photos with --left L... and --right R...");
    if (left.size() != right.size()) {
        throw CLI::ValidationError("--left/--right", std::to_string(left.size()) + " left and " + std::to_string(right.size()) +
                                                         " right photos: they must be pairs, in the same order");
    }
    apps::checkOutputFile("--out", out);
    const track::StereoChessboardResult result = track::calibrateStereoFromChessboards(
        std::vector<std::filesystem::path>(left.begin(), left.end()), std::vector<std::filesystem::path>(right.begin(), right.end()), board);
    const track::StereoCalibration& c = result.calibration;
    track::writeStereoCalibration(out, c);
    for (const std::string& s : result.skipped) std::printf("skipped %s\n", s.c_str());
    std::printf("stereo calibrated from %zu of %zu pairs (%zu skipped): left fx %.3f fy %.3f cx %.3f cy %.3f, RMS %.3f px; "
                "right fx %.3f fy %.3f cx %.3f cy %.3f, RMS %.3f px; baseline %.5f m; wrote %s\n",
                result.views.left.size(), result.pairs, result.skipped.size(), c.left.fx(), c.left.fy(), c.left.cx(), c.left.cy(),
                c.left.rmsError, c.right.fx(), c.right.fy(), c.right.cx(), c.right.cy(), c.right.rmsError, c.baseline(), out.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"phantom-trace: AprilTag detection and pose, camera calibration, phantoms traced on a marker plane, ground truth.",
                 "phantom-trace"};
    apps::TraceCli cli;
    apps::addTraceCli(app, cli);
    const std::string &image = cli.image, &out = cli.out, &polygon = cli.polygon, &board = cli.board;
    const double &tagSize = cli.tagSize, &square = cli.square, &subdivide = cli.subdivide;
    const bool& interactive = cli.interactive;
    const apps::CameraOptions& camera = cli.camera;
    const track::DetectorSettings& detector = cli.detector;
    const std::vector<std::string> &images = cli.images, &leftImages = cli.leftImages, &rightImages = cli.rightImages;
    const bool& stereo = cli.stereo;
    CLI::App *detect = cli.detect, *calibrate = cli.calibrate;

    return apps::runMain(app, argc, argv, [&]() -> int {
        if (cli.truth->parsed()) return apps::runTruth(cli.truthOptions);
        if (cli.disparity->parsed()) return apps::runDisparity(cli.disparityOptions);
        if (calibrate->parsed()) {
            const auto x = board.find('x');
            track::ChessboardSpec spec{std::stoi(board.substr(0, x)), std::stoi(board.substr(x + 1)), square};
            if (stereo) return calibrateStereo(leftImages, rightImages, spec, out);
            if (images.empty()) throw CLI::ValidationError("IMAGES", "give the chessboard photos (or --stereo with --left and --right)");
            apps::checkOutputFile("--out", out);
            std::vector<std::filesystem::path> paths(images.begin(), images.end());
            std::vector<std::string> skipped;
            const track::Calibration calibration = track::calibrateFromChessboards(paths, spec, &skipped);
            track::writeCalibration(out, calibration);
            std::printf("calibrated from %zu of %zu images: fx %.3f fy %.3f cx %.3f cy %.3f, RMS %.3f px; wrote %s\n",
                        images.size() - skipped.size(), images.size(), calibration.fx(), calibration.fy(), calibration.cx(),
                        calibration.cy(), calibration.rmsError, out.c_str());
            for (const std::string& s : skipped) std::printf("board not found in %s\n", s.c_str());
            return 0;
        }
        if (camera.calib.empty() && !(camera.fx > 0 && camera.fy > 0)) {
            throw CLI::ValidationError("camera", "give --calib FILE or --fx --fy --cx --cy");
        }
        apps::checkOutputFile("--out", out);
        const cv::Mat gray = readGray(image, detector);
        const track::Calibration calibration = cameraFor(camera, gray, image);
        const std::vector<track::TagDetection> found = track::TagDetector(detector).detect(gray);
        if (found.empty()) throw std::runtime_error("no " + detector.family + " marker found in '" + image + "'");
        const track::PoseOptions poseOptions{tagSize, 1.0};
        if (detect->parsed()) {
            json detections = json::array();
            for (const track::TagDetection& d : found) {
                const track::TagPose pose = track::estimateTagPose(d, calibration, poseOptions);
                json corners = json::array();
                for (const cv::Point2d& c : d.corners) corners.push_back({c.x, c.y});
                detections.push_back({{"id", d.id}, {"corners", corners}, {"decision_margin", d.decisionMargin},
                                      {"hamming", d.hamming}, {"pose", poseJson(pose.chosen)},
                                      {"other_pose", poseJson(pose.other)}, {"ambiguous", pose.ambiguous}});
            }
            std::printf("%s\n", json{{"image", image},
                                     {"family", detector.family},
                                     {"camera_frame", "OpenCV: x right, y down, z forward; metres"},
                                     {"tag_frame", "origin at the centre, x right, y up as printed, z towards the viewer"},
                                     {"detections", detections}}
                                    .dump(2)
                                    .c_str());
            return 0;
        }
        // phantom: the first tag defines the plane.
        const track::TagPose pose = track::estimateTagPose(found.front(), calibration, poseOptions);
        std::vector<cv::Point2d> clicked;
        if (interactive) {
            const std::optional<std::vector<cv::Point2d>> traced =
                apps::tracePolygonInWindow(cv::imread(image, cv::IMREAD_COLOR), "phantom-trace: " + image, found.front().corners);
            if (!traced) {
                std::fprintf(stderr, "phantom-trace: tracing cancelled; nothing written\n");
                return apps::kExitRuntimeFailure;
            }
            clicked = *traced;
        } else {
            if (polygon.empty()) throw CLI::ValidationError("--polygon", "give --polygon \"x1,y1 ...\" or --interactive");
            const std::regex point(R"((-?[\d.]+),(-?[\d.]+))");
            for (auto it = std::sregex_iterator(polygon.begin(), polygon.end(), point); it != std::sregex_iterator(); ++it) {
                clicked.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
            }
        }
        if (clicked.size() < 3) throw CLI::ValidationError("--polygon", "needs at least three \"x,y\" points");
        const scene::Mesh mesh =
            track::planarMesh(track::backProjectPixels(clicked, calibration, pose.chosen), subdivide);
        track::writeObj(out, mesh);
        std::printf("wrote %s: %zu vertices, %zu triangles in the frame of tag %d%s\n", out.c_str(), mesh.positions.size(),
                    mesh.triangleCount(), found.front().id, pose.ambiguous ? " (pose ambiguous: check the view)" : "");
        return 0;
    });
}
