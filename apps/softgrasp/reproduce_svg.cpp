#include "reproduce_svg.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {
namespace {

constexpr double kSize = 420.0;   // plot square (px)
constexpr double kMargin = 60.0;  // left/top margin (px)
constexpr double kBarWidth = 16.0;

// Blue (low) → red (high).
std::string pressure_color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const auto r = static_cast<int>(std::lround(255.0 * t));
  const auto g = static_cast<int>(std::lround(80.0 * (1.0 - std::abs(2.0 * t - 1.0))));
  const auto b = static_cast<int>(std::lround(255.0 * (1.0 - t)));
  return fmt::format("#{:02x}{:02x}{:02x}", r, g, b);
}

}  // namespace

std::string render_patch_svg(const grasp::PatchPicture& picture, double half_extent) {
  if (!(std::isfinite(half_extent) && half_extent > 0.0)) {
    throw InvalidInput(fmt::format("patch picture: half extent must be > 0, got {}", half_extent));
  }
  // room right of the plot for the colour bar, its labels and the legend ("□ boundary vertex"
  // starts 20 px right of the plot and is about 115 px long at 12 px)
  const double width = kMargin + kSize + 180.0;
  const double height = kMargin + kSize + 50.0;
  const double scale = kSize / (2.0 * half_extent);  // px per m
  const auto px = [&](double u) { return kMargin + kSize / 2.0 + u * scale; };
  const auto py = [&](double v) { return kMargin + kSize / 2.0 - v * scale; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2:.1f}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">Contact patch, {3} "
      "location, f_n = {4:g} N</text>\n"
      "<text x=\"{2:.1f}\" y=\"40\" text-anchor=\"middle\">{5} contact nodes, {6} boundary "
      "vertices</text>\n",
      width, height, kMargin + kSize / 2.0, fem::to_string(picture.location),
      picture.normal_force, picture.nodes.rows(), picture.boundary.rows());
  // frame and ticks (mm)
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"black\"/>\n",
      kMargin, kMargin, kSize, kSize);
  const double extent_mm = half_extent * 1e3;
  double step = std::pow(10.0, std::floor(std::log10(extent_mm)));
  if (extent_mm / step < 2.0) step /= 2.0;
  for (double t = -std::floor(extent_mm / step) * step; t <= extent_mm + 1e-9; t += step) {
    const double x = px(t * 1e-3);
    const double y = py(t * 1e-3);
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n"
        "<line x1=\"{5:.1f}\" y1=\"{6:.1f}\" x2=\"{7:.1f}\" y2=\"{6:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{8:.1f}\" y=\"{9:.1f}\" text-anchor=\"end\">{4:g}</text>\n",
        x, kMargin, kMargin + kSize, kMargin + kSize + 16.0, t, kMargin, y, kMargin + kSize,
        kMargin - 6.0, y + 4.0);
  }
  svg += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">p: along the finger (mm, about "
      "the COP)</text>\n<text x=\"16\" y=\"{:.1f}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 16 {:.1f})\">q = n × p (mm)</text>\n",
      kMargin + kSize / 2.0, kMargin + kSize + 36.0, kMargin + kSize / 2.0,
      kMargin + kSize / 2.0);

  // nodes coloured by pressure
  double pmax = 0.0;
  for (Eigen::Index i = 0; i < picture.pressure.size(); ++i) {
    pmax = std::max(pmax, picture.pressure(i));
  }
  svg += "<g class=\"contact-nodes\">\n";
  for (Eigen::Index i = 0; i < picture.nodes.rows(); ++i) {
    const double t = pmax > 0.0 ? picture.pressure(i) / pmax : 0.0;
    svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n",
                       px(picture.nodes(i, 0)), py(picture.nodes(i, 1)), pressure_color(t));
  }
  svg += "</g>\n";
  // convex boundary and its vertices
  if (picture.boundary.rows() > 0) {
    std::string points;
    for (Eigen::Index i = 0; i < picture.boundary.rows(); ++i) {
      points += fmt::format("{}{:.2f},{:.2f}", i ? " " : "", px(picture.boundary(i, 0)),
                            py(picture.boundary(i, 1)));
    }
    svg += fmt::format(
        "<g class=\"boundary\"><polygon fill=\"none\" stroke=\"black\" stroke-width=\"1.5\" "
        "points=\"{}\"/>\n",
        points);
    for (Eigen::Index i = 0; i < picture.boundary.rows(); ++i) {
      svg += fmt::format(
          "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"7\" height=\"7\" fill=\"none\" "
          "stroke=\"black\" stroke-width=\"1.5\"/>\n",
          px(picture.boundary(i, 0)) - 3.5, py(picture.boundary(i, 1)) - 3.5);
    }
    svg += "</g>\n";
  }
  // COP
  svg += fmt::format(
      "<path d=\"M{0:.1f},{1:.1f} h12 M{2:.1f},{3:.1f} v12\" stroke=\"black\" "
      "stroke-width=\"1.5\"/>\n",
      px(0.0) - 6.0, py(0.0), px(0.0), py(0.0) - 6.0);
  // colour bar
  const double bx = kMargin + kSize + 30.0;
  for (int k = 0; k < 20; ++k) {
    const double t = 1.0 - (k + 0.5) / 20.0;
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.2f}\" fill=\"{}\"/>\n", bx,
        kMargin + kSize * k / 20.0, kBarWidth, kSize / 20.0 + 0.5, pressure_color(t));
  }
  svg += fmt::format(
      "<text x=\"{0:.1f}\" y=\"{1:.1f}\">{2:.3g} kPa</text>\n"
      "<text x=\"{0:.1f}\" y=\"{3:.1f}\">0 kPa</text>\n"
      "<text x=\"{4:.1f}\" y=\"{5:.1f}\">pressure</text>\n"
      "<text x=\"{4:.1f}\" y=\"{6:.1f}\">□ boundary vertex</text>\n",
      bx + kBarWidth + 4.0, kMargin + 10.0, pmax * 1e-3, kMargin + kSize, bx - 10.0,
      kMargin - 8.0, kMargin + kSize + 36.0);
  svg += "</svg>\n";
  return svg;
}

}  // namespace softgrasp::cli
