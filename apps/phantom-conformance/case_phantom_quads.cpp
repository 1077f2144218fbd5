// Projection on the GPU against the detector, on a real photo (duckietown's
// test_image_multiple_01.png, with the K and tag size of data/MANIFEST.md): each tag is detected
// (engine/track), its pose estimated (IPPE), and a quad with the tag's four corners in the tag
// frame is drawn on the GPU through viewFromPose and projectionFromIntrinsics (depth [0, 1],
// infinite far plane), each tag in its own colour. The CPU rasterises each DETECTED corner quad
// (pixel centres inside the polygon, OpenCV pixel coordinates); intersection-over-union per tag
// must exceed 0.95. This checks the whole chain (pose, matrices, Vulkan's pixel-centre convention)
// against the pixels the detector found, not against the code's own projection.
// Lens distortion: this photo is already undistorted (the MANIFEST gives zero distortion), so its
// tag edges are straight and the pinhole quad is comparable with the detected corners as they
// are. For a distorted camera the comparison would be made in the undistorted image the renderer
// composites into (camera_undistort keeps K): the detected corners undistorted with
// cv::undistortPoints(P = K) against a quad drawn with the same K and zero distortion.
#include "apps/phantom-conformance/cases.h"
#include "engine/graph/execute.h"
#include "engine/track/camera_projection.h"
#include "engine/track/tag_pose.h"
#include "engine/vk/pipelines.h"
#include "passes/readback.h"

#include <glm/glm.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstring>
#include <stdexcept>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kTagSize = 0.065;
constexpr double kNearPlane = 0.01;

struct QuadPush {
    glm::mat4 transform;
    glm::vec4 color;
};

// Draws the same tag-frame quad once per tag, under that tag's projection x view, in colour
// (index + 1) / 255 so that the mask tells the tags apart.
class TagQuadsPass {
public:
    explicit TagQuadsPass(const vk::Context& context)
        : layout_(context, {}, sizeof(QuadPush), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                  "tag_quads.layout"),
          pipeline_(context, layout_, desc(), "tag_quads") {}

    ImageRef add(GraphBuilder& graph, BufferRef corners, ImageRef target, std::vector<glm::mat4> transforms) {
        graph.addPass("tag_quads", QueueClass::Graphics, false, [&](PassBuilder& pass) {
            pass.read(corners, Access::VertexBuffer);
            target = pass.write(target, Access::ColorAttachment, LoadOp::Clear, ClearValue{{0, 0, 0, 0}});
            return [this, buffer = corners, transforms = std::move(transforms)](PassContext& ctx) {
                vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
                VkBuffer handle = ctx.buffer(buffer);
                VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &handle, &offset);
                for (size_t i = 0; i < transforms.size(); ++i) {
                    const QuadPush push{transforms[i], glm::vec4(float(i + 1) / 255.0f, 0.0f, 0.0f, 1.0f)};
                    vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                                       0, sizeof(push), &push);
                    vkCmdDraw(ctx.cmd, 6, 1, 0, 0);
                }
            };
        });
        return target;
    }

private:
    static vk::GraphicsPipelineDesc desc() {
        vk::GraphicsPipelineDesc d;
        d.vertexShader = "positions.vert";
        d.fragmentShader = "flat_color.frag";
        d.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
        d.colorFormats = {VK_FORMAT_R8G8B8A8_UNORM};
        return d;
    }
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

// Pixel centres (x, y integers) inside the convex quad, either winding.
std::vector<uint8_t> rasteriseQuad(const std::array<cv::Point2d, 4>& quad) {
    std::vector<uint8_t> inside(size_t{kWidth} * kHeight, 0);
    double minX = kWidth, minY = kHeight, maxX = 0, maxY = 0;
    for (const cv::Point2d& p : quad) {
        minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
    for (int y = std::max(0, int(std::floor(minY))); y <= std::min(kHeight - 1, int(std::ceil(maxY))); ++y) {
        for (int x = std::max(0, int(std::floor(minX))); x <= std::min(kWidth - 1, int(std::ceil(maxX))); ++x) {
            int positive = 0, negative = 0;
            for (int e = 0; e < 4; ++e) {
                const cv::Point2d a = quad[e], b = quad[(e + 1) % 4];
                const double side = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
                positive += side > 0 ? 1 : 0;
                negative += side < 0 ? 1 : 0;
            }
            if (positive == 0 || negative == 0) inside[size_t(y) * kWidth + size_t(x)] = 1;
        }
    }
    return inside;
}

}  // namespace

CaseResult runPhantomQuadsCoverDuckietownTags(vk::Context& context) {
    const std::filesystem::path photoPath = caseDataDirectory() / "apriltag" / "duckietown" / "test_image_multiple_01.png";
    const cv::Mat gray = cv::imread(photoPath.string(), cv::IMREAD_GRAYSCALE);
    if (gray.empty()) throw std::runtime_error("cannot read the photo '" + photoPath.string() + "'");
    track::Calibration calibration;
    calibration.cameraMatrix = cv::Matx33d(338.5633, 0, 336.4550, 0, 338.9393, 230.4870, 0, 0, 1);
    calibration.width = kWidth;
    calibration.height = kHeight;
    track::checkFrameSize(calibration, photoPath.string(), gray.cols, gray.rows);

    // The tags are about 20 px across: at full resolution all six are found, at decimation 2 two.
    track::DetectorSettings settings;
    settings.decimate = 1.0f;
    const std::vector<track::TagDetection> detections = track::TagDetector(settings).detect(gray);
    if (detections.size() != 6) {
        throw std::runtime_error("'" + photoPath.string() + "': " + std::to_string(detections.size()) +
                                 " tags detected, the photo shows 6");
    }
    const glm::dmat4 projection = track::projectionFromIntrinsics(calibration.cameraMatrix, kWidth, kHeight, kNearPlane);
    std::vector<glm::mat4> transforms;
    for (const track::TagDetection& detection : detections) {
        const track::TagPose pose = track::estimateTagPose(detection, calibration, {kTagSize, 1.0});
        transforms.emplace_back(projection * track::viewFromPose(pose.chosen.rotation, pose.chosen.translation));
    }

    const std::array<cv::Point3d, 4> corners = track::tagCorners(kTagSize);
    float vertices[6][4];
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int v = 0; v < 6; ++v) {
        const cv::Point3d& c = corners[order[v]];
        vertices[v][0] = float(c.x), vertices[v][1] = float(c.y), vertices[v][2] = float(c.z), vertices[v][3] = 1.0f;
    }
    vk::Buffer vertexBuffer(context, {sizeof(vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vk::HostAccess::Upload, {}},
                            "tag_corners");
    std::memcpy(vertexBuffer.mapped(), vertices, sizeof(vertices));
    const VkDeviceSize maskBytes = VkDeviceSize{kWidth} * kHeight * 4;
    vk::Buffer readback(context, {maskBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "mask_readback");

    TagQuadsPass quads(context);
    GraphBuilder graph;
    ImportDesc vertexImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    const BufferRef vertexRef = graph.importBuffer("tag_corners", vertexBuffer.size(), vertexImport);
    const BufferRef readbackRef = graph.importBuffer("mask_readback", maskBytes, readbackImport());
    const ImageRef mask = quads.add(graph, vertexRef,
                                       graph.createImage("mask", {VK_FORMAT_R8G8B8A8_UNORM, kWidth, kHeight, 1, false}),
                                       std::move(transforms));
    graph.markOutput(passes::addReadback(graph, "read_mask", mask, readbackRef));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(vertexRef.id, vertexBuffer.handle());
        executor.bindBuffer(readbackRef.id, readback.handle());
    });

    const auto* rgba = static_cast<const uint8_t*>(readback.mapped());
    double worst = 1.0;
    std::string perTag;
    for (size_t i = 0; i < detections.size(); ++i) {
        const std::vector<uint8_t> detected = rasteriseQuad(detections[i].corners);
        size_t both = 0, either = 0;
        for (size_t p = 0; p < detected.size(); ++p) {
            const bool drawn = rgba[4 * p] == i + 1;
            both += drawn && detected[p] ? 1 : 0;
            either += drawn || detected[p] ? 1 : 0;
        }
        const double iou = either == 0 ? 0.0 : double(both) / double(either);
        worst = std::min(worst, iou);
        char line[64];
        std::snprintf(line, sizeof(line), "%s%d: %.3f (%zu px)", i == 0 ? "" : ", ", detections[i].id, iou,
                      both);
        perTag += line;
    }
    CaseResult result;
    result.error = worst;
    result.tolerance = 0.95;
    result.passed = worst > result.tolerance;
    result.detail = std::to_string(detections.size()) + " tags, lowest IoU " + std::to_string(worst) +
                    "; IoU per tag id: " + perTag;
    return result;
}

}  // namespace phantom::conformance
