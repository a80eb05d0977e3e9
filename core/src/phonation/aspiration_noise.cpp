#include "vfbeam/core/phonation/aspiration_noise.hpp"

#include <algorithm>
#include <cmath>

namespace vfbeam::phonation {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {
inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

NormalGenerator::NormalGenerator(std::uint64_t seed) {
  std::uint64_t sm = seed;
  for (auto& w : s_) w = splitmix64(sm);
}

std::uint64_t NormalGenerator::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double NormalGenerator::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double NormalGenerator::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double v1, v2, s;
  do {
    v1 = 2.0 * uniform() - 1.0;
    v2 = 2.0 * uniform() - 1.0;
    s = v1 * v1 + v2 * v2;
  } while (s >= 1.0 || s == 0.0);
  const double m = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v2 * m;
  has_spare_ = true;
  return v1 * m;
}

AspirationNoise::AspirationNoise(std::uint64_t seed, const Constants& k) : gen_(seed), k_(k) {}
AspirationNoise::AspirationNoise(std::uint64_t seed, const Constants& k, bool enabled)
    : gen_(seed), k_(k), enabled_(enabled) {}

double AspirationNoise::step(double U_g) {
  if (!enabled_) return 0.0;
  const double e = gen_.normal();
  const double u = 1.68 * u1_ - 0.72 * u2_ + 0.05 * (e - 0.9 * e1_);
  u2_ = u1_;
  u1_ = u;
  e1_ = e;
  const double Re = k_.rho_kg_m3 * U_g / (k_.length_m * k_.mu_Pa_s);
  const double Rc = k_.critical_reynolds;
  const double sigma = k_.gain * std::max(0.0, Re * Re - Rc * Rc);
  return Re > Rc ? sigma * u : 0.0;
}

}  // namespace vfbeam::phonation
