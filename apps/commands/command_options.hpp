#pragma once
/// \file command_options.hpp
/// The command-line options several commands share: how a value option is declared, whether
/// it was given, --format, the activations of posture and shape, the posture model's options,
/// the beam options (mesh, anterior condition, closure threshold, parameter file, refinements,
/// θ0) of beam, shape, sweep, batch, paper, fit and phonate, and the coupled model's options of
/// shape, sweep, batch, paper, compare, boundaries and fit.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vfbeam/cli/compare.hpp"
#include "vfbeam/cli/input_file.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"
#include "vfbeam/io/parameter_file.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"
#include "command_output.hpp"

namespace vfbeam::cli {

/// The largest closure threshold δ a vocal fold allows [m]: a millimetre is already most of a
/// bowed fold's largest half-gap.
constexpr double kMaxClosureThreshold_m = 1e-3;
/// An option taking a value: `meta` names the value's kind and unit in the help (instead of
/// CLI11's TEXT), `text` says what it is, its unit and its range; the default is the
/// variable's initial value, shown by the help when not empty.
inline CLI::Option* add_value(CLI::App* cmd, const std::string& flags, std::string& var, const std::string& meta,
                       const std::string& text) {
  CLI::Option* o = cmd->add_option(flags, var, text)->type_name(meta);
  if (!var.empty()) o->capture_default_str();
  return o;
}

/// True when the user gave option `flag` of `cmd`.
inline bool given(const CLI::App* cmd, const std::string& flag) { return cmd->get_option(flag)->count() > 0; }

/// --theta0 VALUE|posture: a number [rad], or the rest half-angle of the posture set.
inline double parse_theta0(const std::string& text, const std::string& set, const PostureOverrides& overrides) {
  if (text == "posture") return posture_rest_theta_g(set, overrides);
  try {
    return parse_number_in("--theta0", text, -1.5, 1.5);
  } catch (const InvalidInput&) {  // the option takes a word too: say both
    throw InvalidInput("--theta0", "'" + text + "' is neither a half-angle in radians, in [-1.5, 1.5], nor the word posture");
  }
}

/// --params FILE.json (or - for standard input).
inline void add_params_option(CLI::App* cmd, std::string& var) {
  add_value(cmd, "--params", var, "FILE.json",
            "JSON parameter file with beam and posture values (see `vfbeam params`; - reads standard input); "
            "default: the paper's tables and the posture set of --set");
}

inline ParameterFile read_parameter_file(const std::string& path) {
  return parse_parameter_file(read_input_file("--params", path));
}

/// The beam options shared by beam, shape, sweep, batch and paper.
struct BeamSetupArgs {
  std::string elements = std::to_string(CoupledSettings{}.elements), anterior = to_string(CoupledSettings{}.anterior),
              closure_threshold = format_value(PatternOptions{}.closure_threshold_m), params, theta0, foundation,
              posterior_spring, theory, poisson, shear_correction;
  /// `for_compare`: compare sets the theory itself and gives the refinements other defaults.
  /// `with_elements` false: the command declares --elements itself (another range).
  void add_to(CLI::App* cmd, bool for_compare = false, bool with_elements = true) {
    if (with_elements)
      add_value(cmd, "--elements", elements, "N", "cubic Hermite elements on the uniform mesh, in [1, " +
                                                      std::to_string(kMaxBeamElements) + "]");
    add_value(cmd, "--anterior", anterior, "full|simplified",
              "anterior moment condition: full (M_c(0) = -K_r (theta_G - w'(0) - theta0), the paper's "
              "simulations) or simplified (M_c(0) = -K_r (theta_G - theta0), its Section 3)");
    add_value(cmd, "--closure-threshold", closure_threshold, "M",
              "closure threshold delta [m], in [0, " + format_value(kMaxClosureThreshold_m) +
                  "]: the glottis counts as closed where the half-gap <= delta");
    add_params_option(cmd, params);
    if (for_compare) {
      add_value(cmd, "--foundation", foundation, "K_F",
                "the foundation model's k_f [N/m^2], in (0, " + format_value(kMaxFoundation_N_per_m2) +
                    "]; default: the parameter file's when > 0, else " + format_value(kCompareFoundation_N_per_m2));
      add_value(cmd, "--posterior-spring", posterior_spring, "K_P",
                "the posterior-spring model's K_p [N*m/rad], in (0, " + format_value(kMaxPosteriorSpring_N_m_per_rad) +
                    "]; default: the parameter file's when > 0, else " + format_value(kComparePosteriorSpring_N_m_per_rad));
    } else {
      add_value(cmd, "--foundation", foundation, "K_F",
                "Winkler foundation k_f of the connective tissue [N/m^2], in [0, " + format_value(kMaxFoundation_N_per_m2) +
                    "]; default: the parameter file's "
                "(0, the paper's model, without one)");
      add_value(cmd, "--posterior-spring", posterior_spring, "K_P",
                "posterior rotational spring K_p, M(L) = -K_p phi(L) (phi = w' for Euler-Bernoulli) [N*m/rad], in [0, " +
                    format_value(kMaxPosteriorSpring_N_m_per_rad) + "]; default: the parameter "
                "file's (0, the paper's free end, without one)");
      add_value(cmd, "--beam-theory", theory, "euler-bernoulli|timoshenko",
                "beam theory: euler-bernoulli (the paper) or timoshenko (shear deformation with the shear "
                "stiffness S = kappa (1 + strain) sum E_i A_i / (2 (1 + nu))); default: the parameter file's "
                "(euler-bernoulli without one)");
    }
    add_value(cmd, "--poisson", poisson, "NU",
              "Poisson's ratio nu of the layers in S (Timoshenko), in [0, 0.4999]; default: the parameter file's (" +
                  format_value(BeamParameters{}.poisson) + " without one)");
    add_value(cmd, "--shear-correction", shear_correction, "KAPPA",
              "shear correction factor kappa in S (Timoshenko), in [0.001, 1]; default: the parameter file's (5/6 "
              "without one)");
    add_value(cmd, "--theta0", theta0, "RAD|posture",
              "rest half-angle theta0 [rad], in [-1.5, 1.5], or 'posture' for the rest angle of --set; "
              "default: the parameter file's (" + format_value(BeamParameters{}.theta0_rad) + " without one)");
  }
  /// Fills the beam parameters, mesh size, anterior condition and closure threshold; with
  /// --params also the posture set (`set`, chosen by --set when `set_given`) and its overrides.
  void apply(std::string& set, bool set_given, PostureOverrides& overrides, BeamParameters& params_out,
             int& elements_out, AnteriorCondition& anterior_out, PatternOptions& pattern_out) const {
    if (!params.empty()) {
      const ParameterFile file = read_parameter_file(params);
      params_out = file.beam;
      overrides = file.posture;
      set = posture_set_with_file(file, set, set_given);
    }
    elements_out = parse_int_in("--elements", elements, 1, kMaxBeamElements);
    anterior_out = parse_choice<AnteriorCondition>(
        "--anterior", anterior, {{"full", AnteriorCondition::full}, {"simplified", AnteriorCondition::simplified}});
    pattern_out.closure_threshold_m = parse_length_in("--closure-threshold", closure_threshold, 0.0, kMaxClosureThreshold_m);
    if (!theta0.empty()) params_out.theta0_rad = parse_theta0(theta0, set, overrides);
    if (!foundation.empty()) params_out.foundation_N_per_m2 = parse_number_in("--foundation", foundation, 0.0, kMaxFoundation_N_per_m2);
    if (!posterior_spring.empty())
      params_out.K_p_N_m_per_rad = parse_number_in("--posterior-spring", posterior_spring, 0.0, kMaxPosteriorSpring_N_m_per_rad);
    if (!theory.empty())
      params_out.theory = parse_choice<BeamTheory>(
          "--beam-theory", theory, {{"euler-bernoulli", BeamTheory::euler_bernoulli}, {"timoshenko", BeamTheory::timoshenko}});
    if (!poisson.empty()) params_out.poisson = parse_number_in("--poisson", poisson, 0.0, 0.4999);
    if (!shear_correction.empty())
      params_out.shear_correction = parse_number_in("--shear-correction", shear_correction, 1e-3, 1.0);
  }
};

/// --format json|csv.
inline bool is_json(const std::string& format) {
  return parse_choice<bool>("--format", format, {{"json", true}, {"csv", false}});
}

/// The five activation options, shared by posture and shape (omitted activations are 0).
struct ActivationArgs {
  std::string lca = "0", ia = "0", pca = "0", ct = "0", ta = "0";
  void add_to(CLI::App* cmd, const std::string& ta_note = "") {
    add_value(cmd, "--lca", lca, "A", "lateral cricoarytenoid activation [-], in [0, 1]");
    add_value(cmd, "--ia", ia, "A", "interarytenoid activation [-], in [0, 1]");
    add_value(cmd, "--pca", pca, "A", "posterior cricoarytenoid activation [-], in [0, 1]");
    add_value(cmd, "--ct", ct, "A", "cricothyroid activation [-], in [0, 1]");
    add_value(cmd, "--ta", ta, "A", "thyroarytenoid activation [-], in [0, 1]" + ta_note);
  }
  Activations parse() const {
    return {parse_number_in("--lca", lca, 0.0, 1.0), parse_number_in("--ia", ia, 0.0, 1.0),
            parse_number_in("--pca", pca, 0.0, 1.0), parse_number_in("--ct", ct, 0.0, 1.0),
            parse_number_in("--ta", ta, 0.0, 1.0)};
  }
};

/// The posture model options shared by posture, shape, sweep, batch and paper.
struct PostureModelArgs {
  std::string set = CoupledSettings{}.set, collision = PostureModelOptions{}.collision ? "on" : "off",
              search = PostureModelOptions{}.search == CollisionSearch::original ? "original" : "closed-form";
  void add_to(CLI::App* cmd) {
    add_value(cmd, "--set", set, "NAME", "posture parameter set: Alzamendi2020 | Titze2006 | Palaparthi2019");
    add_value(cmd, "--collision", collision, "on|off", "arytenoid (vocal-process) collision reaction");
    add_value(cmd, "--collision-search", search, "original|closed-form",
              "collision angle: the original capped gradient descent, or the converged closed form");
  }
  /// Options given that have no effect.
  std::vector<std::string> ineffective(const CLI::App* cmd) const {
    if (collision == "off" && given(cmd, "--collision-search"))
      return {"--collision-search has no effect with --collision off"};
    return {};
  }
  PostureModelOptions parse() const {
    posture_parameter_set(set);  // validates the name
    PostureModelOptions o;
    o.collision = parse_choice<bool>("--collision", collision, {{"on", true}, {"off", false}});
    o.search = parse_choice<CollisionSearch>("--collision-search", search,
                                             {{"original", CollisionSearch::original},
                                              {"closed-form", CollisionSearch::closed_form}});
    return o;
  }
};

/// Options shared by shape, sweep and paper.
/// The --accuracy option of the commands that choose their mesh: its help text, and its value
/// [m] (0 when not given), refused together with --elements.
inline constexpr const char* kAccuracyHelp =
    "choose the mesh from --elements' default up so that the discretisation error's estimate is at most M [m], "
    "in [1e-9, 1e-4] (not with --elements)";
inline double parse_accuracy(const CLI::App* cmd, const std::string& accuracy) {
  if (accuracy.empty()) return 0.0;
  if (given(cmd, "--elements"))
    throw InvalidInput("--accuracy", "cannot be given with --elements: it chooses the mesh itself");
  return parse_length_in("--accuracy", accuracy, kMinAccuracy_m, kMaxAccuracy_m);
}

struct CoupledArgs {
  PostureModelArgs posture;
  BeamSetupArgs beam;
  std::string coupling = to_string(CoupledSettings{}.coupling);
  const CLI::App* cmd = nullptr;
  void add_to(CLI::App* c, bool for_compare = false) {
    posture.add_to(c);
    beam.add_to(c, for_compare);
    if (!for_compare)
      add_value(c, "--coupling", coupling, "one-way|two-way",
                "one-way (the paper: posture -> beam) or two-way (the fold's posterior reaction also acts on the "
                "arytenoid; posture and beam solved together, from the one-way solution)");
    cmd = c;
  }
  /// Options given that have no effect; printed on stderr.
  std::vector<std::string> ineffective(const char* command) const {
    std::vector<std::string> notes = posture.ineffective(cmd);
    print_warnings(command, notes);
    return notes;
  }
  CoupledSettings settings() const {
    CoupledSettings c;
    c.posture = posture.parse();
    c.set = posture.set;
    beam.apply(c.set, given(cmd, "--set"), c.posture_overrides, c.beam, c.elements, c.anterior, c.pattern);
    c.coupling = parse_choice<Coupling>("--coupling", coupling, {{"one-way", Coupling::one_way}, {"two-way", Coupling::two_way}});
    return c;
  }
};

}  // namespace vfbeam::cli
