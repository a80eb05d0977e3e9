#include <catch2/catch.hpp>
TEST_CASE("placeholder tract", "[core][phonation]") { CHECK(true); }
