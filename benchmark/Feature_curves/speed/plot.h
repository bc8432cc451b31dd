// A small SVG line plot with logarithmic axes, for the scaling figure of the
// speed benchmark (no plotting library is available on the target machines).
#ifndef FEATURE_CURVES_SPEED_PLOT_H
#define FEATURE_CURVES_SPEED_PLOT_H

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace feature_curves_speed {

struct Plot_series
{
  std::string label;
  std::string color;
  std::vector<std::pair<double, double>> points; // (x, y), both > 0
  bool dashed = false;
  bool markers = true;
};

struct Log_log_plot
{
  std::string title, x_label, y_label;
  std::vector<Plot_series> series;

  // Writes the plot; returns false if the file cannot be written or there is
  // nothing to draw.
  bool write_svg(const std::string& file, int width = 760, int height = 500) const
  {
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (const auto& s : series)
      for (const auto& p : s.points)
        if (p.first > 0 && p.second > 0) {
          x0 = std::min(x0, p.first);
          x1 = std::max(x1, p.first);
          y0 = std::min(y0, p.second);
          y1 = std::max(y1, p.second);
        }
    if (!(x1 > 0)) return false;
    // Whole decades around the data.
    const double lx0 = std::floor(std::log10(x0)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(x1)));
    const double ly0 = std::floor(std::log10(y0)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(y1)));
    const double left = 80, right = 200, top = 40, bottom = 60;
    const double w = width - left - right, h = height - top - bottom;
    auto X = [&](double x) { return left + (std::log10(x) - lx0) / (lx1 - lx0) * w; };
    auto Y = [&](double y) { return top + h - (std::log10(y) - ly0) / (ly1 - ly0) * h; };

    std::ostringstream svg;
    svg << std::fixed << std::setprecision(1);
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << left + w / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title
        << "</text>\n";
    // Grid: decades and their 2 and 5.
    for (double d = lx0; d <= lx1 + 1e-9; ++d)
      for (double m : {1.0, 2.0, 5.0}) {
        const double x = m * std::pow(10.0, d);
        if (std::log10(x) > lx1 + 1e-9) continue;
        svg << "<line x1=\"" << X(x) << "\" y1=\"" << top << "\" x2=\"" << X(x) << "\" y2=\"" << top + h
            << "\" stroke=\"" << (m == 1 ? "#bbb" : "#eee") << "\"/>\n";
        if (m == 1)
          svg << "<text x=\"" << X(x) << "\" y=\"" << top + h + 18 << "\" text-anchor=\"middle\">" << label(x)
              << "</text>\n";
      }
    for (double d = ly0; d <= ly1 + 1e-9; ++d)
      for (double m : {1.0, 2.0, 5.0}) {
        const double y = m * std::pow(10.0, d);
        if (std::log10(y) > ly1 + 1e-9) continue;
        svg << "<line x1=\"" << left << "\" y1=\"" << Y(y) << "\" x2=\"" << left + w << "\" y2=\"" << Y(y)
            << "\" stroke=\"" << (m == 1 ? "#bbb" : "#eee") << "\"/>\n";
        if (m == 1)
          svg << "<text x=\"" << left - 6 << "\" y=\"" << Y(y) + 4 << "\" text-anchor=\"end\">" << label(y)
              << "</text>\n";
      }
    svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << w << "\" height=\"" << h
        << "\" fill=\"none\" stroke=\"black\"/>\n";
    svg << "<text x=\"" << left + w / 2 << "\" y=\"" << height - 18 << "\" text-anchor=\"middle\">" << x_label
        << "</text>\n";
    svg << "<text transform=\"translate(20," << top + h / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << y_label
        << "</text>\n";

    double legend_y = top + 10;
    for (const auto& s : series) {
      std::ostringstream path;
      path << std::fixed << std::setprecision(1);
      bool first = true;
      for (const auto& p : s.points) {
        if (!(p.first > 0 && p.second > 0)) continue;
        path << (first ? "M" : " L") << X(p.first) << " " << Y(p.second);
        first = false;
      }
      if (first) continue;
      svg << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"2\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
      if (s.markers)
        for (const auto& p : s.points)
          if (p.first > 0 && p.second > 0)
            svg << "<circle cx=\"" << X(p.first) << "\" cy=\"" << Y(p.second) << "\" r=\"3.5\" fill=\"" << s.color
                << "\"/>\n";
      svg << "<line x1=\"" << left + w + 12 << "\" y1=\"" << legend_y << "\" x2=\"" << left + w + 36 << "\" y2=\""
          << legend_y << "\" stroke=\"" << s.color << "\" stroke-width=\"2\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
      svg << "<text x=\"" << left + w + 42 << "\" y=\"" << legend_y + 4 << "\">" << s.label << "</text>\n";
      legend_y += 20;
    }
    svg << "</svg>\n";
    std::ofstream out(file);
    out << svg.str();
    return bool(out);
  }

private:
  static std::string label(double v)
  {
    std::ostringstream os;
    if (v >= 1e6) os << v / 1e6 << "M";
    else if (v >= 1e3) os << v / 1e3 << "k";
    else os << v;
    return os.str();
  }
};

} // namespace feature_curves_speed

#endif // FEATURE_CURVES_SPEED_PLOT_H
