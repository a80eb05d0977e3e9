#include <catch2/catch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "vfbeam/cli/parameter_file.hpp"
#include "vfbeam/core/invalid_input.hpp"

using namespace vfbeam;
using namespace vfbeam::cli;

TEST_CASE("parameter file: defaults round-trip, partial files override, errors name the key",
          "[apps]") {
  const ParameterFile defaults;
  const ParameterFile back = parse_parameter_file(to_json(defaults).dump());
  CHECK(back.beam.L0_m == defaults.beam.L0_m);
  CHECK(back.beam.layer(Layer::ta).law.sigma_a_max_Pa == defaults.beam.layer(Layer::ta).law.sigma_a_max_Pa);
  CHECK(to_json(back) == to_json(defaults));

  const ParameterFile partial = parse_parameter_file(R"({"beam": {"theta0_rad": 0.24789, "layers": {"lig": {"n": 12}}}})");
  CHECK(partial.beam.theta0_rad == 0.24789);
  CHECK(partial.beam.layer(Layer::lig).law.n == 12);
  CHECK(partial.beam.layer(Layer::lig).law.m_Pa == defaults.beam.layer(Layer::lig).law.m_Pa);

  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"K_r": 1}})"), Catch::Contains("beam.K_r"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beem": {}})"), Catch::Contains("beem"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"b_m": "5"}})"), Catch::Contains("beam.b_m"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"b_m": -5}})"), Catch::Contains("beam.b_m"));
  CHECK_THROWS_WITH(parse_parameter_file(R"({"beam": {"layers": {"ta": []}}})"), Catch::Contains("beam.layers.ta"));
  CHECK_THROWS_WITH(parse_parameter_file(R"([1, 2])"), Catch::Contains("--params"));
  CHECK_THROWS_WITH(parse_parameter_file("{"), Catch::Contains("malformed"));
  CHECK_THROWS_AS(parse_parameter_file(""), InvalidInput);
}

TEST_CASE("parameter file: inputs found by the fuzzer are clean rejections", "[apps]") {
  // Number overflow (json::out_of_range, not a parse_error) once escaped as an exception.
  CHECK_THROWS_AS(parse_parameter_file("55555555E5555E\xd0{\"b2222EEE22"), InvalidInput);
  CHECK_THROWS_AS(parse_parameter_file("1e99999"), InvalidInput);
  // Invalid UTF-8 inside a value that is reported in the message.
  CHECK_THROWS_AS(parse_parameter_file("{\"beam\": {\"b_m\": \"\xff\xfe\"}}"), InvalidInput);
}

TEST_CASE("parameter file: a key given twice is an error naming its path", "[apps]") {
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

TEST_CASE("parameter file: lengths, areas, moduli and stiffnesses have physical ranges", "[apps]") {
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
