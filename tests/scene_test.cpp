#include "scene/scene.h"

#include <gtest/gtest.h>

#include "core/error.h"

using namespace cohbench;
using namespace cohbench::scene;

TEST(Scene, EmbeddedDefaultsAreThePaperValues) {
  const Scene s = Scene::embedded(kShearScene);
  EXPECT_DOUBLE_EQ(s.real("particle.youngs_modulus"), 10e6);
  EXPECT_DOUBLE_EQ(s.real("cohesion.relative_humidity"), 0.1);
  EXPECT_EQ(s.integer("dem.particles"), 471);
  const Scene r = Scene::embedded(kRiserScene);
  EXPECT_DOUBLE_EQ(r.real("gas.density"), 0.97);
  EXPECT_EQ(r.reals("riser.solids_fraction_sweep").front(), 0.0075);
  EXPECT_FALSE(r.has("shear.rates"));
}

TEST(Scene, UnknownSceneIsAnError) { EXPECT_THROW(Scene::embedded("nope"), InvalidParameter); }

TEST(Scene, SetParsesTypesAndRejectsOutOfRange) {
  Scene s = Scene::embedded(kShearScene);
  s.set_from_assignment("particle.youngs_modulus=2e7");
  EXPECT_DOUBLE_EQ(s.real("particle.youngs_modulus"), 2e7);
  s.set_from_assignment("shear.rates=[10, 20, 30]");
  s.set_from_assignment("shear.durations=0.5,0.5,0.5");
  EXPECT_EQ(s.reals("shear.rates").size(), 3u);
  s.validate();
  s.set_from_assignment("cohesion.enabled=off");
  EXPECT_FALSE(s.boolean("cohesion.enabled"));
  try {
    s.set_from_assignment("particle.youngs_modulus=-1");
    FAIL() << "no throw";
  } catch (const InvalidParameter& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle.youngs_modulus"), std::string::npos) << m;
    EXPECT_NE(m.find("-1"), std::string::npos) << m;
    EXPECT_NE(m.find("(0, inf)"), std::string::npos) << m;
  }
  EXPECT_THROW(s.set_from_assignment("dem.integrator=leapfrog"), InvalidParameter);
  EXPECT_THROW(s.set_from_assignment("dem.particles=3.5"), InvalidParameter);
  EXPECT_THROW(s.set_from_assignment("novalue"), InvalidParameter);
  EXPECT_THROW(s.set_from_assignment("particle.diameter=abc"), InvalidParameter);
  EXPECT_THROW(s.set_from_assignment("particle.diameter=nan"), InvalidParameter);
  EXPECT_THROW(s.set_from_assignment("particle.diameter=inf"), InvalidParameter);
}

TEST(Scene, TomlRoundTripAndLineNumbers) {
  Scene s = Scene::embedded(kRiserScene);
  s.set_from_assignment("riser.solids_fraction=0.015");
  Scene back = Scene::embedded(kRiserScene);
  back.apply_toml(s.to_toml(), "rt");
  EXPECT_DOUBLE_EQ(back.real("riser.solids_fraction"), 0.015);
  try {
    back.apply_toml("[gas]\ndensity = 1.2\nviscosty = 1e-5\n", "f.toml");
    FAIL() << "no throw";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("f.toml:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(back.apply_toml("[gas\n", "g.toml"), InvalidParameter);
  EXPECT_THROW(back.apply_toml("[gas]\ndensity = \"x\"\n", "h.toml"), InvalidParameter);
  EXPECT_THROW(back.apply_toml("scene = \"oscillating-shear\"\n", "i.toml"), InvalidParameter);
}

// Found by the fuzzer: a large real printed as bare digits ("600411111111111081984") read back as
// an overflowing TOML integer. Every real must round-trip exactly, in lists too.
TEST(Scene, TomlRoundTripOfLargeAndAwkwardReals) {
  for (double x : {6.004111111111111e20, 1e15, 9007199254740993.0, 1e300, 123456789012345678.0, 2500.0, 6.4e-05,
                   0.1 + 0.2, 5e-324}) {
    Scene s = Scene::embedded(kShearScene);
    s.set("particle.diameter", x);
    s.set("shear.rates", std::vector<double>{x, 75.0});
    Scene back = Scene::embedded(kShearScene);
    ASSERT_NO_THROW(back.apply_toml(s.to_toml(), "rt")) << x;
    EXPECT_EQ(back.real("particle.diameter"), x);
    EXPECT_EQ(back.reals("shear.rates").front(), x);
  }
  // Ordinary values keep their short form.
  EXPECT_NE(Scene::embedded(kShearScene).to_toml().find("density = 2500\n"), std::string::npos);
}
