#include <catch2/catch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "vfbeam/io/parameter_file.hpp"
#include "vfbeam/core/invalid_input.hpp"

using namespace vfbeam;

TEST_CASE("parameter file: defaults round-trip, partial files override, errors name the key",
          "[solvers]") {
  const ParameterFile defaults;
  const ParameterFile back = parse_parameter_file(to_json(defaults.beam).dump());
  CHECK(back.beam.L0_m == defaults.beam.L0_m);
  CHECK(back.beam.layer(Layer::ta).law.sigma_a_max_Pa == defaults.beam.layer(Layer::ta).law.sigma_a_max_Pa);
  CHECK(to_json(back.beam, back.posture_set) == to_json(defaults.beam));

  const ParameterFile partial = parse_parameter_file(R"({"beam": {"theta0_rad": 0.24789, "layers": {"lig": {"n": 12}}}})");
  CHECK(partial.beam.theta0_rad == 0.24789);
  CHECK(partial.beam.layer(Layer::lig).law.n == 12);
  CHECK(partial.beam.layer(Layer::lig).law.m_Pa == defaults.beam.layer(Layer::lig).law.m_Pa);

  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"K_r": 1}})"), Catch::Contains("beam.K_r"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beem": {}})"), Catch::Contains("beem"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"b_m": "5"}})"), Catch::Contains("beam.b_m"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"b_m": -5}})"), Catch::Contains("beam.b_m"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"layers": {"ta": []}}})"), Catch::Contains("beam.layers.ta"));
  CHECK_THROWS_WITH(parse_parameter_file(R"([1, 2])"), Catch::Contains("params"));
  CHECK_THROWS_WITH(parse_parameter_file("{"), Catch::Contains("malformed"));
  CHECK_THROWS_AS(parse_parameter_file(""), InvalidInput);
}

TEST_CASE("parameter file: inputs found by the fuzzer are clean rejections", "[solvers]") {
  // Number overflow (json::out_of_range, not a parse_error) once escaped as an exception.
  CHECK_THROWS_AS(parse_parameter_file("55555555E5555E\xd0{\"b2222EEE22"), InvalidInput);
  CHECK_THROWS_AS(parse_parameter_file("1e99999"), InvalidInput);
  // Invalid UTF-8 inside a value that is reported in the message.
  CHECK_THROWS_AS(parse_parameter_file("{\"beam\": {\"b_m\": \"\xff\xfe\"}}"), InvalidInput);
}

TEST_CASE("parameter file: a key given twice is an error naming its path", "[solvers]") {
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"L0_m": 0.015, "L0_m": 0.02}})"),
                    "beam.L0_m: the key is given twice in the same object; give each key once");
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {}, "beam": {}})"), Catch::StartsWith("beam: the key is given twice"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"layers": {"ta": {"n": 8, "m_Pa": 900, "n": 9}}}})"),
                    Catch::StartsWith("beam.layers.ta.n: the key is given twice"));
  // The same key in different objects is fine.
  const ParameterFile f = parse_parameter_file(R"({"beam": {"layers": {"muc": {"n": 6}, "lig": {"n": 11}, "ta": {"n": 9}}}})");
  CHECK(f.beam.layer(Layer::muc).law.n == 6);
  CHECK(f.beam.layer(Layer::lig).law.n == 11);
  CHECK(f.beam.layer(Layer::ta).law.n == 9);
}

TEST_CASE("parameter file: lengths, areas, moduli and stiffnesses have physical ranges", "[solvers]") {
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"L0_m": 1}})"),
                    "beam.L0_m: value 1 is outside the allowed range [0.001, 0.025]");
  const std::vector<std::pair<std::string, std::string>> bad{
      {R"({"beam": {"L0_m": 0.0009}})", "beam.L0_m"},
      {R"({"beam": {"b_m": 0.02}})", "beam.b_m: value 0.02 is outside the allowed range [0.001, 0.015]"},
      {R"({"beam": {"K_col_N_per_m2": 1e10}})", "beam.K_col_N_per_m2: value 1e+10 is outside the allowed range [1000000, 1000000000]"},
      {R"({"beam": {"K_r_N_m_per_rad": 2}})", "beam.K_r_N_m_per_rad: value 2 is outside the allowed range [0, 1]"},
      {R"({"beam": {"layers": {"muc": {"area_m2": 1e-7}}}})", "beam.layers.muc.area_m2: value 1e-07 is outside the allowed range [1e-06, 5e-05]"},
      {R"({"beam": {"layers": {"ta": {"area_m2": 1e-5}}}})", "beam.layers.ta.area_m2: value 1e-05 is outside the allowed range [2e-05, 0.0001]"},
      {R"({"beam": {"layers": {"lig": {"m_Pa": 1e6}}}})", "beam.layers.lig.m_Pa: value 1000000 is outside the allowed range [100, 100000]"},
      {R"({"beam": {"layers": {"lig": {"n": 31}}}})", "beam.layers.lig.n"},
      {R"({"beam": {"layers": {"ta": {"sigma_a_max_Pa": 2e6}}}})", "beam.layers.ta.sigma_a_max_Pa"},
  };
  for (const auto& [text, message] : bad) {
    INFO(text);
    CHECK_THROWS_WITH(parse_parameter_file(text), Catch::StartsWith(message));
  }
  // The bounds themselves are accepted.
  CHECK_NOTHROW(parse_parameter_file(R"({"beam": {"L0_m": 0.001, "b_m": 0.015, "K_col_N_per_m2": 1e9, "K_r_N_m_per_rad": 0,
      "layers": {"muc": {"area_m2": 5e-5, "m_Pa": 100, "n": 30}, "ta": {"area_m2": 2e-5, "sigma_a_max_Pa": 1e6}}}})"));
}

TEST_CASE("parameter file: the posture section replaces values of a set, by key", "[solvers]") {
  // The full file of a set gives that set back value by value.
  for (const std::string& set : posture_set_names()) {
    const ParameterFile f = parse_parameter_file(to_json(BeamParameters{}, set).dump());
    CHECK(f.posture_set == set);
    const PostureParameters from_file = posture_parameters(f.posture_set, f.posture);
    const auto expected = posture_parameter_values(posture_parameter_set(set));
    const auto got = posture_parameter_values(from_file);
    REQUIRE(got.size() == expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].first == expected[k].first);
      CHECK(got[k].second == expected[k].second);
    }
  }
  // A partial section changes only what it names; Lg0 follows the TA's rest length.
  const ParameterFile f = parse_parameter_file(R"({"posture": {"M_a_kg": 2e-3, "TA": {"L0_m": 0.016, "sigma_m_Pa": 2e5}}})");
  CHECK(f.posture_set.empty());
  const PostureParameters p = posture_parameters("Titze2006", f.posture);
  const PostureParameters base = posture_parameter_set("Titze2006");
  CHECK(p.M_a_kg == 2e-3);
  CHECK(p[Tissue::ta].L0_m == 0.016);
  CHECK(p.Lg0_m == 0.016);
  CHECK(p[Tissue::ta].sigma_m_Pa == 2e5);
  CHECK(p[Tissue::lca].sigma_m_Pa == base[Tissue::lca].sigma_m_Pa);
  CHECK(p.x_caj_m == base.x_caj_m);

  CHECK_THROWS_WITH(parse_parameter_file(R"({"posture": {"TA": {"L0": 1}}})"), Catch::Contains("posture.TA.L0"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"posture": {"XX": {}}})"), Catch::Contains("posture.XX"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"posture": {"M_a_kg": -1}})"), Catch::Contains("posture.M_a_kg"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"posture": {"LCA": {"eps1": 0.5}}})"), Catch::Contains("posture.LCA.eps1"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"posture": {"set": "Nobody"}})"), Catch::Contains("posture.set"));
  CHECK_THROWS_WITH(posture_parameters("Alzamendi2020", {{"TA.alpha", 2.0}}), Catch::Contains("posture.TA.alpha"));
  // cos_phi divides the CT strain: 0 (and a negative pull) is refused, naming (0, 1].
  for (double bad : {0.0, -0.5, 1.5})
    CHECK_THROWS_WITH(posture_parameters("Alzamendi2020", {{"cos_phi", bad}}),
                      Catch::Contains("posture.cos_phi") && Catch::Contains("(0, 1]"));
  CHECK(posture_parameters("Alzamendi2020", {{"cos_phi", 1.0}}).cos_phi == 1.0);

  // The file's set against a caller's choice.
  ParameterFile named;
  named.posture_set = "Titze2006";
  CHECK(posture_set_with_file(named, "Alzamendi2020", false) == "Titze2006");
  CHECK(posture_set_with_file(named, "Titze2006", true) == "Titze2006");
  CHECK_THROWS_WITH(posture_set_with_file(named, "Palaparthi2019", true), Catch::Contains("posture.set"));
  CHECK(posture_set_with_file(ParameterFile{}, "Palaparthi2019", true) == "Palaparthi2019");
}
