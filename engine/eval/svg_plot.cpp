#include "svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "text.h"

namespace fa {

namespace {

// Layout, in SVG pixels.
constexpr double kPanelWidth = 520, kPanelHeight = 300;
constexpr double kLeft = 70, kTop = 60, kGap = 40, kBottomMargin = 84, kRight = 20;

// A "nice" step (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
double niceStep(double span, int count) {
    const double raw = span / count;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * power) return m * power;
    return 10.0 * power;
}

ValueAxis axisFor(double low, double high) {
    if (!(high > low)) high = low + 1.0;
    const double step = niceStep(high - low, 6);
    ValueAxis a;
    a.low = std::floor(low / step) * step;
    a.high = std::ceil(high / step) * step;
    a.top = kTop;
    a.bottom = kTop + kPanelHeight;
    return a;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string num(double v) { return formatText("%.2f", v); }

std::string header(double width, double height, const std::string& title) {
    return formatText("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                      "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"13\">\n",
                      width, height, width, height) +
           formatText("<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", width, height) +
           "<text x=\"" + num(width / 2) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"17\">" + escape(title) +
           "</text>\n";
}

// Frame, grid and value ticks of a panel whose left edge is `x0`.
std::string panelFrame(double x0, const ValueAxis& axis, const std::string& title, const std::string& valueLabel,
                       bool labelAxis) {
    std::string out;
    const double step = niceStep(axis.high - axis.low, 6);
    for (double v = axis.low; v <= axis.high + step * 1e-6; v += step) {
        const double y = axis.yOf(v);
        out += "<line x1=\"" + num(x0) + "\" x2=\"" + num(x0 + kPanelWidth) + "\" y1=\"" + num(y) + "\" y2=\"" +
               num(y) + "\" stroke=\"#e4e4e4\"/>\n";
        out += "<text x=\"" + num(x0 - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\">" +
               formatText("%g", std::abs(v) < step * 1e-6 ? 0.0 : v) + "</text>\n";
    }
    out += "<rect x=\"" + num(x0) + "\" y=\"" + num(axis.top) + "\" width=\"" + num(kPanelWidth) + "\" height=\"" +
           num(kPanelHeight) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    out += "<text x=\"" + num(x0 + kPanelWidth / 2) + "\" y=\"" + num(axis.top - 10) +
           "\" text-anchor=\"middle\" font-weight=\"bold\">" + escape(title) + "</text>\n";
    if (labelAxis)
        out += "<text transform=\"translate(" + num(x0 - 48) + "," + num((axis.top + axis.bottom) / 2) +
               ") rotate(-90)\" text-anchor=\"middle\">" + escape(valueLabel) + "</text>\n";
    return out;
}

std::string legend(const std::vector<PlotSeries>& series, double y) {
    std::string out;
    double x = kLeft;
    for (const PlotSeries& s : series) {
        out += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 10) + "\" width=\"14\" height=\"10\" fill=\"" +
               escape(s.colour) + "\"/>\n";
        out += "<text x=\"" + num(x + 20) + "\" y=\"" + num(y) + "\">" + escape(s.label) + "</text>\n";
        x += 30 + 8.0 * double(s.label.size());
    }
    return out;
}

constexpr double kRowHeight = kPanelHeight + kTop + 40;

double figureWidth(size_t panels) { return kLeft + double(panels) * (kPanelWidth + kGap) - kGap + kRight; }

}  // namespace

ValueAxis boxFigureAxis(const BoxFigure& f) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const BoxPanel& p : f.panels)
        for (const auto& series : p.boxes)
            for (const Statistics& s : series) {
                low = std::min(low, s.min * f.scale);
                high = std::max(high, s.max * f.scale);
            }
    if (!std::isfinite(low)) low = 0, high = 1;
    return axisFor(std::min(low, 0.0), high);
}

std::string boxFigureSvg(const BoxFigure& f) {
    const ValueAxis axis = boxFigureAxis(f);
    const double height = kTop + kPanelHeight + kBottomMargin;
    std::string out = header(figureWidth(f.panels.size()), height, f.title);
    for (size_t p = 0; p < f.panels.size(); ++p) {
        const BoxPanel& panel = f.panels[p];
        const double x0 = kLeft + double(p) * (kPanelWidth + kGap);
        out += panelFrame(x0, axis, panel.title, f.valueLabel, p == 0);
        const double groupWidth = kPanelWidth / double(std::max<size_t>(1, panel.categories.size()));
        const double boxWidth = groupWidth * 0.7 / double(std::max<size_t>(1, f.series.size()));
        for (size_t c = 0; c < panel.categories.size(); ++c) {
            const double gx = x0 + double(c) * groupWidth;
            out += "<text x=\"" + num(gx + groupWidth / 2) + "\" y=\"" + num(axis.bottom + 18) +
                   "\" text-anchor=\"middle\">" + escape(panel.categories[c]) + "</text>\n";
            for (size_t s = 0; s < f.series.size() && s < panel.boxes.size(); ++s) {
                if (c >= panel.boxes[s].size()) continue;
                const Statistics& st = panel.boxes[s][c];
                const double bx = gx + groupWidth * 0.15 + double(s) * boxWidth;
                const double mid = bx + boxWidth / 2;
                const std::string data = " data-series=\"" + std::to_string(s) + "\" data-category=\"" +
                                         escape(panel.categories[c]) + "\" data-panel=\"" + std::to_string(p) + "\"";
                const std::string colour = escape(f.series[s].colour);
                out += "<line class=\"whisker\"" + data + " x1=\"" + num(mid) + "\" x2=\"" + num(mid) + "\" y1=\"" +
                       num(axis.yOf(st.whiskerLow * f.scale)) + "\" y2=\"" + num(axis.yOf(st.whiskerHigh * f.scale)) +
                       "\" stroke=\"#333\"/>\n";
                const double yTop = axis.yOf(st.q3 * f.scale), yBottom = axis.yOf(st.q1 * f.scale);
                out += "<rect class=\"box\"" + data + " x=\"" + num(bx + 2) + "\" y=\"" + num(yTop) +
                       "\" width=\"" + num(boxWidth - 4) + "\" height=\"" + num(std::max(0.0, yBottom - yTop)) +
                       "\" fill=\"" + colour + "\" fill-opacity=\"0.75\" stroke=\"#333\"/>\n";
                const double ym = axis.yOf(st.median * f.scale);
                out += "<line class=\"median\"" + data + " x1=\"" + num(bx + 2) + "\" x2=\"" + num(bx + boxWidth - 2) +
                       "\" y1=\"" + num(ym) + "\" y2=\"" + num(ym) + "\" stroke=\"black\" stroke-width=\"2\"/>\n";
                // At most 200 outliers a box: enough to show the tail without a 10 MB file.
                const size_t stride = std::max<size_t>(1, st.outliers.size() / 200);
                for (size_t o = 0; o < st.outliers.size(); o += stride)
                    out += "<circle class=\"outlier\" cx=\"" + num(mid) + "\" cy=\"" +
                           num(axis.yOf(st.outliers[o] * f.scale)) + "\" r=\"1.6\" fill=\"none\" stroke=\"#555\"/>\n";
            }
        }
    }
    out += legend(f.series, height - 16);
    out += "</svg>\n";
    return out;
}

ValueAxis lineFigureAxis(const LineFigure& f) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const LinePanel& p : f.panels)
        for (const LineData& l : p.lines)
            for (double v : l.y) {
                low = std::min(low, v);
                high = std::max(high, v);
            }
    if (!std::isfinite(low)) low = 0, high = 1;
    return axisFor(low, high);
}

double lineFigureRowHeight() { return kRowHeight; }

std::string lineFigureSvg(const LineFigure& f) {
    const ValueAxis firstRow = lineFigureAxis(f);
    const size_t columns = f.columns > 0 ? size_t(f.columns) : std::max<size_t>(1, f.panels.size());
    const size_t rows = (f.panels.size() + columns - 1) / columns;
    double xLow = std::numeric_limits<double>::infinity(), xHigh = -xLow;
    for (const LinePanel& p : f.panels)
        for (const LineData& l : p.lines)
            for (double v : l.x) {
                xLow = std::min(xLow, v);
                xHigh = std::max(xHigh, v);
            }
    if (!(xHigh > xLow)) xLow = 0, xHigh = 1;
    const double height = kTop + kPanelHeight + kBottomMargin + double(rows > 0 ? rows - 1 : 0) * kRowHeight;
    std::string out = header(figureWidth(std::min(columns, f.panels.size())), height, f.title);
    for (size_t p = 0; p < f.panels.size(); ++p) {
        const double x0 = kLeft + double(p % columns) * (kPanelWidth + kGap);
        ValueAxis axis = firstRow;
        axis.top += double(p / columns) * kRowHeight;
        axis.bottom += double(p / columns) * kRowHeight;
        out += panelFrame(x0, axis, f.panels[p].title, f.yLabel, p % columns == 0);
        auto xOf = [&](double x) { return x0 + (x - xLow) / (xHigh - xLow) * kPanelWidth; };
        const double step = niceStep(xHigh - xLow, 6);
        for (double v = std::ceil(xLow / step) * step; v <= xHigh + step * 1e-6; v += step)
            out += "<text x=\"" + num(xOf(v)) + "\" y=\"" + num(axis.bottom + 18) + "\" text-anchor=\"middle\">" +
                   formatText("%g", v) + "</text>\n";
        out += "<text x=\"" + num(x0 + kPanelWidth / 2) + "\" y=\"" + num(axis.bottom + 38) +
               "\" text-anchor=\"middle\">" + escape(f.xLabel) + "</text>\n";
        for (const LineData& l : f.panels[p].lines) {
            if (l.series < 0 || size_t(l.series) >= f.series.size()) continue;
            const PlotSeries& s = f.series[l.series];
            out += "<polyline class=\"line\" data-series=\"" + std::to_string(l.series) + "\" data-panel=\"" +
                   std::to_string(p) + "\" fill=\"none\" stroke=\"" + escape(s.colour) + "\" stroke-width=\"1.4\"" +
                   (s.dashed ? " stroke-dasharray=\"5,3\"" : "") + " points=\"";
            for (size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
                if (i) out += ' ';
                out += formatText("%.2f,%.2f", xOf(l.x[i]), axis.yOf(l.y[i]));
            }
            out += "\"/>\n";
        }
    }
    out += legend(f.series, height - 16);
    out += "</svg>\n";
    return out;
}

}  // namespace fa
