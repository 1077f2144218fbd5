// The synthetic real world a scene file describes, for the ground truth of a frame (issue 11): the
// phantoms become the real objects they stand for (their mesh, with the albedo or texture of the
// scene's `look`), each marker becomes its tag36h11 pattern printed on whatever real surface it lies
// on, and the probe lights them. The captured world is that alone; the truth adds the virtual
// objects and the virtual lights as if they were really there. A camera orbits on the scene's
// camera path (`truth` in docs/scene-format.md).
#pragma once

#include "engine/reference/path_tracer.h"
#include "engine/scene/scene_file.h"

#include <opencv2/core.hpp>

#include <deque>
#include <memory>
#include <optional>

namespace phantom::reference {

// Reflectances of the printed tag: a matte black ink and white office paper.
constexpr double kTagInkAlbedo = 0.04;
constexpr double kTagPaperAlbedo = 0.8;

struct TruthWorld {
    track::Calibration calibration;
    scene::TruthDesc path;
    TraceScene captured;         // the real world alone
    TraceScene truth;            // its surfaces first, in the same order, then the virtual objects
    size_t realSurfaces = 0;     // truth.surfaces[realSurfaces...] are virtual
    // What the scenes point into.
    std::deque<scene::Mesh> meshes;
    std::deque<TraceTexture> textures;
    std::unique_ptr<sh::Probe> probe;
};

// `size`: the image size, instead of the calibration's (its intrinsics are scaled to it; a demo
// calibration is made for it, 640x480 when none is given). Throws std::runtime_error naming the
// scene and what the truth cannot render: a traced phantom, a flashlight on a tracked marker, fire,
// several probes, a probe that is not lat-long, an unreadable texture, mesh or probe.
std::unique_ptr<TruthWorld> buildTruthWorld(const scene::SceneDesc& scene, std::optional<cv::Size> size);

// camera-from-world of frame `frame` on the path.
glm::dmat4 truthCameraFromWorld(const scene::TruthDesc& path, int frame);

// What the camera records of a frame's linear radiance: blurred (on light, as a lens blurs), encoded
// as sRGB, with Gaussian sensor noise from `noiseSeed` added in 8-bit levels, and quantised. 8-bit
// BGR. Without blur and noise it is the radiance, clamped to [0, 1], quantised to the nearest sRGB level.
cv::Mat captureFrame(const TraceImage& image, const scene::TruthDesc& path, uint64_t noiseSeed);

double srgbFromLinear(double linear);
double linearFromSrgb(double encoded);

}  // namespace phantom::reference
