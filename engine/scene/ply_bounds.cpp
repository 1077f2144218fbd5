#include "engine/scene/ply_bounds.h"

#include "engine/scene/mesh.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace phantom::scene {
namespace {

struct Property {
    bool list = false;
    uint64_t countSize = 0;  // lists: the size of the count
    uint64_t size = 0;       // the scalar's, or a list item's, size
};

struct Element {
    std::string name;
    uint64_t count = 0;
    uint64_t minimumBinaryBytes = 0;  // per element: each scalar's size, each list's count
    uint64_t values = 0;              // per element: scalars, and lists (at least their count)
    std::vector<Property> properties;
};

struct NotANumber {
    std::string text;
};

// A damaged value as a message may show it: bytes outside printable ASCII as \xNN.
std::string printable(const std::string& text) {
    static const char digits[] = "0123456789abcdef";
    std::string shown;
    for (const char c : text.substr(0, 40)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            shown += c;
        } else {
            shown += {'\\', 'x', digits[byte >> 4], digits[byte & 15]};
        }
    }
    return shown;
}

// Walks the body value by value (lists by their counts) and throws when it ends before the last
// element: the importer fills a cut-off file's missing faces silently.
class BodyWalk {
public:
    BodyWalk(const std::string& body, bool ascii, bool bigEndian) : body_(body), ascii_(ascii), bigEndian_(bigEndian) {}

    // False when the body ends first.
    bool element(const Element& e) {
        for (const Property& p : e.properties) {
            uint64_t items = 1;
            if (p.list) {
                if (!count(p.countSize, items)) return false;
            }
            for (uint64_t i = 0; i < items; ++i) {
                if (!skip(p.size)) return false;
            }
        }
        return true;
    }

private:
    bool token(std::string* out) {
        while (offset_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[offset_]))) ++offset_;
        const size_t start = offset_;
        while (offset_ < body_.size() && !std::isspace(static_cast<unsigned char>(body_[offset_]))) ++offset_;
        if (out) out->assign(body_, start, offset_ - start);
        return offset_ > start;
    }
    bool skip(uint64_t size) {
        if (ascii_) {
            std::string text;
            if (!token(&text)) return false;
            // The importer throws on a value that is not a number and leaks the mesh it was
            // building (found by tests/fuzz): refused here instead.
            // The whole token must be the number: strtod stops at a NUL byte inside it (found by
            // tests/fuzz: "\0\x0e0.05" passed as the empty number before it).
            char* end = nullptr;
            std::strtod(text.c_str(), &end);
            if (end != text.c_str() + text.size()) throw NotANumber{text};
            return true;
        }
        if (body_.size() - offset_ < size) return false;
        offset_ += size;
        return true;
    }
    bool count(uint64_t size, uint64_t& items) {
        if (ascii_) {
            std::string text;
            if (!token(&text)) return false;
            if (text.find_first_not_of("0123456789") != std::string::npos) throw NotANumber{text};
            items = std::strtoull(text.c_str(), nullptr, 10);
            return true;
        }
        if (body_.size() - offset_ < size) return false;
        items = 0;
        for (uint64_t b = 0; b < size; ++b) {
            const auto byte = static_cast<unsigned char>(body_[offset_ + (bigEndian_ ? b : size - 1 - b)]);
            items = (items << 8) | byte;
        }
        offset_ += size;
        return true;
    }

    const std::string& body_;
    bool ascii_, bigEndian_;
    size_t offset_ = 0;
};

uint64_t typeSize(const std::string& type, const std::filesystem::path& path) {
    static const std::map<std::string, uint64_t> sizes = {
        {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2}, {"int16", 2},
        {"uint16", 2}, {"int", 4},   {"uint", 4},   {"int32", 4},   {"uint32", 4},  {"float", 4},  {"float32", 4},
        {"double", 8}, {"float64", 8}};
    const auto found = sizes.find(type);
    if (found == sizes.end()) throw MeshError("mesh '" + path.string() + "': PLY property type '" + type + "' is unknown");
    return found->second;
}

}  // namespace

void checkPlyCounts(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line.size() < 3) return;
    // The importer takes a file starting "ply", in any case, for a PLY file whatever follows on the
    // line, and then read a damaged header for over 10 s (found by tests/fuzz; "plY" was the second).
    const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
    if (lower(line[0]) != 'p' || lower(line[1]) != 'l' || lower(line[2]) != 'y') return;
    const std::string name = path.string();
    if (line != "ply" && line != "ply\r") {
        throw MeshError("mesh '" + name + "': its first line is '" + line.substr(0, 40) + "', not the 'ply' a PLY file starts with");
    }
    std::string format;
    std::vector<Element> elements;
    bool ended = false;
    for (int number = 2; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "end_header") {
            ended = true;
            break;
        }
        // The importer skips a header line it does not know, and then leaks the mesh it builds
        // from such a file (found by tests/fuzz): refused here instead.
        if (keyword != "format" && keyword != "element" && keyword != "property" && keyword != "comment" &&
            keyword != "obj_info" && !keyword.empty()) {
            throw MeshError("mesh '" + name + "': line " + std::to_string(number) + " of the PLY header starts with '" +
                            keyword + "', not format, element, property, comment, obj_info or end_header");
        }
        if (keyword == "format") {
            words >> format;
            if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
                throw MeshError("mesh '" + name + "': PLY format '" + format +
                                "' is not ascii, binary_little_endian or binary_big_endian");
            }
        } else if (keyword == "element") {
            Element element;
            std::string count;
            words >> element.name >> count;
            if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 12) {
                throw MeshError("mesh '" + name + "': PLY element '" + element.name + "' has count '" + count +
                                "', not a whole number up to " + std::to_string(kMaxPlyElementCount));
            }
            // The importer sizes an element's storage by its first declaration and writes a second
            // one's entries past it (a heap overflow found by tests/fuzz, seen by valgrind).
            for (const Element& earlier : elements) {
                if (earlier.name == element.name) {
                    throw MeshError("mesh '" + name + "': line " + std::to_string(number) + " declares PLY element '" + element.name +
                                    "' a second time");
                }
            }
            element.count = std::stoull(count);
            if (element.count > kMaxPlyElementCount) {
                throw MeshError("mesh '" + name + "': PLY element '" + element.name + "' declares " + count +
                                " entries, more than the " + std::to_string(kMaxPlyElementCount) + " a PLY file may hold");
            }
            elements.push_back(element);
        } else if (keyword == "property" && !elements.empty()) {
            std::string type;
            words >> type;
            Property property;
            if (type == "list") {
                std::string countType, itemType;
                words >> countType >> itemType;
                property.list = true;
                property.countSize = typeSize(countType, path);
                property.size = typeSize(itemType, path);
                elements.back().minimumBinaryBytes += property.countSize;
            } else {
                property.size = typeSize(type, path);
                elements.back().minimumBinaryBytes += property.size;
            }
            elements.back().properties.push_back(property);
            ++elements.back().values;
        }
    }
    if (!ended) throw MeshError("mesh '" + name + "': the PLY header has no end_header line");
    const std::streamoff headerEnd = in.tellg();
    in.seekg(0, std::ios::end);
    const auto remaining = static_cast<uint64_t>(in.tellg() - headerEnd);
    const bool ascii = format == "ascii";
    uint64_t needed = 0;
    for (const Element& e : elements) {
        const uint64_t perElement = ascii ? 2 * e.values : e.minimumBinaryBytes;
        needed += e.count * perElement;  // each term below 2^31 x 2^16: no overflow
        // An ASCII file may end without a final separator.
        if (needed > remaining + (ascii ? 1 : 0)) {
            throw MeshError("mesh '" + name + "': its PLY header declares " + std::to_string(e.count) + " " + e.name +
                            " entries, which need at least " + std::to_string(needed) + " bytes with those before them, but only " +
                            std::to_string(remaining) + " bytes follow the header (truncated, or a wrong count)");
        }
    }
    in.clear();
    in.seekg(headerEnd);
    const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BodyWalk walk(body, ascii, format == "binary_big_endian");
    for (const Element& e : elements) {
        if (e.properties.empty()) continue;
        for (uint64_t i = 0; i < e.count; ++i) {
            bool whole = false;
            try {
                whole = walk.element(e);
            } catch (const NotANumber& value) {
                throw MeshError("mesh '" + name + "': " + e.name + " " + std::to_string(i) + " holds '" + printable(value.text) +
                                "', not a number");
            }
            if (!whole) {
                throw MeshError("mesh '" + name + "' ends inside " + e.name + " " + std::to_string(i) + " of " +
                                std::to_string(e.count) + " (truncated)");
            }
        }
    }
}

}  // namespace phantom::scene
