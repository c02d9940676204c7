// The input-file checks and the YAML expansion budget of issue 32 (core/input_file.h,
// core/yaml_budget.h): non-regular files and oversized files are refused before a byte is read, and
// a YAML document is walked at most up to its budget, aliases counted each time they are used.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"
#include "core/input_file.h"
#include "core/yaml_budget.h"

namespace swarmform::core {
namespace {

namespace fs = std::filesystem;

std::string problem(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(InputFile, NonRegularFilesAreRefusedBeforeReading) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_input_file_" + std::to_string(getpid()));
  fs::create_directories(dir);
  EXPECT_EQ(problem([&] { checkInputFile(dir.string(), "the scenario file", kMaxYamlFileBytes); }),
            dir.string() + ": the scenario file is a directory (expected a regular file)");
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO with no writer would block an open: the check must come before it.
  EXPECT_EQ(problem([&] { readInputFile(fifo.string(), "the trajectory file", kMaxDataFileBytes); }),
            fifo.string() + ": the trajectory file is not a regular file (a FIFO, socket or device) (expected a regular file)");
  EXPECT_EQ(problem([&] { readInputFile("/dev/zero", "the scenario file", kMaxYamlFileBytes); }),
            "/dev/zero: the scenario file is not a regular file (a FIFO, socket or device) (expected a regular file)");
  // A missing file passes the check (the caller's open reports it) but not the read.
  EXPECT_EQ(problem([&] { checkInputFile((dir / "none").string(), "x", 10); }), "no error");
  EXPECT_EQ(problem([&] { readInputFile((dir / "none").string(), "the x file", 10); }),
            (dir / "none").string() + ": cannot open the x file (No such file or directory) (expected a readable file)");
  fs::remove_all(dir);
}

// The limit, one byte either side: a 10-byte file passes a 10-byte limit, an 11-byte file does not.
TEST(InputFile, SizeLimitIsInclusive) {
  const fs::path p = fs::temp_directory_path() / ("swarmform_input_size_" + std::to_string(getpid()));
  std::ofstream(p, std::ios::binary) << "0123456789";
  EXPECT_EQ(readInputFile(p.string(), "f", 10), "0123456789");
  EXPECT_EQ(problem([&] { readInputFile(p.string(), "the f file", 9); }),
            p.string() + ": the f file is 10 bytes, over the input limit of 9 bytes (expected a file of at most 9 bytes)");
  fs::remove(p);
  EXPECT_EQ(byteLimitText(kMaxYamlFileBytes), "16 MiB");
  EXPECT_EQ(byteLimitText(kMaxDataFileBytes), "256 MiB");
}

// [1, [2, 3]] is 5 nodes (two lists, three scalars); {a: 1} is 3 (the map, its key, its value).
TEST(YamlBudget, CountsNodesAtTheBudgetAndOneAbove) {
  const YAML::Node list = YAML::Load("[1, [2, 3]]");
  EXPECT_NO_THROW(checkYamlExpansion(list, "f.yaml", 5));
  EXPECT_THROW(checkYamlExpansion(list, "f.yaml", 4), InputError);
  const YAML::Node map = YAML::Load("{a: 1}");
  EXPECT_NO_THROW(checkYamlExpansion(map, "f.yaml", 3));
  EXPECT_THROW(checkYamlExpansion(map, "f.yaml", 2), InputError);
}

// An alias counts once per use: `a: &x [1, 2]` and `b: *x` is the map, 2 keys, 2 lists of 2 = 9.
TEST(YamlBudget, AliasesCountEachTimeTheyAreUsed) {
  const YAML::Node doc = YAML::Load("a: &x [1, 2]\nb: *x\n");
  EXPECT_NO_THROW(checkYamlExpansion(doc, "f.yaml", 9));
  EXPECT_EQ(problem([&] { checkYamlExpansion(doc, "f.yaml", 8); }),
            "f.yaml: the YAML document expands to more than 8 nodes after its aliases are expanded (the budget of one "
            "YAML input) (expected at most 8 nodes; write fewer `*alias` copies)");
  // A cycle (an anchor used inside itself) ends at the budget.
  EXPECT_THROW(checkYamlExpansion(YAML::Load("a: &a [1, *a]\n"), "f.yaml", 1000), InputError);
}

}  // namespace
}  // namespace swarmform::core
