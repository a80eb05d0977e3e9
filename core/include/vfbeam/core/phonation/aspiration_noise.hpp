#pragma once
/// \file aspiration_noise.hpp
/// Aspiration noise (docs/phonation.md §7.3) from a portable, seeded generator: the same stream
/// on every platform and compiler.
///
/// Generator: xoshiro256** (Blackman & Vigna 2018) seeded by four outputs of splitmix64 from
/// the user's seed. Uniforms: the top 53 bits of a draw, u = (x >> 11)·2⁻⁵³ ∈ [0, 1).
/// Normal transform: Marsaglia's polar method (two uniforms v1, v2 in (−1, 1) accepted when
/// 0 < s = v1² + v2² < 1; the pair v·√(−2 ln s / s), the second kept for the next call). It uses
/// only +, ×, √ (exactly rounded by IEEE 754) and one std::log, so streams agree bit for bit
/// wherever the C library's log is correctly rounded and to an ulp otherwise.
#include <cstdint>

namespace vfbeam::phonation {

/// splitmix64 (Steele, Lea & Flood 2014): one step of the state, returns the mixed output.
std::uint64_t splitmix64(std::uint64_t& state);

/// xoshiro256** with a standard normal transform (see the file comment).
class NormalGenerator {
public:
  explicit NormalGenerator(std::uint64_t seed = 1);
  std::uint64_t next_u64();
  double uniform();   ///< [0, 1)
  double normal();    ///< N(0, 1), polar method

private:
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

struct AspirationNoiseConstants {
  double rho_kg_m3 = 1.146, mu_Pa_s = 18.36922e-6;
  double length_m = 19.8e-3;        ///< L_f, the length scale of Re [m]
  double critical_reynolds = 1200;  ///< Re_c
  double gain = 1e-12;              ///< σ per (Re² − Re_c²) [m³/s]
};

/// The reference's coloured aspiration noise (§7.3): Re = ρU_g/(L_f μ),
/// σ = 1e-12·max(0, Re² − Re_c²), u[n] = 1.68u[n−1] − 0.72u[n−2] + 0.05(ε[n] − 0.9ε[n−1]),
/// U_n = σ·u[n]. The filter runs every sample; U_n is zero while Re ≤ Re_c.
class AspirationNoise {
public:
  using Constants = AspirationNoiseConstants;
  explicit AspirationNoise(std::uint64_t seed = 1, const Constants& k = {});
  AspirationNoise(std::uint64_t seed, const Constants& k, bool enabled);
  /// The noise flow U_n [m³/s] added to the glottal flow U_g [m³/s] at this sample.
  double step(double U_g_m3s);

private:
  NormalGenerator gen_;
  Constants k_;
  bool enabled_ = true;
  double u1_ = 0, u2_ = 0, e1_ = 0;
};

}  // namespace vfbeam::phonation
