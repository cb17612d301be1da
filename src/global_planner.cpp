#include "varm/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "elapsed.hpp"
#include "varm/error.hpp"
#include "varm/kinematics.hpp"

namespace varm {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using detail::Clock;
using detail::ms_since;

Eigen::VectorXd to_eigen(const ob::State* s, int m) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(m);
  for (int k = 0; k < m; ++k) q[k] = v->values[k];
  return q;
}

// Into a vector of the right size, without allocating.
void copy_state(const ob::State* s, Eigen::VectorXd& q) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = v->values[k];
}

void from_eigen(const Eigen::VectorXd& q, ob::State* s) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  for (Eigen::Index k = 0; k < q.size(); ++k) v->values[k] = q[k];
}

// A configuration is valid when the final check would accept it.
class ClearanceChecker : public ob::StateValidityChecker {
 public:
  ClearanceChecker(const ob::SpaceInformationPtr& si, const VirtualArms& arms, const Obstacles& obstacles,
                   const PathCheckOptions& check)
      : ob::StateValidityChecker(si), arms_(arms), obstacles_(obstacles), check_(check), data_(arms),
        q_(arms.dof()) {}
  double clearance(const ob::State* s) const override {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (int k = 0; k < arms_.dof(); ++k) q_[k] = v->values[k];
    compute_positions(arms_, q_, data_);
    return varm::clearance(arms_, obstacles_, data_, check_.collision);
  }
  bool isValid(const ob::State* s) const override { return clearance(s) > check_.resolution; }

 private:
  const VirtualArms& arms_;
  const Obstacles& obstacles_;
  PathCheckOptions check_;
  mutable KinematicsData data_;  // OMPL's single-threaded planners call one check at a time
  mutable Eigen::VectorXd q_;
};

// A straight motion is valid when check_path would accept it: check_piece,
// the same samples, but it stops at the first sample that fails, and it
// looks at the motion's end first (always one of the samples, so a motion
// into an obstacle fails after one clearance instead of many).
class CheckPathMotionValidator : public ob::MotionValidator {
 public:
  CheckPathMotionValidator(const ob::SpaceInformationPtr& si, const VirtualArms& arms,
                           const Obstacles& obstacles, const PathCheckOptions& check)
      : ob::MotionValidator(si), arms_(arms), obstacles_(obstacles), check_(check), data_(arms),
        a_(arms.dof()), b_(arms.dof()), q_(arms.dof()) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    double last = 0.0;
    const bool ok = advance(s1, s2, last);
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    double last = 0.0;
    const bool ok = advance(s1, s2, last);
    if (ok) {
      ++valid_;
      return true;
    }
    ++invalid_;
    if (last_valid.first != nullptr) {
      q_ = a_ + (b_ - a_) * last;
      from_eigen(q_, last_valid.first);
    }
    last_valid.second = last;
    return false;
  }

 private:
  // True when every sample has a clearance above the resolution; `last` is
  // the fraction of the last sample that passed (0 when the end fails first:
  // a valid, if pessimistic, answer for OMPL's last valid state).
  bool advance(const ob::State* s1, const ob::State* s2, double& last) const {
    const double res = check_.resolution;
    copy_state(s1, a_);
    copy_state(s2, b_);
    if (!(configuration_clearance(arms_, obstacles_, b_, check_, data_) > res)) return false;
    const double c = configuration_clearance(arms_, obstacles_, a_, check_, data_);
    if (!(c > res)) return false;
    const PieceCheckResult p = check_piece(arms_, obstacles_, a_, b_, c, check_, true, data_, q_);
    last = p.last_free;
    return p.collision_free;
  }

  const VirtualArms& arms_;
  const Obstacles& obstacles_;
  PathCheckOptions check_;
  mutable KinematicsData data_;
  mutable Eigen::VectorXd a_, b_, q_;
};

ob::PlannerPtr make_planner(GlobalAlgorithm a, const ob::SpaceInformationPtr& si, double range) {
  switch (a) {
    case GlobalAlgorithm::RRTConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::PRM: return std::make_shared<og::PRM>(si);
    case GlobalAlgorithm::KPIECE1: {
      auto p = std::make_shared<og::KPIECE1>(si);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::BiTRRT: {
      auto p = std::make_shared<og::BiTRRT>(si);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::RRT: {
      auto p = std::make_shared<og::RRT>(si);
      if (range > 0) p->setRange(range);
      return p;
    }
  }
  return nullptr;
}

}  // namespace

std::string to_string(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::RRTConnect: return "rrt_connect";
    case GlobalAlgorithm::PRM: return "prm";
    case GlobalAlgorithm::KPIECE1: return "kpiece1";
    case GlobalAlgorithm::BiTRRT: return "bitrrt";
    case GlobalAlgorithm::RRT: return "rrt";
  }
  return "unknown";
}

GlobalAlgorithm parse_global_algorithm(const std::string& name, const std::string& field) {
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::PRM, GlobalAlgorithm::KPIECE1,
                            GlobalAlgorithm::BiTRRT, GlobalAlgorithm::RRT})
    if (to_string(a) == name) return a;
  throw InputError(field, "one of rrt_connect, prm, kpiece1, bitrrt, rrt", "\"" + name + "\"");
}

std::string to_string(GlobalStatus s) {
  switch (s) {
    case GlobalStatus::Solved: return "solved";
    case GlobalStatus::Timeout: return "timeout";
    case GlobalStatus::NoGoal: return "no_goal_configuration";
    case GlobalStatus::StartInCollision: return "start_in_collision";
    case GlobalStatus::PathInCollision: return "path_in_collision";
  }
  return "unknown";
}

void validate(const GlobalPlannerOptions& o) {
  require(o.time_limit > 0 && std::isfinite(o.time_limit), "global", "time_limit",
          "a positive number of seconds", o.time_limit);
  require_non_negative(o.range, "global", "range");
  require(o.simplify_time > 0 && std::isfinite(o.simplify_time), "global", "simplify_time",
          "a positive number of seconds", o.simplify_time);
  require_positive(o.goal_threshold, "global", "goal_threshold");
  require_positive(o.check.resolution, "global", "check.resolution");
}

GlobalPlanResult plan_global(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                             const std::vector<Eigen::VectorXd>& goals, const GlobalPlannerOptions& o,
                             unsigned seed) {
  const auto t0 = Clock::now();
  validate(o);
  const int m = arms.dof();
  if (start.size() != m || !start.allFinite())
    throw InputError("start", std::to_string(m) + " finite joint values", std::to_string(start.size()) + " values");
  for (size_t i = 0; i < goals.size(); ++i)
    if (goals[i].size() != m || !goals[i].allFinite())
      throw InputError("goals[" + std::to_string(i + 1) + "]", std::to_string(m) + " finite joint values",
                       std::to_string(goals[i].size()) + " values");
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);
  });

  GlobalPlanResult r;
  auto finish = [&](GlobalStatus s) {
    r.status = s;
    r.solved = s == GlobalStatus::Solved;
    r.time_ms = ms_since(t0);
    return r;
  };
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(m));
  ob::RealVectorBounds bounds(static_cast<unsigned>(m));
  for (int k = 0; k < m; ++k) {
    const auto& lim = arms.chain().link(k).limits;
    double lo = lim ? lim->lower : -EIGEN_PI, hi = lim ? lim->upper : EIGEN_PI;
    if (!lim) {
      lo = std::min(lo, start[k]);
      hi = std::max(hi, start[k]);
      for (const auto& g : goals) lo = std::min(lo, g[k]), hi = std::max(hi, g[k]);
    }
    bounds.setLow(static_cast<unsigned>(k), lo);
    bounds.setHigh(static_cast<unsigned>(k), hi);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto checker = std::make_shared<ClearanceChecker>(si, arms, obstacles, o.check);
  si->setStateValidityChecker(checker);
  si->setMotionValidator(std::make_shared<CheckPathMotionValidator>(si, arms, obstacles, o.check));
  si->setup();

  ob::ScopedState<> s(space);
  from_eigen(start, s.get());
  if (!checker->isValid(s.get())) return finish(GlobalStatus::StartInCollision);
  auto goal_states = std::make_shared<ob::GoalStates>(si);
  std::vector<int> goal_ids;
  for (size_t i = 0; i < goals.size(); ++i) {
    ob::ScopedState<> g(space);
    from_eigen(goals[i], g.get());
    if (!checker->isValid(g.get())) continue;
    goal_states->addState(g);
    goal_ids.push_back(static_cast<int>(i));
  }
  if (goal_ids.empty()) return finish(GlobalStatus::NoGoal);
  goal_states->setThreshold(o.goal_threshold);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(s);
  pdef->setGoal(goal_states);
  // Any path is good enough: the planners stop at the first one.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(objective->infiniteCost());
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = make_planner(o.algorithm, si, o.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const auto deadline = t0 + detail::seconds(o.time_limit);
  // Keep the shortening's share of the time when there is room for it.
  const auto plan_deadline = o.simplify && o.time_limit > 4 * o.simplify_time
                                 ? deadline - detail::seconds(o.simplify_time)
                                 : deadline;
  const auto t_plan = Clock::now();
  const ob::PlannerStatus status = planner->solve(
      ob::timedPlannerTerminationCondition(std::max(1e-6, detail::seconds_until(plan_deadline))));
  r.planning_ms = ms_since(t_plan);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->getSolutionPath())
    return finish(GlobalStatus::Timeout);
  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();

  // End exactly on the nearest goal configuration.
  const Eigen::VectorXd last = to_eigen(path.getState(path.getStateCount() - 1), m);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < goal_ids.size(); ++i) {
    const double d = (goals[static_cast<size_t>(goal_ids[i])] - last).norm();
    if (d < best) best = d, r.goal_index = goal_ids[i];
  }
  const Eigen::VectorXd& target = goals[static_cast<size_t>(r.goal_index)];
  if (best > 0) {
    ob::ScopedState<> g(space);
    from_eigen(target, g.get());
    if (!si->checkMotion(path.getState(path.getStateCount() - 1), g.get())) return finish(GlobalStatus::Timeout);
    path.append(g.get());
  }
  if (o.simplify) {
    const auto t_simplify = Clock::now();
    const double left = detail::seconds_until(deadline);
    og::PathSimplifier simplifier(si);
    // Not even one round past the time limit: a round on a long path can take long.
    if (left > 0)
      simplifier.simplify(path, ob::timedPlannerTerminationCondition(std::min(o.simplify_time, left)), false);
    r.simplify_ms = ms_since(t_simplify);
  }
  for (size_t i = 0; i < path.getStateCount(); ++i) r.path.push_back(to_eigen(path.getState(i), m));
  r.path.front() = start;  // the same values, without a round trip
  r.path.back() = target;
  r.check = check_path(arms, obstacles, r.path, o.check);
  return finish(r.check.collision_free ? GlobalStatus::Solved : GlobalStatus::PathInCollision);
}

}  // namespace varm
