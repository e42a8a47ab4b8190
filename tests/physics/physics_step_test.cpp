// The physics as a const model, a plain state and one step function: two
// states of one model stepped from two threads, a copied state as a
// checkpoint, the snapshot that leaves the physics, and the inputs step
// refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>

#include "physics/ground_cover.h"
#include "physics/physics_model.h"
#include "physics/physics_state.h"
#include "physics/physics_step.h"
#include "physics/simulation.h"
#include "physics/snapshot.h"
#include "physics/trajectory.h"
#include "wake_test_support.h"

namespace brownout::physics {
namespace {

PhysicsModel uh60_over_fine_dust(unsigned threads) {
  GroundCover cover;
  EXPECT_TRUE(ground_cover_preset("fine_dust", &cover));
  SimulationOptions o;
  o.wake.threads = threads;
  o.cluster_budget = 2000;  // the budget's eviction runs too
  return build_physics_model(testing::preset("UH-60M"), testing::kMassUh60, GroundCoverMap(cover), o);
}

// Two flights: a hover at 1 R, and a descent onto the pad from 15 m.
AircraftState flight_pose(int flight, double t) {
  if (flight == 0) return testing::hover_state(testing::preset("UH-60M"), 1.0);
  static const Trajectory descent({{0, {0, -20, 15}}, {4, {0, 0, 3}}});
  return descent.state_at(t);
}

void fly(const PhysicsModel& model, PhysicsState& state, int flight, int from_frame, int to_frame) {
  for (int k = from_frame + 1; k <= to_frame; ++k) {
    const AircraftState s = flight_pose(flight, k / 60.0);
    step(model, state, StepInput{s, s.position.z(), 1.0 / 60});
  }
}

// Every bit of what a step advances.
bool same_state(const PhysicsState& x, const PhysicsState& y) {
  if (x.time != y.time || x.wake.time != y.wake.time || x.wake.ground_z != y.wake.ground_z) return false;
  if (x.wake.rotors.size() != y.wake.rotors.size()) return false;
  for (size_t i = 0; i < x.wake.rotors.size(); ++i) {
    const RotorWakeState &p = x.wake.rotors[i], &q = y.wake.rotors[i];
    if (p.markers != q.markers || p.ages != q.ages || p.retained != q.retained || p.thrust != q.thrust ||
        p.jet_strength != q.jet_strength)
      return false;
  }
  const DustState &a = x.dust, &b = y.dust;
  if (a.clusters.size() != b.clusters.size() || a.deposited != b.deposited || a.removed != b.removed) return false;
  for (size_t i = 0; i < a.clusters.size(); ++i) {
    const DustCluster &p = a.clusters[i], &q = b.clusters[i];
    if (p.position != q.position || p.velocity != q.velocity || p.sigma != q.sigma || p.mass != q.mass ||
        p.bin != q.bin || p.age != q.age || p.id != q.id ||
        p.origin != q.origin)
      return false;
  }
  if (a.next_id != b.next_id) return false;
  return a.cells.ground_mass_by_cover() == b.cells.ground_mass_by_cover() &&
         a.cells.pending_mass_by_cover() == b.cells.pending_mass_by_cover();
}

// The stepper reads the model and writes only the state it is given: two
// states stepped at once from two threads (each step itself on 2 threads)
// end bit for bit as each stepped alone.
TEST(PhysicsStep, TwoStatesOfOneModelSteppedFromTwoThreadsEndAsEachSteppedAlone) {
  const PhysicsModel model = uh60_over_fine_dust(2);
  const int frames = 90;
  PhysicsState alone0(model), alone1(model), together0(model), together1(model);
  fly(model, alone0, 0, 0, frames);
  fly(model, alone1, 1, 0, frames);
  std::thread t0([&] { fly(model, together0, 0, 0, frames); });
  std::thread t1([&] { fly(model, together1, 1, 0, frames); });
  t0.join();
  t1.join();
  EXPECT_TRUE(same_state(alone0, together0));
  EXPECT_TRUE(same_state(alone1, together1));
  EXPECT_FALSE(same_state(alone0, alone1));  // the test can tell two states apart
  EXPECT_GT(alone0.dust.clusters.size(), 100u);  // dust was lifted
  EXPECT_GT(alone1.wake.rotors[0].markers[0].size(), 50u);
}

// The same bits on 1 and 2 threads: the thread count is a model option
// that sets only the cost.
TEST(PhysicsStep, OneAndTwoThreadsGiveTheSameBits) {
  const PhysicsModel one = uh60_over_fine_dust(1), two = uh60_over_fine_dust(2);
  PhysicsState a(one), b(two);
  fly(one, a, 0, 0, 60);
  fly(two, b, 0, 0, 60);
  EXPECT_TRUE(same_state(a, b));
}

// Every buffer of a workspace, its sizes kept, filled with NaN (or an
// index out of range): what a step must never read before writing.
void poison(PhysicsWorkspace& w) {
  const double nan = std::nan("");
  const Eigen::Vector3d nan3(nan, nan, nan);
  for (auto* v : {&w.wake.markers, &w.wake.start, &w.wake.u0, &w.wake.u1, &w.wake.jets, &w.wake.free_points,
                  &w.wake.free_induced, &w.dust.at, &w.dust.air})
    std::fill(v->begin(), v->end(), nan3);
  for (auto* v : {&w.wake.share, &w.dust.decay}) std::fill(v->begin(), v->end(), nan);
  for (PointSet* p : {&w.wake.points, &w.wake.induced})
    for (auto* v : {&p->x, &p->y, &p->z}) std::fill(v->begin(), v->end(), float(nan));
  std::fill(w.wake.free.begin(), w.wake.free.end(), ~0u);
  std::fill(w.wake.tree.keys.begin(), w.wake.tree.keys.end(), ~0ull);
  for (auto& t : w.wake.tree.threads)
    for (PointSet* p : {&t.points, &t.u})
      for (auto* v : {&p->x, &p->y, &p->z}) std::fill(v->begin(), v->end(), float(nan));
  for (auto& d : w.dust.released) d.position = nan3;
  std::fill(w.dust.evicted.begin(), w.dust.evicted.end(), ~0u);
}

// A workspace holds buffers, not state: one workspace lent in turn to two
// states of one model (a hover and a descent, frame by frame), its buffers
// poisoned after every step, leaves each as fresh workspaces every step
// would, over 2 s (the wall jet forms, the budget evicts).
TEST(PhysicsStep, AWorkspaceCarriesNothingFromOneStepToTheNext) {
  const PhysicsModel model = uh60_over_fine_dust(2);
  PhysicsState hover(model), descent(model), hover_fresh(model), descent_fresh(model);
  PhysicsWorkspace shared;
  const int frames = 120;
  for (int k = 1; k <= frames; ++k) {
    const AircraftState h = flight_pose(0, k / 60.0), d = flight_pose(1, k / 60.0);
    step(model, hover, StepInput{h, h.position.z(), 1.0 / 60}, shared);
    poison(shared);
    step(model, descent, StepInput{d, d.position.z(), 1.0 / 60}, shared);
    poison(shared);
  }
  fly(model, hover_fresh, 0, 0, frames);
  fly(model, descent_fresh, 1, 0, frames);
  EXPECT_TRUE(same_state(hover, hover_fresh));
  EXPECT_TRUE(same_state(descent, descent_fresh));
  EXPECT_EQ(hover.dust.clusters.size(), 2000u);  // at the budget
  EXPECT_GT(hover.wake.rotors[0].jet.momentum, 0.0);  // the wall jet formed
  EXPECT_GT(shared.dust.at.capacity(), 100u);  // the buffers were used
}

// A state is plain data: a copy taken mid-flight goes on as the original.
TEST(PhysicsStep, ACopiedStateIsACheckpoint) {
  const PhysicsModel model = uh60_over_fine_dust(2);
  PhysicsState state(model);
  fly(model, state, 1, 0, 45);
  PhysicsState checkpoint = state;
  fly(model, state, 1, 45, 75);
  EXPECT_FALSE(same_state(state, checkpoint));
  fly(model, checkpoint, 1, 45, 75);
  EXPECT_TRUE(same_state(state, checkpoint));
}

// What leaves the physics: every cluster with its cover's albedo, the
// ledger closed, the pose and the ground plane of the step's end.
TEST(PhysicsStep, TheSnapshotIsTheStateAsTheRendererReadsIt) {
  const PhysicsModel model = uh60_over_fine_dust(2);
  PhysicsState state(model);
  fly(model, state, 1, 0, 60);
  const Snapshot s = take_snapshot(model, state);
  EXPECT_EQ(s.time, state.time);
  EXPECT_EQ(s.aircraft.position, flight_pose(1, 1.0).position);
  EXPECT_EQ(s.ground_z, 0.0);
  ASSERT_EQ(s.clusters.size(), state.dust.clusters.size());
  ASSERT_GT(s.clusters.size(), 0u);
  const Eigen::Vector3f albedo = model.dust.covers.covers()[0].albedo;
  for (size_t i = 0; i < s.clusters.size(); ++i) {
    const DustCluster& d = state.dust.clusters[i];
    EXPECT_EQ(s.clusters[i].position, d.position);
    EXPECT_EQ(s.clusters[i].sigma, d.sigma);
    EXPECT_DOUBLE_EQ(s.clusters[i].count * d.particle_mass(), d.mass);
    EXPECT_EQ(s.clusters[i].color, albedo);
  }
  const MassBudget& b = s.budget;
  EXPECT_GT(b.initial, 0.0);
  EXPECT_NEAR(b.airborne + b.ground + b.deposited + b.removed, b.initial, 1e-9 * b.initial);
  ASSERT_EQ(s.budget_by_cover.size(), 1u);
  EXPECT_EQ(s.budget_by_cover[0].airborne, b.airborne);
}

// The host API is a wrapper of the same step: the same bits.
TEST(PhysicsStep, TheHostApiStepsAsStepDoes) {
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("fine_dust", &cover));
  SimulationOptions o;
  o.wake.threads = 2;
  o.cluster_budget = 2000;
  Simulation sim(testing::preset("UH-60M"), testing::kMassUh60, cover, o);
  const PhysicsModel model = uh60_over_fine_dust(2);
  PhysicsState state(model);
  for (int k = 1; k <= 30; ++k) {
    const AircraftState s = flight_pose(1, k / 60.0);
    sim.update(s, s.position.z(), 1.0 / 60);
  }
  fly(model, state, 1, 0, 30);
  EXPECT_TRUE(same_state(sim.state(), state));
  EXPECT_GT(sim.stage_times().wake, 0.0);
}

// A dt that is not > 0, or a pose that is not finite, is refused and leaves
// the state as it was.
TEST(PhysicsStep, RefusesABadStepAndLeavesTheStateUnchanged) {
  const PhysicsModel model = uh60_over_fine_dust(2);
  PhysicsState state(model);
  fly(model, state, 1, 0, 20);
  const PhysicsState before = state;
  const AircraftState s = flight_pose(1, 0.5);
  for (double dt : {0.0, -1.0 / 60, double(NAN), double(INFINITY)})
    EXPECT_THROW(step(model, state, StepInput{s, s.position.z(), dt}), std::invalid_argument) << dt;
  AircraftState bad = s;
  bad.position.x() = std::nan("");
  EXPECT_THROW(step(model, state, StepInput{bad, 10.0, 1.0 / 60}), std::invalid_argument);
  EXPECT_THROW(step(model, state, StepInput{s, INFINITY, 1.0 / 60}), std::invalid_argument);
  EXPECT_TRUE(same_state(state, before));
  // A state made for another model is refused.
  const PhysicsModel other = uh60_over_fine_dust(2);
  EXPECT_THROW(step(other, state, StepInput{s, s.position.z(), 1.0 / 60}), std::invalid_argument);
  EXPECT_TRUE(same_state(state, before));
}

}  // namespace
}  // namespace brownout::physics
