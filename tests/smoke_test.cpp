#include <gtest/gtest.h>
#include "test_support.hpp"
TEST(Smoke, Help) { EXPECT_EQ(catoptric::test::run_cli("--help").exit_code, 0); }
