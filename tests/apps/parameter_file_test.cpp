#include <catch2/catch.hpp>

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
