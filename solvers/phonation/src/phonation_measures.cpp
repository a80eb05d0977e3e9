#include "vfbeam/solvers/phonation/phonation_measures.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

namespace {

using cd = std::complex<double>;

/// Contact pressures below this are the rounding of a contact integral, not contact [Pa].
constexpr double kContactPressureFloor_Pa = 1e-3;
/// The reference pressure of SPL; a quieter radiated pressure (a steady leak's rounding) has no level [Pa].
constexpr double kHearingThreshold_Pa = 20e-6;

double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// In-place iterative radix-2 FFT (size a power of two); inverse without the 1/N.
void fft(std::vector<cd>& a, bool inverse) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = 2.0 * std::numbers::pi / static_cast<double>(len) * (inverse ? 1.0 : -1.0);
    const cd wl(std::cos(ang), std::sin(ang));
    for (std::size_t i = 0; i < n; i += len) {
      cd w(1.0);
      for (std::size_t k = 0; k < len / 2; ++k) {
        const cd u = a[i + k], t = w * a[i + k + len / 2];
        a[i + k] = u + t;
        a[i + k + len / 2] = u - t;
        w *= wl;
      }
    }
  }
}

std::vector<double> hann(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; ++k)
    w[k] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n - 1));
  return w;
}

/// |Σ w x e^{−i2πfn/fs}| at frequency f [Hz].
double dtft_magnitude(const std::vector<double>& wx, double fs, double f) {
  const double dphi = 2.0 * std::numbers::pi * f / fs;
  const cd step(std::cos(dphi), -std::sin(dphi));
  cd ph(1.0), acc(0.0);
  for (std::size_t n = 0; n < wx.size(); ++n) {
    acc += wx[n] * ph;
    ph *= step;
    if ((n & 1023) == 1023) ph /= std::abs(ph);
  }
  return std::abs(acc);
}

/// The largest |X(f)| for f in [lo, hi]: golden-section search, the band lying inside the
/// Hann main lobe of the harmonic (±2 fs/N), where the magnitude is unimodal; to 1e-4 of the
/// band, about 20 evaluations.
double spectral_peak(const std::vector<double>& wx, double fs, double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = dtft_magnitude(wx, fs, c), fd = dtft_magnitude(wx, fs, d);
  while (b - a > 1e-4 * (hi - lo)) {
    if (fc > fd) {
      b = d; d = c; fd = fc;
      c = b - g * (b - a);
      fc = dtft_magnitude(wx, fs, c);
    } else {
      a = c; c = d; fc = fd;
      d = a + g * (b - a);
      fd = dtft_magnitude(wx, fs, d);
    }
  }
  return std::max({fc, fd, dtft_magnitude(wx, fs, lo), dtft_magnitude(wx, fs, hi)});
}

double cepstral_peak_prominence(const std::vector<double>& p, double fs) {
  const std::size_t n = p.size();
  std::size_t nfft = 1;
  while (nfft < n) nfft <<= 1;
  const std::vector<double> w = hann(n);
  std::vector<cd> a(nfft, 0.0);
  const double m = mean_of(p);
  for (std::size_t k = 0; k < n; ++k) a[k] = w[k] * (p[k] - m);
  fft(a, false);
  double peak_power = 0;
  for (const auto& x : a) peak_power = std::max(peak_power, std::norm(x));
  if (!(peak_power > 0)) return 0.0;
  for (auto& x : a) x = 10.0 * std::log10(std::norm(x) + 1e-12 * peak_power);
  fft(a, true);
  const auto q_lo = static_cast<std::size_t>(std::ceil(1e-3 * fs));
  const auto q_hi = std::min(nfft / 2, static_cast<std::size_t>(std::floor(fs / 60.0)));
  // Regression line of the cepstrum (dB) against quefrency on [q_lo, q_hi].
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t best = q_lo;
  double best_v = -1e300;
  for (std::size_t q = q_lo; q <= q_hi; ++q) {
    const double y = a[q].real() / static_cast<double>(nfft), x = static_cast<double>(q);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    if (y > best_v) { best_v = y; best = q; }
  }
  const double cnt = static_cast<double>(q_hi - q_lo + 1);
  const double slope = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
  const double icpt = (sy - slope * sx) / cnt;
  return best_v - (icpt + slope * static_cast<double>(best));
}

}  // namespace

PhonationMeasures phonation_measures(const PhonationSignals& s, const MeasureOptions& o) {
  const double fs = s.fs_hz;
  const auto N = static_cast<std::size_t>(std::lround(o.analysis_s * fs));
  if (!(o.analysis_s > 0) || N < 16 || N > s.samples.size())
    throw InvalidInput("analysis_s", format_value(o.analysis_s),
                       "(0, " + format_value(static_cast<double>(s.samples.size()) / fs) + "] (the run's duration)");
  const std::size_t first = s.samples.size() - N;
  std::vector<double> U(N), P(N), am(N), ag(N);
  for (std::size_t k = 0; k < N; ++k) {
    const PhonationSample& x = s.samples[first + k];
    U[k] = x.U_t_m3s;
    P[k] = x.P_out_Pa;
    am[k] = x.a_m_m2;
    ag[k] = x.a_g_m2;
  }
  PhonationMeasures m;
  // Measures that exist for every run.
  m.area_max_m2 = *std::max_element(ag.begin(), ag.end());
  m.area_min_m2 = *std::min_element(ag.begin(), ag.end());
  m.membranous_area_min_m2 = *std::min_element(am.begin(), am.end());
  m.closed_fraction = static_cast<double>(std::count_if(am.begin(), am.end(), [](double a) { return a <= 0.0; })) /
                      static_cast<double>(N);
  const double Umean = mean_of(U);
  m.flow_mean_m3s = Umean;
  m.flow_min_m3s = *std::min_element(U.begin(), U.end());
  m.flow_max_m3s = *std::max_element(U.begin(), U.end());
  double psub = 0, power = 0, p2 = 0, pc_max = -1;
  for (std::size_t k = 0; k < N; ++k) {
    const PhonationSample& x = s.samples[first + k];
    psub += x.P_sub_Pa;
    power += x.radiated_power_W;
    if (x.contact_pressure_Pa > kContactPressureFloor_Pa) pc_max = std::max(pc_max, x.contact_pressure_Pa);
  }
  const double Pm = mean_of(P);
  for (double v : P) p2 += (v - Pm) * (v - Pm);
  psub /= static_cast<double>(N);
  power /= static_cast<double>(N);
  m.subglottal_pressure_pa = psub;
  if (pc_max > 0) m.collision_pressure_max_pa = pc_max;
  if (psub * Umean > 0) m.vocal_efficiency = power / (psub * Umean);
  const double rms = std::sqrt(p2 / static_cast<double>(N));
  if (rms >= kHearingThreshold_Pa) {
    m.spl_lips_db = 20.0 * std::log10(rms / 20e-6);
    double ratio = 1.0;
    if (o.distance_m > 0 && o.lips_area_m2 > 0) {
      const double a = std::sqrt(o.lips_area_m2 / std::numbers::pi);
      ratio = std::min(1.0, 3.0 * std::numbers::pi * a / (16.0 * o.distance_m));
    }
    m.spl_db = *m.spl_lips_db + 20.0 * std::log10(ratio);
  }

  // Zero crossings and the oscillation test.
  std::vector<double> tc;  // crossing instants, in samples of the window
  std::vector<std::size_t> ic;
  for (std::size_t k = 1; k < N; ++k) {
    const double d0 = U[k - 1] - Umean, d1 = U[k] - Umean;
    if (d0 < 0 && d1 >= 0) {
      tc.push_back(static_cast<double>(k - 1) + d0 / (d0 - d1));
      ic.push_back(k);
    }
  }
  const double pp = *m.flow_max_m3s - *m.flow_min_m3s;
  auto pp_of = [&](std::size_t a, std::size_t b) {
    const auto [lo, hi] = std::minmax_element(U.begin() + static_cast<long>(a), U.begin() + static_cast<long>(b));
    return *hi - *lo;
  };
  const bool enough_cycles = tc.size() >= 4;
  const double f0 = enough_cycles ? fs * static_cast<double>(tc.size() - 1) / (tc.back() - tc.front()) : 0.0;
  m.oscillates = enough_cycles && pp >= std::max(1e-6, 0.05 * std::abs(Umean)) &&
                 pp_of(2 * N / 3, N) >= 0.5 * pp_of(0, N / 3) && f0 >= 40.0 && f0 <= 2000.0;
  if (!m.oscillates) return m;

  m.f0_hz = f0;
  const std::size_t M = tc.size();
  std::vector<double> T(M - 1), A(M - 1), ac(M - 1), mfdr(M - 1);
  std::vector<std::size_t> imin(M - 1);
  for (std::size_t c = 0; c + 1 < M; ++c) {
    T[c] = tc[c + 1] - tc[c];
    const std::size_t a = ic[c], b = ic[c + 1];
    const auto [plo, phi] = std::minmax_element(P.begin() + static_cast<long>(a), P.begin() + static_cast<long>(b));
    A[c] = *phi - *plo;
    const auto [ulo, uhi] = std::minmax_element(U.begin() + static_cast<long>(a), U.begin() + static_cast<long>(b));
    ac[c] = *uhi - *ulo;
    imin[c] = static_cast<std::size_t>(ulo - U.begin());
    double dmin = 0;
    for (std::size_t k = std::max<std::size_t>(a, 1); k < b; ++k) dmin = std::min(dmin, (U[k] - U[k - 1]) * fs);
    mfdr[c] = -dmin;
  }
  auto rel_variation = [](const std::vector<double>& v) {
    double d = 0;
    for (std::size_t i = 0; i + 1 < v.size(); ++i) d += std::abs(v[i + 1] - v[i]);
    const double mv = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    return v.size() < 2 || mv == 0 ? 0.0 : d / static_cast<double>(v.size() - 1) / mv;
  };
  m.jitter = rel_variation(T);
  m.shimmer = rel_variation(A);
  m.flow_ac_m3s = mean_of(ac);
  m.mfdr_m3s2 = mean_of(mfdr);
  if (*m.mfdr_m3s2 > 0) m.naq = *m.flow_ac_m3s * f0 / *m.mfdr_m3s2;

  // Quotients per cycle between successive flow minima.
  std::vector<double> oq, sq, cq;
  for (std::size_t c = 0; c + 1 < imin.size(); ++c) {
    const std::size_t a = imin[c], b = imin[c + 1];
    if (b <= a + 2) continue;
    const auto pk = static_cast<std::size_t>(std::max_element(U.begin() + static_cast<long>(a), U.begin() + static_cast<long>(b)) - U.begin());
    const double level = U[a] + 0.1 * (U[pk] - U[a]);
    double t_open = static_cast<double>(a), t_close = static_cast<double>(b);
    for (std::size_t k = a + 1; k <= pk; ++k)
      if (U[k] >= level) { t_open = static_cast<double>(k - 1) + (level - U[k - 1]) / (U[k] - U[k - 1]); break; }
    for (std::size_t k = pk + 1; k <= b; ++k)
      if (U[k] < level) { t_close = static_cast<double>(k - 1) + (U[k - 1] - level) / (U[k - 1] - U[k]); break; }
    const double period = static_cast<double>(b - a), tp = static_cast<double>(pk);
    oq.push_back((t_close - t_open) / period);
    cq.push_back((t_close - tp) / period);
    if (t_close > tp) sq.push_back((tp - t_open) / (t_close - tp));
  }
  if (!oq.empty()) m.open_quotient = mean_of(oq);
  if (!cq.empty()) m.closing_quotient = mean_of(cq);
  if (!sq.empty()) m.speed_quotient = mean_of(sq);

  // H1 − H2 of the flow.
  const std::vector<double> w = hann(N);
  std::vector<double> wx(N);
  for (std::size_t k = 0; k < N; ++k) wx[k] = w[k] * (U[k] - Umean);
  const double h1 = spectral_peak(wx, fs, 0.95 * f0, 1.05 * f0);
  const double h2 = spectral_peak(wx, fs, 1.95 * f0, 2.05 * f0);
  if (h1 > 0 && h2 > 0) m.h1_h2_db = 20.0 * std::log10(h1 / h2);
  if (rms >= kHearingThreshold_Pa) m.cpp_db = cepstral_peak_prominence(P, fs);
  return m;
}

}  // namespace vfbeam::phonation
