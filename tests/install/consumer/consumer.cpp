// Uses the installed vfbeam: a coupled point solve of the paper's complete-closure case
// (a_lca = a_ia = 0.45, a_ta = 0.7) must converge with the pattern `complete`.
#include <cstdio>
#include <cstring>

#include "vfbeam/vfbeam.hpp"

int main() {
  vfbeam::CoupledModel model(vfbeam::CoupledSettings{});
  const vfbeam::CoupledSolution s = model.solve(vfbeam::Activations{0.45, 0.45, 0.0, 0.0, 0.7});
  std::printf("vfbeam %s: %s, %s, strain %.5f\n", vfbeam::version_string, vfbeam::to_string(s.status),
              vfbeam::to_string(s.shape.pattern), s.load.strain);
  const bool ok = vfbeam::succeeded(s.status) && s.shape.pattern == vfbeam::Pattern::complete &&
                  std::strcmp(vfbeam::version_string, VFBEAM_VERSION_STRING) == 0;
  return ok ? 0 : 1;
}
