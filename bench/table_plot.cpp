// Plots a markdown table that a bench wrote into docs/bench/ as an SVG line plot, so the tables
// and their figures come from the same run:
//   phantom_table_plot TABLE.md OUT.svg --section TEXT --x COLUMN --y COLUMN [--y ...]
//                      [--series-by COLUMN] [--title T] [--logx] [--logy]
// The table is the first one after the "## " heading containing TEXT; rows whose x or y is not a
// number (a reference row, for example) are left out.
#include "bench/svg_plot.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace {

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) {
        const size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
        out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return out;
}

std::optional<double> number(const std::string& text) {
    try {
        size_t used = 0;
        const double value = std::stod(text, &used);
        return used > 0 ? std::optional<double>(value) : std::nullopt;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Plots a markdown table of docs/bench/ as SVG.", "phantom_table_plot"};
    std::string input, output, section, xColumn, seriesBy, title;
    std::vector<std::string> yColumns;
    bool logX = false, logY = false;
    app.add_option("TABLE", input, "the markdown file")->required();
    app.add_option("OUT", output, "the SVG to write")->required();
    app.add_option("--section", section, "text of the heading above the table")->required();
    app.add_option("--x", xColumn, "the x column")->required();
    app.add_option("--y", yColumns, "y columns (one series each)")->required();
    app.add_option("--series-by", seriesBy, "split the rows into series by this column");
    app.add_option("--title", title, "plot title");
    app.add_flag("--logx", logX, "logarithmic x");
    app.add_flag("--logy", logY, "logarithmic y");
    CLI11_PARSE(app, argc, argv);
    try {
        std::ifstream in(input);
        if (!in) throw std::runtime_error("cannot read '" + input + "'");
        std::vector<std::string> header;
        std::vector<std::vector<std::string>> rows;
        bool inSection = false;
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("## ", 0) == 0) {
                if (!header.empty()) break;
                inSection = line.find(section) != std::string::npos;
            } else if (inSection && line.rfind("|", 0) == 0) {
                if (header.empty()) {
                    header = cells(line);
                } else if (line.rfind("|---", 0) != 0) {
                    rows.push_back(cells(line));
                }
            } else if (!header.empty()) {
                break;
            }
        }
        if (header.empty()) throw std::runtime_error("'" + input + "' has no table under a heading with '" + section + "'");
        auto column = [&](const std::string& name) {
            for (size_t i = 0; i < header.size(); ++i) {
                if (header[i] == name) return i;
            }
            throw std::runtime_error("'" + input + "': the table has no column '" + name + "'");
        };
        const size_t x = column(xColumn);
        std::map<std::string, phantom::bench::Series> series;
        for (const std::string& y : yColumns) {
            const size_t yi = column(y);
            const bool split = !seriesBy.empty();
            const size_t by = split ? column(seriesBy) : 0;
            for (const std::vector<std::string>& row : rows) {
                const std::optional<double> xv = number(row.at(x)), yv = number(row.at(yi));
                if (!xv || !yv) continue;
                const std::string name =
                    (yColumns.size() > 1 || !split ? y : "") + (split ? (yColumns.size() > 1 ? ", " : "") + row.at(by) : "");
                series[name].name = name;
                series[name].points.emplace_back(*xv, *yv);
            }
        }
        std::vector<phantom::bench::Series> list;
        for (auto& [name, s] : series) list.push_back(std::move(s));
        std::ofstream(output) << phantom::bench::linePlot(title.empty() ? section : title, xColumn,
                                                          yColumns.size() == 1 ? yColumns[0] : "", list, logX, logY);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "phantom_table_plot: %s\n", e.what());
        return 1;
    }
}
