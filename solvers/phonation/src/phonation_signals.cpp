#include "vfbeam/solvers/phonation/phonation_signals.hpp"

#include <cstdio>

namespace vfbeam::phonation {

void write_signals_csv(std::ostream& out, const PhonationSignals& s, bool velocities) {
  out << "t_s,a_g_m2,a_m_m2,a_PGO_m2,Ug_m3s,Ut_m3s,Psub_Pa,Psup_Pa,Pout_Pa,xu_m,xl_m,xb_m,alpha_u,alpha_l";
  if (velocities) out << ",vu_ms,vl_ms,vb_ms";
  out << '\n';
  char buf[64];
  auto put = [&](double x, bool first = false) {
    std::snprintf(buf, sizeof buf, "%.12g", x);
    if (!first) out << ',';
    out << buf;
  };
  for (std::size_t n = 0; n < s.samples.size(); ++n) {
    const PhonationSample& p = s.samples[n];
    put(static_cast<double>(n + 1) / s.fs_hz, true);
    put(p.a_g_m2); put(p.a_m_m2); put(p.a_pgo_m2); put(p.U_g_m3s); put(p.U_t_m3s);
    put(p.P_sub_Pa); put(p.P_sup_Pa); put(p.P_out_Pa);
    put(p.state.x_u_m); put(p.state.x_l_m); put(p.state.x_b_m); put(p.alpha_u); put(p.alpha_l);
    if (velocities) { put(p.state.v_u_m_s); put(p.state.v_l_m_s); put(p.state.v_b_m_s); }
    out << '\n';
  }
}

}  // namespace vfbeam::phonation
