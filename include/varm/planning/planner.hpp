#pragma once
// The obstacle-avoidance planner with virtual arms (paper, Steps 1-5, eq. 18-21):
// every point gets a desired displacement away from what is near it (the
// actual end-point also toward the goal) and a priority weight; the solver of
// eq. (11), (13), (14) turns them into one joint step; a feasibility check
// re-weights colliding points. docs/PLANNER.md states how the paper was read.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/priority_solver.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/world.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

/// Constants of the planner; the scenario's `planner:` block sets them by these names.
struct PlannerOptions {
  double search_radius = 0.12;  ///< r of the searched area around each point, m (Step 1)
  double k_o = 500.0;           ///< obstacle weight, eq. (20)-(21)
  double k_g = 300.0;           ///< goal weight of eq. (21) (the paper's k_s)
  double k_i = 100.0;           ///< Step 5 factor for colliding points, > 1 (the paper's k_t)
  /// m: the unit of the distances d*_oi and d_g in eq. (20)-(21). The paper's
  /// constants fit centimetres (its searched area is 12 cm): in metres a point
  /// at the edge of its area would weigh 500 / 0.12^2 = 35000 against 1 for a free one.
  double weight_unit = 0.01;
  /// f(n), m: the desired displacement of the actual end-point per step; a point
  /// at arc length s_i from the base gets f(i) = step * s_i / s_n (eq. 19).
  double step = 0.015;
  double max_point_step = 0.03;  ///< m: the joint step is scaled down so that no point moves more (first order)
  double goal_tolerance = 0.005; ///< m: reached when the end-point is this close to the goal
  /// m: Step 5 counts a link as colliding when its clearance would fall to 0,
  /// or below this and below its clearance before the step: a pair already
  /// closer may not come closer, none may cross below it.
  double margin = 0.01;
  int max_steps = 1000;          ///< step limit
  int max_reweights = 5;         ///< Step 5: re-weightings by k_i before the step is halved
  int max_halvings = 4;          ///< Step 5: halvings of dX* before giving up (Collision)
  int deadlock_steps = 60;       ///< deadlock: no progress toward the goal over this many steps
  double deadlock_progress = 0.002;  ///< m: what counts as progress
  /// Stall (0: off, the paper's planner): the plan ends with Stalled when over
  /// the last `stall_steps` steps, against the end-point motion Step 2 asked
  /// for in them (C, the sum of |dX_n*|, eq. 18-19), the end-point's best
  /// distance to the goal dropped by less than stall_approach * C and the
  /// end-point ended less than stall_motion * C from where it was.
  int stall_steps = 0;
  double stall_approach = 0.01;  ///< in (0, 1]
  double stall_motion = 0.05;    ///< in (0, 1]
  /// >= 1 (1: off, the paper's f(n)): f(n) = step * clamp(c / search_radius,
  /// 1, step_growth), c the arm's clearance before the step, and never more
  /// than max(step, max_point_step). f(i) of eq. (19) grows alike.
  double step_growth = 1.0;
  /// Step 2-1's avoidance vector alpha_i: false (the paper's), the unit vector
  /// of the sum of the directions away from the neighbours weighted by
  /// 1/d_oi(k); true, that sum over the sum of the weights: the same direction,
  /// 1 long when the pushes agree, shorter as they cancel (the unit sum of two
  /// nearly opposite pushes is a full push that flips as a point crosses the
  /// middle between two walls).
  bool mean_avoidance = false;
  /// Planar worlds: the arm's own links are obstacles (Step 1, Step 5, check),
  /// and links are capsules of `link_radius` (m). A spatial world takes both
  /// from its ArmCollisionModel.
  bool self_collision = true;
  double link_radius = 0.0;
  double check_resolution = 0.002;  ///< m: PathCheckOptions::resolution of the final check
  /// rad: the largest joint step |dq|_inf the planner takes (the joint step
  /// itself, not its first-order point motion); a step beyond it is scaled
  /// down. A quarter turn: it stops a step running away near a singularity
  /// and leaves ordinary steps alone (docs/PERFORMANCE.md).
  double max_joint_step = 1.5707963267948966;
  /// >= 0, 1/step (0: off, the paper's minimum-norm step of eq. 13): the
  /// posture level, below the points' level: eq. (12)'s null-space vector is
  /// u = posture_gain * (start - q) (periodic joints the short way round),
  /// each joint's at most posture_step, so that the joints the points leave free
  /// (a wrist roll on a position task) go back toward the start instead of
  /// staying where other steps left them. It moves nothing the points' level
  /// asks for: J u's projection is 0, dX of eq. (14) is unchanged.
  double posture_gain = 0.0;
  double posture_step = 0.05;  ///< rad, > 0: the posture level's u per joint at most this
  SolverOptions solver;

  /// The fields by their names in `planner:` (varm/fields.hpp): the reader,
  /// the JSON's "planner", the Python attributes and docs/FORMAT.md's table.
  template <class Visitor>
  void visit_fields(Visitor& v) {
    v("search_radius", search_radius);
    v("k_o", k_o);
    v("k_g", k_g);
    v("k_i", k_i);
    v("weight_unit", weight_unit);
    v("step", step);
    v("max_point_step", max_point_step);
    v("goal_tolerance", goal_tolerance);
    v("margin", margin);
    v("max_steps", max_steps);
    v("max_reweights", max_reweights);
    v("max_halvings", max_halvings);
    v("deadlock_steps", deadlock_steps);
    v("deadlock_progress", deadlock_progress);
    v("stall_steps", stall_steps);
    v("stall_approach", stall_approach);
    v("stall_motion", stall_motion);
    v("step_growth", step_growth);
    v("mean_avoidance", mean_avoidance);
    v("self_collision", self_collision);
    v("link_radius", link_radius);
    v("check_resolution", check_resolution);
    v("max_joint_step", max_joint_step);
    v("posture_gain", posture_gain);
    v("posture_step", posture_step);
    v("solver", solver);
  }
};

/// Throws InputError naming "planner.<name>" for a value out of range
/// ("planner.solver.<name>" for the solver's, validate(SolverOptions)).
void validate(const PlannerOptions& options);

/// The options of the hybrid's local phases (the first one and the finish):
/// PlannerOptions{} with the stall rule (stall_steps 30, stall_approach 0.01,
/// stall_motion 0.05), the clearance-grown step (step_growth 2) and the
/// posture level (posture_gain 0.1) on. The paper's planner (`plan()` with
/// PlannerOptions{}) has all three off.
PlannerOptions hybrid_local_defaults();

/// Something within a point's searched area (Step 1).
struct Neighbour {
  double distance = 0.0;        ///< d_oi(k), m (>= a tiny positive floor)
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();  ///< o_i(k): its nearest point (planar: z = 0)
  Eigen::Vector3d away = Eigen::Vector3d::Zero();     ///< unit vector from it to the point
  int obstacle = -1;            ///< obstacle index, or -1 for a link of the arm
  int link = -1;                ///< 0-based link when it is the arm itself
};

/// Every buffer of a planner step, sized once.
class PlannerWorkspace {
 public:
  /// Throws InputError ("task") unless the arm fits the world
  /// (World::require_arm), and for invalid options.
  PlannerWorkspace(const VirtualArms& arms, const World& world, const PlannerOptions& options);

  KinematicsData now;    ///< kinematics at the current q
  KinematicsData trial;  ///< positions after the tried step (Step 5)
  PrioritySolver solver;    ///< one level; the joint limits as options.solver.limits says
  StepBounds bounds;        ///< the joint limits as bounds on the step at the current q
  WorldData world;          ///< the world's query buffers
  Eigen::VectorXd dx_star;  ///< dX_v* (eq. 18), dim n (dim = 2 planar, 3 spatial)
  Eigen::VectorXd weights;  ///< diagonal of W (eq. 20-21), dim n
  Eigen::VectorXd dq, dx;   ///< dtheta (eq. 13) and dX_v (eq. 14)
  Eigen::VectorXd q_trial;
  /// The posture level's target (PlannerOptions::posture_gain): plan() sets
  /// it to the start; empty (the default), no posture level.
  Eigen::VectorXd posture_target;
  Eigen::VectorXd posture_u;    ///< its u of eq. (12), dim m
  Eigen::VectorXd no_posture;   ///< empty: u = 0
  Eigen::VectorXd nearest;  ///< d*_oi per point (infinity when nothing is near)
  Eigen::Matrix3Xd alpha;   ///< direction of motion per point (Step 2-1; planar: z = 0)
  std::vector<Neighbour> neighbours;  ///< capacity() per point
  std::vector<int> neighbour_count;
  Eigen::VectorXd link_clearance_now, link_clearance_trial;
  std::vector<char> point_colliding;
  /// Step 5, after its re-weightings and halvings: joints held still (1) so
  /// that the pairs that would come too close keep their distance.
  std::vector<char> frozen;
  Eigen::MatrixXd jacobian;   ///< J with the frozen joints' columns zero
  Eigen::VectorXd dx_star_0;  ///< dX* before Step 5's halvings
  /// Step 5's memory across steps (docs/REACTIVE.md, "Step time"): off
  /// unless `remember` is set, as the reactive controller does
  /// (ReactiveOptions::remember_step5); the planners never set it, and
  /// their steps are the paper's. After a step that moved only with joints
  /// held still, what its Step 5 ended with; the next step, when its first
  /// attempt fails on links whose pairs those joints hold, tries that at
  /// once (the same check decides), and, if it fails too, goes on from its
  /// first attempt as without the memory.
  struct Step5Memory {
    bool remember = false;
    bool valid = false;              ///< the last step moved with joints held still
    std::vector<char> frozen;        ///< m: the joints it held
    std::vector<int> reweights;      ///< n: the times it re-weighted each point by k_i
    int halvings_before_solve = 0;   ///< dX* halvings after the first hold, before its last solve
    int halvings_after_solve = 0;    ///< and of that solve's step
  } step5;
  std::vector<int> point_reweights;  ///< n: this step's re-weightings per point (with step5.remember)
  Eigen::VectorXd weights_0;         ///< W before Step 5 (with step5.remember)
  double rounding = 0.0;      ///< m: what a rigid pair's distance may change by rounding
  std::vector<int> first_link, last_link;  ///< the links each point lies on (0-based)
  std::vector<double> point_radius;        ///< spatial: the largest primitive radius of those links
  /// Spatial: point i's Step 1 looks at links self_links[self_begin[i] .. self_begin[i + 1]).
  std::vector<int> self_begin, self_links;
  std::vector<int> fallback_point;          ///< per link: the point re-weighted when none lies on it
  double goal_distance = 0.0;               ///< d_g at the current q
  /// f(n) / step at the current q (PlannerOptions::step_growth); planner_step
  /// sets it before Steps 1-3, plan_point_motion uses it.
  double step_scale = 1.0;

  // The target of the Goal steps (set_goal); a Point target by default, as
  // the Vector3d steps aim at.
  GoalTarget target;
  /// Joints: every point's position at the goal configuration (3 x n; planar: z = 0).
  Eigen::Matrix3Xd point_goals;
  /// Pose: rows of the tip's rotation after the points' rows in J, dX*, W
  /// (3 spatial, 1 planar: about z); 0 otherwise.
  int rotation_rows = 0;
  /// Pose: the final approach's solver, the tip's rows (position and
  /// rotation) a level above the other points'.
  std::optional<PrioritySolver> approach_solver;
  Eigen::VectorXd q_check;  ///< Joints: the final joint-space step's check buffer
  /// Sizes the buffers for `target` (validated by the caller): the points'
  /// goals, the rotation rows. Allocates; planner_step calls it when the
  /// target differs from the last one.
  void set_goal(const VirtualArms& arms, const GoalTarget& target);
  /// Whether set_goal was last called with this target (compares values).
  bool has_goal(const GoalTarget& target) const;

  int capacity() const { return capacity_; }
  const Neighbour& neighbour(int point, int k) const {
    return neighbours[static_cast<size_t>(point * capacity_ + k)];
  }

 private:
  int capacity_;
};

enum class StepStatus {
  Moved,      ///< a collision-free step was taken
  AtGoal,     ///< already within the goal tolerance; nothing done
  Blocked,    ///< Step 5 could not find a collision-free step
  /// Step 5 found no step that keeps every link's clearance: each step it
  /// tried was collision-free, but a pair below `margin` came closer, or one
  /// crossed below it (StepResult::blocking).
  MarginBlocked,
  Numerical,  ///< the solver gave a non-finite step
  TimeLimit,  ///< the step's deadline passed before a collision-free step was found
};
std::string to_string(StepStatus s);

struct StepResult {
  StepStatus status = StepStatus::Moved;
  int reweights = 0;         ///< Step 5 re-weightings used
  int halvings = 0;          ///< Step 5 halvings used
  /// d_g after the step; Goal steps: the target's error measure (pose:
  /// d_g + search_radius * orientation error; joints: the sum over the
  /// points of their distances to their goals).
  double goal_distance = 0;
  /// Arm clearance after the step (infinity when nothing is near); in a
  /// spatial world exact only below `margin`, otherwise some value >= margin.
  double clearance = 0;
  double commanded = 0;      ///< |dX_n*| of Step 2: the end-point's desired displacement, m
  Eigen::Index rank = 0;     ///< p of the last solve
  int frozen = 0;            ///< joints Step 5 held still
  /// Moved by the previous step's Step 5 outcome (PlannerWorkspace::step5),
  /// its re-weightings and halvings not redone (reweights, halvings 0).
  bool remembered = false;
  /// Goal steps (pose, joints): the target is met at the new q (point
  /// targets: false, the plan's ending decides), and the tip's orientation
  /// error and the joint error there (NaN where the kind has none).
  bool met = false;
  double orientation_error = std::numeric_limits<double>::quiet_NaN();
  double joint_error = std::numeric_limits<double>::quiet_NaN();
  /// Joints: this step was the final straight joint-space step to the goal
  /// configuration (every point near its goal, the motion checked clear).
  bool final_step = false;
  /// Blocked, MarginBlocked: the pair that stopped the step; Moved with
  /// frozen > 0: the last pair held. With its clearance before the step;
  /// link -1 when none.
  ArmClearance blocking;
};

/// Steps 1-3 for point i at the workspace's current kinematics (`now`): its
/// neighbours, alpha_i, dX_i* (eq. 18-19; f(i) times ws.step_scale) and its
/// weights (eq. 20-21).
/// Independent across points. Allocates nothing. In 3D the searched area is
/// a ball and the directions are 3D unit vectors; the equations are the same.
/// The goal's z is not used in a planar world. Spatial: the primitives in
/// ws.world must be placed at `now` (place_primitives; planner_step does it).
void plan_point_motion(const VirtualArms& arms, const World& world, const Eigen::Vector3d& goal,
                       const PlannerOptions& options, PlannerWorkspace& ws, int i);

/// One iteration of Steps 1-5 from `q`; on Moved, `q` holds the new joint
/// values (within the chain's joint limits). Allocates nothing. Past
/// `deadline` it ends with StepStatus::TimeLimit rather than start another
/// solve (Step 5's re-weighting).
StepResult planner_step(const VirtualArms& arms, const World& world, const Eigen::Vector3d& goal,
                        const PlannerOptions& options, PlannerWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        const Deadline& deadline = {});

/// One iteration toward any target (goal.hpp; validated by the caller):
/// a point as the Vector3d step (with the target's tolerance when it has
/// one, else options.goal_tolerance); a joint target by every point toward its
/// own position at the goal configuration (eq. 18-21 for each point), the
/// posture toward it a level below, and a final joint-space step; a pose
/// target with the tip's rotation rows added (docs/PLANNER.md, "Joint and
/// pose goals"). Allocates nothing once ws.set_goal(arms, target) was called
/// (it calls it itself when the target changed).
StepResult planner_step(const VirtualArms& arms, const World& world, const GoalTarget& target,
                        const PlannerOptions& options, PlannerWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        const Deadline& deadline = {});

/// The tip's angular Jacobian at `kin` (compute_positions): column k the
/// world axis of joint k when it is revolute, 0 when prismatic; a planar
/// arm's single row is the rotation about z. `out` is 3 x m (planar: 1 x m).
void tip_rotation_jacobian(const VirtualArms& arms, const KinematicsData& kin, Eigen::Ref<Eigen::MatrixXd> out);
/// The rotation vector (axis times angle, world frame) from the tip's
/// orientation at `kin` to `goal`: log(R_goal R_tip^T); planar: (0, 0, angle
/// about z in (-pi, pi]).
Eigen::Vector3d tip_rotation_error(const KinematicsData& kin, const Eigen::Matrix3d& goal, bool planar);

enum class PlanStatus {
  Reached,          ///< the goal is reached and the final path check passed
  Deadlock,         ///< no progress toward the goal over deadlock_steps steps
  Stalled,          ///< approach and motion below their fractions of the commanded motion over stall_steps steps
  StepBlocked,      ///< Step 5 found no step: every step it tried would collide ("step_blocked"; the path so far is clear)
  /// Step 5 found only steps that bring a pair below `margin` closer, or
  /// one below it, at positive clearance; or the plan ended in a deadlock or
  /// stall while Step 5 held joints for such a pair (PlanResult::blocking, hint)
  MarginBlocked,
  StepLimit,        ///< max_steps taken without reaching the goal
  StartInCollision, ///< the start configuration collides
  PathInCollision,  ///< the goal was reached but the final path check failed
  Numerical,        ///< the solver gave a non-finite step
  TimeLimit,        ///< the deadline ended the planning or the final check
};
std::string to_string(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::StepLimit;
  /// The goal reached and the path check passed (status == Reached).
  bool reached() const { return status == PlanStatus::Reached; }
  explicit operator bool() const { return reached(); }
  int steps = 0;                 ///< planner steps taken (path has steps + 1 waypoints)
  std::vector<Eigen::VectorXd> path;  ///< joint values, from the start
  double end_error = 0.0;        ///< final distance of the end-point to the goal, m
  /// The goal's target reached (goal.hpp), or the nearest when none is; its
  /// errors at the last waypoint by goal_error (NaN where the kind has none).
  int goal_index = 0;
  double orientation_error = std::numeric_limits<double>::quiet_NaN();
  double joint_error = std::numeric_limits<double>::quiet_NaN();
  double min_clearance = 0.0;    ///< from the final path check, m
  int reweights = 0, halvings = 0;  ///< Step 5 totals
  double time_ms = 0.0;          ///< wall time of planning and checking
  PathCheckResult check;       ///< the final check (planar: z = 0 in its points)
  /// Collision, MarginBlocked: the pair that stopped the planner (links
  /// 0-based, link -1 when none) and its clearance there; `hint` says what
  /// to change (planner.margin, arm.ignore_self_pairs). A deadlock or stall
  /// whose last step held joints for such a pair is MarginBlocked too.
  ArmClearance blocking;
  std::string hint;
};

/// PlanResult::hint of a plan that ended with `status`, stopped by the pair
/// `blocking`: which pair, how far apart, and what frees it (planner.margin,
/// arm.ignore_self_pairs on a spatial arm, the hybrid planner); "" for other
/// statuses.
std::string margin_hint(PlanStatus status, const ArmClearance& blocking, double margin, bool spatial);

/// Steps 1-5 repeated from `start` until the goal is reached or the planner is
/// stuck, then the final path check. `deadline` bounds the whole plan(),
/// final check included; when it binds the status is TimeLimit, never
/// Reached. Throws InputError for a start of the wrong size, a non-finite
/// goal, a task that does not fit the world or invalid options.
PlanResult plan(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                const Eigen::Vector3d& goal, const PlannerOptions& options = {}, const Deadline& deadline = {});
/// To any goal kind (goal.hpp): a point as above; a joint goal by virtual
/// arms, each point's goal its own position at the goal configuration, the
/// posture at a lower level; a pose goal with the tip's orientation rows
/// added to the task. Several targets: toward the nearest at the start
/// (goal_measure), then, while steps and the deadline remain after a failure, the
/// next nearest, each from the start; the result is the first reached
/// attempt's, else the nearest target's. Reached when the last waypoint
/// meets the target (match_goal) and the final path check passes;
/// goal_index, end_error, orientation_error, joint_error from match_goal
/// at the last waypoint. Throws InputError naming "goal" for a goal that
/// does not suit the arm (validate).
PlanResult plan(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start, const Goal& goal,
                const PlannerOptions& options = {}, const Deadline& deadline = {});

/// How far q is from a target, in m, for choosing among several targets and
/// for the deadlock rule: point: the tip's distance d_g; pose: d_g +
/// `rotation_length` times the orientation error; joints: the mean distance
/// of the points to their positions at the goal configuration. Allocates.
double goal_measure(const VirtualArms& arms, const GoalTarget& target, const Eigen::VectorXd& q,
                    double rotation_length);

}  // namespace varm
