#pragma once
// The steps of time_parameterize that time_parameterize_checked shares
// (time_parameterization.cpp). Internal to src/trajectory.

#include <vector>

#include <Eigen/Core>

#include "varm/trajectory/path_blend.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm::timing {

/// The InputErrors of time_parameterize.
void validate_timing(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                     const TimingOptions& options);

/// `path` without repeated waypoints (the last one kept exactly); index[w]:
/// the kept waypoint that input waypoint w is.
std::vector<Eigen::VectorXd> drop_repeated(const std::vector<Eigen::VectorXd>& path, std::vector<int>& index);

/// The timing of `path` (built on `kept`), sampled into r (its buffers
/// reused); `input` and `index` as drop_repeated's.
void time_blended(const std::vector<Eigen::VectorXd>& input, const std::vector<Eigen::VectorXd>& kept,
                  const std::vector<int>& index, const BlendedPath& path, const TimingLimits& limits,
                  const TimingOptions& options, TimingResult& r);

}  // namespace varm::timing
