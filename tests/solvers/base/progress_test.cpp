#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "vfbeam/solvers/base/progress.hpp"

using namespace vfbeam;

TEST_CASE("a callback of the line alone becomes a ProgressCallback that passes the message and its answer",
          "[solvers][progress]") {
  std::vector<std::string> seen;
  const std::function<bool(const std::string&)> lines = [&](const std::string& l) {
    seen.push_back(l);
    return l != "stop";
  };
  const ProgressCallback p = progress_lines(lines);
  REQUIRE(p);
  CHECK(p(Progress{1, 2, 0.5, "start 1/2"}));
  CHECK_FALSE(p(Progress{2, 2, 1.0, "stop"}));
  CHECK(seen == std::vector<std::string>{"start 1/2", "stop"});
  CHECK_FALSE(progress_lines({}));  // none stays none
}
