#include "vfbeam/solvers/phonation/replay.hpp"

#include <sstream>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

std::vector<ReplaySample> read_replay_trace(std::istream& in, const std::string& source,
                                            const std::string& parameter) {
  std::string line;
  std::vector<int> col(std::size(kReplayColumns), -1);
  bool have_header = false;
  std::vector<ReplaySample> trace;
  long row = 0;
  std::vector<double> v;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    {
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    }
    if (!have_header) {
      for (std::size_t j = 0; j < std::size(kReplayColumns); ++j)
        for (std::size_t c = 0; c < cells.size(); ++c)
          if (cells[c] == kReplayColumns[j]) col[j] = static_cast<int>(c);
      for (std::size_t j = 0; j < std::size(kReplayColumns); ++j)
        if (col[j] < 0) throw InvalidInput(parameter, "'" + source + "' has no column " + kReplayColumns[j]);
      have_header = true;
      continue;
    }
    v.assign(std::size(kReplayColumns), 0.0);
    for (std::size_t j = 0; j < v.size(); ++j) {
      const auto c = static_cast<std::size_t>(col[j]);
      if (c >= cells.size())
        throw InvalidInput(parameter, "'" + source + "' line " + std::to_string(row) + " has too few columns");
      try {
        v[j] = std::stod(cells[c]);
      } catch (const std::exception&) {
        throw InvalidInput(parameter, "'" + source + "' line " + std::to_string(row) + ": '" + cells[c] +
                                          "' is not a number");
      }
    }
    ReplaySample s;
    s.lung_pressure_Pa = v[0];
    BodyCoverParameters& p = s.params;
    p.L_g_m = v[1];
    p.T_g_m = v[2];
    p.T_u_m = v[3];
    p.T_l_m = v[4];
    p.xi01_m = v[5];
    p.xi02_m = v[6];
    p.k_u_N_m = v[7];
    p.k_l_N_m = v[8];
    p.k_c_N_m = v[9];
    p.k_b_N_m = v[10];
    p.m_u_kg = v[11];
    p.m_l_kg = v[12];
    p.m_b_kg = v[13];
    p.pgo_area_m2 = v[14];
    trace.push_back(s);
  }
  if (trace.empty()) throw InvalidInput(parameter, "'" + source + "' holds no samples");
  return trace;
}

PhonationSignals replay_phonation(const std::vector<ReplaySample>& trace, const ReplayOptions& o) {
  PhonationSystem sys(o.vocal_tract, o.subglottal, TbcmVariant{o.reference_compatible}, false, 1);
  PhonationSignals sig;
  sig.fs_hz = sys.fs_hz();
  sig.samples.reserve(trace.size());
  if (trace.empty()) return sig;
  sys.init(trace.front().params);
  for (const auto& s : trace) sig.samples.push_back(sys.step(s.params, s.lung_pressure_Pa));
  return sig;
}

}  // namespace vfbeam::phonation
