// libFuzzer target: a scenario file from arbitrary bytes, read as `varm plan`
// and `varm simulate` read it (arm, points, task, angles, start, goal,
// obstacles, the planner: and simulation: blocks with their solver: options),
// and the start's clearance measured.
//
// Expected outcomes: a valid scenario or an InputError naming the field.
// Anything else (another exception, an assertion, a sanitizer report) is a
// finding and crashes, and so is a geometric answer that contradicts itself:
// a non-finite clearance of a finite scene, or a link that crosses a segment
// obstacle (exact test) at a positive clearance.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "varm/geometry/collision.hpp"
#include "varm/error.hpp"
#include "varm/input_limits.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/kinematics/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const varm::io::Scenario s =
        varm::io::read_scenario(varm::io::parse_document(text, "fuzz"), "fuzz.yaml");
    if (s.start.size() != s.arms.dof() || !s.start.allFinite() || !s.goal.allFinite()) std::abort();
    if (s.goal.cwiseAbs().maxCoeff() > varm::kMaxCoordinate) std::abort();
    for (const std::string& w : s.warnings)
      if (w.empty()) std::abort();
    const varm::Obstacles obstacles = s.obstacles;
    const varm::PlannerOptions options = s.planner.local;
    if (!(options.max_joint_step > 0) || !(options.check_resolution > 0)) std::abort();
    if (s.arms.dof() <= 64) {
      const varm::Simulation sim = varm::io::read_simulation(s);
      if (!(sim.options().energy_tolerance > 0) || !(sim.options().max_joint_motion > 0)) std::abort();
    }
    if (!s.arms.chain().is_planar() || s.arms.dof() > 64) return 0;
    varm::KinematicsData kd(s.arms);
    varm::compute_positions(s.arms, s.start, kd);
    const varm::Clearance c = varm::arm_clearance(s.arms, obstacles, kd);
    if (std::isnan(c.distance)) std::abort();
    if (!obstacles.empty() && !std::isfinite(c.distance)) std::abort();
    for (int k = 0; k < s.arms.dof(); ++k)
      for (int o = 0; o < obstacles.size(); ++o)
        for (int e = 0; e < obstacles[o].num_edges(); ++e)
          if (varm::segments_intersect(varm::link_start(kd, k), varm::link_end(kd, k), obstacles[o].edge_start(e),
                                       obstacles[o].edge_end(e)) &&
              c.distance > 0)
            std::abort();
  } catch (const varm::InputError&) {
    // Bad input, reported with its field: the expected answer.
  }
  return 0;
}
