// The tolerance of an elementary case (protocol/elementary_cases.h) by the start of its name, for
// the tests that run the cases on each engine.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace shearbox::testing_support {

inline double elementary_tolerance(const std::string& name, const std::vector<std::pair<std::string, double>>& table) {
  for (const auto& [prefix, bound] : table)
    if (name.rfind(prefix, 0) == 0) return bound;
  ADD_FAILURE() << "no tolerance for " << name;
  return 0.0;
}

}  // namespace shearbox::testing_support
