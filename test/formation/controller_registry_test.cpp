// The controller registry: one declaration per gain (default, range, unit), range errors naming the
// gain and the range, each controller's layer placement, and a new controller being one add().
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "core/parse_number.h"
#include "formation/controller.h"
#include "formation/shape_raster.h"

namespace sf = swarmform::formation;
namespace core = swarmform::core;

namespace {

const sf::ShapeLayers& dotLayers() {
  static const sf::ShapeLayers L = [] {
    sf::ShapeRaster r;
    r.width = r.height = 1;
    r.black = {1};
    return sf::ShapeLayers::withCellSide(r, 3, 1.0);
  }();
  return L;
}

std::string errorOf(const std::string& name, const sf::Gains& gains) {
  try {
    sf::makeController(name, gains, dotLayers(), sf::AgentParams{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(ControllerRegistry, EveryGainDeclaresADefaultInItsRangeAndAUnitOrNone) {
  const sf::ControllerRegistry& reg = sf::ControllerRegistry::instance();
  ASSERT_GE(reg.all().size(), 2u);
  // issue 12: the default is the path-guided controller; the literal law is "paper"
  EXPECT_EQ(reg.defaultName(), "guided");
  EXPECT_EQ(sf::defaultControllerName(), "guided");
  for (const sf::ControllerType& t : reg.all()) {
    for (const core::ParamSpec& g : t.params) {
      double v = 0.0;
      ASSERT_TRUE(core::parseFiniteNumber(g.default_value, v)) << t.name << "." << g.name;
      EXPECT_TRUE(core::inRange(g, v)) << t.name << "." << g.name;
      EXPECT_LT(g.min, g.max) << t.name << "." << g.name;
      EXPECT_FALSE(g.description.empty()) << t.name << "." << g.name;
    }
  }
  EXPECT_EQ(reg.find("c1"), nullptr);
  EXPECT_EQ(reg.find("paper")->params.front().unit, "m/s");
}

TEST(ControllerRegistry, PlacementIsTheControllers) {
  EXPECT_EQ(sf::ControllerRegistry::instance().find("paper")->placement, "goal");
  EXPECT_EQ(sf::ControllerRegistry::instance().find("shape_assembly")->placement, "travel");
}

TEST(ControllerRegistry, OutOfRangeGainNamesTheGainAndTheRange) {
  EXPECT_EQ(errorOf("paper", {{"c1", -1}}), "gain 'c1' of controller 'paper' = -1 is out of range [0, 1000]");
  EXPECT_EQ(errorOf("paper", {{"exp_soft", 1.5}}),
            "gain 'exp_soft' of controller 'paper' = 1.5 is out of range [0, 1]");
  EXPECT_EQ(errorOf("shape_assembly", {{"lag", 0}}),
            "gain 'lag' of controller 'shape_assembly' = 0 is out of range (0, 1]");
  EXPECT_EQ(errorOf("nope", {}), "unknown controller 'nope' (valid: guided, paper, shape_assembly)");
  EXPECT_EQ(errorOf("paper", {{"c9", 1}}),
            "unknown gain 'c9' for controller 'paper' (valid: c1, c2, c3, lambda, window, exp_soft, "
            "max_window_cells, safety, safety_gap)");
  // The edges of a range are valid.
  EXPECT_NO_THROW(sf::makeController("paper", {{"c1", 0}, {"exp_soft", 1}}, dotLayers(), sf::AgentParams{}));
  EXPECT_NO_THROW(sf::makeController("shape_assembly", {{"lag", 1}}, dotLayers(), sf::AgentParams{}));
}

TEST(ControllerRegistry, ValidateFillsDefaults) {
  const sf::Gains g = sf::ControllerRegistry::instance().validate("paper", {{"c2", 3}});
  EXPECT_EQ(g.size(), 9u);
  EXPECT_DOUBLE_EQ(g.at("c2"), 3.0);
  EXPECT_DOUBLE_EQ(g.at("c1"), 50.0);
  EXPECT_DOUBLE_EQ(g.at("safety_gap"), 0.02);
}

// A controller that commands zero velocity.
class Still final : public sf::Controller {
 public:
  std::string_view name() const override { return "still"; }
  void computeCommands(const sf::SwarmView&, std::size_t begin, std::size_t end,
                       std::span<core::Vec2> out) const override {
    for (std::size_t i = begin; i < end; ++i) out[i] = {};
  }
};

sf::ControllerType stillType() {
  sf::ControllerType t;
  t.name = "still";
  t.description = "test only";
  t.params = {core::ParamSpec{"k", core::ParamKind::kReal, "1", 0, 2, {}, "unused", ""}};
  t.factory = [](const sf::Gains&, const sf::ShapeLayers&, const sf::AgentParams&) {
    return std::unique_ptr<sf::Controller>(new Still);
  };
  return t;
}

TEST(ControllerRegistry, AddingAControllerIsOneAdd) {
  sf::ControllerRegistry reg;
  registerBuiltinControllers(reg);
  reg.add(stillType());
  EXPECT_EQ(reg.nameList(), "guided, paper, shape_assembly, still");
  EXPECT_EQ(reg.create("still", {{"k", 2}}, dotLayers(), sf::AgentParams{})->name(), "still");
  EXPECT_THROW(reg.create("still", {{"k", 3}}, dotLayers(), sf::AgentParams{}), std::invalid_argument);
  EXPECT_THROW(reg.add(stillType()), std::logic_error);  // duplicate
  sf::ControllerType bad_default = stillType();
  bad_default.name = "bad_default";
  bad_default.params[0].default_value = "5";  // outside [0, 2]
  EXPECT_THROW(reg.add(bad_default), std::logic_error);
  sf::ControllerType bad_placement = stillType();
  bad_placement.name = "bad_placement";
  bad_placement.placement = "nowhere";
  EXPECT_THROW(reg.add(bad_placement), std::logic_error);
  sf::ControllerType no_factory = stillType();
  no_factory.name = "no_factory";
  no_factory.factory = nullptr;
  EXPECT_THROW(reg.add(no_factory), std::logic_error);
}

}  // namespace
