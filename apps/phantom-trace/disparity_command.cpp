#include "apps/phantom-trace/disparity_command.h"

#include "engine/io/atomic_file.h"
#include "engine/track/disparity.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>

namespace phantom::apps {

namespace {

cv::Mat readImage(const std::string& option, const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(option + " '" + path + "': no such file");
    cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw std::runtime_error(option + " '" + path + "': not an image OpenCV can read");
    return image;
}

void writeDisparityExr(const std::filesystem::path& path, const cv::Mat& disparity) {
    io::writeThroughTemporary(path, [&](const std::filesystem::path& temporary) {
        Imf::Header header(disparity.cols, disparity.rows);
        header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
        Imf::OutputFile file(temporary.c_str(), header);
        Imf::FrameBuffer frame;
        const cv::Mat pixels = disparity.isContinuous() ? disparity : disparity.clone();
        frame.insert("Y", Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(pixels.data)), sizeof(float),
                                     sizeof(float) * static_cast<size_t>(pixels.cols)));
        file.setFrameBuffer(frame);
        file.writePixels(pixels.rows);
    });
}

}  // namespace

int runDisparity(const DisparityOptions& options) {
    checkOutputFile("--out", options.out);
    const cv::Mat left = readImage("--left", options.left), right = readImage("--right", options.right);
    if (left.size() != right.size()) {
        throw std::runtime_error("--left '" + options.left + "' is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                                 " and --right '" + options.right + "' is " + std::to_string(right.cols) + "x" +
                                 std::to_string(right.rows) + ": a rectified pair has one size");
    }
    if (left.cols <= options.maxDisparity) {
        throw std::runtime_error("--max-disparity " + std::to_string(options.maxDisparity) + " is not less than the images' width " +
                                 std::to_string(left.cols));
    }
    track::DisparitySettings settings;
    settings.maxDisparity = options.maxDisparity;
    settings.blockSize = options.blockSize;
    const cv::Mat disparity = track::computeDisparity(left, right, settings);
    writeDisparityExr(options.out, disparity);
    const int valid = cv::countNonZero(disparity);
    std::printf("wrote %s: %dx%d, %d valid pixels (%.1f%%), disparities 0..%d\n", options.out.c_str(), disparity.cols, disparity.rows, valid,
                100.0 * valid / static_cast<double>(disparity.total()), options.maxDisparity - 1);
    return 0;
}

}  // namespace phantom::apps
