#pragma once
// varm's own RRTConnect (Kuffner and LaValle, "RRT-Connect: An Efficient
// Approach to Single-Query Path Planning", ICRA 2000) in joint space, and
// the shortcutting of its paths. Two trees, one rooted at the start and one
// at every goal configuration (a goal set: one tree with several roots);
// each iteration extends one tree by at most `range` toward a uniform
// sample within the joint bounds and, unless that extension was trapped,
// connects the other tree toward the new node (steps of `range` until it
// reaches it or is trapped); then the trees swap roles. Every node and every
// edge is checked by a MotionChecker (a node: clearance above the
// resolution; an edge: check_piece), so a path found passes check_path.
// Seeded (its own generator: the same seed gives the same path in any
// process), bounded by a count of iterations and by a Deadline. The nodes
// live in one contiguous dof x N array per tree of an RrtWorkspace, sized
// once for a capacity; the nearest node is found by a linear scan (in
// float, vectorized, with the candidates decided in double:
// detail::nearest_node). After
// the workspace is warm (its capacity not exceeded), a search allocates
// nothing.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/planning/motion_checker.hpp"

namespace varm {

struct RrtConnectOptions {
  /// rad, > 0: the longest edge (Euclidean in joint space, as OMPL's range).
  double range = 0.5;
  /// >= 0 (0: none): iterations (a sample, an extension, a connection) at most.
  long long max_iterations = 0;
};

/// Throws InputError naming "global.<name>" for a value out of range.
void validate(const RrtConnectOptions& options);

struct ShortcutOptions {
  /// >= 0: attempts at most (a random shortcut between two points of the
  /// path, or the removal of the waypoints between two waypoints).
  int max_attempts = 100;
  /// >= 1: stop after this many attempts in a row that took nothing.
  int stall_attempts = 30;
};

/// Throws InputError naming "global.<name>" for a value out of range.
void validate(const ShortcutOptions& options);

enum class RrtStatus {
  Solved,          ///< a path from the start to a goal configuration
  IterationLimit,  ///< max_iterations without a path
  TimeLimit,       ///< the deadline ended the search without a path
  StartInvalid,    ///< the start is not valid
  NoValidGoal,     ///< no goal configuration is valid
};
std::string to_string(RrtStatus s);

struct RrtResult {
  RrtStatus status = RrtStatus::IterationLimit;
  bool solved() const { return status == RrtStatus::Solved; }
  int goal_index = -1;       ///< which of the goals the path ends at (0-based)
  long long iterations = 0;  ///< iterations made
  int nodes = 0;             ///< in both trees, the roots included
};

struct ShortcutResult {
  int attempts = 0, accepted = 0;
  double length_before = 0.0, length_after = 0.0;  ///< joint-space path length, rad
  bool time_limited = false;                       ///< the deadline ended the attempts
};

namespace detail {
/// The nearest-neighbour scan of a tree: the column of `nodes` (dof x n,
/// column-major, finite) nearest x in squared Euclidean distance, the first
/// one on a tie, and that distance squared (double, summed over the joints
/// in order) into d2. With `blocked` (the same nodes in float, blocks of
/// kNearestBlock nodes, joint-major in a block: node i's joint k at
/// blocked[(i / B) * dof * B + k * B + i % B]) and `scratch` (n floats), the
/// float distances of every node first (vectorized), then the exact double
/// distances of the nodes whose float distance is within twice its rounding
/// bound (with max_abs >= every |value| of the nodes) of the least: the same
/// node and distance as the plain double scan (blocked null), which each
/// node's float error (< (4 m^2 + 24 m + 8) 2^-24 A^2, A the largest |value|
/// of the nodes and x) proves. -1 when n is 0. Allocates nothing.
constexpr int kNearestBlock = 8;
int nearest_node(const double* nodes, const float* blocked, int n, int dof, double max_abs, const double* x,
                 float* scratch, double& d2);
}  // namespace detail

class RrtWorkspace;
RrtResult rrt_connect(MotionChecker& checker, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                      const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals,
                      const RrtConnectOptions& options, std::uint64_t seed, RrtWorkspace& ws,
                      const Deadline& deadline);
ShortcutResult shortcut_path(MotionChecker& checker, RrtWorkspace& ws, const ShortcutOptions& options,
                             std::uint64_t seed, const Deadline& deadline);

/// The trees and the path buffers of RRTConnect and of the shortcutting.
/// Holds `capacity` nodes per tree before it grows (a growth allocates; it
/// happens only when a search exceeds the capacity, and the capacity stays).
class RrtWorkspace {
 public:
  explicit RrtWorkspace(int dof, int capacity = 4096);
  int dof() const { return dof_; }
  int capacity() const { return static_cast<int>(tree_[0].q.cols()); }

  /// The last path (rrt_connect's, shortened by shortcut_path): its waypoints
  /// are the columns 0 .. path_size() - 1.
  int path_size() const { return path_size_; }
  Eigen::Ref<const Eigen::VectorXd> waypoint(int i) const { return path_.col(i); }
  std::vector<Eigen::VectorXd> path() const;
  /// Sets the path (at least one waypoint of dof values), e.g. to shortcut another planner's.
  void set_path(const std::vector<Eigen::VectorXd>& path);
  /// Joint-space length of the path (sum of the pieces' Euclidean lengths).
  double path_length() const;

 private:
  friend struct RrtSearch;
  friend struct PathShortcutter;
  friend RrtResult rrt_connect(MotionChecker&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                               const Eigen::VectorXd&, const std::vector<Eigen::VectorXd>&,
                               const RrtConnectOptions&, std::uint64_t, RrtWorkspace&, const Deadline&);
  friend ShortcutResult shortcut_path(MotionChecker&, RrtWorkspace&, const ShortcutOptions&, std::uint64_t,
                                      const Deadline&);
  struct Tree {
    Eigen::MatrixXd q;               ///< dof x capacity, node i in column i
    std::vector<int> parent;         ///< -1 for a root
    std::vector<int> root;           ///< the goal index of the node's root (start tree: 0)
    std::vector<double> clearance;   ///< of each node
    // The per-node arrays hold the nodes made so far (reserved for the
    // capacity, filled as nodes are added: RrtWorkspace's constructor).
    std::vector<float> qf;           ///< the nodes in float, in blocks (detail::nearest_node)
    std::vector<float> d2f;          ///< one per node: the float scan's squared distances
    double max_abs = 0.0;            ///< the largest |value| of the nodes
    int size = 0;
  };
  void grow(Tree& t);
  void reserve_path(int n);
  size_t blocked_size(Eigen::Index capacity) const;  // Tree::qf's floats for a capacity

  int dof_;
  Tree tree_[2];
  Eigen::MatrixXd path_;  ///< dof x (its capacity)
  int path_size_ = 0;
  Eigen::VectorXd sample_, next_, p1_, p2_;
};

/// RRTConnect from `start` to any of `goals` (each dof values) within the
/// box [lower, upper] (dof values each; samples only: start and goals may
/// lie outside). Invalid goals are left out (NoValidGoal when none is
/// valid). First the direct motion to the nearest valid goal. The path found
/// is in ws (start first, a goal configuration exactly last). The same seed,
/// inputs and options give the same path unless the deadline ends the search.
/// Throws InputError for sizes that do not match or bad options.
RrtResult rrt_connect(MotionChecker& checker, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                      const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals,
                      const RrtConnectOptions& options, std::uint64_t seed, RrtWorkspace& ws,
                      const Deadline& deadline = {});

/// Shortens ws's path in place: random shortcuts (two random points of the
/// path, by length, joined by a straight motion when every new piece is
/// valid) and vertex reductions (two random waypoints joined, the ones
/// between removed), each taken only when it shortens the path and every
/// new piece passes checker.motion_valid. So a path that passes check_path
/// still does, its ends stay, and its length never rises. Seeded and
/// deterministic; ends by its attempts, or at the deadline (then nothing
/// more is taken).
ShortcutResult shortcut_path(MotionChecker& checker, RrtWorkspace& ws, const ShortcutOptions& options,
                             std::uint64_t seed, const Deadline& deadline = {});

}  // namespace varm
