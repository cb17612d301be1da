#pragma once
// Path shortening, certified piece by piece by the final path check. Two
// kinds of random moves replace a span of the path:
//  - a shortcut: the straight joint-space motion between two points of the
//    path (waypoints or points inside pieces);
//  - a pull: one waypoint (or a new one inside a piece) moved so that its
//    end-point goes toward the chord of its neighbours' end-points (the
//    minimum-norm step of eq. 13 for the end-point alone), its joints toward
//    their midpoint in the end-point's null space; this straightens the
//    end-point's zig-zags and bulges that a straight joint motion cannot.
// A move is taken when it lowers the objective
//   J = sum over pieces of (end-point trace length + joint_weight * |dq|)
// (by at least min_gain J: crumbs are not worth their motion check; its new
// pieces' J is known before any check, bounded first by the end-point chords)
// and every new piece passes check_piece (the piece check of check_path) and
// the path's joint-space length stays within the input's, so a path that
// passes check_path still does, neither J nor the joint length ever rises,
// and the start and the last waypoint stay as they are. The joint term
// removes wriggles of the joints that leave the end-point where it was (a
// wrist turned and turned back).

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/obstacles.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/world.hpp"

namespace varm {

struct ShorteningOptions {
  int max_attempts = 1000;     ///< >= 0: attempts (shortcuts and pulls) at most
  /// >= 1, with stall_gain: stop when the last `stall_attempts` attempts
  /// together lowered J by less than `stall_gain` (>= 0) times J.
  int stall_attempts = 200;
  double stall_gain = 0.005;
  /// Check the input with check_path first; false when the caller knows it
  /// passes with these check options (e.g. it joined paths that each did:
  /// a piece's verdict depends on its two waypoints alone).
  bool check_input = true;
  /// m per rad, >= 0: weight of the joint-space length in the objective.
  double joint_weight = 0.01;
  /// m, > 0: the end-point trace is sampled as end_point_path_length samples
  /// it with this spacing. Coarser than the benchmark's 2 mm, for speed (a
  /// local planner's path can have hundreds of metres of motion bound); the
  /// chords of a trace whose points move at most 1 cm between samples are
  /// within a fraction of a percent of its length.
  double spacing = 0.01;
  /// >= 0. Spatial arms, when > 0: the end-point trace is sampled adaptively
  /// (end_point_piece_length_adaptive, path_metrics.hpp) with this tolerance,
  /// no segment split below `spacing` of motion bound; 0 (and planar arms):
  /// every `spacing`, as end_point_piece_length. In 3D the adaptive trace
  /// takes a fraction of the samples for lengths within about tolerance / 3
  /// (docs/PERFORMANCE.md, "Shortening in 3D, faster").
  double trace_tolerance = 0.002;
  /// In [0, 1): a move is checked (and taken) only when it lowers J by at
  /// least this times the current J (and by 1 um). Most accepted moves gain
  /// crumbs (on bench3d the smaller half of them 0.2% of the whole gain)
  /// and each costs a motion check; 0: every gain of 1 um counts.
  double min_gain = 0.001;
  /// m, >= 0 (0: none): a lower bound of the end-point length of any
  /// collision-free path between the path's ends (end_point_bound.hpp). With
  /// it, the shortening stops (status NearBound) once the end-point length is
  /// at most bound_factor times it: what is left to gain is that small.
  double end_length_bound = 0.0;
  /// >= 1. Smaller: shorter paths for more time (the measurements behind
  /// 1.10: docs/PERFORMANCE.md).
  double bound_factor = 1.10;
  unsigned seed = 1;           ///< of the shortcuts tried
  PathCheckOptions check;      ///< the final check the result must pass
};

/// Throws InputError naming "shortening.<name>" for a value out of range.
void validate(const ShorteningOptions& options);

enum class ShorteningStatus {
  Shortened,      ///< at least one shortcut was taken
  Unchanged,      ///< no shortcut lowered the objective (or fewer than 3 waypoints)
  InputRejected,  ///< the input path does not pass check_path; returned as it was
  /// The deadline ended the attempts: the path
  /// may be partly shortened, and passes check_path as the others do.
  TimeLimit,
  /// The end-point length came within bound_factor of end_length_bound
  /// (possibly before any move: the path is returned as it was).
  NearBound,
};
std::string to_string(ShorteningStatus s);

struct ShorteningResult {
  ShorteningStatus status = ShorteningStatus::Unchanged;
  std::vector<Eigen::VectorXd> path;  ///< the shortened path (the input when not Shortened)
  double objective_before = 0.0, objective_after = 0.0;   ///< J, m
  double end_length_before = 0.0, end_length_after = 0.0; ///< end-point trace, m
  double joint_length_before = 0.0, joint_length_after = 0.0;  ///< joint_path_length, rad
  int attempts = 0;   ///< shortcuts tried
  int accepted = 0;   ///< shortcuts taken
  /// Per kind of move: the attempts, those taken, their gain in J (m) and
  /// their wall time (ms; the counts and gains are deterministic for a seed).
  struct MoveStats {
    int attempts = 0, accepted = 0;
    double gain = 0.0, time_ms = 0.0;
  };
  MoveStats whole;          ///< the first attempt: the whole path as one straight motion
  MoveStats short_cuts;     ///< shortcuts over at most 4 pieces
  MoveStats long_cuts;      ///< shortcuts over more
  MoveStats pulls;
  double time_ms = 0.0;
};

/// The objective J of `path` (0 for fewer than two waypoints).
double shortening_objective(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path,
                            const ShorteningOptions& options = {});

/// Shortens `path` (waypoints of m joint values). `deadline` is an outer
/// bound: no attempt starts after it (status TimeLimit). The attempts, not
/// the time, end the shortening otherwise: with the same options and seed
/// the result is the same whenever the deadline did not bind. Throws
/// InputError for waypoints of the wrong size or bad options.
ShorteningResult shorten_path(const VirtualArms& arms, const World& world, const std::vector<Eigen::VectorXd>& path,
                              const ShorteningOptions& options = {}, const Deadline& deadline = {});

}  // namespace varm
