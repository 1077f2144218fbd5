// The shape an OpenCV FileStorage calibration may have, checked before OpenCV parses it.
//
// OpenCV's YAML and XML parsers loop forever or read out of bounds on some damaged files (found by
// tests/fuzz: a "----e" line under a nested map hangs FileStorage::open). Calibration files are
// small and regular: a map of scalars and opencv-matrix maps, one level deep. Only text of that
// shape reaches OpenCV:
//   YAML: an optional %YAML directive, "---"/"..." markers, comments, "key: value" lines (a plain
//     token, a double-quoted string, !!opencv-matrix, or a [ flow ] of numbers that may span lines),
//     and "key:" opening one indented map of such lines;
//   XML: an optional <?xml ...?> declaration, comments, and <opencv_storage> holding elements (with
//     at most a type_id attribute) at most two deep, text only in leaves, no entities;
//   JSON (text starting with '{'): an object of scalars and objects of scalars and number arrays.
#pragma once

#include <string>

namespace phantom::track {

// Throws CalibrationError("<where>: <the problem>") when `text` does not have the shape above.
// `where` names the file, e.g. "calibration 'left.yml'".
void checkStorageShape(const std::string& text, const std::string& where);

}  // namespace phantom::track
