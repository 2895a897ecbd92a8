#pragma once
/// @file
/// A small self-contained SVG line plot (axes from 0, "nice" ticks, labels with units), enough
/// for the paper's Fig. 3 (max τ_z against f_n) without a plotting dependency.

#include <string>
#include <vector>

namespace softgrasp::cli {

/// One polyline with markers. x and y have the same length (≥ 1), finite values.
struct PlotSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
};

/// A line plot. Both axes start at 0 (or at the smallest value when it is negative) and end at
/// a nice number above the largest value.
struct LinePlot {
  std::string title;
  std::string x_label;  ///< with units, e.g. "normal force f_n (N)"
  std::string y_label;
  std::vector<PlotSeries> series;
};

/// The SVG document (UTF-8 text). Each series is one <polyline> with one coordinate pair per
/// point and a marker per point, in a colour, dash pattern and marker shape of its own (cycled
/// by index: circle, square, triangle, diamond, cross), so that coinciding series stay visible;
/// the legend entry of a series that coincides with an earlier one ends with "(= <its label>)".
/// @throws InvalidInput on empty or mismatched series.
std::string render_svg(const LinePlot& plot);

/// Tick step of 1, 2 or 5 × 10^k giving about `target` intervals over [0, span] (span > 0).
double nice_tick_step(double span, int target = 5);

}  // namespace softgrasp::cli
