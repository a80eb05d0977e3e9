#include "vfbeam/core/phonation/wave_reflection_tract.hpp"

#include <cmath>
#include <numbers>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

WaveReflectionLine::WaveReflectionLine(const TractAreaFunction& tract, double loss_coefficient)
    : area_(tract.area_m2) {
  tract.validate("tract");
  require_in_closed("loss_coefficient", loss_coefficient, 0.0, 1.0);
  const std::size_t n = area_.size();
  att_.resize(n);
  refl_.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) att_[k] = 1.0 - loss_coefficient / std::sqrt(area_[k]) * tract.section_length_m;
  for (std::size_t k = 0; k + 1 < n; ++k) refl_[k] = (area_[k] - area_[k + 1]) / (area_[k] + area_[k + 1]);
  reset();
}

void WaveReflectionLine::reset() {
  out.assign(area_.size(), 0.0);
  in.assign(area_.size(), 0.0);
}

void WaveReflectionLine::scatter(std::size_t first) {
  const std::size_t n = area_.size();
  for (std::size_t k = first; k + 1 < n; k += 2) {
    const double f = att_[k] * out[k];
    const double b = att_[k + 1] * in[k + 1];
    const double r = refl_[k];
    out[k + 1] = (1.0 + r) * f - r * b;
    in[k] = r * f + (1.0 - r) * b;
  }
}

SupraglottalTract::SupraglottalTract(const TractAreaFunction& tract, const AcousticConstants& k,
                                     double loss_coefficient)
    : line_(tract, loss_coefficient), k_(k) {
  // Lip radiation: a piston in an infinite baffle (parallel R–L), bilinear (§8.1).
  const double pi = std::numbers::pi;
  const double I = (2.0 * k_.fs_hz / k_.c_m_s) * (8.0 / 3.0) * std::sqrt(last_area_m2() / (pi * pi * pi));
  const double R = 128.0 / (9.0 * pi * pi);
  b1_ = I - R + R * I;
  b2_ = I + R + R * I;
  c1_ = I - R - R * I;
  c2_ = -I - R + R * I;
  reset();
}

void SupraglottalTract::reset() {
  line_.reset();
  f_last_prev_ = 0;
  p_out_ = 0;
  lip_power_ = 0;
}

void SupraglottalTract::step(double U) {
  const std::size_t n = line_.sections();
  auto& F = line_.out;
  auto& B = line_.in;
  // Injection at the glottis, total reflection of the incident wave (r_e = 1, §8.1).
  F[0] = (k_.rho_kg_m3 * k_.c_m_s / line_.area_m2(0)) * U + line_.attenuation(0) * B[0];
  line_.scatter(1);
  // Lip end: the forward waves of one and two samples ago reach the radiation load.
  const double aN = line_.attenuation(n - 1);
  const double f1 = aN * F[n - 1], f2 = aN * f_last_prev_;
  B[n - 1] = (c1_ / b2_) * f2 + (c2_ / b2_) * f1 + (b1_ / b2_) * B[n - 1];
  p_out_ = ((c1_ - b1_) / b2_) * f2 + ((b2_ + c2_) / b2_) * f1 + (b1_ / b2_) * p_out_;
  lip_power_ = line_.area_m2(n - 1) / (k_.rho_kg_m3 * k_.c_m_s) * (f1 * f1 - B[n - 1] * B[n - 1]);
  f_last_prev_ = F[n - 1];
  line_.scatter(0);
}

SubglottalTract::SubglottalTract(const TractAreaFunction& tract, const AcousticConstants& k,
                                 double loss_coefficient, double lung_reflection)
    : line_(tract, loss_coefficient), k_(k), r_end_(lung_reflection) {
  require_in_closed("lung_reflection", lung_reflection, -1.0, 1.0);
}

void SubglottalTract::reset() { line_.reset(); }

void SubglottalTract::step(double U, double P_L) {
  const std::size_t n = line_.sections();
  auto& F = line_.out;
  auto& B = line_.in;
  // Injection: the flow leaves the tract upwards (r_s = 1, §8.2).
  F[0] = -(k_.rho_kg_m3 * k_.c_m_s / line_.area_m2(0)) * U + line_.attenuation(0) * B[0];
  line_.scatter(1);
  B[n - 1] = P_L + r_end_ * line_.attenuation(n - 1) * F[n - 1];
  line_.scatter(0);
}

}  // namespace vfbeam::phonation
