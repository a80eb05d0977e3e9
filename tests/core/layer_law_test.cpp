#include <catch2/catch.hpp>
#include <cmath>

#include "vfbeam/core/layer_law.hpp"

using vfbeam::LayerLaw;

TEST_CASE("layer law is odd in strain and its tangent matches finite differences", "[core]") {
  const LayerLaw law{1.5e3, 7.0, 0.0};
  for (double e : {-0.4, -0.1, -1e-3, 1e-3, 0.05, 0.3}) {
    CHECK(law.stress_Pa(-e, 0.0) == Approx(-law.stress_Pa(e, 0.0)).epsilon(1e-14));
    const double h = 1e-6;
    const double fd = (law.stress_Pa(e + h, 0.0) - law.stress_Pa(e - h, 0.0)) / (2 * h);
    CHECK(law.tangent_modulus_Pa(e) == Approx(fd).epsilon(1e-7));
    const double fd2 = (law.tangent_modulus_Pa(e + h) - law.tangent_modulus_Pa(e - h)) / (2 * h);
    CHECK(law.tangent_modulus_slope_Pa(e) == Approx(fd2).epsilon(1e-7));
  }
  CHECK(law.tangent_modulus_slope_Pa(0.0) == 0.0);
  CHECK(law.stress_Pa(0.0, 0.0) == 0.0);
  CHECK(law.tangent_modulus_Pa(0.0) == Approx(1.5e3 * 7.0));
}

TEST_CASE("active stress adds a constant a * sigma_a_max", "[core]") {
  const LayerLaw ta{1.0e3, 8.0, 105e3};
  for (double e : {-0.3, 0.0, 0.2})
    CHECK(ta.stress_Pa(e, 0.7) - ta.stress_Pa(e, 0.0) == Approx(0.7 * 105e3).epsilon(1e-12));
  CHECK(ta.stress_Pa(0.1, 0.0) == Approx(1.0e3 * (std::exp(0.8) - 1.0)).epsilon(1e-14));
}
