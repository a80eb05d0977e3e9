#include <catch2/catch.hpp>
TEST_CASE("placeholder tbcm", "[core][phonation]") { CHECK(true); }
