// The speed/accuracy study of environment lighting, printed as Markdown tables:
//  - irradiance error against the brute-force integral of each probe (engine/reference) for
//    orders 1..8, with and without sun extraction, and the projection time of each order;
//  - transfer error against Funk-Hecke's analytic value (unshadowed unit sphere) for 64..4096
//    samples per vertex, stratified and random, with the bake time.
#include "engine/bake/transfer_bake.h"
#include "engine/reference/irradiance_reference.h"
#include "engine/reference/transfer_reference.h"
#include "engine/sh/basis.h"
#include "engine/sh/irradiance.h"
#include "engine/sh/probe_io.h"

#include "bench/svg_plot.h"

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace phantom;
using Clock = std::chrono::steady_clock;

double milliseconds(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::vector<bench::Series> irradianceTable(const char* name, const char* label) {
    bench::Series plainSeries{label, {}}, sunSeries{std::string(label) + ", sun out", {}};
    const sh::Probe probe = sh::loadProbe(std::string(PHANTOM_BENCH_DATA "/hdr/") + name);
    const std::vector<glm::dvec3> normals = reference::spreadNormals(200);
    const std::vector<double> truth = reference::bruteForceIrradiance(probe, normals);
    sh::Probe withoutSun = probe;
    const std::optional<sh::DirectionalLight> sun = sh::extractSun(withoutSun, 200.0);
    std::printf("\n### %s: irradiance error against the brute-force integral (200 normals)\n\n", name);
    std::printf("| order | coefficients | mean | max | mean, sun extracted | max, sun extracted | CPU projection ms |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (int bands = 1; bands <= 8; ++bands) {
        const auto start = Clock::now();
        const sh::ShRgb plain = sh::convolveClampedCosine(sh::project(probe, bands));
        const double ms = milliseconds(start);
        const sh::ShRgb split = sh::convolveClampedCosine(sh::project(withoutSun, bands));
        double mean = 0, max = 0, meanSplit = 0, maxSplit = 0;
        for (size_t i = 0; i < normals.size(); ++i) {
            const double e = std::abs(sh::irradiance(plain, std::nullopt, normals[i]).y - truth[i]) / truth[i];
            const double s = std::abs(sh::irradiance(split, sun, normals[i]).y - truth[i]) / truth[i];
            mean += e / static_cast<double>(normals.size());
            meanSplit += s / static_cast<double>(normals.size());
            max = std::max(max, e);
            maxSplit = std::max(maxSplit, s);
        }
        plainSeries.points.emplace_back(bands, mean);
        if (sun) sunSeries.points.emplace_back(bands, meanSplit);
        std::printf("| %d | %d | %.2f%% | %.2f%% | ", bands, bands * bands, 100 * mean, 100 * max);
        if (sun) {
            std::printf("%.2f%% | %.2f%% | ", 100 * meanSplit, 100 * maxSplit);
        } else {
            std::printf("no sun | no sun | ");
        }
        std::printf("%.1f |\n", ms);
    }

    // Ringing control at 9 coefficients: windows against sun extraction. Ringing shows as the
    // lowest irradiance of all normals going below zero.
    std::printf("\n| 9 coefficients | mean | max | lowest irradiance / mean irradiance |\n|---|---|---|---|\n");
    double meanTruth = 0;
    for (double t : truth) meanTruth += t / static_cast<double>(truth.size());
    struct Variant {
        const char* name;
        sh::Window window;
        bool extractSun;
    };
    for (const Variant& variant : {Variant{"no window", sh::Window::None, false}, Variant{"Hann window", sh::Window::Hann, false},
                                   Variant{"Lanczos window", sh::Window::Lanczos, false},
                                   Variant{"sun extracted", sh::Window::None, true}}) {
        if (variant.extractSun && !sun) continue;
        const sh::Probe& source = variant.extractSun ? withoutSun : probe;
        const sh::ShRgb e = sh::convolveClampedCosine(sh::applyWindow(sh::project(source, 3), variant.window));
        const std::optional<sh::DirectionalLight> light = variant.extractSun ? sun : std::nullopt;
        double mean = 0, max = 0, lowest = 1e300;
        for (size_t i = 0; i < normals.size(); ++i) {
            const double value = sh::irradiance(e, light, normals[i]).y;
            const double err = std::abs(value - truth[i]) / truth[i];
            mean += err / static_cast<double>(normals.size());
            max = std::max(max, err);
            lowest = std::min(lowest, value);
        }
        std::printf("| %s | %.2f%% | %.2f%% | %.3f |\n", variant.name, 100 * mean, 100 * max, lowest / meanTruth);
    }
    std::vector<bench::Series> result{plainSeries};
    if (sun) result.push_back(sunSeries);
    return result;
}

scene::Mesh unitSphere() {
    scene::Mesh mesh;
    const int rings = 8, segments = 16;
    for (int i = 0; i <= rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            const double t = std::numbers::pi * i / rings, p = 2 * std::numbers::pi * j / segments;
            const glm::vec3 n(static_cast<float>(std::sin(t) * std::cos(p)), static_cast<float>(std::cos(t)),
                              static_cast<float>(std::sin(t) * std::sin(p)));
            mesh.positions.push_back(n);
            mesh.normals.push_back(n);
        }
    }
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            const auto a = static_cast<uint32_t>(i * segments + j), b = static_cast<uint32_t>(i * segments + (j + 1) % segments);
            mesh.indices.insert(mesh.indices.end(), {a, a + segments, b, b, a + segments, b + segments});
        }
    }
    return mesh;
}

std::vector<bench::Series> samplesTable() {
    std::vector<bench::Series> series{{"stratified", {}}, {"random", {}}};
    const scene::Mesh sphere = unitSphere();
    const int order = 3;
    std::printf("\n### Transfer error against Funk-Hecke (unshadowed unit sphere, order 3, RMS over vertices and coefficients)\n\n");
    std::printf("| samples | stratified RMS | stratified ms | random RMS | random ms |\n|---|---|---|---|---|\n");
    for (uint32_t samples : {64u, 256u, 1024u, 4096u}) {
        std::printf("| %u", samples);
        for (bake::Sampler sampler : {bake::Sampler::Stratified, bake::Sampler::Random}) {
            bench::Series& line = series[sampler == bake::Sampler::Stratified ? 0 : 1];
            bake::BakeOptions options;
            options.transfer = bake::TransferKind::Unshadowed;
            options.order = order;
            options.samples = samples;
            options.sampler = sampler;
            options.threads = 1;
            const auto start = Clock::now();
            const std::vector<float> t = bake::bakeTransfer(sphere, {&sphere}, options, 0, sphere.positions.size());
            const double ms = milliseconds(start);
            const double error = reference::unshadowedTransferRmsError(sphere, t, order);
            line.points.emplace_back(samples, error);
            std::printf(" | %.2e | %.1f", error, ms);
        }
        std::printf(" |\n");
    }
    return series;
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

// Usage: phantom_sh_study [PLOT_DIR]: the tables on stdout, the plots as SVG into PLOT_DIR.
int main(int argc, char** argv) {
    std::printf("## Environment lighting: speed against accuracy\n\nGenerated by `bench/run` (build/bench/phantom_sh_study).\n");
    std::vector<bench::Series> orders = irradianceTable("openexr_KernerEnvLatLong.exr", "Kerner");
    for (bench::Series& s : irradianceTable("probulator_uffizi.hdr", "Uffizi")) orders.push_back(std::move(s));
    const std::vector<bench::Series> samples = samplesTable();
    if (argc > 1) {
        const std::string dir = argv[1];
        writeFile(dir + "/sh_irradiance_error_by_order.svg",
                  bench::linePlot("Irradiance error against the brute-force integral", "SH order (bands)",
                                  "mean relative error", orders, false, true));
        writeFile(dir + "/transfer_error_by_samples.svg",
                  bench::linePlot("Transfer error against Funk-Hecke (order 3)", "samples per vertex", "RMS error", samples,
                                  true, true));
        std::printf("\n![irradiance error by order](sh_irradiance_error_by_order.svg)\n"
                    "![transfer error by samples](transfer_error_by_samples.svg)\n");
    }
    return 0;
}
