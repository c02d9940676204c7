#pragma once
// The fuzz regression inputs (fuzz/regressions/<target>/, every finding of a fuzz target) for the
// suites that replay them through the loader the target fuzzes, and the rule they check: bad input
// may throw core::InputError with a one-line message, nothing else.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"

namespace swarmform::test {

// The files of fuzz/regressions/<target>/ in name order.
inline std::vector<std::filesystem::path> fuzzRegressionInputs(const std::string& target) {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = std::filesystem::path(SWARMFORM_SOURCE_DIR) / "fuzz" / "regressions" / target;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `body` on the input `file`: success or a one-line core::InputError pass, any other exception fails.
template <class F>
void expectOnlyInputError(const std::filesystem::path& file, F&& body) {
  SCOPED_TRACE(file.string());
  try {
    body();
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  } catch (...) {
    ADD_FAILURE() << "not an InputError: an exception of unknown type";
  }
}

}  // namespace swarmform::test
