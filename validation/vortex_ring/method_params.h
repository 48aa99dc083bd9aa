// The Biot-Savart methods every ring test runs with, and their test-name suffixes.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "vortex/biot_savart.h"

namespace wake::test {

inline auto bothBiotSavartMethods() {
  return ::testing::Values(BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment);
}

inline std::string methodTestName(const ::testing::TestParamInfo<BiotSavartMethod>& info) {
  return std::string(toString(info.param));
}

}  // namespace wake::test
