#include "apps/phantom-hmd/scene_run.h"

#include "apps/common/frame_bounds.h"
#include "apps/common/png.h"
#include "apps/common/progress.h"
#include "apps/phantom-hmd/frame_compare.h"
#include "apps/phantom-hmd/input_loss.h"
#include "apps/phantom-hmd/run_fault.h"
#include "apps/phantom-hmd/run_stats.h"
#include "apps/phantom-hmd/scene_frame.h"
#include "apps/phantom-hmd/scene_limits.h"
#include "apps/phantom-hmd/stop_signal.h"
#include "engine/io/atomic_file.h"
#include "engine/scene/mesh_topology.h"
#include "engine/track/camera_projection.h"
#include "engine/track/capture_thread.h"
#include "engine/track/render_pose.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace phantom::apps {

namespace {

constexpr double kFilePlaybackFps = 30.0;  // a file's frame rate when --pace does not give one
constexpr auto kTrackingTimeout = std::chrono::milliseconds(5000);

glm::dmat4 matrixOf(const track::Pose& pose) { return track::viewFromPose(pose.rotation, pose.translation); }

// The scene's lights placed for this frame. A light on a tracked marker (the flashlight) follows
// that tag: world-from-tag = world-from-camera x camera-from-tag, with the tag's planar candidate
// chosen against its previous pose; while the tag is not in view the light is off.
class LightPlacer {
public:
    explicit LightPlacer(const SceneAssets& assets) : assets_(assets), previous_(assets.lights.size()) {}

    std::vector<passes::GpuLight> place(const track::TrackResult& tracked) {
        std::vector<passes::GpuLight> lights;
        for (size_t i = 0; i < assets_.lights.size(); ++i) {
            const SceneLight& light = assets_.lights[i];
            if (!light.trackedMarker) {
                lights.push_back(placeLight(light.unplaced, light.parentFromLight));
                continue;
            }
            const auto tag = std::find_if(tracked.detections.begin(), tracked.detections.end(),
                                          [&](const track::TagDetection& d) { return d.id == *light.trackedMarker; });
            if (tag == tracked.detections.end() || !tracked.cameraFromWorld) {
                passes::GpuLight off = placeLight(light.unplaced, glm::dmat4(1.0));
                off.color = glm::vec4(0.0f, 0.0f, 0.0f, off.color.w);
                lights.push_back(off);
                previous_[i].reset();
                continue;
            }
            const track::TagPose pose =
                track::estimateTagPose(*tag, assets_.calibration, {light.trackedMarkerSize, 1.0}, previous_[i]);
            previous_[i] = pose.chosen;
            const glm::dmat4 worldFromTag = glm::inverse(matrixOf(*tracked.cameraFromWorld)) * matrixOf(pose.chosen);
            lights.push_back(placeLight(light.unplaced, worldFromTag * light.parentFromLight));
        }
        return lights;
    }

private:
    const SceneAssets& assets_;
    std::vector<std::optional<track::Pose>> previous_;
};

// What the frames rendered with: per frame the captured frame its pose came from, and the tracking
// thread's throughput, for --stats.
class TrackingStats {
public:
    // Room for `expectedFrames` (at most kPreallocatedFrames) reserved and touched before the
    // first frame, so that a soak's resident memory does not grow with these records
    // (docs/bench/soak.md).
    explicit TrackingStats(size_t expectedFrames) {
        const size_t frames = std::min(expectedFrames, kPreallocatedFrames);
        for (std::vector<double>* values : {&ageMs_, &ageFrames_, &predictedMs_}) {
            values->resize(frames);
            values->clear();
        }
        frames_.resize(frames);
        frames_.clear();
    }
    // `fresh`: the pose's tracking result is one no earlier frame used.
    void add(const track::RenderPose& pose, bool fresh) {
        if (!pose.poseSequence) {
            ++withoutPose_;
        } else {
            if (fresh) ++status_[pose.status];
            ageMs_.push_back(pose.ageMs);
            ageFrames_.push_back(static_cast<double>(pose.imageSequence - *pose.poseSequence));
            predictedMs_.push_back(1e3 * pose.predictedSeconds);
        }
        frames_.push_back({pose.imageSequence, pose.poseSequence});
    }
    uint64_t count(track::TrackingStatus status) const {
        auto found = status_.find(status);
        return found == status_.end() ? 0 : found->second;
    }
    uint64_t withoutPose() const { return withoutPose_; }
    double medianAgeFrames() const { return percentile(ageFrames_, 0.5); }

    nlohmann::json toJson(const track::TrackingCounts& counts, double runSeconds) const {
        using track::TrackingStatus;
        return {{"tracked", count(TrackingStatus::Tracked)},
                {"held", count(TrackingStatus::Held)},
                {"lost", count(TrackingStatus::Lost)},
                {"frames_without_pose", withoutPose_},
                {"detections_per_second", runSeconds > 0 ? static_cast<double>(counts.tracked) / runSeconds : 0.0},
                {"tracking_ms_mean", counts.tracked > 0 ? 1e3 * counts.busySeconds / static_cast<double>(counts.tracked) : 0.0},
                {"skipped", counts.skipped},
                {"pose_age_ms", {{"median", percentile(ageMs_, 0.5)}, {"p95", percentile(ageMs_, 0.95)}}},
                {"pose_age_frames", {{"median", percentile(ageFrames_, 0.5)}, {"max", percentile(ageFrames_, 1.0)}}},
                {"predicted_ms", {{"median", percentile(predictedMs_, 0.5)}, {"p95", percentile(predictedMs_, 0.95)}}},
                {"frame_pose_of", framePoseOf()}};
    }

private:
    std::map<track::TrackingStatus, uint64_t> status_;
    uint64_t withoutPose_ = 0;
    std::vector<double> ageMs_, ageFrames_, predictedMs_;
    // per rendered frame: its image's sequence and its pose's (none: no pose yet)
    std::vector<std::pair<uint64_t, std::optional<uint64_t>>> frames_;

    nlohmann::json framePoseOf() const {
        nlohmann::json frames = nlohmann::json::array();
        for (const auto& [image, pose] : frames_) frames.push_back({image, pose ? nlohmann::json(*pose) : nlohmann::json(nullptr)});
        return frames;
    }
};

passes::CameraVisibility visibilityOf(track::TrackingStatus status) {
    switch (status) {
        case track::TrackingStatus::Tracked: return passes::CameraVisibility::Tracked;
        case track::TrackingStatus::Held: return passes::CameraVisibility::Held;
        case track::TrackingStatus::Lost: break;
    }
    return passes::CameraVisibility::Lost;
}

// Per frame, for --stats: the captured frame shown, the tracking result the graph was built with
// and the one latched, and the camera state read back from the slot's buffer once the frame
// completed (what the GPU read). Plain records reserved and touched before the first frame, like
// TrackingStats', so that a soak's resident memory does not grow with them; JSON only at the end.
class LatchLog {
public:
    struct Latch {
        uint64_t image = 0;
        std::optional<uint64_t> built;
        std::optional<uint64_t> latched;
    };
    explicit LatchLog(size_t expectedFrames) {
        frames_.resize(std::min(expectedFrames, kPreallocatedFrames));
        frames_.clear();
    }
    void latched(uint32_t slot, const Latch& latch) { pending_[slot] = latch; }
    void complete(uint32_t slot, const SceneFrame& frame) {
        const auto found = pending_.find(slot);
        if (found == pending_.end()) return;
        const passes::GpuCameraState gpu = frame.cameraState(slot);
        frames_.push_back({found->second, gpu.views[0].viewFromWorld, gpu.flags});
        pending_.erase(found);
    }
    nlohmann::json json() const {
        const auto sequence = [](const std::optional<uint64_t>& s) { return s ? nlohmann::json(*s) : nlohmann::json(nullptr); };
        nlohmann::json frames = nlohmann::json::array();
        for (const Completed& f : frames_) {
            nlohmann::json matrix = nlohmann::json::array();
            for (int c = 0; c < 4; ++c) {
                for (int r = 0; r < 4; ++r) matrix.push_back(f.viewFromWorld[c][r]);
            }
            frames.push_back({{"image", f.latch.image},
                              {"built", sequence(f.latch.built)},
                              {"latched", sequence(f.latch.latched)},
                              {"read", {{"pose_sequence", f.flags.w}, {"visible", f.flags.x != 0}, {"status", f.flags.y},
                                        {"view_from_world", matrix}}}});
        }
        return frames;
    }

private:
    struct Completed {
        Latch latch;
        glm::mat4 viewFromWorld;  // view 0's, as the GPU read it
        glm::uvec4 flags;         // GpuCameraState::flags
    };
    std::map<uint32_t, Latch> pending_;
    std::vector<Completed> frames_;
};

void report(const scene::SceneDesc& scene, const SceneAssets& assets, const std::string& input) {
    std::printf("scene %s: input %s, %dx%d, fx %.2f fy %.2f%s\n", scene.file.c_str(), input.c_str(),
                assets.calibration.width, assets.calibration.height, assets.calibration.fx(), assets.calibration.fy(),
                assets.undistort ? ", undistorted on the GPU" : "");
    std::printf("  markers:");
    for (const track::MappedTag& tag : assets.markers) std::printf(" %d (%.3f m)", tag.id, tag.size);
    std::printf("\n");
    for (const ScenePhantom& p : assets.phantoms) {
        const scene::Topology topology = scene::buildTopology(p.mesh);
        std::printf("  phantom %s: %zu vertices, %zu triangles, %zu open and %zu non-manifold edges\n", p.name.c_str(),
                    p.mesh.positions.size(), p.mesh.triangleCount(), topology.boundaryEdges, topology.nonManifoldEdges);
    }
    for (const SceneObject& o : assets.objects) {
        if (o.bake) {
            std::printf("  object %s: %zu vertices, transfer baked at %u bands%s\n", o.name.c_str(), o.mesh.positions.size(),
                        o.bake->header.order, assets.lit() ? ", lit by the probe and the virtual lights" : "");
        } else {
            std::printf("  object %s: %zu vertices, lit by the virtual lights\n", o.name.c_str(), o.mesh.positions.size());
        }
    }
    for (const SceneLight& l : assets.lights) {
        std::printf("  light %s%s%s\n", l.name.c_str(),
                    l.trackedMarker ? (" on tracked marker " + std::to_string(*l.trackedMarker)).c_str() : "",
                    l.castsShadows ? ", casts shadows" : "");
    }
    for (const SceneFire& f : assets.fires) {
        std::printf("  fire %s: %u particles in %u lights\n", f.name.c_str(), f.params.particleCount, f.groups);
    }
    for (const SceneReceiver& r : assets.receivers) {
        std::printf("  receiver %s: ratios baked at %u bands\n", assets.phantoms[r.phantom].name.c_str(), r.bake.header.order);
    }
    if (assets.bands > 0) std::printf("  SH lighting at %d bands: %s\n", assets.bands, assets.orderChoice.c_str());
}

// --quality presets: the scene's speed/accuracy knobs in one word. fast: the lowest SH order within
// 2% of the brightest radiance and decimation 4; balanced: within 1/255 (invisible in 8 bits) and the
// scene's decimation; reference: every baked band and full-resolution detection.
void applyQuality(scene::SceneDesc& scene, const std::string& quality) {
    if (quality == "fast") {
        scene.lighting = {std::nullopt, 0.02};
        scene.tracking.detector.decimate = 4.0f;
    } else if (quality == "balanced") {
        scene.lighting = {std::nullopt, 1.0 / 255.0};
    } else {
        scene.lighting = {};
        scene.tracking.detector.decimate = 1.0f;
    }
}

void applyOverrides(scene::SceneDesc& scene, const SceneOverrides& overrides, std::string& input) {
    if (!overrides.calib.empty()) {
        scene.camera.source = scene::CameraDesc::Source::File;
        scene.camera.calibrationFile = overrides.calib;
        scene.camera.calibration = track::readCalibration(overrides.calib);
    }
    if (overrides.quality) applyQuality(scene, *overrides.quality);
    if (overrides.size) {
        if (input.rfind("demo", 0) != 0) {
            throw CLI::ValidationError("--size", "with --scene the input's frames set the size (--size only sizes the demo input)");
        }
        input = "demo:" + *overrides.size;
    }
    track::DetectorSettings& d = scene.tracking.detector;
    if (overrides.family) d.family = *overrides.family;
    if (overrides.decimate) d.decimate = *overrides.decimate;
    if (overrides.sigma) d.sigma = *overrides.sigma;
    if (overrides.refineEdges) d.refineEdges = *overrides.refineEdges;
    if (overrides.sharpening) d.sharpening = *overrides.sharpening;
    if (overrides.threads) d.threads = *overrides.threads;
}

}  // namespace

int runScene(const SceneRunOptions& options) {
    scene::SceneDesc scene = scene::readScene(options.scene);
    std::string input = options.input.empty() ? scene.input : options.input;
    applyOverrides(scene, options.overrides, input);
    std::optional<StereoInputPlan> stereo;
    if (options.stereo) {
        stereo = resolveStereoInput(*options.stereo, input);
        scene.camera.source = scene::CameraDesc::Source::File;
        scene.camera.calibration = stereo->calibration.left;
    }
    std::unique_ptr<track::CaptureSource> source = stereo ? openStereoInput(*stereo) : track::openCapture(input);
    const uint32_t views = stereo ? 2 : 1;
    const cv::Size frameSize = source->frameSize();
    // Before tracking and before any allocation: apriltag crashes on frames smaller than its tiles.
    checkFramePixels("input '" + input + "'", frameSize.width, frameSize.height, 1);
    track::checkDetectableSize(scene.tracking.detector, "input '" + input + "'", frameSize.width, frameSize.height);
    const SceneAssets assets = loadSceneAssets(scene, frameSize);
    report(scene, assets, input);
    if (stereo) {
        std::printf("  stereo: two views, the right camera %.1f mm from the left (stereo calibration %s)\n",
                    1e3 * stereo->calibration.baseline(), stereo->calibrationName.c_str());
    }

    vk::Context context(contextOptions(options.device, "phantom-hmd"));
    reportDevice(context);
    checkFrameFitsDevice(context, "input '" + input + "'", frameSize.width, frameSize.height, views, options.framesInFlight);
    checkSceneFitsDevice(context, assets, options.framesInFlight);

    SceneFrame frame(context, assets, options.framesInFlight,
                     stereo ? std::optional<track::StereoCalibration>(stereo->calibration) : std::nullopt);
    graph::Executor executor(context, options.framesInFlight);
    LightPlacer lights(assets);
    // The first graph already has every pass a tracked frame has: tracking found later changes no
    // structure.
    SceneFrameState first;
    first.lights = lights.place(track::TrackResult{});
    executor.setGraph(frame.buildGraph(first));
    LatchLog latches(options.frames);
    std::optional<FrameComparison> comparison;
    if (!options.compare.empty()) comparison.emplace(options.compare);
    uint64_t recompiles = 0;

    track::CaptureThread capture(std::move(source), {options.paceFps});
    const TrackingWait wait = options.trackingWait.value_or(
        capture.source().live() || options.paceFps > 0 ? TrackingWait::Latest : TrackingWait::EachFrame);
    // A renderer that waits for the tracking gains nothing from lowering its priority.
    track::TrackingThread tracking(assets.tracker, track::MarkerMap(assets.markers), assets.calibration,
                                   {wait == TrackingWait::Latest ? options.trackingNice : 0});
    RunStats stats(options.frames);
    TrackingStats trackingStats(options.frames);
    std::map<uint64_t, std::chrono::steady_clock::time_point> captured;
    auto collect = [&] {
        for (const graph::FrameTiming& timing : executor.takeTimings()) {
            stats.addFrame(timing, captured.at(timing.frameIndex));
            captured.erase(timing.frameIndex);
        }
    };
    const double playbackFps = options.paceFps > 0 ? options.paceFps : kFilePlaybackFps;
    FrameOutput frameOutput(options.frameOutput, frame.width(), frame.height(), frame.views(), playbackFps, options.framesInFlight);
    ProgressLine progress(options.quiet);
    uint32_t rendered = 0, lastSlot = 0;
    std::optional<std::chrono::steady_clock::time_point> firstCapture;
    const auto runStart = std::chrono::steady_clock::now();
    std::optional<uint64_t> lastUsed;  // the sequence of the tracking result the previous frame used
    InputLoss inputLoss(options.inputLoss);
    std::optional<RunFault> fault;
    catchStopSignals();
    while (rendered < options.frames && (rendered == 0 || !stopSignal())) {
        std::optional<track::CapturedFrame> camera = capture.waitLatest(std::chrono::milliseconds(5000));
        if (!camera) {
            if (!capture.ended()) throw std::runtime_error("input '" + input + "': no frame for 5 s");
            if (rendered == 0) throw std::runtime_error("input '" + input + "' ended before its first frame");
            std::printf("input %s ended after %u frames\n", input.c_str(), rendered);
            break;
        }
        // The smoothing filter's clock: a camera's capture times; a file's frame numbers at its
        // playback rate, so that a file gives the same poses however fast this machine reads it.
        if (!firstCapture) firstCapture = camera->captureTime;
        const double seconds = capture.source().live()
                                   ? std::chrono::duration<double>(camera->captureTime - *firstCapture).count()
                                   : static_cast<double>(camera->sequence) / playbackFps;
        const track::TrackingJob shown{camera->image, camera->sequence, seconds, camera->captureTime};
        tracking.submit(shown);
        std::shared_ptr<const track::TrackedFrame> newest;
        if (wait == TrackingWait::EachFrame) {
            newest = tracking.waitFor(camera->sequence, kTrackingTimeout);
            if (!newest) throw std::runtime_error("input '" + input + "': tracking frame " + std::to_string(camera->sequence) + " took over 5 s");
        } else {
            newest = tracking.latest();
        }
        const track::RenderPose built = track::renderPose(newest.get(), shown);
        SceneFrameState state;
        if (built.cameraFromWorld) state.viewFromWorld = matrixOf(*built.cameraFromWorld);
        state.lights = newest ? lights.place(newest->result) : lights.place(track::TrackResult{});
        state.seconds = seconds;
        track::TrackingStatus status = track::TrackingStatus::Lost;  // of the pose latched into this frame
        try {
            recompiles += executor.updateGraph(frame.buildGraph(state)) ? 1 : 0;

            const uint32_t slot = executor.beginFrame();
            frameOutput.slotBegun(slot, frame.readback(slot));
            collect();
            latches.complete(slot, frame);
            if (comparison) comparison->completed(slot, frame.readback(slot), frame.width(), frame.height());
            captured[executor.frameIndex()] = camera->captureTime;
            frame.prepare(executor, slot, *camera, state);
            if (comparison) comparison->submitted(slot, camera->sequence);
            // The late latch: the newest tracking result once the frame is recorded, never an older one
            // than the graph was built with.
            executor.submitFrame([&] {
                std::shared_ptr<const track::TrackedFrame> latched = wait == TrackingWait::EachFrame ? newest : tracking.latest();
                if (!latched || (newest && latched->sequence < newest->sequence)) latched = newest;
                const track::RenderPose pose = track::renderPose(latched.get(), shown);
                trackingStats.add(pose, pose.poseSequence && pose.poseSequence != lastUsed);
                lastUsed = pose.poseSequence;
                status = pose.status;
                LatchedPose latch;
                if (pose.cameraFromWorld) latch.viewFromWorld = matrixOf(*pose.cameraFromWorld);
                latch.visibility = visibilityOf(pose.status);
                latch.poseSequence = pose.poseSequence.value_or(0);
                latch.seconds = seconds;
                frame.latch(slot, latch);
                latches.latched(slot, {camera->sequence, built.poseSequence, pose.poseSequence});
            });
            frameOutput.slotSubmitted(slot);
            lastSlot = slot;
        } catch (const vk::Error& error) {
            fault = faultOf(error);
            break;
        }
        ++rendered;
        if (progress.due()) progress.show(framesProgress(rendered, options.frames, progress.elapsed()));
        if (!inputLoss.keepGoing(*camera, seconds, status)) break;
    }
    finishFrames(executor, fault);
    collect();
    progress.clear();
    frameOutput.finish([&](uint32_t slot) { return frame.readback(slot); }, !(fault && fault->deviceLost()));
    for (uint32_t slot = 0; slot < executor.framesInFlight(); ++slot) {
        latches.complete(slot, frame);
        if (comparison && !fault) comparison->completed(slot, frame.readback(slot), frame.width(), frame.height());
    }
    const double runSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
    tracking.latest();  // an error of the frame tracked last
    const track::TrackingCounts counts = tracking.counts();
    if (!options.dumpGraph.empty()) writeGraphDump(options.dumpGraph, executor);

    const uint64_t tracked = trackingStats.count(track::TrackingStatus::Tracked);
    std::printf("graph recompiled %lu time(s) after the first frame's\n", static_cast<unsigned long>(recompiles > 0 ? recompiles - 1 : 0));
    if (const std::string live = frame.liveProbeSummary(); !live.empty()) std::printf("live probe: %s\n", live.c_str());
    std::printf("frames %u: tracked %lu, held %lu, lost %lu; dropped by the capture thread %lu\n", rendered,
                static_cast<unsigned long>(tracked), static_cast<unsigned long>(trackingStats.count(track::TrackingStatus::Held)),
                static_cast<unsigned long>(trackingStats.count(track::TrackingStatus::Lost)),
                static_cast<unsigned long>(capture.dropped()));
    std::printf("tracking %s: %lu results (%.1f/s), %lu frames skipped, %lu drawn before the first pose, pose age median %.1f frames\n",
                wait == TrackingWait::EachFrame ? "waited for each frame" : "latest result, never waited for",
                static_cast<unsigned long>(counts.tracked), runSeconds > 0 ? static_cast<double>(counts.tracked) / runSeconds : 0.0,
                static_cast<unsigned long>(counts.skipped), static_cast<unsigned long>(trackingStats.withoutPose()),
                trackingStats.medianAgeFrames());
    if (const int failed = validationVerdict(context, "phantom-hmd")) return failed;
    auto writeStats = [&] {
        if (options.stats.empty()) return false;
        nlohmann::json json = stats.toJson(context.deviceName(), frame.width(), frame.height(), frame.views(), executor);
        json["tracking"] = trackingStats.toJson(counts, runSeconds);
        json["tracking"]["wait"] = wait == TrackingWait::EachFrame ? "each_frame" : "latest";
        json["tracking"]["dropped"] = capture.dropped();
        json["input"] = inputLoss.toJson();
        if (fault) json["fault"] = faultJson(*fault, rendered);
        if (const nlohmann::json written = frameOutput.stats(); !written.is_null()) json["frame_output"] = written;
        json["camera_state"] = latches.json();
        if (comparison) json["error"] = comparison->json();
        json["graph"] = {{"compiles", executor.compileCount()},
                         {"slot_allocations", executor.slotAllocations()},
                         {"camera_state_allocations", frame.cameraStateAllocations()}};
        io::writeFileAtomically(options.stats, json.dump(2) + "\n");
        return true;
    };
    // In stereo one image per eye, as the built-in demo names them.
    const auto writeFrame = [&] {
        std::filesystem::create_directories(options.out);
        const size_t viewBytes = size_t{frame.width()} * frame.height() * 4;
        for (uint32_t view = 0; view < frame.views(); ++view) {
            const std::string name = frame.views() == 1 ? "frame.png" : "frame_view" + std::to_string(view) + ".png";
            const std::filesystem::path png = std::filesystem::path(options.out) / name;
            writePng(png, frame.width(), frame.height(), frame.readback(lastSlot) + view * viewBytes);
            std::printf("wrote %s\n", png.c_str());
        }
    };
    if (fault) {
        const bool frameWritten = rendered > 0 && !fault->deviceLost();
        if (frameWritten) writeFrame();
        return reportFault(*fault, rendered, frameWritten, writeStats());
    }
    if (rendered > 0 && trackingStats.withoutPose() == rendered) {
        std::fprintf(stderr, "phantom-hmd: input '%s': no tracking result arrived within the %u frames (tracking takes longer "
                             "than the run: more --frames, or --tracking wait); virtual content stayed hidden\n", input.c_str(), rendered);
        return kExitRuntimeFailure;
    }
    if (rendered > 0 && tracked == 0) {
        std::fprintf(stderr, "phantom-hmd: input '%s': no marker of the scene (ids", input.c_str());
        for (const track::MappedTag& tag : assets.markers) std::fprintf(stderr, " %d", tag.id);
        std::fprintf(stderr, ") was in view in %u frames; virtual content stayed hidden\n", rendered);
        return kExitRuntimeFailure;
    }
    if (rendered > 0) writeFrame();
    writeStats();
    if (const std::string lost = inputLoss.failure(input); !lost.empty()) {
        std::fprintf(stderr, "phantom-hmd: %s\n", lost.c_str());
        return kExitRuntimeFailure;
    }
    if (const int stopped = reportStop(rendered, options.frames)) return stopped;
    return 0;
}

}  // namespace phantom::apps
