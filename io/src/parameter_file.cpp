#include "vfbeam/io/parameter_file.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {
namespace {

using nlohmann::json;

/// The beam object's numbers under their keys, and those of a layer's law: the one list that
/// the writer (to_json) and the reader (parameter_file_from_json) share.
struct BeamNumber {
  const char* key;
  double BeamParameters::*value;
};
constexpr std::array<BeamNumber, 9> kBeamNumbers{{{"L0_m", &BeamParameters::L0_m},
                                                  {"b_m", &BeamParameters::b_m},
                                                  {"theta0_rad", &BeamParameters::theta0_rad},
                                                  {"K_col_N_per_m2", &BeamParameters::K_col_N_per_m2},
                                                  {"K_r_N_m_per_rad", &BeamParameters::K_r_N_m_per_rad},
                                                  {"foundation_N_per_m2", &BeamParameters::foundation_N_per_m2},
                                                  {"K_p_N_m_per_rad", &BeamParameters::K_p_N_m_per_rad},
                                                  {"poisson", &BeamParameters::poisson},
                                                  {"shear_correction", &BeamParameters::shear_correction}}};
struct LawNumber {
  const char* key;
  double LayerLaw::*value;
};
constexpr std::array<LawNumber, 3> kLawNumbers{
    {{"m_Pa", &LayerLaw::m_Pa}, {"n", &LayerLaw::n}, {"sigma_a_max_Pa", &LayerLaw::sigma_a_max_Pa}}};

/// The keys of a JSON object.
std::set<std::string> keys_of(const json& obj) {
  std::set<std::string> keys;
  for (auto it = obj.begin(); it != obj.end(); ++it) keys.insert(it.key());
  return keys;
}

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
  if (!j.is_object()) throw InvalidInput(path.empty() ? "params" : path, "must be a JSON object");
  return j;
}

/// JSON text parsed, with an object that has the same key twice rejected (nlohmann's parser
/// would keep the last value without a word). The message names the key path ("beam.L0_m").
json parse_without_duplicate_keys(const std::string& text) {
  struct Open {
    bool array = false;
    std::string prefix;  ///< the key path of the members, e.g. "beam.layers."
    std::set<std::string> keys;
  };
  std::vector<Open> open;  // the objects and arrays being read, innermost last
  std::string key;         // the last key read
  const json::parser_callback_t reject_duplicates = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        Open o;
        o.array = event == json::parse_event_t::array_start;
        if (!open.empty()) o.prefix = open.back().array ? open.back().prefix : open.back().prefix + key + (o.array ? "[]." : ".");
        open.push_back(std::move(o));
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: open.pop_back(); break;
      case json::parse_event_t::key:
        key = parsed.get<std::string>();
        if (!open.back().keys.insert(key).second)
          throw InvalidInput(open.back().prefix + key, "the key is given twice in the same object; give each key once");
        break;
      case json::parse_event_t::value: break;
    }
    return true;
  };
  return json::parse(text, reject_duplicates);
}

void read_number(const json& obj, const std::string& path, const char* key, double& out) {
  auto it = obj.find(key);
  if (it == obj.end()) return;
  if (!it->is_number())
    throw InvalidInput(path + key, "must be a number, got " + it->dump(-1, ' ', false, json::error_handler_t::replace));
  out = it->get<double>();
}

/// The ranges the parameter file accepts for the lengths, areas, moduli and stiffnesses: wide
/// enough for any human vocal fold (newborn to adult male) and the material fits in the
/// literature, narrow enough that each value at either bound, with the other parameters at
/// their defaults, still gives converged solves (checked with `vfbeam shape`/`batch` on every
/// activation vector of {0, 0.5, 1}^5 and `vfbeam beam` from strain -0.6 to 0.6). Several
/// extremes at once can still fail to converge; that is reported as such (exit 1).
void require_physical_ranges(const BeamParameters& b) {
  // Membranous fold length: about 2.5 mm at birth, 8-11 mm in adult women, 14-21 mm in men.
  // Longer folds deflect so far (slopes > 0.6) that contact solves fail from about 30 mm.
  require_in_closed("beam.L0_m", b.L0_m, 1e-3, 0.025);
  // Inferior-superior thickness of the layers: 2-5 mm in humans.
  require_in_closed("beam.b_m", b.b_m, 1e-3, 0.015);
  // Penalty stiffness: below 1e6 N/m^2 the folds overlap by more than half a millimetre; above
  // 1e9 the contact problem is so stiff that Newton fails for some activations (at 5e9 for 23
  // of the 243).
  require_in_closed("beam.K_col_N_per_m2", b.K_col_N_per_m2, 1e6, 1e9);
  // Anterior rotational spring: 0 is a hinge, 1 N m/rad is 20 times the paper's value and holds
  // the anterior angle against the largest induced moments (about 0.01 N m).
  require_in_closed("beam.K_r_N_m_per_rad", b.K_r_N_m_per_rad, 0.0, 1.0);
  // The foundation, the posterior spring, Poisson's ratio and the shear correction:
  // BeamParameters::validate's ranges.
  for (Layer l : kLayers) {
    const std::string prefix = std::string("beam.layers.") + layer_name(l) + ".";
    const LayerParameters& p = b.layer(l);
    // Cross-sections: the cover (mucosa) and the ligament 1-50 mm^2; the TA muscle 20-100 mm^2
    // (a thinner TA leaves the fold too soft in bending for the contact solve at some
    // activations: 58 of 243 fail at 1 mm^2, 3 at 10 mm^2).
    if (l == Layer::ta) require_in_closed(prefix + "area_m2", p.area_m2, 2e-5, 1e-4);
    else require_in_closed(prefix + "area_m2", p.area_m2, 1e-6, 5e-5);
    // Scale and exponent of the exponential passive law: fits of vocal-fold tissue give
    // m of 1-10 kPa and n of 4-15 (an exponent below 0.5 leaves the fold too soft: at 0.1, 82
    // of the 243 grid activations fail, at 0.2, 7; at 0.5 none).
    require_in_closed(prefix + "m_Pa", p.law.m_Pa, 100.0, 1e5);
    require_in_closed(prefix + "n", p.law.n, 0.5, 30.0);
    // Largest active stress: about 0.1-0.3 MPa in skeletal muscle.
    require_in_closed(prefix + "sigma_a_max_Pa", p.law.sigma_a_max_Pa, 0.0, 1e6);
  }
}

}  // namespace

void to_json(json& j, const LayerParameters& p) {
  j = {{"area_m2", p.area_m2}};
  for (const LawNumber& n : kLawNumbers) j[n.key] = p.law.*n.value;
}

void to_json(json& j, const BeamParameters& b) {
  j = {{"theory", to_string(b.theory)}, {"layers", json::object()}};
  for (const BeamNumber& n : kBeamNumbers) j[n.key] = b.*n.value;
  for (Layer l : kLayers) j["layers"][layer_name(l)] = b.layer(l);
}

void from_json(const json& j, ParameterFile& f) { f = parameter_file_from_json(j); }

json to_json(const BeamParameters& b, const std::string& posture_set) {
  json posture = json::object();
  posture["set"] = posture_set;
  for (const auto& [key, value] : posture_parameter_values(posture_parameter_set(posture_set))) {
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) posture[key] = value;
    else posture[key.substr(0, dot)][key.substr(dot + 1)] = value;
  }
  return json{{"beam", b}, {"posture", posture}};
}

namespace {

void read_posture(const json& obj, ParameterFile& f) {
  require_object(obj, "posture");
  std::set<std::string> globals, tissues;
  std::map<std::string, std::set<std::string>> fields;
  for (const auto& [key, value] : posture_parameter_values(posture_parameter_set("Alzamendi2020"))) {
    (void)value;
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) {
      globals.insert(key);
    } else {
      tissues.insert(key.substr(0, dot));
      fields[key.substr(0, dot)].insert(key.substr(dot + 1));
    }
  }
  std::set<std::string> known = globals;
  known.insert(tissues.begin(), tissues.end());
  known.insert("set");
  reject_unknown(obj, "posture.", known);
  if (auto it = obj.find("set"); it != obj.end()) {
    if (!it->is_string()) throw InvalidInput("posture.set", "must be the name of a parameter set, got " + it->dump());
    f.posture_set = it->get<std::string>();
    try {
      posture_parameter_set(f.posture_set);
    } catch (const InvalidInput& e) {
      throw InvalidInput("posture.set", std::string(e.what()).substr(e.parameter().size() + 2));
    }
  }
  for (const std::string& g : globals) {
    double v = 0;
    if (obj.contains(g)) {
      read_number(obj, "posture.", g.c_str(), v);
      f.posture[g] = v;
    }
  }
  for (const std::string& t : tissues) {
    auto ti = obj.find(t);
    if (ti == obj.end()) continue;
    const std::string tp = "posture." + t + ".";
    require_object(*ti, "posture." + t);
    reject_unknown(*ti, tp, fields[t]);
    for (const std::string& field : fields[t]) {
      double v = 0;
      if (ti->contains(field)) {
        read_number(*ti, tp, field.c_str(), v);
        f.posture[t + "." + field] = v;
      }
    }
  }
}

}  // namespace

ParameterFile parse_parameter_file(const std::string& text) {
  json root;
  try {
    root = parse_without_duplicate_keys(text);
  } catch (const json::exception& e) {  // parse errors, number overflow, …
    throw InvalidInput("params", std::string("malformed JSON: ") + e.what());
  }
  return parameter_file_from_json(root);
}

ParameterFile parameter_file_from_json(const json& root) {
  ParameterFile f;
  require_object(root, "");
  reject_unknown(root, "", {"beam", "posture"});
  if (auto it = root.find("beam"); it != root.end()) {
    const std::string p = "beam.";
    const json& b = require_object(*it, "beam");
    reject_unknown(b, p, keys_of(json(BeamParameters{})));
    for (const BeamNumber& n : kBeamNumbers) read_number(b, p, n.key, f.beam.*n.value);
    if (auto th = b.find("theory"); th != b.end()) {
      if (!th->is_string())
        throw InvalidInput(p + "theory", "must be a string (euler-bernoulli | timoshenko), got " +
                                              th->dump(-1, ' ', false, json::error_handler_t::replace));
      f.beam.theory = beam_theory_from_string(p + "theory", th->get<std::string>());
    }
    if (auto lt = b.find("layers"); lt != b.end()) {
      const json& layers = require_object(*lt, p + "layers");
      reject_unknown(layers, p + "layers.", keys_of(json(BeamParameters{})["layers"]));
      for (Layer l : kLayers) {
        auto li = layers.find(layer_name(l));
        if (li == layers.end()) continue;
        const std::string lp = p + "layers." + layer_name(l) + ".";
        const json& lo = require_object(*li, lp.substr(0, lp.size() - 1));
        reject_unknown(lo, lp, keys_of(json(LayerParameters{})));
        LayerParameters& dst = f.beam.layer(l);
        read_number(lo, lp, "area_m2", dst.area_m2);
        for (const LawNumber& n : kLawNumbers) read_number(lo, lp, n.key, dst.law.*n.value);
      }
    }
  }
  if (auto it = root.find("posture"); it != root.end()) read_posture(*it, f);
  require_physical_ranges(f.beam);
  try {
    f.beam.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput("beam." + e.parameter(), std::string(e.what()).substr(e.parameter().size() + 2));
  }
  posture_parameters(f.posture_set.empty() ? "Alzamendi2020" : f.posture_set, f.posture);
  return f;
}

ParameterFile load_parameter_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InvalidInput("params", "cannot read file '" + path + "': it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("params", "cannot read file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InvalidInput("params", "error reading file '" + path + "'");
  return parse_parameter_file(ss.str());
}

std::string posture_set_with_file(const ParameterFile& file, const std::string& set, bool set_given) {
  if (file.posture_set.empty()) return set;
  if (!set_given) return file.posture_set;
  if (file.posture_set != set)
    throw InvalidInput("set", "'" + set + "' differs from the parameter file's posture set '" + file.posture_set +
                                  "' (posture.set); give one of them, or the same in both");
  return set;
}

}  // namespace vfbeam
