// ibm::forced_step, the one implementation of the forced fluid step (method.md §Forcing
// sequence): the same bits as the sequence written out by hand, for either forcing stage; its
// hooks run where it says and its stages are timed under their names.
#include "velum/ibm/forced_step.hpp"
#include "velum/ibm/rigid_body.hpp"
#include "velum/mesh/generators.hpp"

#include <bit>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

using namespace velum;

namespace {

// A translating cylinder (D = 1, h = 1/8) in a periodic box of fluid at rest.
struct Cylinder {
  explicit Cylinder(ibm::ForcingStage stage) {
    fluid::GridSpec<2> g;
    g.cells = {48, 32};
    g.origin = {-3.0, -2.0};
    g.spacing = {0.125, 0.125};
    fluid::FluidParams fp;
    fp.nu = 0.02;
    fp.dt = 0.01;
    fp.store_predictor = true;
    fp.fft.rigor = fluid::FftRigor::estimate;
    fp.fft.wisdom_file = "none";
    ns = std::make_unique<fluid::NavierStokes<2>>(g, fp);
    ns->set_initial([](const Vec2&) { return Vec2{}; });
    ibm::ForcingParams p;
    p.mdf_iterations = 2;
    p.stage = stage;
    forcing = std::make_unique<ibm::DirectForcing<2>>(*ns, p);
    ibm::RigidMotion<2> m;
    m.type = ibm::MotionType::translating;
    m.velocity = Vec2{{0.5, 0.1}};
    body = std::make_unique<ibm::RigidBody<2>>("cyl", mesh::circle(30, Vec2{}, 0.5), Vec2{}, m);
    body->add_markers(markers, 0.125);
  }
  std::unique_ptr<fluid::NavierStokes<2>> ns;
  std::unique_ptr<ibm::DirectForcing<2>> forcing;
  std::unique_ptr<ibm::RigidBody<2>> body;
  ibm::Markers<2> markers;
};

void expect_same_bits(const fluid::NavierStokes<2>& a, const fluid::NavierStokes<2>& b) {
  const auto sa = a.state(), sb = b.state();
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].first, sb[k].first);
    ASSERT_EQ(sa[k].second.size(), sb[k].second.size()) << sa[k].first;
    for (std::size_t i = 0; i < sa[k].second.size(); ++i)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(sa[k].second[i]),
                std::bit_cast<std::uint64_t>(sb[k].second[i]))
          << sa[k].first << "[" << i << "]";
  }
}

} // namespace

class ForcedStepStage : public ::testing::TestWithParam<ibm::ForcingStage> {};

TEST_P(ForcedStepStage, IsTheSequenceWrittenOutByHandBitForBit) {
  Cylinder hand(GetParam()), one(GetParam());
  for (int k = 0; k < 5; ++k) {
    hand.ns->predict();
    const double t_old = hand.ns->time(), t_new = t_old + hand.ns->dt();
    hand.body->place(hand.markers, t_new);
    hand.forcing->before_viscous(hand.markers);
    hand.ns->solve_viscous();
    hand.forcing->after_viscous(hand.markers);
    hand.ns->project();
    hand.ns->finish_step();

    ibm::ForcedStepHooks hooks;
    hooks.place = [&](double t) { one.body->place(one.markers, t); };
    const ibm::StepTimes t = ibm::forced_step(*one.ns, one.forcing.get(), &one.markers, hooks);
    EXPECT_EQ(t.old_time, t_old);
    EXPECT_EQ(t.new_time, t_new);
  }
  expect_same_bits(*hand.ns, *one.ns);
}

INSTANTIATE_TEST_SUITE_P(BothStages, ForcedStepStage,
                         ::testing::Values(ibm::ForcingStage::predictor,
                                           ibm::ForcingStage::after_viscous));

TEST(ForcedStep, RunsItsHooksInOrderAndTimesItsStages) {
  Cylinder c(ibm::ForcingStage::predictor);
  StageTimers timers;
  std::vector<std::string> calls;
  ibm::ForcedStepHooks hooks;
  hooks.place = [&](double t_new) {
    // After the predictor: dt is known, the fluid still at t^n.
    EXPECT_EQ(t_new, c.ns->time() + c.ns->dt());
    calls.push_back("place");
    c.body->place(c.markers, t_new);
  };
  hooks.after_viscous = [&] {
    // The forcing has run on these markers; the projection has not (the time is still t^n).
    EXPECT_FALSE(c.forcing->marker_forces().empty());
    calls.emplace_back("after_viscous");
  };
  hooks.timers = &timers;
  for (int k = 0; k < 3; ++k) ibm::forced_step(*c.ns, c.forcing.get(), &c.markers, hooks);
  EXPECT_EQ(calls, (std::vector<std::string>{"place", "after_viscous", "place", "after_viscous",
                                             "place", "after_viscous"}));
  const auto& st = timers.stages();
  EXPECT_EQ(st.at(ibm::kPredictStage).calls, 3);
  EXPECT_EQ(st.at(ibm::kForcingStage).calls, 6); // placement + forcing, and the forcing after
  EXPECT_EQ(st.at(ibm::kViscousStage).calls, 3);
  EXPECT_EQ(st.at(ibm::kProjectionStage).calls, 3);
  EXPECT_NEAR(c.ns->time(), 0.03, 1e-15);
}

TEST(ForcedStep, WithoutForcingIsThePlainFluidStep) {
  Cylinder plain(ibm::ForcingStage::predictor), none(ibm::ForcingStage::predictor);
  StageTimers timers;
  bool placed = false;
  ibm::ForcedStepHooks hooks;
  hooks.place = [&](double) { placed = true; };
  hooks.timers = &timers;
  for (int k = 0; k < 3; ++k) {
    plain.ns->predict();
    plain.ns->solve_viscous();
    plain.ns->project();
    plain.ns->finish_step();
    ibm::forced_step<2>(*none.ns, nullptr, nullptr, hooks);
  }
  EXPECT_FALSE(placed);
  EXPECT_EQ(timers.stages().count(ibm::kForcingStage), 0u);
  expect_same_bits(*plain.ns, *none.ns);
}
