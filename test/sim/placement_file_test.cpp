// swarm.placement: {type: file}: positions read exactly, and one-line errors naming the line.
#include "sim/placement_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("swarmform_placement_" + std::to_string(::getpid()) + name);
  std::ofstream(p) << text;
  return p.string();
}

// The message of the InputError thrown for `text` read for n agents of radius 0.2.
std::string errorOf(const std::string& text, std::size_t n) {
  const std::string path = writeTemp("bad.csv", text);
  try {
    swarmform::sim::readPlacementFile(path, n, 0.2);
  } catch (const swarmform::core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return std::string(e.what()).substr(path.size());
  }
  return "no error";
}

TEST(PlacementFile, ReadsTheRowsInOrderWithTheirExactValues) {
  const std::string path = writeTemp("ok.csv", "# from another tool\nagent,x,y\n0,10.125,-3\n\n1, 11.5 ,7e-1\n");
  const auto p = swarmform::sim::readPlacementFile(path, 2, 0.2);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].x, 10.125);
  EXPECT_EQ(p[0].y, -3.0);
  EXPECT_EQ(p[1].x, 11.5);
  EXPECT_EQ(p[1].y, 0.7);
}

TEST(PlacementFile, BadInputIsOneLineNamingTheLine) {
  EXPECT_EQ(errorOf("x,y\n1,2\nnan,3\n", 2), ":3: x = 'nan' is not a finite number (expected a finite real number (m))");
  EXPECT_EQ(errorOf("x,y\n1,2\n3,inf\n", 2), ":3: y = 'inf' is not a finite number (expected a finite real number (m))");
  EXPECT_EQ(errorOf("x,y\n1,2\n3\n", 2), ":3: the row has 1 fields (expected at least 2 like the header)");
  EXPECT_EQ(errorOf("x,y\n1,2\n5,5\n", 3), ":3: only 2 data rows for swarm.n = 3 agents (expected exactly 3 data rows)");
  EXPECT_EQ(errorOf("x,y\n1,2\n5,5\n9,9\n", 2), ":4: more rows than agents (swarm.n = 2) (expected exactly 2 data rows)");
  EXPECT_EQ(errorOf("a,b\n1,2\n", 1), ":1: the header has no 'x' and 'y' columns (expected a header like x,y)");
  // Bodies of radius 0.2 overlap below 0.4 m: agents 0 and 2 are 0.3 m apart, named at the later line.
  EXPECT_EQ(errorOf("x,y\n0,0\n5,5\n0.3,0\n", 3),
            ":4: agent 2 overlaps agent 0 (line 2): centres 0.3 m apart (expected centres at least 2 body_radius = "
            "0.4 m apart)");
  // Exactly 0.4 m apart touch but do not overlap: accepted.
  EXPECT_EQ(errorOf("x,y\n0,0\n0.4,0\n", 2), "no error");
}

}  // namespace
