// The evaluation's figures: each mark read back from the SVG sits where its value says, on the
// axis all panels share.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "svg_plot.h"

namespace fa {
namespace {

double attribute(const std::string& element, const std::string& name) {
    std::smatch m;
    const std::regex re(" " + name + "=\"([-0-9.]+)\"");
    if (!std::regex_search(element, m, re)) ADD_FAILURE() << "no " << name << " in " << element;
    return std::stod(m[1]);
}

std::vector<std::string> elements(const std::string& svg, const std::string& start) {
    std::vector<std::string> out;
    for (size_t at = svg.find(start); at != std::string::npos; at = svg.find(start, at + 1))
        out.push_back(svg.substr(at, svg.find('>', at) - at));
    return out;
}

TEST(SvgPlot, BoxesSitWhereTheirQuartilesSay) {
    BoxFigure f;
    f.title = "t & <co>";  // escaped, so the file stays well formed
    f.valueLabel = "cm";
    f.scale = 100.0;
    f.series = {{"Uniform", "#e07b39"}, {"Fitted", "#3b7dd8"}};
    for (int p = 0; p < 2; ++p) {
        BoxPanel panel;
        panel.title = p ? "male" : "female";
        panel.categories = {"SA", "N_SA", "W_SA"};
        panel.boxes.resize(2);
        for (int s = 0; s < 2; ++s)
            for (int c = 0; c < 3; ++c) {
                std::vector<double> v;
                for (int i = 0; i < 41; ++i) v.push_back(0.01 * (1 + s + 2 * c + p) + 0.001 * i);  // metres
                v.push_back(0.5);  // an outlier
                panel.boxes[s].push_back(describe(v));
            }
        f.panels.push_back(panel);
    }
    const std::string svg = boxFigureSvg(f);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("t &amp; &lt;co&gt;"), std::string::npos);
    EXPECT_EQ(svg.find("<co>"), std::string::npos);
    const ValueAxis axis = boxFigureAxis(f);
    EXPECT_LE(axis.low, 0.0);
    EXPECT_GE(axis.high, 50.0);  // the outlier, in centimetres
    const std::vector<std::string> boxes = elements(svg, "<rect class=\"box\"");
    const std::vector<std::string> medians = elements(svg, "<line class=\"median\"");
    ASSERT_EQ(boxes.size(), 12u);
    ASSERT_EQ(medians.size(), 12u);
    const double tolerance = (axis.high - axis.low) / 300.0 * 0.01;  // a hundredth of a pixel
    for (size_t k = 0; k < boxes.size(); ++k) {
        const int p = int(attribute(boxes[k], "data-panel")), s = int(attribute(boxes[k], "data-series"));
        const std::string category = boxes[k].substr(boxes[k].find("data-category=\"") + 15);
        const int c = category.rfind("SA\"", 0) == 0 ? 0 : category.rfind("N_SA", 0) == 0 ? 1 : 2;
        const Statistics& st = f.panels[p].boxes[s][c];
        const double y = attribute(boxes[k], "y"), h = attribute(boxes[k], "height");
        EXPECT_NEAR(axis.valueAt(y), st.q3 * 100.0, tolerance);
        EXPECT_NEAR(axis.valueAt(y + h), st.q1 * 100.0, tolerance);
        EXPECT_NEAR(axis.valueAt(attribute(medians[k], "y1")), st.median * 100.0, tolerance);
    }
    EXPECT_EQ(elements(svg, "<circle class=\"outlier\"").size(), 12u);
}

TEST(SvgPlot, LinesPassThroughTheirPointsInEveryPanel) {
    LineFigure f;
    f.title = "knee";
    f.xLabel = "s";
    f.yLabel = "deg";
    f.columns = 2;
    f.series = {{"SA", "green"}, {"truth", "black", true}};
    for (int p = 0; p < 4; ++p) {
        LinePanel panel;
        panel.title = "panel";
        LineData line;
        line.series = p % 2;
        for (int i = 0; i <= 100; ++i) {
            line.x.push_back(0.1 * i);
            line.y.push_back(130 + 40 * std::sin(0.1 * i + p));
        }
        panel.lines.push_back(line);
        f.panels.push_back(panel);
    }
    const std::string svg = lineFigureSvg(f);
    const std::vector<std::string> lines = elements(svg, "<polyline class=\"line\"");
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_NE(lines[1].find("stroke-dasharray"), std::string::npos);
    EXPECT_EQ(lines[0].find("stroke-dasharray"), std::string::npos);
    const ValueAxis first = lineFigureAxis(f);
    for (size_t p = 0; p < lines.size(); ++p) {
        ValueAxis axis = first;
        const double down = double(p / 2) * lineFigureRowHeight();
        axis.top += down;
        axis.bottom += down;
        const std::string points = lines[p].substr(lines[p].find("points=\"") + 8);
        std::istringstream in(points);
        std::string pair;
        int i = 0;
        while (in >> pair && pair != "\"/") {
            const double y = std::stod(pair.substr(pair.find(',') + 1));
            ASSERT_LT(i, 101);
            EXPECT_NEAR(axis.valueAt(y), f.panels[p].lines[0].y[i], (axis.high - axis.low) / 300.0 * 0.01);
            ++i;
        }
        EXPECT_EQ(i, 101);
    }
}

}  // namespace
}  // namespace fa
