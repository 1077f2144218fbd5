#include "engine/track/storage_shape.h"

#include "engine/track/calibration.h"

#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>

namespace phantom::track {
namespace {

const std::regex kNumber(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|[-+]?\.(inf|Inf|INF|nan|NaN|NAN))");
const std::regex kName(R"([A-Za-z_][A-Za-z0-9_]*)");
const std::regex kPlainScalar(R"([A-Za-z0-9_.+\-]+)");
const std::regex kQuoted(R"("[^"\\]*")");

[[noreturn]] void refuse(const std::string& where, const std::string& problem) { throw CalibrationError(where + ": " + problem); }

std::string trimmed(const std::string& text) {
    const auto begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string::npos) return {};
    return text.substr(begin, text.find_last_not_of(" \t\r\n") - begin + 1);
}

// Numbers separated by commas and spaces; returns whether the flow ended with ']'.
bool checkFlowNumbers(const std::string& text, const std::string& where, int line) {
    std::string rest = text;
    bool closed = false;
    const auto close = rest.find(']');
    if (close != std::string::npos) {
        if (!trimmed(rest.substr(close + 1)).empty()) refuse(where, "line " + std::to_string(line) + " has text after the ']'");
        rest = rest.substr(0, close);
        closed = true;
    }
    std::stringstream items(rest);
    std::string item;
    while (std::getline(items, item, ',')) {
        const std::string value = trimmed(item);
        if (value.empty()) continue;
        if (!std::regex_match(value, kNumber)) refuse(where, "line " + std::to_string(line) + " holds '" + value + "' in a list, not a number");
    }
    return closed;
}

void checkYaml(const std::string& text, const std::string& where) {
    std::stringstream lines(text);
    std::string raw;
    int line = 0;
    bool inFlow = false;
    bool mapOpen = false;  // the previous key opened an indented map (a matrix, or a ROS-style map)
    int mapIndent = -1;    // the indent of that map's keys, once its first key is seen
    while (std::getline(lines, raw)) {
        ++line;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        const std::string content = trimmed(raw);
        if (inFlow) {
            inFlow = !checkFlowNumbers(content, where, line);
            continue;
        }
        if (content.empty() || content[0] == '#') continue;
        if (line == 1 && (content == "%YAML:1.0" || content == "%YAML 1.0")) continue;
        if ((content == "---" || content == "...") && raw.rfind(content, 0) == 0) continue;
        const auto indent = static_cast<int>(raw.find_first_not_of(' '));
        const auto colon = content.find(':');
        if (colon == std::string::npos || !std::regex_match(content.substr(0, colon), kName)) {
            refuse(where, "line " + std::to_string(line) + " is not 'key: value' (a calibration is a map of keys)");
        }
        if (indent > 0) {
            if (!mapOpen || (mapIndent >= 0 && indent != mapIndent)) {
                refuse(where, "line " + std::to_string(line) + " is indented where no map is open");
            }
            mapIndent = indent;
        } else {
            mapOpen = false;
            mapIndent = -1;
        }
        const std::string value = trimmed(content.substr(colon + 1));
        if (colon + 1 < content.size() && content[colon + 1] != ' ') {
            refuse(where, "line " + std::to_string(line) + " has no space after its key's ':'");
        }
        if (value.empty() || value == "!!opencv-matrix") {
            if (indent > 0) refuse(where, "line " + std::to_string(line) + " opens a map inside a map (calibrations are one level deep)");
            mapOpen = true;
            continue;
        }
        if (value[0] == '[') {
            inFlow = !checkFlowNumbers(value.substr(1), where, line);
            continue;
        }
        if (!std::regex_match(value, kQuoted) && !std::regex_match(value, kPlainScalar)) {
            refuse(where, "line " + std::to_string(line) + " has the value '" + value + "', not a number, a word or a \"string\"");
        }
    }
    if (inFlow) refuse(where, "a [ list ] is not closed by the end of the file");
}

void checkXml(const std::string& text, const std::string& where) {
    std::vector<std::string> open;
    bool rootSeen = false;
    size_t at = 0;
    const auto fail = [&](const std::string& problem) { refuse(where, "at byte " + std::to_string(at) + ", " + problem); };
    while (at < text.size()) {
        const auto tag = text.find('<', at);
        const std::string between = text.substr(at, (tag == std::string::npos ? text.size() : tag) - at);
        if (between.find('&') != std::string::npos || between.find('>') != std::string::npos) fail("the text holds '&' or '>'");
        if (!trimmed(between).empty() && open.size() < 2) fail("there is text outside a leaf element");
        if (tag == std::string::npos) break;
        at = tag;
        if (text.compare(at, 4, "<!--") == 0) {
            const auto end = text.find("-->", at + 4);
            if (end == std::string::npos) fail("a comment is not closed");
            at = end + 3;
            continue;
        }
        const auto close = text.find('>', at);
        if (close == std::string::npos) fail("a tag is not closed");
        const std::string inside = text.substr(at + 1, close - at - 1);
        if (inside.find('<') != std::string::npos) fail("a tag holds '<'");
        if (at == text.find_first_not_of(" \t\r\n") && inside.rfind("?xml ", 0) == 0 && inside.back() == '?') {
            at = close + 1;
            continue;
        }
        static const std::regex start(R"(([A-Za-z_][A-Za-z0-9_]*)( type_id="[A-Za-z0-9_-]+")?)");
        static const std::regex end(R"(/([A-Za-z_][A-Za-z0-9_]*))");
        std::smatch match;
        if (std::regex_match(inside, match, end)) {
            if (open.empty() || open.back() != match[1].str()) fail("</" + match[1].str() + "> closes no open element of that name");
            open.pop_back();
        } else if (std::regex_match(inside, match, start)) {
            if (rootSeen && open.empty()) fail("there is an element after </opencv_storage>");
            if (open.empty() && match[1].str() != "opencv_storage") fail("the root element is <" + match[1].str() + ">, not <opencv_storage>");
            if (open.size() == 3) fail("elements nest deeper than a calibration's (opencv_storage, a matrix, its fields)");
            open.push_back(match[1].str());
            rootSeen = true;
        } else {
            fail("<" + inside.substr(0, 40) + "> is not a start or end tag of a calibration");
        }
        at = close + 1;
    }
    if (!rootSeen) refuse(where, "there is no <opencv_storage> element");
    if (!open.empty()) refuse(where, "<" + open.back() + "> is not closed by the end of the file");
}

void checkJsonValue(const nlohmann::json& value, const std::string& where, const std::string& key, int depth) {
    if (value.is_number() || value.is_string() || value.is_boolean()) return;
    if (value.is_array() && depth == 2) {
        for (const auto& item : value) {
            if (!item.is_number()) refuse(where, "'" + key + "' holds a list with an item that is not a number");
        }
        return;
    }
    if (value.is_object() && depth == 1) {
        for (const auto& [name, item] : value.items()) checkJsonValue(item, where, key + "." + name, depth + 1);
        return;
    }
    refuse(where, "'" + key + "' is not a number, a string, a matrix object or a list of numbers");
}

void checkJson(const std::string& text, const std::string& where) {
    const auto json = nlohmann::json::parse(text, nullptr, false);
    if (json.is_discarded()) refuse(where, "is not valid JSON");
    if (!json.is_object()) refuse(where, "is not a JSON object");
    for (const auto& [name, item] : json.items()) checkJsonValue(item, where, name, 1);
}

}  // namespace

void checkStorageShape(const std::string& text, const std::string& where) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) refuse(where, "is empty");
    if (text[first] == '{') return checkJson(text, where);
    if (text[first] == '<') return checkXml(text, where);
    checkYaml(text, where);
}

}  // namespace phantom::track
