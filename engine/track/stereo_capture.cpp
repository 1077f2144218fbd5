#include "engine/track/stereo_capture.h"

#include <algorithm>

namespace phantom::track {

namespace {

std::string sizeText(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

bool isDemo(const std::string& spec) { return spec == "demo" || spec.rfind("demo:", 0) == 0; }

class EyeSizeCheck {
public:
    EyeSizeCheck(const StereoCalibration& calibration, std::string calibrationName)
        : size_(calibration.left.width, calibration.left.height), calibrationName_(std::move(calibrationName)) {}

    void operator()(cv::Size eye, const std::string& what) const {
        if (eye != size_) {
            throw CaptureError(what + " is " + sizeText(eye) + " but the stereo calibration " + calibrationName_ + " is for " +
                               sizeText(size_) + " per eye");
        }
    }
    cv::Size size() const { return size_; }

private:
    cv::Size size_;
    std::string calibrationName_;
};

class TwoSources final : public CaptureSource {
public:
    TwoSources(const StereoInput& input, std::unique_ptr<CaptureSource> left, std::unique_ptr<CaptureSource> right, EyeSizeCheck check)
        : input_(input), left_(std::move(left)), right_(std::move(right)), check_(std::move(check)) {
        check_(left_->frameSize(), "the left input '" + input_.left + "'");
        check_(right_->frameSize(), "the right input '" + input_.right + "'");
    }

    std::optional<CapturedFrame> read() override {
        std::optional<CapturedFrame> left = left_->read();
        if (!left) return std::nullopt;
        std::optional<CapturedFrame> right = right_->read();
        if (!right) return std::nullopt;
        check_(left->image.size(), "frame " + std::to_string(next_) + " of the left input '" + input_.left + "'");
        check_(right->image.size(), "frame " + std::to_string(next_) + " of the right input '" + input_.right + "'");
        CapturedFrame frame;
        frame.image = std::move(left->image);
        frame.right = std::move(right->image);
        frame.sequence = next_++;
        frame.captureTime = std::max(left->captureTime, right->captureTime);
        // Either eye missing makes the pair missing: tracking and the passes need both.
        frame.missing = !left->missing.empty() ? "left: " + left->missing
                        : !right->missing.empty() ? "right: " + right->missing : std::string();
        return frame;
    }

    std::string describe() const override { return "stereo: left " + left_->describe() + ", right " + right_->describe(); }
    bool live() const override { return left_->live() || right_->live(); }
    cv::Size frameSize() const override { return check_.size(); }

private:
    StereoInput input_;
    std::unique_ptr<CaptureSource> left_, right_;
    EyeSizeCheck check_;
    uint64_t next_ = 0;
};

class SideBySide final : public CaptureSource {
public:
    SideBySide(const StereoInput& input, std::unique_ptr<CaptureSource> source, EyeSizeCheck check)
        : input_(input), source_(std::move(source)), check_(std::move(check)) {
        checkFrame(source_->frameSize(), "the side-by-side input '" + input_.left + "'");
    }

    std::optional<CapturedFrame> read() override {
        std::optional<CapturedFrame> frame = source_->read();
        if (!frame) return std::nullopt;
        const std::string what = "frame " + std::to_string(frame->sequence) + " of the side-by-side input '" + input_.left + "'";
        checkFrame(frame->image.size(), what);
        StereoImages eyes = splitSideBySide(frame->image, what);
        frame->image = std::move(eyes.left);
        frame->right = std::move(eyes.right);
        return frame;
    }

    std::string describe() const override { return "stereo side by side: " + source_->describe(); }
    bool live() const override { return source_->live(); }
    cv::Size frameSize() const override { return check_.size(); }

private:
    void checkFrame(cv::Size size, const std::string& what) const {
        if (size.width % 2 != 0) throw CaptureError(what + " is " + sizeText(size) + ": a side-by-side frame needs an even width");
        check_(cv::Size(size.width / 2, size.height), "each eye of " + what + " (" + sizeText(size) + ")");
    }

    StereoInput input_;
    std::unique_ptr<CaptureSource> source_;
    EyeSizeCheck check_;
};

}  // namespace

StereoImages splitSideBySide(const cv::Mat& frame, const std::string& source) {
    if (frame.cols % 2 != 0) throw CaptureError(source + " is " + sizeText(frame.size()) + ": a side-by-side frame needs an even width");
    const int half = frame.cols / 2;
    return {frame(cv::Rect(0, 0, half, frame.rows)).clone(), frame(cv::Rect(half, 0, half, frame.rows)).clone()};
}

std::unique_ptr<CaptureSource> openStereoCapture(const StereoInput& input, const StereoCalibration& calibration,
                                                 const std::string& calibrationName) {
    EyeSizeCheck check(calibration, calibrationName);
    if (input.layout == StereoLayout::SideBySide) {
        if (!input.right.empty()) {
            throw CaptureError("a side-by-side input is one source ('" + input.left + "'); a right input ('" + input.right + "') cannot go with it");
        }
        if (isDemo(input.left)) throw CaptureError("the demo camera renders its stereo pair itself; it is not a side-by-side source");
        return std::make_unique<SideBySide>(input, openCapture(input.left), std::move(check));
    }
    if (input.right.empty()) {
        if (!isDemo(input.left)) {
            throw CaptureError("stereo input '" + input.left + "' needs a right input as well (or the side-by-side layout)");
        }
        if (input.left != "demo") {
            check(openCapture(input.left)->frameSize(), "the demo input '" + input.left + "'");
        }
        return openStereoDemoCamera(calibration);
    }
    std::unique_ptr<CaptureSource> left = openCapture(input.left);
    std::unique_ptr<CaptureSource> right = openCapture(input.right);
    return std::make_unique<TwoSources>(input, std::move(left), std::move(right), std::move(check));
}

}  // namespace phantom::track
