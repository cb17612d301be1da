// All points' Jacobians: varm's one-pass concatenated Jacobian against KDL's
// ChainJntToJacSolver called once per point (segment argument, plus a
// reference-point change for points in the middle of a link), and against
// KDL's Jacobian of the tip alone.

#include <random>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "comparison.hpp"
#include "support/kdl_chain.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::bench {
namespace {

struct JacobianProblem {
  VirtualArms arms;
  Eigen::VectorXd q;
};

// m links with the paper's placement: the middle of every link and every joint
// but the first (2m - 1 virtual points).
JacobianProblem make_jacobian_problem(int links, bool planar) {
  std::mt19937 rng(static_cast<unsigned>(links) * 2 + planar);
  Chain chain = planar ? test::planar_arm(links, 2.0 / links) : [&] {
    std::vector<LinkSpec> specs = test::random_chain(rng, links, false).links();
    for (LinkSpec& s : specs) s.joint = JointType::Revolute;
    return Chain(specs);
  }();
  Task task = planar ? Task::planar_xyphi() : Task::spatial_full();
  return {VirtualArms(std::move(chain), test::paper_points(links), std::move(task)),
          test::random_q(rng, links, 0.5)};
}

void register_size(int links, bool planar) {
  const std::string name = std::string("jacobian/") + (planar ? "planar" : "spatial") + "/" +
                           std::to_string(links) + "x" + std::to_string(2 * links - 1);
  compare(name, "ours", [=](benchmark::State& state) {
    const JacobianProblem p = make_jacobian_problem(links, planar);
    KinematicsData data(p.arms);
    for (auto _ : state) {
      compute_kinematics(p.arms, p.q, data);
      benchmark::DoNotOptimize(data.jacobian.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { compute_kinematics(p.arms, p.q, data); });
    state.SetLabel(std::to_string(p.arms.rows()) + "x" + std::to_string(p.arms.dof()));
  });
  compare(name, "kdl_jnttojac", [=](benchmark::State& state) {
    const JacobianProblem p = make_jacobian_problem(links, planar);
    const KDL::Chain chain = test::to_kdl(p.arms.chain());
    KDL::ChainJntToJacSolver jac_solver(chain);
    KDL::ChainFkSolverPos_recursive fk(chain);
    const KDL::JntArray q = test::to_kdl_joints(p.q);
    KDL::Jacobian jac(static_cast<unsigned>(links));
    KDL::Frame tip;
    // Segment counts (see kdl_chain.hpp): joint k ends 2k segments, link k's end 2k + 1.
    struct Query {
      int segment;
      bool change_ref;
      double back;  // distance from the segment's tip back along the link
    };
    std::vector<Query> queries;
    for (const PointSpec& s : p.arms.specs()) {
      if (s.kind == PointSpec::Kind::Joint)
        queries.push_back({2 * s.index, false, 0.0});
      else
        queries.push_back({2 * s.index + 1, s.at < 1.0,
                           (1.0 - s.at) * p.arms.chain().link(s.index - 1).length});
    }
    auto run = [&] {
      for (const Query& qy : queries) {
        jac_solver.JntToJac(q, jac, qy.segment);
        if (qy.change_ref) {
          fk.JntToCart(q, tip, qy.segment);
          jac.changeRefPoint(tip.M * KDL::Vector(-qy.back, 0, 0));
        }
        benchmark::DoNotOptimize(jac.data.data());
      }
    };
    time_and_count(state, run);
  });
  // The target: all points cost at most what KDL needs for ONE point (the tip).
  compare(name, "kdl_one_point", [=](benchmark::State& state) {
    const JacobianProblem p = make_jacobian_problem(links, planar);
    const KDL::Chain chain = test::to_kdl(p.arms.chain());
    KDL::ChainJntToJacSolver jac_solver(chain);
    const KDL::JntArray q = test::to_kdl_joints(p.q);
    KDL::Jacobian jac(static_cast<unsigned>(links));
    auto run = [&] {
      jac_solver.JntToJac(q, jac);
      benchmark::DoNotOptimize(jac.data.data());
    };
    time_and_count(state, run);
  });
}

const bool jacobian_registered = [] {
  for (bool planar : {true, false})
    for (int links : {5, 7, 20, 100}) register_size(links, planar);
  return true;
}();

}  // namespace
}  // namespace varm::bench
