#include "apps/phantom-trace/truth_command.h"

#include "apps/common/png.h"
#include "engine/io/atomic_file.h"
#include "engine/reference/truth_files.h"
#include "engine/reference/truth_world.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace phantom::apps {

namespace {

using nlohmann::json;

std::string frameName(int frame, const char* extension) {
    char name[32];
    std::snprintf(name, sizeof(name), "%04d.%s", frame, extension);
    return name;
}

void writeCaptured(const std::filesystem::path& path, const cv::Mat& bgr) {
    std::vector<uint8_t> rgba(size_t(bgr.total()) * 4);
    for (int y = 0; y < bgr.rows; ++y) {
        for (int x = 0; x < bgr.cols; ++x) {
            const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
            uint8_t* out = &rgba[(size_t(y) * size_t(bgr.cols) + size_t(x)) * 4];
            out[0] = p[2];
            out[1] = p[1];
            out[2] = p[0];
            out[3] = 255;
        }
    }
    writePng(path, uint32_t(bgr.cols), uint32_t(bgr.rows), rgba.data());
}

reference::LinearImage linear(const reference::TraceImage& image) { return {image.width, image.height, image.radiance}; }

// The virtual content's own pixels (seen through the pixel's centre), and the real pixels it changed
// by more than half an 8-bit level once encoded, as the camera would show the change.
std::vector<reference::PixelRegion> regionsOf(const reference::TraceImage& captured, const reference::TraceImage& truth, size_t realSurfaces) {
    std::vector<reference::PixelRegion> regions(truth.radiance.size(), reference::PixelRegion::UntouchedReal);
    for (size_t i = 0; i < regions.size(); ++i) {
        if (truth.centreSurface[i] != ~0u && truth.centreSurface[i] >= realSurfaces) {
            regions[i] = reference::PixelRegion::Virtual;
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            const double change = 255.0 * std::abs(reference::srgbFromLinear(truth.radiance[i][c]) - reference::srgbFromLinear(captured.radiance[i][c]));
            if (change > 0.5) regions[i] = reference::PixelRegion::ChangedReal;
        }
    }
    return regions;
}

json poseJson(int frame, const glm::dmat4& cameraFromWorld) {
    json rotation = json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({cameraFromWorld[0][r], cameraFromWorld[1][r], cameraFromWorld[2][r]});
    return {{"frame", frame},
            {"captured", "captured/" + frameName(frame, "png")},
            {"truth", "truth/" + frameName(frame, "exr")},
            {"regions", "masks/" + frameName(frame, "png")},
            {"camera_from_world", {{"rotation", rotation}, {"translation", {cameraFromWorld[3][0], cameraFromWorld[3][1], cameraFromWorld[3][2]}}}}};
}

// Two renders with independent seeds differ by sqrt(2) times one render's noise: over the frame
// and over each of its regions, so that it can be set against the errors measured there.
json noiseJson(const reference::TraceImage& a, const reference::TraceImage& b, const std::vector<reference::PixelRegion>& regions,
               int samples) {
    struct Sums {
        double squared = 0, mean = 0;
        size_t pixels = 0;
    } all, perRegion[3];
    for (size_t i = 0; i < a.radiance.size(); ++i) {
        const glm::dvec3 d = glm::dvec3(a.radiance[i]) - glm::dvec3(b.radiance[i]);
        for (Sums* sums : {&all, &perRegion[size_t(regions[i])]}) {
            sums->squared += glm::dot(d, d) / 3.0;
            sums->mean += (double(a.radiance[i].x) + a.radiance[i].y + a.radiance[i].z) / 3.0;
            ++sums->pixels;
        }
    }
    const auto summary = [](const Sums& s) {
        if (s.pixels == 0) return json{{"pixels", 0}};
        const double rms = std::sqrt(s.squared / double(s.pixels) / 2.0), mean = s.mean / double(s.pixels);
        return json{{"pixels", s.pixels},
                    {"rms", rms},
                    {"mean_radiance", mean},
                    {"relative_rms", mean > 0 ? rms / mean : 0.0},
                    {"psnr_db", rms > 0 ? json(20.0 * std::log10(1.0 / rms)) : json(nullptr)}};
    };
    json out = summary(all);
    out["samples"] = samples;
    out["frame"] = 0;
    out["virtual"] = summary(perRegion[size_t(reference::PixelRegion::Virtual)]);
    out["changed_real"] = summary(perRegion[size_t(reference::PixelRegion::ChangedReal)]);
    out["untouched_real"] = summary(perRegion[size_t(reference::PixelRegion::UntouchedReal)]);
    out["method"] = "frame 0 rendered with --seed and --seed + 1; rms = RMS(difference) / sqrt(2), linear radiance, peak 1";
    return out;
}

}  // namespace

int runTruth(const TruthOptions& options) {
    std::optional<cv::Size> size;
    if (!options.size.empty()) {
        const auto x = options.size.find('x');
        size = cv::Size(std::stoi(options.size.substr(0, x)), std::stoi(options.size.substr(x + 1)));
    }
    const std::filesystem::path out = options.out;
    std::error_code error;
    if (std::filesystem::exists(out, error) && !std::filesystem::is_directory(out, error)) {
        throw CLI::ValidationError("--out", "'" + out.string() + "' is a file, not a directory");
    }
    const scene::SceneDesc scene = scene::readScene(options.scene);
    const std::unique_ptr<reference::TruthWorld> world = reference::buildTruthWorld(scene, size);
    const bool anythingVirtual = world->truth.surfaces.size() > world->realSurfaces || !world->truth.lights.empty();
    for (const char* sub : {"captured", "truth", "masks"}) {
        std::filesystem::create_directories(out / sub, error);
        if (error) throw std::runtime_error("cannot create '" + (out / sub).string() + "': " + error.message());
    }

    reference::TraceSettings settings;
    settings.samples = static_cast<uint32_t>(options.samples);
    settings.maxBounces = static_cast<uint32_t>(world->path.bounces);
    settings.threads = static_cast<unsigned>(options.threads);
    json frames = json::array();
    std::optional<reference::TraceImage> firstTruth;
    std::vector<reference::PixelRegion> firstRegions;
    for (int frame = 0; frame < options.frames; ++frame) {
        const reference::TraceCamera camera{world->calibration, reference::truthCameraFromWorld(world->path, frame)};
        // The same seed for both renders: where the virtual content changes nothing, captured and
        // truth agree path for path.
        settings.seed = options.seed * 0x9e3779b97f4a7c15ull + uint64_t(frame);
        const reference::TraceImage captured = reference::tracePaths(world->captured, camera, settings);
        writeCaptured(out / "captured" / frameName(frame, "png"), reference::captureFrame(captured, world->path, settings.seed));
        const reference::TraceImage truth = anythingVirtual ? reference::tracePaths(world->truth, camera, settings) : captured;
        reference::writeLinearExr(out / "truth" / frameName(frame, "exr"), linear(truth));
        const std::vector<reference::PixelRegion> regions = regionsOf(captured, truth, world->realSurfaces);
        reference::writeRegionMask(out / "masks" / frameName(frame, "png"), truth.width, truth.height, regions);
        frames.push_back(poseJson(frame, camera.cameraFromWorld));
        if (frame == 0) {
            firstTruth = truth;
            firstRegions = regions;
        }
        std::printf("frame %d of %d\n", frame + 1, options.frames);
        std::fflush(stdout);
    }

    const track::Calibration& c = world->calibration;
    track::writeCalibration(out / "calibration.yml", c);
    json poses = {{"scene", options.scene},
                  {"camera_frame", "OpenCV: x right, y down, z forward; metres"},
                  {"world_frame", "the scene's world (its markers' frame); z up"},
                  {"calibration", {{"file", "calibration.yml"}, {"fx", c.fx()}, {"fy", c.fy()}, {"cx", c.cx()}, {"cy", c.cy()},
                                   {"width", c.width}, {"height", c.height}, {"distortion", c.distortion}}},
                  {"samples", options.samples},
                  {"seed", options.seed},
                  {"frames", frames}};
    io::writeFileAtomically(out / "poses.json", poses.dump(2) + "\n");

    settings.seed = (options.seed + 1) * 0x9e3779b97f4a7c15ull;
    const reference::TraceCamera first{world->calibration, reference::truthCameraFromWorld(world->path, 0)};
    const json noise = noiseJson(*firstTruth, reference::tracePaths(world->truth, first, settings), firstRegions, options.samples);
    io::writeFileAtomically(out / "noise.json", noise.dump(2) + "\n");
    const std::string psnr = noise["psnr_db"].is_number() ? std::to_string(noise["psnr_db"].get<double>()) + " dB" : "identical";
    std::printf("wrote %d frames of %dx%d at %d samples to %s; the truth's noise: RMS %.5f of mean radiance %.4f (%.2f %%, PSNR %s)\n",
                options.frames, c.width, c.height, options.samples, out.string().c_str(), noise["rms"].get<double>(),
                noise["mean_radiance"].get<double>(), 100.0 * noise["relative_rms"].get<double>(), psnr.c_str());
    return 0;
}

}  // namespace phantom::apps
