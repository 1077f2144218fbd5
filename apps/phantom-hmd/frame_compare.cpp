#include "apps/phantom-hmd/frame_compare.h"

#include "engine/reference/truth_files.h"

#include <cmath>
#include <cstdio>

namespace phantom::apps {

namespace {

double linearFromLevel(uint8_t level) {
    const double e = level / 255.0;
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

std::string numbered(uint64_t sequence, const char* extension) {
    char name[40];
    std::snprintf(name, sizeof(name), "%04llu.%s", static_cast<unsigned long long>(sequence), extension);
    return name;
}

}  // namespace

FrameComparison::FrameComparison(std::filesystem::path truthDirectory)
    : truth_(std::move(truthDirectory)), masks_(truth_.parent_path() / "masks") {
    std::error_code error;
    if (!std::filesystem::is_directory(truth_, error)) {
        throw std::runtime_error("--compare '" + truth_.string() + "': not a directory (phantom-trace truth's DIR/truth)");
    }
}

void FrameComparison::completed(uint32_t slot, const uint8_t* rgba, uint32_t width, uint32_t height) {
    const auto found = pending_.find(slot);
    if (found == pending_.end()) return;
    const uint64_t sequence = found->second;
    pending_.erase(found);
    const reference::LinearImage truth = reference::readLinearExr(truth_ / numbered(sequence, "exr"));
    if (truth.width != width || truth.height != height) {
        throw std::runtime_error("truth '" + (truth_ / numbered(sequence, "exr")).string() + "' is " + std::to_string(truth.width) + "x" +
                                 std::to_string(truth.height) + ", the output " + std::to_string(width) + "x" + std::to_string(height));
    }
    const std::vector<reference::PixelRegion> regions = reference::readRegionMask(masks_ / numbered(sequence, "png"), width, height);
    reference::LinearImage output{width, height, {}};
    output.rgb.reserve(size_t{width} * height);
    for (size_t i = 0; i < size_t{width} * height; ++i) {
        output.rgb.emplace_back(linearFromLevel(rgba[4 * i]), linearFromLevel(rgba[4 * i + 1]), linearFromLevel(rgba[4 * i + 2]));
    }
    const reference::FrameError e = reference::frameError(output, truth, regions);
    frame_.add(e.frame);
    virtual_.add(e.virtualContent);
    changed_.add(e.changedReal);
    untouched_.add(e.untouchedReal);
    ++compared_;
}

void FrameComparison::Pooled::add(const reference::RegionError& e) {
    const double n = double(e.pixels);
    pixels += e.pixels;
    squared += std::isinf(e.psnrDb) ? 0.0 : n * std::pow(10.0, -e.psnrDb / 10.0);
    absolute += n * e.mae;
    ssim += n * e.ssim;
}

nlohmann::json FrameComparison::Pooled::json() const {
    if (pixels == 0) return {{"pixels", 0}, {"psnr_db", nullptr}, {"ssim", nullptr}, {"mae", nullptr}};
    const double n = double(pixels);
    nlohmann::json out = {{"pixels", pixels}, {"ssim", ssim / n}, {"mae", absolute / n}};
    out["psnr_db"] = squared > 0 ? nlohmann::json(10.0 * std::log10(n / squared)) : nlohmann::json(nullptr);
    return out;
}

nlohmann::json FrameComparison::json() const {
    return {{"frames_compared", compared_},
            {"truth", truth_.string()},
            {"linear_light", true},
            {"frame", frame_.json()},
            {"virtual", virtual_.json()},
            {"changed_real", changed_.json()},
            {"untouched_real", untouched_.json()}};
}

}  // namespace phantom::apps
