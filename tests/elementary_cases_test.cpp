// protocol::run_elementary_cases on both backends: every case finishes and meets its closed form
// within the tolerance stated per case (the DEM's from tests/dem_contact_test.cpp at the engine's
// default step; Bullet's from tests/bullet_physics_test.cpp and docs/bullet.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "bullet/bullet_engine.h"
#include "dem/dem_engine.h"
#include "protocol/elementary_cases.h"
#include "elementary_tolerance.h"

namespace shearbox {
namespace {

std::vector<protocol::ElementaryResult> run_on(const std::string& backend, const protocol::ElementaryParameters& p) {
  const protocol::EngineFactory factory = [&backend](const protocol::WorldDefinition& world)
      -> std::unique_ptr<protocol::Engine> {
    if (backend == "dem") {
      scene::DemNumerics numerics;
      numerics.threads = 1;
      return std::make_unique<dem::DemEngine>(world, numerics);
    }
    scene::BulletNumerics numerics;
    numerics.contact = scene::BulletContact::rigid;  // the tolerances below are the rigid contact's,
    numerics.solver_iterations = 20;                 // measured at 20 iterations
    return std::make_unique<bullet::BulletEngine>(world, numerics);
  };
  auto results = protocol::run_elementary_cases(factory, p);
  for (const auto& r : results)
    std::printf("[elementary %s] %-40s %-45s expected %.6g measured %.6g error %.2e steps %lld overlap %.3g %s\n",
                backend.c_str(), r.name.c_str(), r.quantity.c_str(), r.expected, r.measured, r.error,
                static_cast<long long>(r.steps), r.max_overlap_ratio, r.note.c_str());
  return results;
}

using testing_support::elementary_tolerance;

TEST(ElementaryCases, DemMeetsTheClosedForms) {
  const auto results = run_on("dem", {});
  ASSERT_EQ(results.size(), 9u);
  // Restitution 4 % at the default step, 0.2 of the critical one (measured 3.2 %, 1.9 %, 0.8 %,
  // 0.08 % for e = 0.3, 0.5, 0.7, 0.9, in 40 to 23 steps of contact; below 0.5 % at 0.1, the
  // price of the tradeoff's default), oblique 2 %, incline: sticks within 1e-3 of the foot
  // radius, slides within 2 %; column 0.5 %.
  const std::vector<std::pair<std::string, double>> table{
      {"drop", 0.04}, {"oblique", 0.02}, {"incline mu=0.5 tan=0.4", 1e-3}, {"incline", 0.02}, {"column", 0.005}};
  for (const auto& r : results) {
    EXPECT_TRUE(r.finished) << r.name << ": " << r.note;
    EXPECT_LT(r.error, elementary_tolerance(r.name, table)) << r.name << " " << r.quantity << ": measured " << r.measured
                                                 << ", expected " << r.expected;
    EXPECT_GT(r.steps, 0);
  }
}

TEST(ElementaryCases, BulletMeetsTheClosedForms) {
  const auto results = run_on("bullet", {});
  ASSERT_EQ(results.size(), 9u);
  // Rigid contacts: restitution to 1e-6 (tests/bullet_physics_test.cpp), incline slide 3 %; the
  // column still rattles after its 0.5 s (measured floor pressure 4.8 % above W / A): 6 %.
  const std::vector<std::pair<std::string, double>> table{
      {"drop", 1e-6}, {"oblique", 0.05}, {"incline mu=0.5 tan=0.4", 1e-2}, {"incline", 0.03}, {"column", 0.06}};
  for (const auto& r : results) {
    EXPECT_TRUE(r.finished) << r.name << ": " << r.note;
    EXPECT_LT(r.error, elementary_tolerance(r.name, table)) << r.name << " " << r.quantity << ": measured " << r.measured
                                                 << ", expected " << r.expected;
  }
}

TEST(ElementaryCases, AnEngineFailureIsReportedNotThrown) {
  const protocol::EngineFactory failing = [](const protocol::WorldDefinition&) -> std::unique_ptr<protocol::Engine> {
    throw protocol::NumericalFailure("numerical failure at step 1: test");
  };
  const auto results = protocol::run_elementary_cases(failing, {});
  ASSERT_FALSE(results.empty());
  for (const auto& r : results) {
    EXPECT_FALSE(r.finished) << r.name;
    EXPECT_NE(r.note.find("numerical failure"), std::string::npos) << r.name;
  }
}

}  // namespace
}  // namespace shearbox
