// The ground-truth path tracer (engine/reference/path_tracer.h) against closed forms. Where the
// estimator has variance, the tolerance is five standard deviations of the pixel's mean over its
// samples (the standard deviation bounded from the closed form itself); where every path carries the
// exact answer (cosine sampling under a uniform sky, emitting walls), it is float rounding.
#include "engine/reference/path_tracer.h"

#include "engine/scene/shapes.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <numbers>

namespace phantom::reference {
namespace {

constexpr double kPi = std::numbers::pi;

TraceCamera cameraAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double focal = 40.0) {
    TraceCamera camera;
    camera.calibration.cameraMatrix = cv::Matx33d(focal, 0, 31.5, 0, focal, 23.5, 0, 0, 1);
    camera.calibration.width = 64;
    camera.calibration.height = 48;
    camera.cameraFromWorld = cameraLookingAt(eye, target, up);
    return camera;
}

sh::Probe constantProbe(uint32_t width, uint32_t height, float value) {
    sh::Probe probe;
    probe.source = "constant";
    probe.width = width;
    probe.height = height;
    probe.rgb.assign(size_t{3} * width * height, value);
    return probe;
}

// True where the pixel and its 8 neighbours see the same surface: no footprint straddles an edge.
bool inside(const TraceImage& image, uint32_t x, uint32_t y) {
    if (x == 0 || y == 0 || x + 1 >= image.width || y + 1 >= image.height) return false;
    const uint32_t s = image.centreSurface[size_t{y} * image.width + x];
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            if (image.centreSurface[size_t(y + dy) * image.width + size_t(x + dx)] != s) return false;
        }
    }
    return true;
}

TEST(PathTracer, DiffusePlaneUnderAUniformWhiteSkyHasTheAlbedosRadiance) {
    const scene::Mesh floor = scene::floorMesh(100.0f);
    TraceScene scene;
    scene.surfaces = {{&floor, glm::dvec3(0.6, 0.4, 0.2), {}, glm::dvec3(0.0)}};
    scene.environment.constant = glm::dvec3(1.0);
    const TraceImage image = tracePaths(scene, cameraAt({0, 1, 0}, {0.3, 0, 0.2}, {0, 0, 1}), {8, 3, 1, 2});
    for (size_t i = 0; i < image.radiance.size(); ++i) {
        ASSERT_EQ(image.centreSurface[i], 0u);
        EXPECT_NEAR(image.radiance[i].x, 0.6, 1e-5) << i;
        EXPECT_NEAR(image.radiance[i].y, 0.4, 1e-5) << i;
        EXPECT_NEAR(image.radiance[i].z, 0.2, 1e-5) << i;
    }
}

// A sky bright only within 45 degrees of the zenith (the first quarter of a centred lat-long map's
// rows) gives a plane the irradiance pi L sin^2(45 deg), radiance a L / 2. With cosine sampling
// alone each path sees the cap or not (probability 1/2): one path's standard deviation is a L / 2.
// With the probe importance sampled as well, a path's two estimates (the probe's sample and the
// continuation, each weighted by the balance heuristic) each lie in [0, a L]: its standard
// deviation is at most a L.
TEST(PathTracer, PlaneUnderAPolarCapProbeMatchesTheCapsIrradiance) {
    const scene::Mesh floor = scene::floorMesh(100.0f);
    sh::Probe probe = constantProbe(32, 16, 0.0f);
    probe.latLongPixels = sh::LatLongPixels::Centred;
    std::fill(probe.rgb.begin(), probe.rgb.begin() + 3 * 32 * 4, 2.0f);
    TraceScene scene;
    const double albedo = 0.5;
    scene.surfaces = {{&floor, glm::dvec3(albedo), {}, glm::dvec3(0.0)}};
    scene.environment.probe = &probe;
    const uint32_t samples = 32;
    const double expected = albedo * 2.0 * 0.5;
    for (const bool importance : {false, true}) {
        const TraceImage image = tracePaths(scene, cameraAt({0, 1, 0}, {0.3, 0, 0.2}, {0, 0, 1}), {samples, 1, 7, 2, importance});
        const double sigma = importance ? albedo * 2.0 : albedo * 2.0 * 0.5;
        double mean = 0;
        for (size_t i = 0; i < image.radiance.size(); ++i) {
            EXPECT_NEAR(image.radiance[i].x, expected, 5 * sigma / std::sqrt(samples)) << i << (importance ? " importance" : " cosine");
            mean += image.radiance[i].x;
        }
        mean /= double(image.radiance.size());
        EXPECT_NEAR(mean, expected, 5 * sigma / std::sqrt(double(samples) * double(image.radiance.size())));
    }
}

// A sun: one bright pixel of a black probe, whose cell spans longitudes [w, e] and latitudes with
// sines [s0, s1] above the horizon, gives a plane facing the zenith (+y) the irradiance
// L (e - w) (s1^2 - s0^2) / 2 (the integral of cos = sin(latitude) over the cell). Each path's
// estimate lies in [0, 2 a E / pi] whatever the sampling, so the image mean's tolerance follows from
// that range. The probe's importance sampling must also make the image far less noisy than the
// cosine continuations alone (measured between two seeds).
TEST(PathTracer, PlaneUnderASunPixelMatchesItsIrradianceAndImportanceSamplingTamesIt) {
    const scene::Mesh floor = scene::floorMesh(100.0f);
    sh::Probe probe = constantProbe(32, 16, 0.0f);
    probe.latLongPixels = sh::LatLongPixels::Centred;
    const uint32_t sunX = 5, sunY = 3;
    const float sun = 3000.0f;
    for (int c = 0; c < 3; ++c) probe.rgb[3 * (sunY * 32 + sunX) + c] = sun;
    const double s0 = std::sin(kPi / 2 - kPi * (sunY + 1) / 16), s1 = std::sin(kPi / 2 - kPi * sunY / 16);
    const double irradiance = sun * (2 * kPi / 32) * (s1 * s1 - s0 * s0) / 2;
    TraceScene scene;
    const double albedo = 0.5, expected = albedo * irradiance / kPi;
    scene.surfaces = {{&floor, glm::dvec3(albedo), {}, glm::dvec3(0.0)}};
    scene.environment.probe = &probe;
    const TraceCamera camera = cameraAt({0, 1, 0}, {0.3, 0, 0.2}, {0, 0, 1});
    const uint32_t samples = 16;
    const auto rmsBetweenSeeds = [&](bool importance, double* mean) {
        const TraceImage a = tracePaths(scene, camera, {samples, 0, 1, 2, importance});
        const TraceImage b = tracePaths(scene, camera, {samples, 0, 2, 2, importance});
        double squared = 0;
        *mean = 0;
        for (size_t i = 0; i < a.radiance.size(); ++i) {
            squared += std::pow(a.radiance[i].x - b.radiance[i].x, 2);
            *mean += a.radiance[i].x;
        }
        *mean /= double(a.radiance.size());
        return std::sqrt(squared / double(a.radiance.size()) / 2);
    };
    double importanceMean = 0, cosineMean = 0;
    const double importanceRms = rmsBetweenSeeds(true, &importanceMean);
    const double cosineRms = rmsBetweenSeeds(false, &cosineMean);
    const double sigma = 2 * expected;  // half the range [0, 4 E a / pi] of one path's sum of two estimates
    EXPECT_NEAR(importanceMean, expected, 5 * sigma / std::sqrt(double(samples) * 64 * 48));
    EXPECT_LT(importanceRms, cosineRms / 4) << "importance " << importanceRms << ", cosine " << cosineRms;
}

// A point light of intensity I at height h over a plane: radiance a / pi I cos / r^2 = a I h / (pi r^3).
// The expected value of a pixel is that law averaged over its footprint on the plane (a 16 x 16
// grid of rays, intersected with the plane here); its samples' spread is at most half the law's
// range over the footprint.
TEST(PathTracer, PointLightOverAPlaneFollowsTheInverseSquareAndCosineLaws) {
    const scene::Mesh floor = scene::floorMesh(100.0f);
    TraceScene scene;
    const double albedo = 0.5, intensity = 2.0;
    const glm::dvec3 light(0.2, 0.5, -0.1);
    scene.surfaces = {{&floor, glm::dvec3(albedo), {}, glm::dvec3(0.0)}};
    lighting::GpuLight point{};
    point.position = glm::vec4(glm::vec3(light), 1.0f);
    point.color = glm::vec4(glm::vec3(float(intensity)), 0.0f);
    point.cone.z = float(lighting::LightType::Point);
    scene.lights = {point};
    const TraceCamera camera = cameraAt({0, 1.5, 0}, {0.1, 0, 0.1}, {0, 0, 1});
    const uint32_t samples = 16;
    const TraceImage image = tracePaths(scene, camera, {samples, 2, 3, 2});

    const glm::dmat4 worldFromCamera = glm::inverse(camera.cameraFromWorld);
    const glm::dvec3 eye(worldFromCamera[3]);
    const auto law = [&](double u, double v) {
        const glm::dvec3 d = glm::dmat3(worldFromCamera) * glm::dvec3((u - 31.5) / 40.0, (v - 23.5) / 40.0, 1.0);
        const glm::dvec3 p = eye + (-eye.y / d.y) * d;
        const double r = glm::length(light - p);
        return albedo * intensity * light.y / (kPi * r * r * r);
    };
    double brightest = 0, dimmest = 1e9;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            double sum = 0, lo = 1e9, hi = 0;
            for (int j = 0; j < 16; ++j) {
                for (int i = 0; i < 16; ++i) {
                    const double value = law(x - 0.5 + (i + 0.5) / 16, y - 0.5 + (j + 0.5) / 16);
                    sum += value;
                    lo = std::min(lo, value);
                    hi = std::max(hi, value);
                }
            }
            const double expected = sum / 256, tolerance = 5 * (hi - lo) / 2 / std::sqrt(samples) + 1e-5 * expected;
            const double got = image.radiance[size_t{y} * image.width + x].x;
            EXPECT_NEAR(got, expected, tolerance) << x << "," << y;
            brightest = std::max(brightest, got);
            dimmest = std::min(dimmest, got);
        }
    }
    EXPECT_GT(brightest, 2 * dimmest);  // the law really varies across the view
}

TEST(PathTracer, SphereUnderAConstantProbeHasTheAlbedosRadianceAndTheBackgroundTheProbes) {
    const scene::Mesh sphere = scene::uvSphere({0, 0, 0}, 0.5f, 24, 48);
    const sh::Probe probe = constantProbe(16, 8, 1.5f);
    TraceScene scene;
    scene.surfaces = {{&sphere, glm::dvec3(0.7), {}, glm::dvec3(0.0)}};
    scene.environment.probe = &probe;
    scene.environment.intensity = 2.0;
    const TraceImage image = tracePaths(scene, cameraAt({0.3, 0.4, 2.0}, {0, 0, 0}, {0, 1, 0}), {8, 3, 5, 2, false});
    size_t onSphere = 0, offSphere = 0;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            if (!inside(image, x, y)) continue;
            const size_t i = size_t{y} * image.width + x;
            const bool hit = image.centreSurface[i] == 0;
            (hit ? onSphere : offSphere)++;
            EXPECT_NEAR(image.radiance[i].x, hit ? 0.7 * 3.0 : 3.0, 1e-5) << x << "," << y;
        }
    }
    EXPECT_GT(onSphere, 150u);
    EXPECT_GT(offSphere, 300u);
}

// Inside a closed box whose walls emit Le and reflect a fraction a, every path of B bounces carries
// Le (1 + a + ... + a^B): the geometric series, converging to Le / (1 - a). A ray escaping through a
// crack would see the black outside and fall short.
TEST(PathTracer, ClosedWhiteBoxConvergesToTheAlbedosGeometricSeries) {
    const scene::Mesh box = scene::boxMesh({-1, -1, -1}, {1, 1, 1});
    TraceScene scene;
    const double albedo = 0.5;
    scene.surfaces = {{&box, glm::dvec3(albedo), {}, glm::dvec3(1.0)}};
    const TraceCamera camera = cameraAt({0.1, 0.2, 0.3}, {1, 0.3, 0.2}, {0, 1, 0});
    for (uint32_t bounces : {0u, 3u, 12u}) {
        const TraceImage image = tracePaths(scene, camera, {4, bounces, 11, 2});
        const double expected = (1 - std::pow(albedo, bounces + 1)) / (1 - albedo);
        for (size_t i = 0; i < image.radiance.size(); ++i) {
            ASSERT_NEAR(image.radiance[i].x, expected, 1e-5) << "bounces " << bounces << " pixel " << i;
        }
    }
}

// A small emitting square on a black wall seen through a lens with strong barrel distortion: the
// image's centroid of light lies where OpenCV's forward model projects the square's centre.
TEST(PathTracer, DistortedCameraSeesAPointWhereOpenCvProjectsIt) {
    const glm::dvec3 centre(0.55, 0.35, 0.0);
    scene::Mesh patch;
    const float h = 0.03f;
    const glm::vec3 c(centre);
    patch.positions = {c + glm::vec3(-h, -h, 0), c + glm::vec3(h, -h, 0), c + glm::vec3(h, h, 0), c + glm::vec3(-h, h, 0)};
    patch.indices = {0, 1, 2, 0, 2, 3};
    scene::Mesh wall = patch;
    wall.positions = {{-5, -5, -0.01f}, {5, -5, -0.01f}, {5, 5, -0.01f}, {-5, 5, -0.01f}};
    TraceScene scene;
    scene.surfaces = {{&patch, glm::dvec3(0.0), {}, glm::dvec3(1.0)}, {&wall, glm::dvec3(0.0), {}, glm::dvec3(0.0)}};
    TraceCamera camera = cameraAt({0, 0, 1}, {0, 0, 0}, {0, 1, 0});
    camera.calibration.distortion = {-0.3, 0.06, 0.002, -0.001, 0.0};
    const TraceImage image = tracePaths(scene, camera, {64, 0, 3, 2});

    double sum = 0, sx = 0, sy = 0;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const double v = image.radiance[size_t{y} * image.width + x].x;
            sum += v;
            sx += v * x;
            sy += v * y;
        }
    }
    ASSERT_GT(sum, 1.0);
    const glm::dvec3 inCamera = glm::dvec3(camera.cameraFromWorld * glm::dvec4(centre, 1.0));
    std::vector<cv::Point2d> projected;
    cv::projectPoints(std::vector<cv::Point3d>{{inCamera.x, inCamera.y, inCamera.z}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                      cv::Mat(camera.calibration.cameraMatrix), camera.calibration.distortion, projected);
    const cv::Point2d undistorted(31.5 + 40.0 * inCamera.x / inCamera.z, 23.5 + 40.0 * inCamera.y / inCamera.z);
    ASSERT_GT(cv::norm(projected[0] - undistorted), 2.0);  // the lens really moves the point
    EXPECT_NEAR(sx / sum, projected[0].x, 0.2);
    EXPECT_NEAR(sy / sum, projected[0].y, 0.2);
}

TEST(PathTracer, TheImageIsTheSameWhateverTheThreadCountAndChangesWithTheSeed) {
    const scene::Mesh floor = scene::floorMesh(2.0f);
    const scene::Mesh sphere = scene::uvSphere({0, 0.3f, 0}, 0.3f, 12, 24);
    sh::Probe probe = constantProbe(32, 16, 0.2f);
    probe.rgb[3 * 40] = 500.0f;
    TraceScene scene;
    scene.surfaces = {{&floor, glm::dvec3(0.5), {}, glm::dvec3(0.0)}, {&sphere, glm::dvec3(0.8), {}, glm::dvec3(0.0)}};
    scene.environment.probe = &probe;
    const TraceCamera camera = cameraAt({1, 1.5, 1.5}, {0, 0.2, 0}, {0, 1, 0});
    const TraceImage one = tracePaths(scene, camera, {4, 2, 9, 1});
    const TraceImage three = tracePaths(scene, camera, {4, 2, 9, 3});
    const TraceImage other = tracePaths(scene, camera, {4, 2, 10, 3});
    EXPECT_EQ(one.radiance, three.radiance);
    EXPECT_NE(one.radiance, other.radiance);
}

TEST(PathTracer, ProbeLookupReturnsThePixelWhoseCentreItLooksAt) {
    for (const sh::LatLongPixels pixels : {sh::LatLongPixels::OpenExr, sh::LatLongPixels::Centred}) {
        sh::Probe probe = constantProbe(24, 12, 0.0f);
        probe.latLongPixels = pixels;
        for (size_t i = 0; i < probe.rgb.size(); ++i) probe.rgb[i] = float(i / 3);
        TraceEnvironment environment;
        environment.probe = &probe;
        for (uint32_t y = 1; y + 1 < probe.height; ++y) {
            for (uint32_t x = 1; x + 1 < probe.width; ++x) {
                const glm::dvec3 d = sh::latLongDirection(x + 0.3, y - 0.2, probe.width, probe.height, pixels);
                EXPECT_EQ(environmentRadiance(environment, d).x, double(y * probe.width + x)) << x << "," << y;
            }
        }
    }
}

TEST(PathTracer, BadInputIsRejectedWithTheProblemNamed) {
    const scene::Mesh floor = scene::floorMesh(1.0f);
    TraceScene scene;
    scene.surfaces = {{&floor, glm::dvec3(0.5), {}, glm::dvec3(0.0)}};
    const TraceCamera camera = cameraAt({0, 1, 0}, {0.3, 0, 0.2}, {0, 0, 1});
    const auto message = [&](const TraceScene& s, const TraceCamera& c, const TraceSettings& settings) {
        try {
            tracePaths(s, c, settings);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(scene, camera, {0, 1, 1, 1}).find("zero samples"), std::string::npos);
    sh::Probe angular = constantProbe(8, 8, 1.0f);
    angular.layout = sh::ProbeLayout::AngularMap;
    TraceScene withAngular = scene;
    withAngular.environment.probe = &angular;
    EXPECT_NE(message(withAngular, camera, {1, 1, 1, 1}).find("not a lat-long map"), std::string::npos);
    TraceCamera flat = camera;
    flat.calibration.cameraMatrix(0, 0) = 0;
    EXPECT_NE(message(scene, flat, {1, 1, 1, 1}).find("focal lengths"), std::string::npos);
    EXPECT_NE(message(TraceScene{}, camera, {1, 1, 1, 1}).find("no surfaces"), std::string::npos);
    EXPECT_THROW(cameraLookingAt({0, 1, 0}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::reference
