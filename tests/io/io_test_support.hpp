#pragma once
// Helpers shared by the io tests: test-data paths and InputError expectations.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "linecrew/io/input_error.hpp"

namespace linecrew::io::testing {

inline std::filesystem::path data_dir() {
  return std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data";
}

/// Run `fn`, expect an InputError at exactly `pointer` whose reason contains `reason`.
template <typename Fn>
void expect_input_error(Fn&& fn, const std::string& pointer, const std::string& reason) {
  try {
    fn();
    ADD_FAILURE() << "expected InputError at " << pointer << " (" << reason << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), pointer) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos)
        << "reason: " << e.reason() << "\nwanted: " << reason;
  }
}

}  // namespace linecrew::io::testing
