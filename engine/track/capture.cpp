#include "engine/track/capture.h"

#include "engine/track/demo_camera.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <thread>

namespace phantom::track {

CaptureSource::~CaptureSource() = default;

namespace {

namespace fs = std::filesystem;

std::string sizeText(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

CapturedFrame stamped(cv::Mat image, uint64_t sequence) {
    return CapturedFrame{std::move(image), sequence, std::chrono::steady_clock::now(), {}};
}

CapturedFrame missingFrame(cv::Size size, uint64_t sequence, std::string why) {
    return CapturedFrame{cv::Mat::zeros(size, CV_8UC3), sequence, std::chrono::steady_clock::now(), std::move(why)};
}

// How long a camera that delivers nothing is waited for before each missing frame: a frame period.
constexpr auto kCameraRetry = std::chrono::milliseconds(33);

// Cameras and videos may deliver grey or BGRA frames; every consumer gets BGR.
cv::Mat asBgr(const cv::Mat& image) {
    if (image.channels() == 3) return image;
    cv::Mat bgr;
    cv::cvtColor(image, bgr, image.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
    return bgr;
}

cv::Mat readImage(const std::string& path, const std::string& spec) {
    if (!fs::exists(path)) throw CaptureError(spec + ": no such file '" + path + "'");
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (image.empty()) throw CaptureError(spec + ": '" + path + "' is not a readable image");
    return image;
}

class StillImage final : public CaptureSource {
public:
    explicit StillImage(const std::string& path) : path_(path), image_(readImage(path, "image input")) {}
    std::optional<CapturedFrame> read() override { return stamped(image_.clone(), next_++); }
    std::string describe() const override { return "image " + path_ + " (" + sizeText(frameSize()) + ")"; }
    bool live() const override { return false; }
    cv::Size frameSize() const override { return image_.size(); }

private:
    std::string path_;
    cv::Mat image_;
    uint64_t next_ = 0;
};

// A pattern with one printf integer field, %d or %0Nd.
struct SequencePattern {
    std::string prefix, suffix;
    int width = 0;
    bool zeroPadded = false;

    std::string path(uint64_t index) const {
        std::string digits = std::to_string(index);
        if (digits.size() < static_cast<size_t>(width)) digits.insert(0, static_cast<size_t>(width) - digits.size(), zeroPadded ? '0' : ' ');
        return prefix + digits + suffix;
    }

    // The highest index of a file in the pattern's directory that matches it, if any.
    std::optional<uint64_t> lastIndex() const {
        const fs::path stem(prefix);
        const fs::path directory = stem.has_filename() ? stem.parent_path() : stem;
        const std::string head = stem.has_filename() ? stem.filename().string() : "";
        std::error_code error;
        std::optional<uint64_t> last;
        for (const fs::directory_entry& entry : fs::directory_iterator(directory.empty() ? "." : directory, error)) {
            const std::string name = entry.path().filename().string();
            if (name.size() <= head.size() + suffix.size() || name.rfind(head, 0) != 0 ||
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
                continue;
            }
            const std::string digits = name.substr(head.size(), name.size() - head.size() - suffix.size());
            if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
            const uint64_t index = std::stoull(digits);
            if (path(index) == (directory / name).string() || path(index) == name) last = std::max(last.value_or(0), index);
        }
        return last;
    }
};

bool allDigits(const std::string& text) {
    return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::optional<SequencePattern> parsePattern(const std::string& spec) {
    const size_t percent = spec.find('%');
    if (percent == std::string::npos) return std::nullopt;
    const size_t d = spec.find('d', percent);
    const std::string flags = d == std::string::npos ? "" : spec.substr(percent + 1, d - percent - 1);
    if (d == std::string::npos || (!flags.empty() && !allDigits(flags)) || flags.size() > 2 || spec.find('%', percent + 1) != std::string::npos) {
        throw CaptureError(spec + ": an image-sequence pattern needs exactly one %d field (%d or %0Nd, e.g. img_%04d.png)");
    }
    SequencePattern pattern;
    pattern.prefix = spec.substr(0, percent);
    pattern.suffix = spec.substr(d + 1);
    pattern.zeroPadded = !flags.empty() && flags[0] == '0';
    pattern.width = flags.empty() ? 0 : std::stoi(flags);
    return pattern;
}

class ImageSequence final : public CaptureSource {
public:
    ImageSequence(const std::string& spec, SequencePattern pattern) : spec_(spec), pattern_(std::move(pattern)) {
        if (fs::exists(pattern_.path(0))) {
            first_ = 0;
        } else if (fs::exists(pattern_.path(1))) {
            first_ = 1;
        } else {
            throw CaptureError(spec + ": no file matches the pattern (tried '" + pattern_.path(0) + "' and '" + pattern_.path(1) + "')");
        }
        pending_ = readImage(pattern_.path(first_), spec_);
        size_ = pending_.size();
        last_ = pattern_.lastIndex().value_or(first_);
    }

    std::optional<CapturedFrame> read() override {
        const uint64_t index = first_ + next_;
        cv::Mat image;
        if (next_ == 0) {
            image = std::move(pending_);
        } else {
            const std::string path = pattern_.path(index);
            if (!fs::exists(path)) {
                if (index >= last_) return std::nullopt;
                return missingFrame(size_, next_++, "'" + path + "' is missing (the sequence goes on to index " + std::to_string(last_) + ")");
            }
            last_ = std::max(last_, index);
            image = readImage(path, spec_);
            if (image.size() != size_) {
                throw CaptureError(spec_ + ": '" + path + "' is " + sizeText(image.size()) + " but the sequence began at " + sizeText(size_));
            }
        }
        return stamped(std::move(image), next_++);
    }

    std::string describe() const override {
        return "image sequence " + spec_ + " from index " + std::to_string(first_) + " (" + sizeText(size_) + ")";
    }
    bool live() const override { return false; }
    cv::Size frameSize() const override { return size_; }

private:
    std::string spec_;
    SequencePattern pattern_;
    uint64_t first_ = 0;
    uint64_t last_ = 0;  // the highest index found on opening, or read since
    uint64_t next_ = 0;
    cv::Mat pending_;
    cv::Size size_;
};

// A video file or a camera: the first frame is read on opening, so that an empty video or a
// camera that opens but delivers nothing fails there, and the frame size is known.
class VideoStream final : public CaptureSource {
public:
    VideoStream(std::string name, cv::VideoCapture capture, std::optional<int> cameraIndex)
        : name_(std::move(name)), capture_(std::move(capture)), camera_(cameraIndex.has_value()), cameraIndex_(cameraIndex.value_or(0)) {
        cv::Mat first;
        if (!capture_.read(first) || first.empty()) {
            throw CaptureError(name_ + (camera_ ? ": the camera opened but delivered no frame" : ": the video has no frame that can be read"));
        }
        pending_ = asBgr(first);
        size_ = pending_.size();
        const double counted = camera_ ? 0.0 : capture_.get(cv::CAP_PROP_FRAME_COUNT);
        headerFrames_ = counted > 0 && counted < 1e9 ? static_cast<uint64_t>(counted) : 0;
    }

    std::optional<CapturedFrame> read() override {
        cv::Mat image;
        if (next_ == 0) {
            image = std::move(pending_);
        } else {
            cv::Mat raw;
            if (!readRaw(raw)) {
                if (camera_) return missingCameraFrame();
                if (next_ < headerFrames_) {
                    const uint64_t frame = next_++;
                    return missingFrame(size_, frame, "the video has no readable frame " + std::to_string(frame) + " of the " +
                                                          std::to_string(headerFrames_) + " its header counts (the file is cut short)");
                }
                return std::nullopt;
            }
            image = asBgr(raw);
            if (image.size() != size_) {
                throw CaptureError(name_ + ": frame " + std::to_string(next_) + " is " + sizeText(image.size()) + " but the stream began at " + sizeText(size_));
            }
        }
        return stamped(std::move(image), next_++);
    }

    std::string describe() const override { return (camera_ ? "camera " : "video ") + name_ + " (" + sizeText(size_) + ")"; }
    bool live() const override { return camera_; }
    cv::Size frameSize() const override { return size_; }

private:
    // A file cut short stays cut: once a read fails, the rest are missing without trying the decoder.
    bool readRaw(cv::Mat& raw) {
        if (!camera_ && cut_) return false;
        const bool read = capture_.isOpened() && capture_.read(raw) && !raw.empty();
        if (!read && !camera_) cut_ = true;
        return read;
    }

    // A camera that delivers nothing has stalled or gone (unplugged: its device node disappears).
    // It is closed, and reopened once its node is back; meanwhile each read waits a frame period.
    CapturedFrame missingCameraFrame() {
        const std::string device = "/dev/video" + std::to_string(cameraIndex_);
        std::string why = "the camera stopped delivering frames";
        capture_.release();
        std::this_thread::sleep_for(kCameraRetry);
        if (!fs::exists(device)) {
            why = device + " is gone (the camera was unplugged)";
        } else if (!capture_.open(cameraIndex_, cv::CAP_V4L2)) {
            why = device + " is back but cannot be opened (V4L2)";
        }
        return missingFrame(size_, next_++, why);
    }

    std::string name_;
    cv::VideoCapture capture_;
    bool camera_;
    int cameraIndex_ = 0;
    uint64_t headerFrames_ = 0;  // the frame count the file's header gives; 0 when it gives none
    bool cut_ = false;
    uint64_t next_ = 0;
    cv::Mat pending_;
    cv::Size size_;
};

std::optional<int> parseInteger(const std::string& text) {
    if (!allDigits(text) || text.size() > 6) return std::nullopt;
    return std::stoi(text);
}

std::unique_ptr<CaptureSource> openCamera(const std::string& spec) {
    const std::optional<int> index = parseInteger(spec.substr(4));
    if (!index) throw CaptureError(spec + ": a camera is cam:N with N a camera index (cam:0 is /dev/video0)");
    const std::string device = "/dev/video" + std::to_string(*index);
    if (!fs::exists(device)) throw CaptureError(spec + ": no camera (" + device + " does not exist)");
    cv::VideoCapture capture(*index, cv::CAP_V4L2);
    if (!capture.isOpened()) throw CaptureError(spec + ": no camera could be opened at " + device + " (V4L2)");
    return std::make_unique<VideoStream>(spec, std::move(capture), *index);
}

std::unique_ptr<CaptureSource> openDemo(const std::string& spec) {
    if (spec == "demo") return openDemoCamera(cv::Size(640, 480));
    const std::string size = spec.substr(5);
    const size_t x = size.find('x');
    const std::optional<int> width = parseInteger(size.substr(0, x)), height = x == std::string::npos ? std::nullopt : parseInteger(size.substr(x + 1));
    if (!width || !height) throw CaptureError(spec + ": the demo camera is 'demo' or 'demo:WxH' (for example demo:1280x720)");
    return openDemoCamera(cv::Size(*width, *height));
}

bool isImageFile(const std::string& path) {
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    static const char* const kImageExtensions[] = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp", ".pgm", ".ppm", ".pnm", ".exr", ".hdr"};
    return std::any_of(std::begin(kImageExtensions), std::end(kImageExtensions), [&](const char* e) { return extension == e; });
}

}  // namespace

std::unique_ptr<CaptureSource> openCapture(const std::string& spec) {
    if (spec.empty()) throw CaptureError("the capture input is empty (an image, a pattern like frames/%04d.png, a video, cam:N or demo)");
    if (spec == "demo" || spec.rfind("demo:", 0) == 0) return openDemo(spec);
    if (spec.rfind("cam:", 0) == 0) return openCamera(spec);
    if (std::optional<SequencePattern> pattern = parsePattern(spec)) return std::make_unique<ImageSequence>(spec, std::move(*pattern));
    if (isImageFile(spec)) return std::make_unique<StillImage>(spec);
    if (!fs::exists(spec)) throw CaptureError(spec + ": no such file");
    cv::VideoCapture capture(spec, cv::CAP_ANY);
    if (!capture.isOpened()) throw CaptureError(spec + ": cannot be opened as a video (OpenCV VideoCapture)");
    return std::make_unique<VideoStream>(spec, std::move(capture), std::nullopt);
}

}  // namespace phantom::track
