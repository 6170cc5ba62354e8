#pragma once
// Figures for the accuracy evaluation as SVG, the kind a researcher puts in a paper: grouped
// boxplots (the seed paper's Figs. 12 and 15) and time plots (Fig. 13). Every panel of a
// figure shares one value axis, so panels compare at a glance. The SVG marks what it draws
// with classes and data attributes (`class="box" data-series=… data-category=…`), which the
// tests read back to check each mark sits where its value says.
#include <string>
#include <vector>

#include "accuracy_evaluation.h"

namespace fa {

struct PlotSeries {
    std::string label;   // legend text
    std::string colour;  // CSS colour
    bool dashed = false; // line plots only
};

// Boxes in groups: one group per category, one box per series.
struct BoxPanel {
    std::string title;
    std::vector<std::string> categories;
    std::vector<std::vector<Statistics>> boxes;  // [series][category]
};

struct BoxFigure {
    std::string title, valueLabel;
    double scale = 1.0;  // values are drawn times this (metres -> centimetres: 100)
    std::vector<PlotSeries> series;
    std::vector<BoxPanel> panels;
};

struct LineData {
    int series = 0;  // index into LineFigure::series
    std::vector<double> x, y;
};

struct LinePanel {
    std::string title;
    std::vector<LineData> lines;
};

struct LineFigure {
    std::string title, xLabel, yLabel;
    int columns = 0;  // panels per row; 0: all in one row
    std::vector<PlotSeries> series;
    std::vector<LinePanel> panels;
};

std::string boxFigureSvg(const BoxFigure& figure);
std::string lineFigureSvg(const LineFigure& figure);

// The value a vertical pixel position stands for on the panels' shared axis: what the tests
// use to read a mark back. The figure's layout is fixed by its contents.
struct ValueAxis {
    double low = 0, high = 1;     // values at the bottom and the top of a panel
    double top = 0, bottom = 1;   // pixel rows of those
    double valueAt(double y) const { return low + (bottom - y) / (bottom - top) * (high - low); }
    double yOf(double value) const { return bottom - (value - low) / (high - low) * (bottom - top); }
};
ValueAxis boxFigureAxis(const BoxFigure& figure);
// The first row's axis; row r lies lineFigureRowHeight() * r pixels lower.
ValueAxis lineFigureAxis(const LineFigure& figure);
double lineFigureRowHeight();

}  // namespace fa
