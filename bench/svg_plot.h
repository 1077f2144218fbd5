// A small line plot as SVG (log axes where asked): enough for the study's figures in docs/,
// without a plotting dependency.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace phantom::bench {

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points;
};

std::string linePlot(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                     const std::vector<Series>& series, bool logX, bool logY);

}  // namespace phantom::bench
