#include "phonation_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace vfbeam::cli {

PlotSeries flow_spectrum_series(const phonation::PhonationSignals& s, double analysis_s, double fmax, double df,
                                const std::string& name, const char* color, bool dashed) {
  PlotSeries out{name, {}, {}, color, dashed};
  const auto& x = s.samples;
  const std::size_t N = std::min(x.size(), static_cast<std::size_t>(std::lround(analysis_s * s.fs_hz)));
  if (N < 2 || !(df > 0)) return out;
  std::vector<double> u(N);
  double mean = 0;
  for (std::size_t k = 0; k < N; ++k) mean += (u[k] = x[x.size() - N + k].U_t_m3s);
  mean /= static_cast<double>(N);
  for (std::size_t k = 0; k < N; ++k)
    u[k] = (u[k] - mean) * (0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(N - 1)));
  std::vector<double> mag;
  double top = 0;
  for (double f = df; f <= fmax; f += df) {
    double re = 0, im = 0;
    const double w = 2 * std::numbers::pi * f / s.fs_hz;
    for (std::size_t k = 0; k < N; ++k) {
      re += u[k] * std::cos(w * static_cast<double>(k));
      im -= u[k] * std::sin(w * static_cast<double>(k));
    }
    out.x.push_back(f);
    mag.push_back(std::hypot(re, im));
    top = std::max(top, mag.back());
  }
  for (double m : mag) out.y.push_back(top > 0 ? 20 * std::log10(std::max(m, 1e-9 * top) / top) : 0.0);
  return out;
}


}  // namespace vfbeam::cli
