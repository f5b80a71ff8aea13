#pragma once
// Where the tests find ../shared/data: $SSFSRVM_DATA_DIR, else the path configured in CMake.
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

namespace ssfsrvm::test {

inline std::filesystem::path dataDir() {
  if (const char* env = std::getenv("SSFSRVM_DATA_DIR")) return env;
  return SSFSRVM_DATA_DIR_DEFAULT;
}

// Path of a data file; the calling test skips when the data set is not there.
#define SSFSRVM_REQUIRE_DATA(var, relative)                                                   \
  const std::filesystem::path var = ::ssfsrvm::test::dataDir() / (relative);                 \
  if (!std::filesystem::exists(var)) GTEST_SKIP() << "data file not found: " << var.string()

}  // namespace ssfsrvm::test
