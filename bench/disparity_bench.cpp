// The stereo depth table (issue 12, bench): disparity of Middlebury's Aloe at half size cropped to
// 640x480 (tests/track/aloe_pair.h), on one OpenCV worker thread (cv::setNumThreads(1)): bad pixels
// (|d - d_true| > 1 px over the pixels with known truth and an estimate), density (estimates over
// pixels with known truth) and the median time of RUNS runs, for our matcher (engine/track/disparity:
// StereoSGBM plus the texture mask) and for OpenCV's StereoSGBM at the settings of its
// samples/cpp/stereo_match.cpp (block 3, P1 = 8 cn 3^2, P2 = 32 cn 3^2, preFilterCap 63,
// uniquenessRatio 10, speckle window 100 and range 32/16 px, disp12MaxDiff 1) in each of its modes.
// Prints markdown to stdout. Usage: phantom_disparity_bench [RUNS]   (default 5)
#include "engine/track/disparity.h"
#include "tests/track/aloe_pair.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using namespace phantom::track;

namespace {

struct Row {
    std::string name;
    DisparitySettings settings;
    bool textureMask;
};

const char* modeName(int mode) {
    switch (mode) {
        case cv::StereoSGBM::MODE_SGBM: return "SGBM";
        case cv::StereoSGBM::MODE_HH: return "HH";
        case cv::StereoSGBM::MODE_SGBM_3WAY: return "SGBM_3WAY";
        default: return "HH4";
    }
}

}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    cv::setNumThreads(1);
    const phantom::testing::AloePair aloe = phantom::testing::loadAloe640x480(PHANTOM_BENCH_DATA "/stereo/aloe");

    std::vector<Row> rows;
    for (int mode : {cv::StereoSGBM::MODE_SGBM, cv::StereoSGBM::MODE_HH, cv::StereoSGBM::MODE_SGBM_3WAY}) {
        DisparitySettings sample;
        sample.blockSize = 3;
        sample.mode = mode;
        sample.textureThreshold = 0;
        rows.push_back({std::string("OpenCV stereo_match sample, ") + modeName(mode), sample, false});
    }
    for (int mode : {cv::StereoSGBM::MODE_HH, cv::StereoSGBM::MODE_SGBM_3WAY}) {
        DisparitySettings ours;
        ours.mode = mode;
        rows.push_back({std::string("ours (block ") + std::to_string(ours.blockSize) + ", texture mask), " + modeName(mode), ours, true});
    }

    std::printf("# Stereo disparity on Aloe, 640x480, %d disparities, one worker thread\n\n", DisparitySettings{}.maxDisparity);
    std::printf("| matcher | bad pixels (>1 px) | density | median time (ms) |\n|---|---|---|---|\n");
    for (const Row& row : rows) {
        const std::function<cv::Mat()> match = [&] {
            return row.textureMask ? computeDisparity(aloe.left, aloe.right, row.settings) : computeOpenCvSgbm(aloe.left, aloe.right, row.settings);
        };
        std::vector<double> times;
        cv::Mat disparity;
        for (int i = 0; i < runs; ++i) {
            const auto start = std::chrono::steady_clock::now();
            disparity = match();
            times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(times.begin(), times.end());
        const phantom::testing::DisparityError e = phantom::testing::measureDisparity(disparity, aloe.truth);
        std::printf("| %s | %.2f%% | %.1f%% | %.1f |\n", row.name.c_str(), 100 * e.badFraction, 100 * e.density, times[times.size() / 2]);
    }
    return 0;
}
