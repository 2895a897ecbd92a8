#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {
namespace {

constexpr double kWidth = 640.0;
constexpr double kHeight = 420.0;
constexpr double kLeft = 80.0;
constexpr double kRight = 24.0;
constexpr double kTop = 40.0;
constexpr double kBottom = 60.0;
constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
// Dash patterns (SVG stroke-dasharray; "" solid) and marker shapes by series index.
constexpr const char* kDashes[] = {"", "8 4", "2 3", "10 3 2 3", "5 2 1 2"};
enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kCross };
constexpr Marker kMarkers[] = {Marker::kCircle, Marker::kSquare, Marker::kTriangle,
                               Marker::kDiamond, Marker::kCross};

// One marker centred at (x, y): the circle filled, the others hollow (white inside), so that a
// marker drawn on top of another leaves the one below visible.
std::string marker_svg(Marker m, double x, double y, const char* color) {
  switch (m) {
    case Marker::kCircle:
      return fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\"/>", x, y,
                         color);
    case Marker::kSquare:
      return fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"9\" height=\"9\" "
                         "fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>",
                         x - 4.5, y - 4.5, color);
    case Marker::kTriangle:
      return fmt::format("<path d=\"M{:.2f},{:.2f} l5.5,9.5 h-11 z\" fill=\"none\" "
                         "stroke=\"{}\" stroke-width=\"1.5\"/>",
                         x, y - 6.3, color);
    case Marker::kDiamond:
      return fmt::format("<path d=\"M{:.2f},{:.2f} l7,7 l-7,7 l-7,-7 z\" fill=\"none\" "
                         "stroke=\"{}\" stroke-width=\"1.5\"/>",
                         x, y - 7.0, color);
    case Marker::kCross:
      return fmt::format("<path d=\"M{0:.2f},{1:.2f} l8,8 M{2:.2f},{1:.2f} l-8,8\" "
                         "stroke=\"{3}\" stroke-width=\"1.5\"/>",
                         x - 4.0, y - 4.0, x + 4.0, color);
  }
  return {};
}

// Whether two series draw the same line: same x values and y within 1e-6 of the y axis span
// (far below a pixel).
bool coincide(const PlotSeries& a, const PlotSeries& b, double y_span) {
  if (a.x != b.x) return false;
  for (std::size_t i = 0; i < a.y.size(); ++i) {
    if (std::abs(a.y[i] - b.y[i]) > 1e-6 * y_span) return false;
  }
  return true;
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

// An axis range [lo, hi] with its tick step.
struct Axis {
  double lo = 0.0;
  double hi = 1.0;
  double step = 0.2;
};

Axis make_axis(double min_value, double max_value) {
  Axis a;
  a.lo = std::min(0.0, min_value);
  double hi = std::max(0.0, max_value);
  if (!(hi > a.lo)) hi = a.lo + 1.0;
  a.step = nice_tick_step(hi - a.lo);
  a.lo = std::floor(a.lo / a.step) * a.step;
  a.hi = std::ceil(hi / a.step - 1e-9) * a.step;
  if (!(a.hi > a.lo)) a.hi = a.lo + a.step;
  return a;
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < 1e-12 * step) value = 0.0;
  return fmt::format("{:.{}f}", value, decimals);
}

}  // namespace

double nice_tick_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw * (1.0 - 1e-12)) return m * magnitude;
  }
  return 10.0 * magnitude;
}

std::string render_svg(const LinePlot& plot) {
  if (plot.series.empty()) throw InvalidInput("render_svg: no series to plot");
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  for (const PlotSeries& s : plot.series) {
    if (s.x.empty() || s.x.size() != s.y.size()) {
      throw InvalidInput(fmt::format("render_svg: series \"{}\" has {} x and {} y values",
                                     s.label, s.x.size(), s.y.size()));
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        throw InvalidInput(fmt::format("render_svg: series \"{}\" point {} is not finite",
                                       s.label, i));
      }
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
      y_min = std::min(y_min, s.y[i]);
      y_max = std::max(y_max, s.y[i]);
    }
  }
  const Axis ax = make_axis(x_min, x_max);
  const Axis ay = make_axis(y_min, y_max);
  const double plot_w = kWidth - kLeft - kRight;
  const double plot_h = kHeight - kTop - kBottom;
  auto px = [&](double x) { return kLeft + (x - ax.lo) / (ax.hi - ax.lo) * plot_w; };
  auto py = [&](double y) { return kTop + plot_h - (y - ay.lo) / (ay.hi - ay.lo) * plot_h; };

  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      kWidth, kHeight);
  svg += fmt::format("<text x=\"{:.1f}\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n",
                     kLeft + plot_w / 2, xml_escape(plot.title));

  // grid and ticks
  const int nx = static_cast<int>(std::lround((ax.hi - ax.lo) / ax.step));
  const int ny = static_cast<int>(std::lround((ay.hi - ay.lo) / ay.step));
  svg += "<g class=\"ticks\" stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (int i = 0; i <= nx; ++i) {
    const double x = px(ax.lo + i * ax.step);
    svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n", x,
                       kTop, kTop + plot_h);
  }
  for (int i = 0; i <= ny; ++i) {
    const double y = py(ay.lo + i * ay.step);
    svg += fmt::format("<line x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\"/>\n", y,
                       kLeft, kLeft + plot_w);
  }
  svg += "</g>\n<g class=\"tick-labels\" fill=\"black\">\n";
  for (int i = 0; i <= nx; ++i) {
    const double v = ax.lo + i * ax.step;
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n",
                       px(v), kTop + plot_h + 18, tick_label(v, ax.step));
  }
  for (int i = 0; i <= ny; ++i) {
    const double v = ay.lo + i * ay.step;
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n",
                       kLeft - 6, py(v) + 4, tick_label(v, ay.step));
  }
  svg += "</g>\n";

  // axes and labels
  svg += fmt::format(
      "<g class=\"axes\" stroke=\"black\" stroke-width=\"1.5\">\n"
      "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\"/>\n"
      "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{3:.2f}\"/>\n</g>\n",
      kLeft, kTop + plot_h, kLeft + plot_w, kTop);
  svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n",
                     kLeft + plot_w / 2, kHeight - 16, xml_escape(plot.x_label));
  svg += fmt::format(
      "<text x=\"18\" y=\"{0:.2f}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0:.2f})\">"
      "{1}</text>\n",
      kTop + plot_h / 2, xml_escape(plot.y_label));

  // series: each its own colour, dash pattern and marker shape, so that a series drawn exactly
  // over another stays visible; the legend also names the series it coincides with
  const double y_span = ay.hi - ay.lo;
  std::string legend;
  std::size_t legend_chars = 0;  // bytes of the longest label (UTF-8: an over-estimate)
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const char* color = kColors[k % std::size(kColors)];
    const char* dash = kDashes[k % std::size(kDashes)];
    const Marker marker = kMarkers[k % std::size(kMarkers)];
    std::string points;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      points += fmt::format("{}{:.2f},{:.2f}", i ? " " : "", px(s.x[i]), py(s.y[i]));
    }
    const std::string dash_attr =
        *dash != '\0' ? fmt::format(" stroke-dasharray=\"{}\"", dash) : std::string();
    svg += fmt::format(
        "<g class=\"series\"><title>{}</title>\n"
        "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{} points=\"{}\"/>\n",
        xml_escape(s.label), color, dash_attr, points);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      svg += marker_svg(marker, px(s.x[i]), py(s.y[i]), color);
    }
    svg += "</g>\n";
    // legend entry, drawn after every series
    std::string label = s.label;
    for (std::size_t j = 0; j < k; ++j) {
      if (coincide(plot.series[j], s, y_span)) {
        label += fmt::format(" (= {})", plot.series[j].label);
        break;
      }
    }
    const double ly = kTop + 14.0 + 16.0 * static_cast<double>(k);
    legend += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"{3}\" "
        "stroke-width=\"2\"{4}/>{5}<text x=\"{6:.2f}\" y=\"{7:.2f}\">{8}</text>\n",
        kLeft + 8, ly, kLeft + 36, color, dash_attr, marker_svg(marker, kLeft + 22, ly, color),
        kLeft + 42, ly + 4, xml_escape(label));
    legend_chars = std::max(legend_chars, label.size());
  }
  // the legend on a translucent white box, so that series under it stay visible but do not
  // cross its text (≈ 0.6 em per character at 12 px)
  svg += fmt::format(
      "<g class=\"legend\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
      "fill=\"white\" fill-opacity=\"0.85\" stroke=\"#cccccc\"/>\n{}</g>\n",
      kLeft + 4, kTop + 4, std::min(plot_w - 8, 44.0 + 7.2 * static_cast<double>(legend_chars)),
      16.0 * static_cast<double>(plot.series.size()) + 6.0, legend);
  svg += "</svg>\n";
  return svg;
}

}  // namespace softgrasp::cli
