#include "bench/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace phantom::bench {

std::string linePlot(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                     const std::vector<Series>& series, bool logX, bool logY) {
    const double width = 640, height = 400, left = 70, right = 160, top = 40, bottom = 50;
    auto tx = [&](double x) { return logX ? std::log10(x) : x; };
    auto ty = [&](double y) { return logY ? std::log10(y) : y; };
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Series& s : series) {
        for (auto [x, y] : s.points) {
            if ((logX && x <= 0) || (logY && y <= 0)) continue;
            x0 = std::min(x0, tx(x));
            x1 = std::max(x1, tx(x));
            y0 = std::min(y0, ty(y));
            y1 = std::max(y1, ty(y));
        }
    }
    if (logY) {
        y0 = std::floor(y0);
        y1 = std::ceil(y1);
    }
    if (x1 <= x0) x1 = x0 + 1;
    if (y1 <= y0) y1 = y0 + 1;
    auto px = [&](double x) { return left + (tx(x) - x0) / (x1 - x0) * (width - left - right); };
    auto py = [&](double y) { return height - bottom - (ty(y) - y0) / (y1 - y0) * (height - top - bottom); };
    const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << title << "</text>\n";
    svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << width - left - right << "\" height=\""
        << height - top - bottom << "\" fill=\"none\" stroke=\"black\"/>\n";
    if (logY) {
        for (double e = y0; e <= y1 + 1e-9; e += 1) {
            const double y = height - bottom - (e - y0) / (y1 - y0) * (height - top - bottom);
            svg << "<line x1=\"" << left << "\" x2=\"" << width - right << "\" y1=\"" << y << "\" y2=\"" << y
                << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e"
                << static_cast<int>(e) << "</text>\n";
        }
    }
    for (const Series& s : series) {
        for (auto [x, y] : s.points) {
            (void)y;
            svg << "<text x=\"" << px(x) << "\" y=\"" << height - bottom + 16 << "\" text-anchor=\"middle\">" << x << "</text>\n";
        }
        break;
    }
    svg << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << height - 10 << "\" text-anchor=\"middle\">" << xLabel
        << "</text>\n<text transform=\"rotate(-90)\" x=\"" << -(top + height - bottom) / 2 << "\" y=\"16\" text-anchor=\"middle\">"
        << yLabel << "</text>\n";
    for (size_t i = 0; i < series.size(); ++i) {
        const char* color = colors[i % 6];
        svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" points=\"";
        for (auto [x, y] : series[i].points) {
            if ((logX && x <= 0) || (logY && y <= 0)) continue;
            svg << px(x) << "," << py(y) << " ";
        }
        svg << "\"/>\n<text x=\"" << width - right + 10 << "\" y=\"" << top + 16 + 18 * static_cast<double>(i) << "\" fill=\""
            << color << "\">" << series[i].name << "</text>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace phantom::bench
