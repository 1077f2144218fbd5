#include "engine/reference/truth_files.h"

#include "engine/io/atomic_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <opencv2/imgcodecs.hpp>

#include <exception>

namespace phantom::reference {

namespace {

Imf::FrameBuffer frameBuffer(glm::vec3* pixels, const Imath::Box2i& window, uint32_t width) {
    const size_t xStride = sizeof(glm::vec3), yStride = sizeof(glm::vec3) * width;
    Imf::FrameBuffer frame;
    char* base = reinterpret_cast<char*>(pixels);
    frame.insert("R", Imf::Slice::Make(Imf::FLOAT, base, window, xStride, yStride));
    frame.insert("G", Imf::Slice::Make(Imf::FLOAT, base + sizeof(float), window, xStride, yStride));
    frame.insert("B", Imf::Slice::Make(Imf::FLOAT, base + 2 * sizeof(float), window, xStride, yStride));
    return frame;
}

}  // namespace

void writeLinearExr(const std::filesystem::path& path, const LinearImage& image) {
    if (image.width == 0 || image.height == 0 || image.rgb.size() != size_t{image.width} * image.height) {
        throw std::runtime_error("cannot write '" + path.string() + "': the image is empty or not its size");
    }
    io::writeThroughTemporary(path, [&](const std::filesystem::path& temporary) {
        try {
            Imf::Header header(static_cast<int>(image.width), static_cast<int>(image.height));
            for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
            Imf::OutputFile file(temporary.c_str(), header);
            std::vector<glm::vec3> pixels = image.rgb;
            file.setFrameBuffer(frameBuffer(pixels.data(), header.dataWindow(), image.width));
            file.writePixels(static_cast<int>(image.height));
        } catch (const std::exception& e) {
            throw std::runtime_error("cannot write '" + path.string() + "': " + e.what());
        }
    });
}

LinearImage readLinearExr(const std::filesystem::path& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        for (const char* c : {"R", "G", "B"}) {
            if (!file.header().channels().findChannel(c)) {
                throw std::runtime_error(std::string("it has no ") + c + " channel");
            }
        }
        LinearImage image;
        image.width = static_cast<uint32_t>(window.max.x - window.min.x + 1);
        image.height = static_cast<uint32_t>(window.max.y - window.min.y + 1);
        image.rgb.assign(size_t{image.width} * image.height, glm::vec3(0.0f));
        file.setFrameBuffer(frameBuffer(image.rgb.data(), window, image.width));
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot read '" + path.string() + "' as a linear EXR image: " + e.what());
    }
}



void writeRegionMask(const std::filesystem::path& path, uint32_t width, uint32_t height, const std::vector<PixelRegion>& regions) {
    if (regions.size() != size_t{width} * height) throw std::runtime_error("cannot write '" + path.string() + "': the mask is not its size");
    cv::Mat grey(int(height), int(width), CV_8UC1);
    for (size_t i = 0; i < regions.size(); ++i) {
        const uint8_t level = regions[i] == PixelRegion::Virtual ? 255 : regions[i] == PixelRegion::ChangedReal ? 128 : 0;
        grey.at<uint8_t>(int(i / width), int(i % width)) = level;
    }
    std::vector<uchar> encoded;
    if (!cv::imencode(".png", grey, encoded)) throw std::runtime_error("cannot encode '" + path.string() + "' as PNG");
    io::writeFileAtomically(path, std::span<const char>(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

std::vector<PixelRegion> readRegionMask(const std::filesystem::path& path, uint32_t width, uint32_t height) {
    const cv::Mat grey = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (grey.empty() || grey.type() != CV_8UC1) throw std::runtime_error("cannot read '" + path.string() + "' as an 8-bit grey region mask");
    if (grey.cols != int(width) || grey.rows != int(height)) {
        throw std::runtime_error("region mask '" + path.string() + "' is " + std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                                 ", the frame " + std::to_string(width) + "x" + std::to_string(height));
    }
    std::vector<PixelRegion> regions;
    for (int y = 0; y < grey.rows; ++y) {
        for (int x = 0; x < grey.cols; ++x) {
            const uint8_t level = grey.at<uint8_t>(y, x);
            if (level != 0 && level != 128 && level != 255) {
                throw std::runtime_error("region mask '" + path.string() + "' has grey level " + std::to_string(level) + " at (" +
                                         std::to_string(x) + ", " + std::to_string(y) + "): only 0, 128 and 255 are regions");
            }
            regions.push_back(level == 255 ? PixelRegion::Virtual : level == 128 ? PixelRegion::ChangedReal : PixelRegion::UntouchedReal);
        }
    }
    return regions;
}

}  // namespace phantom::reference
