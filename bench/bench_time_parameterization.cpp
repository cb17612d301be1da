// Timing a path: a 50-waypoint 7-joint random path (steps of up to 0.3 rad
// per joint, Panda-like limits), the time-optimal profile with blends of
// 0.01 and 0.1 rad against the trapezoid baseline, sampled at 1 kHz (and at
// 100 Hz: the profile without most of the sampling). The label gives the
// trajectory's duration and samples.

#include <random>

#include "comparison.hpp"
#include "support/random.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm::bench {
namespace {

std::vector<Eigen::VectorXd> timing_bench_path() {
  std::mt19937 rng(50);
  std::vector<Eigen::VectorXd> path{test::random_vector(rng, 7, -1.0, 1.0)};
  while (path.size() < 50) path.push_back(path.back() + test::random_vector(rng, 7, -0.3, 0.3));
  return path;
}

TimingLimits timing_bench_limits() {
  TimingLimits l;
  l.velocity.resize(7);
  l.velocity << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61;  // the Panda's URDF
  l.acceleration.resize(7);
  l.acceleration << 15, 7.5, 10, 12.5, 15, 20, 20;  // the Panda's joint_limits.yaml
  return l;
}

void register_timing(const std::string& name, TimingMethod method, double deviation, double rate) {
  compare("time_parameterization/50x7/" + name, method == TimingMethod::Trapezoid ? "trapezoid" : "ours",
          [=](benchmark::State& state) {
            const auto path = timing_bench_path();
            const TimingLimits limits = timing_bench_limits();
            TimingOptions o;
            o.method = method;
            o.max_deviation = deviation;
            o.rate = rate;
            // Into one result: its sample buffers are reused (fresh ones cost page
            // faults, most of a 1 kHz timing's time on a virtual machine).
            TimingResult r;
            for (auto _ : state) {
              time_parameterize(path, limits, o, r);
              benchmark::DoNotOptimize(r.trajectory.q.data());
            }
            state.SetLabel("duration " + std::to_string(r.trajectory.duration) + " s, " +
                           std::to_string(r.trajectory.t.size()) + " samples");
          });
}

const bool timing_registered = [] {
  for (double rate : {1000.0, 100.0}) {
    const std::string hz = rate == 1000.0 ? "1kHz" : "100Hz";
    // blend0.01: ours beside the trapezoid baseline.
    register_timing("blend0.01/" + hz, TimingMethod::TimeOptimal, 0.01, rate);
    register_timing("blend0.01/" + hz, TimingMethod::Trapezoid, 0.0, rate);
    register_timing("blend0.1/" + hz, TimingMethod::TimeOptimal, 0.1, rate);
  }
  return true;
}();

}  // namespace
}  // namespace varm::bench
