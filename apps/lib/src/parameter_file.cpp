#include "vfbeam/cli/parameter_file.hpp"

#include <set>
#include <sstream>

#include "vfbeam/cli/input_file.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {
namespace {

using nlohmann::json;

void reject_unknown(const json& obj, const std::string& path, const std::set<std::string>& known) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!known.count(it.key()))
      throw InvalidInput(path + it.key(), "unknown key (allowed: " + [&] {
        std::string s;
        for (const auto& k : known) s += (s.empty() ? "" : ", ") + k;
        return s;
      }() + ")");
}

const json& require_object(const json& j, const std::string& path) {
  if (!j.is_object()) throw InvalidInput(path.empty() ? "--params" : path, "must be a JSON object");
  return j;
}

void read_number(const json& obj, const std::string& path, const char* key, double& out) {
  auto it = obj.find(key);
  if (it == obj.end()) return;
  if (!it->is_number())
    throw InvalidInput(path + key, "must be a number, got " + it->dump(-1, ' ', false, json::error_handler_t::replace));
  out = it->get<double>();
}

}  // namespace

json to_json(const ParameterFile& f) {
  const BeamParameters& b = f.beam;
  json layers = json::object();
  for (Layer l : kLayers) {
    const LayerParameters& p = b.layer(l);
    layers[layer_name(l)] = {{"area_m2", p.area_m2},
                             {"m_Pa", p.law.m_Pa},
                             {"n", p.law.n},
                             {"sigma_a_max_Pa", p.law.sigma_a_max_Pa}};
  }
  return json{{"beam",
               {{"L0_m", b.L0_m},
                {"b_m", b.b_m},
                {"theta0_rad", b.theta0_rad},
                {"K_col_N_per_m2", b.K_col_N_per_m2},
                {"K_r_N_m_per_rad", b.K_r_N_m_per_rad},
                {"layers", layers}}}};
}

ParameterFile parse_parameter_file(const std::string& text) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, number overflow, …
    throw InvalidInput("--params", std::string("malformed JSON: ") + e.what());
  }
  ParameterFile f;
  require_object(root, "");
  reject_unknown(root, "", {"beam"});
  if (auto it = root.find("beam"); it != root.end()) {
    const std::string p = "beam.";
    const json& b = require_object(*it, "beam");
    reject_unknown(b, p, {"L0_m", "b_m", "theta0_rad", "K_col_N_per_m2", "K_r_N_m_per_rad", "layers"});
    read_number(b, p, "L0_m", f.beam.L0_m);
    read_number(b, p, "b_m", f.beam.b_m);
    read_number(b, p, "theta0_rad", f.beam.theta0_rad);
    read_number(b, p, "K_col_N_per_m2", f.beam.K_col_N_per_m2);
    read_number(b, p, "K_r_N_m_per_rad", f.beam.K_r_N_m_per_rad);
    if (auto lt = b.find("layers"); lt != b.end()) {
      const json& layers = require_object(*lt, p + "layers");
      reject_unknown(layers, p + "layers.", {"muc", "lig", "ta"});
      for (Layer l : kLayers) {
        auto li = layers.find(layer_name(l));
        if (li == layers.end()) continue;
        const std::string lp = p + "layers." + layer_name(l) + ".";
        const json& lo = require_object(*li, lp.substr(0, lp.size() - 1));
        reject_unknown(lo, lp, {"area_m2", "m_Pa", "n", "sigma_a_max_Pa"});
        LayerParameters& dst = f.beam.layer(l);
        read_number(lo, lp, "area_m2", dst.area_m2);
        read_number(lo, lp, "m_Pa", dst.law.m_Pa);
        read_number(lo, lp, "n", dst.law.n);
        read_number(lo, lp, "sigma_a_max_Pa", dst.law.sigma_a_max_Pa);
      }
    }
  }
  try {
    f.beam.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput("beam." + e.parameter(), std::string(e.what()).substr(e.parameter().size() + 2));
  }
  return f;
}

ParameterFile load_parameter_file(const std::string& path) {
  return parse_parameter_file(read_input_file("--params", path));
}

}  // namespace vfbeam::cli
