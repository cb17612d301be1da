#include "varm/planning/global_planner.hpp"

#include <atomic>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <random>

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
#include "varm/planning/goal_configurations.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/motion_checker.hpp"
#include "varm/planning/rrt_connect.hpp"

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
  ClearanceChecker(const ob::SpaceInformationPtr& si, const VirtualArms& arms, const World& world,
                   const PathCheckOptions& check)
      : ob::StateValidityChecker(si), arms_(arms), world_(world), check_(check), data_(arms), world_data_(world),
        q_(arms.dof()) {}
  double clearance(const ob::State* s) const override {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (int k = 0; k < arms_.dof(); ++k) q_[k] = v->values[k];
    compute_positions(arms_, q_, data_);
    return varm::clearance(arms_, world_, data_, world_data_);
  }
  bool isValid(const ob::State* s) const override { return clearance(s) > check_.resolution; }

 private:
  const VirtualArms& arms_;
  const World& world_;
  PathCheckOptions check_;
  mutable KinematicsData data_;  // OMPL's single-threaded planners call one check at a time
  mutable WorldData world_data_;
  mutable Eigen::VectorXd q_;
};

// A straight motion is valid when check_path would accept it: check_piece,
// the same samples, but it stops at the first sample that fails, and it
// looks at the motion's end first (always one of the samples, so a motion
// into an obstacle fails after one clearance instead of many).
class CheckPathMotionValidator : public ob::MotionValidator {
 public:
  CheckPathMotionValidator(const ob::SpaceInformationPtr& si, const VirtualArms& arms, const World& world,
                           const PathCheckOptions& check, const Deadline& deadline)
      : ob::MotionValidator(si), arms_(arms), world_(world), check_(check), deadline_(deadline), data_(arms),
        world_data_(world), a_(arms.dof()), b_(arms.dof()), q_(arms.dof()) {}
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
    // Past the deadline every motion is invalid: the search and the
    // simplifier then end at once (check_piece stops at it too).
    if (deadline_.expired()) return false;
    const double res = check_.resolution;
    copy_state(s1, a_);
    copy_state(s2, b_);
    if (!(configuration_clearance(arms_, world_, b_, data_, world_data_) > res)) return false;
    const double c = configuration_clearance(arms_, world_, a_, data_, world_data_);
    if (!(c > res)) return false;
    const PieceCheckResult p = check_piece(arms_, world_, a_, b_, c, check_, true, data_, world_data_, q_, deadline_);
    last = p.last_free;
    return p.collision_free;
  }

  const VirtualArms& arms_;
  const World& world_;
  PathCheckOptions check_;
  Deadline deadline_;
  mutable KinematicsData data_;
  mutable WorldData world_data_;
  mutable Eigen::VectorXd a_, b_, q_;
};

// OMPL seeds each generator (ompl::RNG) from one process-wide sequence when
// it is made, and ompl::RNG::setSeed works only before the first: a second
// plan in the same process would draw other numbers. So every generator a
// plan draws from is given its own seed (setLocalSeed) from this call's seed.
// The planners' and the simplifier's are protected members, hence these
// subclasses; the state sampler's comes from the space's sampler allocator.
using SeedSource = std::shared_ptr<std::mt19937>;

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

template <class Planner>
class Seeded : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : Planner(si) { this->rng_.setLocalSeed(seed); }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

ob::PlannerPtr make_planner(GlobalAlgorithm a, const ob::SpaceInformationPtr& si, double range,
                            std::uint_fast32_t seed) {
  switch (a) {
    case GlobalAlgorithm::RRTConnect: {
      auto p = std::make_shared<Seeded<og::RRTConnect>>(si, seed);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::PRM: return std::make_shared<Seeded<og::PRM>>(si, seed);
    case GlobalAlgorithm::KPIECE1: {
      auto p = std::make_shared<Seeded<og::KPIECE1>>(si, seed);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::BiTRRT: {  // no generator of its own: the sampler's
      auto p = std::make_shared<og::BiTRRT>(si);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::RRT: {
      auto p = std::make_shared<Seeded<og::RRT>>(si, seed);
      if (range > 0) p->setRange(range);
      return p;
    }
    case GlobalAlgorithm::VarmRRTConnect: break;  // not OMPL's (plan_global runs it)
  }
  return nullptr;
}

// OMPL's PathSimplifier::simplify, by rounds instead of time: shortcuts
// (up to 6 while they help), B-spline smoothing, vertex reduction (up to 6
// while it helps) and collapsing; it stops when a round reduces nothing, or
// at the deadline. Every new motion goes through the motion validator.
// Returns the rounds done; `cut` says whether the deadline ended it.
int simplify_by_rounds(og::PathSimplifier& simplifier, og::PathGeometric& path, int rounds,
                       const Deadline& deadline, bool& cut) {
  int done = 0;
  cut = false;
  for (int round = 0; round < rounds && path.getStateCount() >= 3; ++round) {
    for (int k = 0; k < 6 && !deadline.expired(); ++k)
      if (!simplifier.shortcutPath(path)) break;
    if (!deadline.expired()) simplifier.smoothBSpline(path, 3, path.length() / 100.0);
    bool more = !deadline.expired() && simplifier.reduceVertices(path);
    if (!deadline.expired()) simplifier.collapseCloseVertices(path);
    for (int k = 0; k < 5 && more && !deadline.expired(); ++k) more = simplifier.reduceVertices(path);
    if (deadline.expired()) {
      cut = true;
      break;
    }
    ++done;
    if (!more) break;
  }
  return done;
}

}  // namespace

std::string to_string(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::RRTConnect: return "rrt_connect";
    case GlobalAlgorithm::PRM: return "prm";
    case GlobalAlgorithm::KPIECE1: return "kpiece1";
    case GlobalAlgorithm::BiTRRT: return "bitrrt";
    case GlobalAlgorithm::RRT: return "rrt";
    case GlobalAlgorithm::VarmRRTConnect: return "varm_rrt_connect";
  }
  return "unknown";
}

GlobalAlgorithm parse_global_algorithm(const std::string& name, const std::string& field) {
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::PRM, GlobalAlgorithm::KPIECE1,
                            GlobalAlgorithm::BiTRRT, GlobalAlgorithm::RRT, GlobalAlgorithm::VarmRRTConnect})
    if (to_string(a) == name) return a;
  throw InputError(field, "one of varm_rrt_connect, rrt_connect, prm, kpiece1, bitrrt, rrt", "\"" + name + "\"");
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
  require_non_negative(o.range, "global", "range");
  require(o.max_iterations >= 0, "global", "max_iterations", "an integer >= 0 (0: no limit)",
          static_cast<double>(o.max_iterations));
  require(o.simplify_time > 0 && std::isfinite(o.simplify_time), "global", "simplify_time",
          "a positive number of seconds", o.simplify_time);
  require_in_range(o.simplify_rounds, 1, 1000, "global", "simplify_rounds");
  require_positive(o.goal_threshold, "global", "goal_threshold");
  require(o.shortcut_attempts >= 0, "global", "shortcut_attempts", "a non-negative count", o.shortcut_attempts);
  require(o.shortcut_stall_attempts >= 1, "global", "shortcut_stall_attempts", "a positive count",
          o.shortcut_stall_attempts);
  require_in_range(o.node_capacity, 2, 100000000, "global", "node_capacity");
  require_positive(o.check.resolution, "global", "check.resolution");
}

GlobalPlanResult plan_global(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                             const std::vector<Eigen::VectorXd>& goals, const GlobalPlannerOptions& o,
                             unsigned seed, const Deadline& deadline) {
  const auto t0 = Clock::now();
  validate(o);
  world.require_arm(arms);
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
    // Only what this call does not seed itself (e.g. GNAT's pivots, which
    // change no nearest-neighbour answer) still draws from this sequence.
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
  });
  const PathCheckOptions& check = o.check;  // everything ends at `deadline`

  GlobalPlanResult r;
  auto finish = [&](GlobalStatus s) {
    r.status = s;
    r.time_ms = ms_since(t0);
    return r;
  };
  // The search runs from the start wrapped to [-pi, pi] for the periodic
  // joints (goals within pi of it); the path goes back to the start's period
  // at the end.
  const Chain& chain = arms.chain();
  const Eigen::VectorXd start_w = wrap_angles(chain, start);
  const Eigen::VectorXd offset = start - start_w;  // multiples of 2 pi (0 for other joints)
  std::vector<Eigen::VectorXd> goals_w;
  goals_w.reserve(goals.size());
  // A periodic joint's goal at the angle nearest the wrapped start's (a goal
  // at -3 from a start at 3 is 0.28 rad away, not 6); a joint with limits
  // keeps the goal's value, which the caller chose (goal_configurations
  // chooses the turn nearest the start).
  for (const Eigen::VectorXd& g : goals) {
    Eigen::VectorXd w = wrap_angles(chain, g);
    const Eigen::VectorXd near = nearest_turns(chain, w, start_w);
    for (int k = 0; k < m; ++k)
      if (!chain.link(k).limits) w[k] = near[k];
    goals_w.push_back(std::move(w));
  }

  Eigen::VectorXd lower(m), upper(m);
  for (int k = 0; k < m; ++k) {
    const auto& lim = chain.link(k).limits;
    double lo = lim ? lim->lower : -EIGEN_PI, hi = lim ? lim->upper : EIGEN_PI;
    if (!lim) {
      lo = std::min(lo, start_w[k]);
      hi = std::max(hi, start_w[k]);
      for (const auto& g : goals_w) lo = std::min(lo, g[k]), hi = std::max(hi, g[k]);
    }
    lower[k] = lo;
    upper[k] = hi;
  }
  // The seeds of this call's generators, in the order they are made.
  const SeedSource seeds = std::make_shared<std::mt19937>(seed);
  // Keep the shortening's and the final check's share of the time when there
  // is room for it. Without the simplification only the check of the path
  // keeps a share (a fifth of simplify_time).
  const double limit = deadline.seconds_left();
  const double kept = o.simplify ? o.simplify_time : 0.2 * o.simplify_time;
  const Deadline plan_deadline = limit > 4 * kept && !deadline.is_none() ? deadline.sooner(limit - kept) : deadline;

  // The path found (in the wrapped period, ending exactly at goals_w[r.goal_index])
  // back to the start's period and through the final check.
  const auto certify = [&](const std::vector<Eigen::VectorXd>& path_w) {
    const Eigen::VectorXd& target = goals_w[static_cast<size_t>(r.goal_index)];
    // Back to the start's period: the first waypoint is the start itself.
    for (const Eigen::VectorXd& q : path_w) r.path.push_back(q + offset);
    r.path.front() = start;
    // The goal as given where it lies in the start's period.
    const Eigen::VectorXd& given = goals[static_cast<size_t>(r.goal_index)];
    for (int k = 0; k < m; ++k)
      r.path.back()[k] = given[k] - target[k] == offset[k] ? given[k] : target[k] + offset[k];
    if (!o.certify) return finish(GlobalStatus::Solved);  // the caller checks what it makes of it
    r.check = check_path(arms, world, r.path, check, deadline);
    if (r.check.timed_out) {
      r.time_limited = true;
      return finish(GlobalStatus::Timeout);
    }
    return finish(r.check.collision_free ? GlobalStatus::Solved : GlobalStatus::PathInCollision);
  };

  if (o.algorithm == GlobalAlgorithm::VarmRRTConnect) {
    // varm's RRTConnect: the same checks through a MotionChecker (every
    // motion invalid past the deadline, as the OMPL validator's).
    MotionChecker checker(arms, world, check, deadline);
    if (!checker.valid(start_w)) return finish(GlobalStatus::StartInCollision);
    RrtWorkspace ws(m, o.node_capacity);
    RrtConnectOptions ro;
    ro.range = o.range > 0 ? o.range : 0.2 * (upper - lower).norm();  // OMPL's default range otherwise
    ro.max_iterations = o.max_iterations;
    const std::uint64_t search_seed = (*seeds)(), shortcut_seed = (*seeds)();
    const auto t_plan = Clock::now();
    const RrtResult found = rrt_connect(checker, lower, upper, start_w, goals_w, ro, search_seed, ws, plan_deadline);
    r.planning_ms = ms_since(t_plan);
    if (found.status == RrtStatus::StartInvalid) return finish(GlobalStatus::StartInCollision);
    if (found.status == RrtStatus::NoValidGoal) return finish(GlobalStatus::NoGoal);
    if (!found.solved()) {
      r.time_limited = true;
      return finish(GlobalStatus::Timeout);
    }
    r.goal_index = found.goal_index;
    if (o.simplify) {
      const auto t_simplify = Clock::now();
      ShortcutOptions so;
      so.max_attempts = o.shortcut_attempts;
      so.stall_attempts = o.shortcut_stall_attempts;
      const ShortcutResult sr = shortcut_path(checker, ws, so, shortcut_seed, deadline);
      r.simplify_rounds = 1;
      r.time_limited = r.time_limited || sr.time_limited;
      r.simplify_ms = ms_since(t_simplify);
    }
    return certify(ws.path());
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(m));
  ob::RealVectorBounds bounds(static_cast<unsigned>(m));
  for (int k = 0; k < m; ++k) {
    bounds.setLow(static_cast<unsigned>(k), lower[k]);
    bounds.setHigh(static_cast<unsigned>(k), upper[k]);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator([seeds](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(sp, (*seeds)());
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto checker = std::make_shared<ClearanceChecker>(si, arms, world, check);
  si->setStateValidityChecker(checker);
  si->setMotionValidator(std::make_shared<CheckPathMotionValidator>(si, arms, world, check, deadline));
  si->setup();

  ob::ScopedState<> s(space);
  from_eigen(start_w, s.get());
  if (!checker->isValid(s.get())) return finish(GlobalStatus::StartInCollision);
  auto goal_states = std::make_shared<ob::GoalStates>(si);
  std::vector<int> goal_ids;
  for (size_t i = 0; i < goals_w.size(); ++i) {
    ob::ScopedState<> g(space);
    from_eigen(goals_w[i], g.get());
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

  ob::PlannerPtr planner = make_planner(o.algorithm, si, o.range, (*seeds)());
  planner->setProblemDefinition(pdef);
  planner->setup();
  // The termination condition reads the clock itself (OMPL's timed one
  // converts the seconds to its own clock, which overflows).
  const auto t_plan = Clock::now();
  std::atomic<long long> evaluations{0};  // PRM's second thread evaluates the condition too
  const long long max_evaluations = o.max_iterations;
  const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] {
    if (max_evaluations > 0 && ++evaluations > max_evaluations) return true;
    return plan_deadline.expired();
  }));
  r.planning_ms = ms_since(t_plan);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->getSolutionPath()) {
    r.time_limited = true;
    return finish(GlobalStatus::Timeout);
  }
  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();

  // End exactly on the nearest goal configuration.
  const Eigen::VectorXd last = to_eigen(path.getState(path.getStateCount() - 1), m);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < goal_ids.size(); ++i) {
    const double d = (goals_w[static_cast<size_t>(goal_ids[i])] - last).norm();
    if (d < best) best = d, r.goal_index = goal_ids[i];
  }
  const Eigen::VectorXd& target = goals_w[static_cast<size_t>(r.goal_index)];
  if (best > 0) {
    ob::ScopedState<> g(space);
    from_eigen(target, g.get());
    if (!si->checkMotion(path.getState(path.getStateCount() - 1), g.get())) {
      r.time_limited = deadline.expired();
      return finish(GlobalStatus::Timeout);
    }
    path.append(g.get());
  }
  if (o.simplify) {
    const auto t_simplify = Clock::now();
    SeededSimplifier simplifier(si, (*seeds)());
    bool cut = false;
    r.simplify_rounds = simplify_by_rounds(simplifier, path, o.simplify_rounds, deadline, cut);
    r.time_limited = r.time_limited || cut;
    r.simplify_ms = ms_since(t_simplify);
  }
  std::vector<Eigen::VectorXd> path_w;
  for (size_t i = 0; i < path.getStateCount(); ++i) path_w.push_back(to_eigen(path.getState(i), m));
  return certify(path_w);
}

}  // namespace varm
