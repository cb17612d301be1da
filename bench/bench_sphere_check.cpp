// Validity checks of the sphere checker (issue 29's target: one Panda
// configuration, sphere model, 20 primitives, under 100 ns amortized over a
// SIMD batch): the URDF Panda's ~20 spheres against 20 mixed primitives
// (spheres, boxes, capsules, cylinders) and its own self pairs, 64 random
// configurations within the limits per iteration (counter: configs per
// second), forward kinematics included on every side. Peers: the portable
// kernel (one configuration at a time), and the exact double checks of the
// same sphere model (compute_positions + in_collision_3d, + arm_clearance_3d).
// Then a motion check: 32 straight motions of 1 rad (joint-space norm) from
// valid configurations, the sphere checker's rake against the exact
// check_piece (resolution 2 mm, the sphere checker at step 4 mm and margin
// 6 mm, the pairing of SphereCheckOptions::motion_step). Last, the planners'
// coarse check on a table (TableScene below).

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "comparison.hpp"
#include "support/random.hpp"
#include "support/spatial_scenes.hpp"
#include "support/sphere_check_scenes.hpp"
#include "varm/geometry/sphere_check.hpp"
#include "varm/planning/path_check.hpp"

namespace varm::bench {
namespace {

constexpr int kBatch = 64;
constexpr int kMotions = 32;

struct SphereScene {
  Chain chain = test::panda_urdf_chain();
  VirtualArms arms{chain, {}, Task::spatial_xyz()};
  ArmCollisionModel model = test::panda_sphere_model(chain);
  Shapes shapes;
  Eigen::MatrixXd qs;
  std::vector<Eigen::VectorXd> from, to;

  SphereScene() : qs(7, kBatch) {
    std::mt19937 rng(2029);
    // 20 of the random primitives, leaving out those within 8 cm of the
    // column of links 1 and 2 above the base (they would block every configuration).
    std::vector<Shape> kept;
    while (kept.size() < 20) {
      const Shapes drawn = test::random_shapes(rng, 20);
      for (const Shape& sh : drawn.all())
        if (kept.size() < 20 && segment_proximity(sh, {0, 0, 0}, {0, 0, 0.45}).distance > 0.08) kept.push_back(sh);
    }
    shapes = Shapes(kept);
    for (int i = 0; i < kBatch; ++i) qs.col(i) = test::random_within_limits(rng, chain);
    SphereCheckOptions o;
    const SphereChecker check(chain, model, shapes, o);
    for (int tries = 0; static_cast<int>(from.size()) < kMotions && tries < 100000; ++tries) {
      const Eigen::VectorXd a = test::random_within_limits(rng, chain);
      if (!check.valid(a)) continue;
      from.push_back(a);
      to.push_back(a + test::random_vector(rng, 7, -1.0, 1.0).normalized());
    }
  }
  std::string label() const {
    const SphereChecker check(chain, model, shapes);
    return std::to_string(model.num_primitives()) + " spheres, " + std::to_string(shapes.size()) + " primitives, " +
           std::to_string(check.num_sphere_pairs()) + " sphere pairs, " +
           std::to_string(__builtin_popcountll(check.valid_batch(qs))) + "/64 valid";
  }
};

const SphereScene& sphere_scene() {
  static const SphereScene scene;
  return scene;
}

void per_config(benchmark::State& state, int n) {
  state.counters["configs_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}

void batch(benchmark::State& state, bool force_scalar) {
  const SphereScene& s = sphere_scene();
  SphereCheckOptions o;
  o.force_scalar = force_scalar;
  const SphereChecker check(s.chain, s.model, s.shapes, o);
  auto run = [&] { benchmark::DoNotOptimize(check.valid_batch(s.qs)); };
  time_and_count(state, run);
  per_config(state, kBatch);
  state.SetLabel(s.label() + (check.simd() ? ", AVX2" : ", portable"));
}
void batch_ours(benchmark::State& state) { batch(state, false); }
void batch_scalar(benchmark::State& state) { batch(state, true); }

template <bool clearance>
void batch_exact(benchmark::State& state) {
  const SphereScene& s = sphere_scene();
  KinematicsData kin(s.arms);
  ArmCollisionData work(s.model);
  auto run = [&] {
    int free = 0;
    for (int i = 0; i < kBatch; ++i) {
      compute_positions(s.arms, s.qs.col(i), kin);
      free += clearance ? arm_clearance_3d(s.model, s.shapes, kin, work).distance > 0.0
                        : !in_collision_3d(s.model, s.shapes, kin, work);
    }
    benchmark::DoNotOptimize(free);
  };
  time_and_count(state, run);
  per_config(state, kBatch);
  state.SetLabel(s.label());
}

void motion(benchmark::State& state, bool force_scalar) {
  const SphereScene& s = sphere_scene();
  SphereCheckOptions o;
  o.motion_step = 0.004;
  o.margin = 0.006;
  o.force_scalar = force_scalar;
  const SphereChecker check(s.chain, s.model, s.shapes, o);
  std::int64_t samples = 0;
  int ok = 0;
  for (int i = 0; i < static_cast<int>(s.from.size()); ++i) {
    samples += check.motion_samples(s.from[static_cast<size_t>(i)], s.to[static_cast<size_t>(i)]);
    ok += check.motion_valid(s.from[static_cast<size_t>(i)], s.to[static_cast<size_t>(i)]);
  }
  auto run = [&] {
    int n = 0;
    for (int i = 0; i < static_cast<int>(s.from.size()); ++i) n += check.motion_valid(s.from[static_cast<size_t>(i)], s.to[static_cast<size_t>(i)]);
    benchmark::DoNotOptimize(n);
  };
  time_and_count(state, run);
  state.SetLabel(std::to_string(kMotions) + " motions of 1 rad, " + std::to_string(samples / kMotions) +
                 " samples each (mean), " + std::to_string(ok) + " valid" + (check.simd() ? ", AVX2" : ", portable"));
}
void motion_ours(benchmark::State& state) { motion(state, false); }
void motion_scalar(benchmark::State& state) { motion(state, true); }

void motion_exact(benchmark::State& state) {
  const SphereScene& s = sphere_scene();
  KinematicsData kin(s.arms);
  ArmCollisionData work(s.model);
  Eigen::VectorXd q(7);
  PathCheckOptions po;
  po.resolution = 0.002;
  std::vector<double> ca;
  for (int i = 0; i < static_cast<int>(s.from.size()); ++i)
    ca.push_back(configuration_nearest(s.arms, s.model, s.shapes, s.from[static_cast<size_t>(i)], kin, work).distance);
  int checks = 0, ok = 0;
  auto run = [&] {
    checks = ok = 0;
    for (int i = 0; i < static_cast<int>(s.from.size()); ++i) {
      const PieceCheckResult r = check_piece(s.arms, s.model, s.shapes, s.from[static_cast<size_t>(i)],
                                             s.to[static_cast<size_t>(i)], ca[static_cast<size_t>(i)], po, true, kin, work, q);
      checks += r.checks;
      ok += r.collision_free;
    }
  };
  time_and_count(state, run);
  state.SetLabel(std::to_string(kMotions) + " motions of 1 rad, " + std::to_string(checks / kMotions) +
                 " clearances each (mean), " + std::to_string(ok) + " free");
}

// The MotionBenchMaker layout: the same Panda with link 1's lowest sphere
// 14 mm above a table (a box under the whole arm), 32 motions of the wrist
// (joints 5-7, 1 rad) from configurations valid at the fine margin. The
// planners' coarse check (margin 18 mm, a sample every 16 mm, the start
// checked too) with margins per link, against the fine samples (margin 6 mm,
// every 4 mm) that decided every such motion while the coarse check's full
// margin refused the table's neighbourhood.
struct TableScene {
  Chain chain = test::panda_urdf_chain();
  VirtualArms arms{chain, {}, Task::spatial_xyz()};
  ArmCollisionModel model = test::panda_sphere_model(chain);
  Shapes shapes;
  std::vector<Eigen::VectorXd> from, to;

  TableScene() {
    KinematicsData kin(arms);
    ArmCollisionData work(model);
    compute_positions(arms, Eigen::VectorXd::Zero(7), kin);
    place_primitives(model, kin, work);
    double lowest = 1e9;
    for (int p = model.link_begin(0); p < model.link_end(0); ++p)
      lowest = std::min(lowest, work.a(2, p) - model.primitive(p).radius);
    const double top = lowest - 0.014;
    shapes = Shapes({Shape::box(Eigen::Vector3d(0, 0, top - 0.05), Eigen::Vector3d(2.0, 2.0, 0.1))});
    std::mt19937 rng(2030);
    SphereCheckOptions o;
    o.margin = 0.006;
    const SphereChecker fine(chain, model, shapes, o);
    for (int tries = 0; static_cast<int>(from.size()) < kMotions && tries < 100000; ++tries) {
      const Eigen::VectorXd a = test::random_within_limits(rng, chain);
      if (!fine.valid(a)) continue;
      Eigen::VectorXd b = a;
      b.tail(3) += test::random_vector(rng, 3, -1.0, 1.0).normalized();
      from.push_back(a);
      to.push_back(b);
    }
  }
};

const TableScene& table_scene() {
  static const TableScene scene;
  return scene;
}

void table_motion(benchmark::State& state, bool coarse) {
  const TableScene& s = table_scene();
  SphereCheckOptions o;
  o.motion_step = coarse ? 0.016 : 0.004;
  o.margin = 0.002 + o.motion_step;
  const SphereChecker check(s.chain, s.model, s.shapes, o);
  std::int64_t samples = 0;
  int ok = 0;
  for (size_t i = 0; i < s.from.size(); ++i) {
    samples += check.motion_samples(s.from[i], s.to[i]) + (coarse ? 1 : 0);
    ok += check.motion_valid(s.from[i], s.to[i], coarse);
  }
  auto run = [&] {
    int n = 0;
    for (size_t i = 0; i < s.from.size(); ++i) n += check.motion_valid(s.from[i], s.to[i], coarse);
    benchmark::DoNotOptimize(n);
  };
  time_and_count(state, run);
  state.SetLabel(std::to_string(kMotions) + " wrist motions of 1 rad, " + std::to_string(samples / kMotions) +
                 " samples each (mean), " + std::to_string(ok) + " valid" + (check.simd() ? ", AVX2" : ", portable"));
}
void table_coarse(benchmark::State& state) { table_motion(state, true); }
void table_fine(benchmark::State& state) { table_motion(state, false); }

const bool sphere_check_registered = [] {
  compare("sphere_check/panda_20_spheres_20_primitives_64_configs", "ours", batch_ours);
  compare("sphere_check/panda_20_spheres_20_primitives_64_configs", "portable_kernel", batch_scalar);
  compare("sphere_check/panda_20_spheres_20_primitives_64_configs", "exact_in_collision_3d", batch_exact<false>);
  compare("sphere_check/panda_20_spheres_20_primitives_64_configs", "exact_arm_clearance_3d", batch_exact<true>);
  compare("sphere_motion/panda_32_motions_of_1_rad", "ours", motion_ours);
  compare("sphere_motion/panda_32_motions_of_1_rad", "portable_kernel", motion_scalar);
  compare("sphere_motion/panda_32_motions_of_1_rad", "exact_check_piece", motion_exact);
  compare("sphere_motion/panda_table_32_wrist_motions", "ours_coarse_per_link", table_coarse);
  compare("sphere_motion/panda_table_32_wrist_motions", "fine_samples", table_fine);
  return true;
}();

}  // namespace
}  // namespace varm::bench
