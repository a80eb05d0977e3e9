#include "vfbeam/cli/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace vfbeam::cli {
namespace {

/// Characters of a UTF-8 text (not bytes).
std::size_t utf8_length(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

/// A boundary label's box: 0.6 em per character of the 10-px font, and its line height [px].
constexpr double kMapLabelCharWidth_px = 6.0;
constexpr double kMapLabelHeight_px = 12.0;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string label_num(double v, double step) {
  char b[32];
  // As many decimals as the step needs to be exact (0.25: 2, 0.5: 1, 2.5e-4: 5), at most 6.
  int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (; digits < 6; ++digits) {
    const double scaled = step * std::pow(10.0, digits);
    if (std::abs(scaled - std::round(scaled)) <= 1e-6 * scaled) break;
  }
  std::snprintf(b, sizeof b, "%.*f", digits, std::abs(v) < 1e-12 * step ? 0.0 : v);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

/// "Nice" tick step for a range.
double nice_step(double range, int target) {
  const double raw = range / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10 * mag;
}

/// Title, ticks (with grid lines when asked), the zero line, the frame and the axis labels of a
/// plot area [L, L + W] × [T, T + H] showing [x0, x1] × [y0, y1].
void draw_axes(std::string& svg, const std::string& title, const std::string& xlabel, const std::string& ylabel,
               double x0, double x1, double y0, double y1, double L, double T, double W, double H, double width_px,
               double height_px, bool grid_lines) {
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * W; };
  auto Y = [&](double v) { return T + (y1 - v) / (y1 - y0) * H; };
  // Centred over the plot, moved right or set smaller where it would not fit (its width
  // estimated at 0.55 em per character).
  const double chars = static_cast<double>(utf8_length(title));
  const double room = width_px - 16, title_px = 0.55 * 14 * chars;  // UTF-8: characters, not bytes
  const double font = title_px > room ? 14 * room / title_px : 14, shown = std::min(title_px, room);
  const double centre = std::min(std::max(L + W / 2, shown / 2 + 8), width_px - shown / 2 - 8);
  svg += "<text x=\"" + num(centre) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"" + num(font) + "\">" +
         escape(title) + "</text>\n";
  const double sx = nice_step(x1 - x0, 6), sy = nice_step(y1 - y0, 6);
  for (double v = std::ceil(x0 / sx) * sx; v <= x1 + 1e-12 * sx; v += sx) {
    if (grid_lines)
      svg += "<line x1=\"" + num(X(v)) + "\" y1=\"" + num(T) + "\" x2=\"" + num(X(v)) + "\" y2=\"" + num(T + H) +
             "\" stroke=\"#e6e6e6\"/>\n";
    svg += "<text x=\"" + num(X(v)) + "\" y=\"" + num(T + H + 16) + "\" text-anchor=\"middle\">" + label_num(v, sx) + "</text>\n";
  }
  for (double v = std::ceil(y0 / sy) * sy; v <= y1 + 1e-12 * sy; v += sy) {
    if (grid_lines)
      svg += "<line x1=\"" + num(L) + "\" y1=\"" + num(Y(v)) + "\" x2=\"" + num(L + W) + "\" y2=\"" + num(Y(v)) +
             "\" stroke=\"#e6e6e6\"/>\n";
    svg += "<text x=\"" + num(L - 6) + "\" y=\"" + num(Y(v) + 4) + "\" text-anchor=\"end\">" + label_num(v, sy) + "</text>\n";
  }
  if (grid_lines && y0 < 0 && y1 > 0)
    svg += "<line x1=\"" + num(L) + "\" y1=\"" + num(Y(0)) + "\" x2=\"" + num(L + W) + "\" y2=\"" + num(Y(0)) +
           "\" stroke=\"#999\" stroke-width=\"0.8\"/>\n";
  svg += "<rect x=\"" + num(L) + "\" y=\"" + num(T) + "\" width=\"" + num(W) + "\" height=\"" + num(H) +
         "\" fill=\"none\" stroke=\"black\"/>\n";
  svg += "<text x=\"" + num(L + W / 2) + "\" y=\"" + num(height_px - 18) + "\" text-anchor=\"middle\">" + escape(xlabel) + "</text>\n";
  svg += "<text x=\"18\" y=\"" + num(T + H / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " + num(T + H / 2) +
         ")\">" + escape(ylabel) + "</text>\n";
}

std::string svg_header(double width_px, double height_px) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_px) + "\" height=\"" + num(height_px) +
         "\" viewBox=\"0 0 " + num(width_px) + " " + num(height_px) + "\" font-family=\"sans-serif\" font-size=\"12\">\n" +
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

}  // namespace

const char* palette(int i) {
  static const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                 "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return colors[((i % 10) + 10) % 10];
}

std::string render_svg(const Figure& f) {
  double width = 0, height = 0;
  for (const Plot& p : f.panels) {
    width = std::max(width, p.width_px);
    height += p.height_px;
  }
  std::string svg = svg_header(width, height);
  double y = 0;
  const std::string outer = "<svg xmlns=\"http://www.w3.org/2000/svg\" ";
  for (const Plot& p : f.panels) {
    std::string panel = render_svg(p);
    // The panel's own root element becomes a viewport placed at its offset.
    panel.replace(0, outer.size(), "<svg x=\"0\" y=\"" + num(y) + "\" ");
    svg += panel;
    y += p.height_px;
  }
  return svg + "</svg>\n";
}

std::string render_svg(const Plot& p) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]); x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]); y1 = std::max(y1, s.y[i]);
    }
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 - x0 <= 0) { x0 -= 0.5; x1 += 0.5; }
  if (y1 - y0 <= 0) { y0 -= 0.5; y1 += 0.5; }
  const double padx = 0.04 * (x1 - x0), pady = 0.06 * (y1 - y0);
  x0 -= padx; x1 += padx; y0 -= pady; y1 += pady;
  std::size_t longest = 0;
  for (const auto& s : p.series) longest = std::max(longest, s.name.size());
  const double L = 80, R = 60 + 7.0 * static_cast<double>(longest), T = 40, B = 60;
  const double W = p.width_px - L - R, H = p.height_px - T - B;
  if (p.equal_aspect) {  // widen the range that is too narrow for a common scale
    const double sx = W / (x1 - x0), sy = H / (y1 - y0);
    if (sx < sy) { const double c = 0.5 * (y0 + y1), half = 0.5 * H / sx; y0 = c - half; y1 = c + half; }
    else { const double c = 0.5 * (x0 + x1), half = 0.5 * W / sy; x0 = c - half; x1 = c + half; }
  }
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * W; };
  auto Y = [&](double v) { return T + (y1 - v) / (y1 - y0) * H; };

  std::string svg = svg_header(p.width_px, p.height_px);
  draw_axes(svg, p.title, p.xlabel, p.ylabel, x0, x1, y0, y1, L, T, W, H, p.width_px, p.height_px, true);
  // Series.
  int legend_row = 0;
  for (const auto& s : p.series) {
    std::string pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      pts += num(X(s.x[i])) + "," + num(Y(s.y[i])) + " ";
    }
    if (s.line)
      svg += "<polyline fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"1.6\"" +
             (s.dashed ? std::string(" stroke-dasharray=\"5,3\"") : std::string()) + " points=\"" + pts + "\"/>\n";
    if (s.markers || !s.line)
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        svg += "<circle cx=\"" + num(X(s.x[i])) + "\" cy=\"" + num(Y(s.y[i])) + "\" r=\"3\" fill=\"" + s.color + "\"/>\n";
    if (!s.name.empty() && !s.line) {
      const double ly = T + 12 + 18 * legend_row++;
      svg += "<circle cx=\"" + num(L + W + 24) + "\" cy=\"" + num(ly) + "\" r=\"3\" fill=\"" + s.color + "\"/>\n";
      svg += "<text x=\"" + num(L + W + 42) + "\" y=\"" + num(ly + 4) + "\">" + escape(s.name) + "</text>\n";
    } else if (!s.name.empty()) {
      const double ly = T + 12 + 18 * legend_row++;
      svg += "<line x1=\"" + num(L + W + 12) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(L + W + 36) + "\" y2=\"" + num(ly) +
             "\" stroke=\"" + s.color + "\" stroke-width=\"2\"" +
             (s.dashed ? std::string(" stroke-dasharray=\"5,3\"") : std::string()) + "/>\n";
      svg += "<text x=\"" + num(L + W + 42) + "\" y=\"" + num(ly + 4) + "\">" + escape(s.name) + "</text>\n";
    }
  }
  svg += "</svg>\n";
  return svg;
}

std::string render_svg(const CategoryMap& m) {
  const std::size_t nx = m.x.size(), ny = m.y.size();
  if (nx < 2 || ny < 2 || m.cell.size() != nx * ny)
    throw std::invalid_argument("CategoryMap: need at least 2 × 2 cell centres and one category per cell");
  for (std::size_t i = 1; i < nx; ++i)
    if (!(m.x[i] > m.x[i - 1])) throw std::invalid_argument("CategoryMap: x must increase");
  for (std::size_t j = 1; j < ny; ++j)
    if (!(m.y[j] > m.y[j - 1])) throw std::invalid_argument("CategoryMap: y must increase");
  // Cell edges halfway between centres; the outer cells as wide as their neighbours' halves.
  auto edges = [](const std::vector<double>& c) {
    std::vector<double> e(c.size() + 1);
    for (std::size_t i = 1; i < c.size(); ++i) e[i] = 0.5 * (c[i - 1] + c[i]);
    e.front() = c.front() - (e[1] - c.front());
    e.back() = c.back() + (c.back() - e[c.size() - 1]);
    return e;
  };
  const std::vector<double> ex = edges(m.x), ey = edges(m.y);
  const double x0 = ex.front(), x1 = ex.back(), y0 = ey.front(), y1 = ey.back();
  bool any_none = false;
  std::vector<bool> used(m.categories.size(), false);
  for (int c : m.cell) {
    if (c < 0) any_none = true;
    else if (static_cast<std::size_t>(c) < used.size()) used[static_cast<std::size_t>(c)] = true;
    else throw std::invalid_argument("CategoryMap: a cell's category has no name");
  }
  std::size_t longest = any_none ? m.none_name.size() : 0;
  for (const auto& n : m.categories) longest = std::max(longest, n.size());
  const double L = 80, R = 60 + 7.0 * static_cast<double>(longest), T = 40, B = 60;
  const double W = m.width_px - L - R, H = m.height_px - T - B;
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * W; };
  auto Y = [&](double v) { return T + (y1 - v) / (y1 - y0) * H; };

  std::string svg = svg_header(m.width_px, m.height_px);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const int c = m.cell[j * nx + i];
      const std::string fill = c < 0 ? std::string("#ffffff") : std::string(palette(c));
      // A hair wider than the cell and with crisp edges, so that no seams show between neighbours.
      svg += "<rect class=\"cell\" x=\"" + num(X(ex[i])) + "\" y=\"" + num(Y(ey[j + 1])) + "\" width=\"" +
             num(X(ex[i + 1]) - X(ex[i]) + 0.3) + "\" height=\"" + num(Y(ey[j]) - Y(ey[j + 1]) + 0.3) + "\" fill=\"" + fill +
             "\" shape-rendering=\"crispEdges\"" +
             (c < 0 ? std::string(" stroke=\"#bbbbbb\" stroke-width=\"0.5\"") : std::string()) + "/>\n";
    }
  for (const CategoryMap::Line& line : m.lines) {
    if (line.x.size() != line.y.size()) throw std::invalid_argument("CategoryMap: a line's x and y differ in length");
    if (line.x.size() < 2) continue;
    std::string pts;
    for (std::size_t k = 0; k < line.x.size(); ++k) {
      if (k) pts += ' ';
      pts += num(X(line.x[k]));
      pts += ',';
      pts += num(Y(line.y[k]));
    }
    svg += "<polyline class=\"boundary\" points=\"" + pts + "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.6\"/>\n";
  }
  // The labels, after every line: each at the first point along its curve (from the middle
  // outwards) where its box stays inside the plot and clear of the labels placed before it,
  // else where it overlaps them least; on a white ground so that the lines do not cross it.
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  auto overlap = [](const Box& a, const Box& b) {
    const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0.0;
  };
  for (const CategoryMap::Line& line : m.lines) {
    if (line.label.empty() || line.x.size() < 2) continue;
    const double width = kMapLabelCharWidth_px * static_cast<double>(utf8_length(line.label)) + 4;
    Box best{};
    double best_cost = std::numeric_limits<double>::infinity();
    for (double f : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.1, 0.9, 0.05, 0.95}) {
      const auto k = static_cast<std::size_t>(std::lround(f * static_cast<double>(line.x.size() - 1)));
      const double bx = X(line.x[k]) + 3, by = Y(line.y[k]) - 3;
      Box b{bx - 2, by - kMapLabelHeight_px + 2, bx - 2 + width, by + 2};
      double cost = 0;
      for (const Box& q : placed) cost += overlap(b, q);
      // Outside the plot costs as much as covering a label of its own size.
      if (b.x0 < L || b.x1 > L + W || b.y0 < T || b.y1 > T + H) cost += (b.x1 - b.x0) * (b.y1 - b.y0);
      if (cost < best_cost) {
        best_cost = cost;
        best = b;
      }
      if (cost == 0) break;
    }
    placed.push_back(best);
    svg += "<rect class=\"boundary-label-ground\" x=\"" + num(best.x0) + "\" y=\"" + num(best.y0) + "\" width=\"" +
           num(best.x1 - best.x0) + "\" height=\"" + num(best.y1 - best.y0) +
           "\" rx=\"2\" fill=\"#ffffff\" fill-opacity=\"0.8\"/>\n";
    svg += "<text class=\"boundary-label\" x=\"" + num(best.x0 + 2) + "\" y=\"" + num(best.y1 - 2) +
           "\" font-size=\"10\">" + escape(line.label) + "</text>\n";
  }
  draw_axes(svg, m.title, m.xlabel, m.ylabel, x0, x1, y0, y1, L, T, W, H, m.width_px, m.height_px, false);
  int legend_row = 0;
  auto legend = [&](const std::string& name, const std::string& fill) {
    const double ly = T + 12 + 18 * legend_row++;
    svg += "<rect x=\"" + num(L + W + 12) + "\" y=\"" + num(ly - 6) + "\" width=\"24\" height=\"12\" fill=\"" + fill +
           "\" stroke=\"#888888\" stroke-width=\"0.5\"/>\n";
    svg += "<text x=\"" + num(L + W + 42) + "\" y=\"" + num(ly + 4) + "\">" + escape(name) + "</text>\n";
  };
  for (std::size_t k = 0; k < m.categories.size(); ++k)
    if (used[k]) legend(m.categories[k], palette(static_cast<int>(k)));
  if (any_none) legend(m.none_name, "#ffffff");
  svg += "</svg>\n";
  return svg;
}

}  // namespace vfbeam::cli
