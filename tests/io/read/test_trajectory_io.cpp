#include "varm/io/read/trajectory_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"

namespace varm {
namespace trajectory_io_test {
namespace {

const std::string kRobots = std::string(VARM_SOURCE_DIR) + "/robots/";
const std::string kPlanar = "arm: {planar: {links: {count: 3, length: 0.4, mass: 1}}}\nstart: [0.1, 0.2, 0.3]\ngoal: [0.5, 0.2]\n";
const std::string kPanda = "arm: {urdf: " + kRobots + "panda.urdf, tip_link: panda_hand_tcp}\n" +
                           "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n";

io::Scenario scenario(const std::string& text, const std::string& source = "t") {
  return io::read_scenario(io::parse_document(text, source), source);
}

// The message of the InputError that loading `text` throws ("" when none).
std::string load_error(const std::string& text, const std::string& source = "t") {
  try {
    scenario(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string limits_error(const std::string& text) {
  try {
    io::timing_limits(scenario(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A folder with `name` holding `text`, and a scenario beside it (returns the scenario's path).
std::string with_limits_file(const std::string& scenario_text, const std::string& name, const std::string& text) {
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/" + name) << text;
  std::ofstream(dir + "/scenario.yaml") << scenario_text;
  return dir + "/scenario.yaml";
}

std::string file_error(const std::string& path) {
  try {
    io::load_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryIo, PlanarArmTakesItsLimitsFromTheLimitsBlock) {
  const io::Scenario s = scenario(kPlanar + "limits: {velocity: [1, 2, 3], acceleration: [4, 5, 6], jerk: [7, 8, 9]}\n");
  const TimingLimits l = io::timing_limits(s);
  EXPECT_EQ(l.velocity, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(l.acceleration, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(l.jerk, Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(s.limits.acceleration[2].from, "limits.acceleration[3] (line 4)");
}

TEST(TrajectoryIo, DegreesScaleTheRevoluteJointsInlineLimits) {
  const io::Scenario s = scenario("angles: deg\n" + std::string("arm: {planar: {links: {count: 3, length: 0.4}}}\n") +
                                  "start: [5, 10, 15]\ngoal: [0.5, 0.2]\nlimits: {velocity: [180, 90, 45], "
                                  "acceleration: [360, 360, 360]}\n");
  const TimingLimits l = io::timing_limits(s);
  EXPECT_NEAR(l.velocity[0], M_PI, 1e-12);
  EXPECT_NEAR(l.velocity[2], M_PI / 4, 1e-12);
  EXPECT_NEAR(l.acceleration[1], 2 * M_PI, 1e-12);
}

TEST(TrajectoryIo, NoJerkLimitsLeaveJerkEmpty) {
  const TimingLimits l = io::timing_limits(scenario(kPlanar + "limits: {velocity: [1, 1, 1], acceleration: [2, 2, 2]}\n"));
  EXPECT_EQ(l.jerk.size(), 0);
}

TEST(TrajectoryIo, UrdfVelocityWithInlineAcceleration) {
  const io::Scenario s = scenario(kPanda + "limits: {acceleration: [1, 2, 3, 4, 5, 6, 7]}\n");
  const TimingLimits l = io::timing_limits(s);
  ASSERT_EQ(l.velocity.size(), 7);
  EXPECT_DOUBLE_EQ(l.velocity[0], 2.175);  // <limit velocity="2.1750">
  EXPECT_DOUBLE_EQ(l.velocity[6], 2.61);
  EXPECT_DOUBLE_EQ(l.acceleration[6], 7);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(TrajectoryIo, InlineVelocityOnlyTightensTheUrdfs) {
  const io::Scenario s =
      scenario(kPanda + "limits: {velocity: [1, 9, 1, 1, 1, 1, 1], acceleration: [1, 2, 3, 4, 5, 6, 7]}\n");
  const TimingLimits l = io::timing_limits(s);
  EXPECT_DOUBLE_EQ(l.velocity[0], 1.0);    // tighter: taken
  EXPECT_DOUBLE_EQ(l.velocity[1], 2.175);  // looser: the URDF's kept, with a warning
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("limits.velocity[2]"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("panda_joint2"), std::string::npos) << s.warnings[0];
}

TEST(TrajectoryIo, MoveItJointLimitsFile) {
  const std::string dir = test::temp_dir();
  std::filesystem::create_directory_symlink(kRobots, dir + "/robots");
  std::ofstream(dir + "/s.yaml") << "arm: {urdf: robots/panda.urdf, tip_link: panda_hand_tcp}\n"
                                    "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n"
                                    "limits: {file: robots/panda_joint_limits.yaml}\n";
  const io::Scenario s = io::load_scenario(dir + "/s.yaml");
  const TimingLimits l = io::timing_limits(s);
  EXPECT_DOUBLE_EQ(l.acceleration[0], 3.75);
  EXPECT_DOUBLE_EQ(l.acceleration[1], 1.875);
  EXPECT_DOUBLE_EQ(l.velocity[4], 2.61);
  EXPECT_EQ(l.jerk.size(), 0);
  EXPECT_NE(s.limits.acceleration[1].from.find("joint_limits.panda_joint2.max_acceleration (line"), std::string::npos)
      << s.limits.acceleration[1].from;
  EXPECT_TRUE(s.warnings.empty());
}

TEST(TrajectoryIo, MoveItFileScalingFactorsAreTheDefaults) {
  const std::string file = "default_velocity_scaling_factor: 0.5\ndefault_acceleration_scaling_factor: 0.25\n"
                           "joint_limits:\n  joint1: {has_velocity_limits: true, max_velocity: 1, "
                           "has_acceleration_limits: true, max_acceleration: 2}\n"
                           "  joint2: {max_velocity: 1, max_acceleration: 2, has_jerk_limits: false, max_jerk: 0}\n"
                           "  joint3: {max_velocity: 1, max_acceleration: 2}\n";
  const io::Scenario s = io::load_scenario(with_limits_file(kPlanar + "limits: {file: jl.yaml}\n", "jl.yaml", file));
  TimingOptions o = io::timing_options(s);
  EXPECT_EQ(o.velocity_scaling, 0.5);
  EXPECT_EQ(o.acceleration_scaling, 0.25);
  EXPECT_EQ(io::timing_limits(s).acceleration, Eigen::Vector3d(2, 2, 2));
  // trajectory: sets them: the file's defaults give way.
  const io::Scenario t = io::load_scenario(with_limits_file(
      kPlanar + "limits: {file: jl.yaml}\ntrajectory: {max_velocity_scaling_factor: 1}\n", "jl.yaml", file));
  o = io::timing_options(t);
  EXPECT_EQ(o.velocity_scaling, 1.0);
  EXPECT_EQ(o.acceleration_scaling, 0.25);
}

TEST(TrajectoryIo, MoveItFileAboveTheUrdfKeepsTheUrdfAndWarns) {
  const std::string file = "joint_limits:\n  panda_joint1: {has_velocity_limits: true, max_velocity: 5, "
                           "has_acceleration_limits: true, max_acceleration: 2}\n";
  const io::Scenario s = io::load_scenario(
      with_limits_file(kPanda + "limits: {file: jl.yaml, acceleration: [1, 1, 1, 1, 1, 1, 1]}\n", "jl.yaml", file));
  const TimingLimits l = io::timing_limits(s);
  EXPECT_DOUBLE_EQ(l.velocity[0], 2.175);
  EXPECT_DOUBLE_EQ(l.acceleration[0], 1.0);  // the smaller of the inline and the file's
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("joint_limits.panda_joint1.max_velocity"), std::string::npos) << s.warnings[0];
}

TEST(TrajectoryIo, TrajectoryBlockOptions) {
  const io::Scenario s = scenario(kPlanar + "trajectory: {rate: 250, max_deviation: 0.05, method: trapezoid, "
                                            "max_velocity_scaling_factor: 0.5, max_acceleration_scaling_factor: 0.1}\n");
  const TimingOptions o = io::timing_options(s);
  EXPECT_EQ(o.rate, 250);
  EXPECT_EQ(o.max_deviation, 0.05);
  EXPECT_EQ(o.method, TimingMethod::Trapezoid);
  EXPECT_EQ(o.velocity_scaling, 0.5);
  EXPECT_EQ(o.acceleration_scaling, 0.1);
  // Defaults.
  const TimingOptions d = io::timing_options(scenario(kPlanar));
  EXPECT_EQ(d.rate, 1000);
  EXPECT_EQ(d.method, TimingMethod::TimeOptimal);
  EXPECT_EQ(d.max_deviation, 0.01);
}

TEST(TrajectoryIo, OverridesReplaceOnlyTheKeysGiven) {
  const io::Scenario s = scenario(kPlanar + "trajectory: {rate: 250, method: trapezoid}\n");
  const io::TrajectorySection u = io::read_trajectory_section(
      io::Field{io::parse_document("{rate: 100}", "python").node, "trajectory"}, s.trajectory);
  EXPECT_EQ(u.options.rate, 100);
  EXPECT_EQ(u.options.method, TimingMethod::Trapezoid);
}

// Every bad value names its field, what was expected and what was found.
TEST(TrajectoryIo, BadLimitsNameTheirField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"limits: {acceleration: [1, 2, 0]}", "limits.acceleration[3] (line 4): expected a number > 0, found 0"},
      {"limits: {acceleration: [1, -2, 3]}", "limits.acceleration[2] (line 4): expected a number > 0, found -2"},
      {"limits: {velocity: [1, .nan, 3]}", "limits.velocity[2] (line 4): expected a finite number, found nan"},
      {"limits: {jerk: [1, .inf, 3]}", "limits.jerk[2] (line 4): expected a finite number"},
      {"limits: {velocity: [1, 2]}", "limits.velocity (line 4): expected 3 numbers > 0 (one per joint), found a list of 2"},
      {"limits: {acceleration: 3}", "limits.acceleration (line 4): expected 3 numbers > 0 (one per joint), found '3'"},
      {"limits: {acceleration: [1, x, 3]}", "limits.acceleration[2] (line 4): expected a number, found 'x'"},
      {"limits: {accel: [1, 2, 3]}", "limits.accel (line 4): expected one of the keys velocity, acceleration, jerk, file"},
      {"limits: [1, 2]", "limits (line 4): expected a mapping"},
      {"limits: {file: ''}", "limits.file (line 4): expected the path of a MoveIt joint_limits.yaml, found an empty string"},
      {"limits: {file: /nonexistent/jl.yaml}", "limits.file (line 4): /nonexistent/jl.yaml: expected a readable file"},
      {"trajectory: {rate: 0}", "trajectory.rate (line 4): expected a number of samples per second > 0, found 0"},
      {"trajectory: {rate: -5}", "trajectory.rate (line 4): expected a number of samples per second > 0, found -5"},
      {"trajectory: {rate: .nan}", "trajectory.rate (line 4): expected a finite number, found nan"},
      {"trajectory: {max_deviation: -0.1}", "trajectory.max_deviation (line 4): expected a number >= 0"},
      {"trajectory: {method: fastest}", "trajectory.method (line 4): expected time_optimal or trapezoid, found 'fastest'"},
      {"trajectory: {max_velocity_scaling_factor: 0}",
       "trajectory.max_velocity_scaling_factor (line 4): expected a number in (0, 1], found 0"},
      {"trajectory: {max_acceleration_scaling_factor: 1.5}",
       "trajectory.max_acceleration_scaling_factor (line 4): expected a number in (0, 1], found 1.5"},
      {"trajectory: {velocity_scaling: 0.5}", "trajectory.velocity_scaling (line 4): expected one of the keys"},
      {"trajectory: 5", "trajectory (line 4): expected a mapping"},
  };
  for (const auto& [text, message] : cases) {
    const std::string e = load_error(kPlanar + text + "\n");
    EXPECT_EQ(e.rfind(message, 0), 0u) << text << "\n  got: " << e;
  }
}

TEST(TrajectoryIo, BadMoveItFilesNameTheFileAndTheirField) {
  const std::string ok = "{has_velocity_limits: true, max_velocity: 1, has_acceleration_limits: true, max_acceleration: 1}";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"joint_limits:\n  panda_joint9: " + ok + "\n", "joint_limits.panda_joint9 (line 2): expected a joint of the arm"},
      {"joint_limits:\n  panda_joint1: {has_acceleration_limits: true, max_acceleration: 0}\n",
       "joint_limits.panda_joint1.max_acceleration (line 2): expected a number > 0 (has_acceleration_limits is true), found 0"},
      {"joint_limits:\n  panda_joint1: {has_acceleration_limits: true}\n",
       "joint_limits.panda_joint1.max_acceleration (line 2): expected a number > 0 (has_acceleration_limits is true), "
       "found nothing"},
      {"joint_limits:\n  panda_joint1: {has_velocity_limits: yes, max_velocity: -1}\n",
       "joint_limits.panda_joint1.max_velocity (line 2): expected a number > 0"},
      {"joint_limits:\n  panda_joint1: {max_velocity: 1, max_accel: 2}\n",
       "joint_limits.panda_joint1.max_accel (line 2): expected one of the keys"},
      {"joint_limits:\n  panda_joint1: {has_jerk_limits: maybe, max_jerk: 2}\n",
       "joint_limits.panda_joint1.has_jerk_limits (line 2): expected true or false"},
      {"default_velocity_scaling_factor: 2\njoint_limits: {}\n",
       "default_velocity_scaling_factor (line 1): expected a number in (0, 1], found 2"},
      {"limits: {}\n", "limits (line 1): expected one of the keys joint_limits,"},
      {"default_velocity_scaling_factor: 1\n", ": expected a mapping: joint name -> its limits, found nothing"},
      {"joint_limits: [1]\n", "joint_limits (line 1): expected a mapping: joint name -> its limits"},
      {"joint_limits:\n  panda_joint1: " + ok + "\n  panda_joint1: " + ok + "\n",
       "joint_limits.panda_joint1 (line 3): expected each joint once, found 'panda_joint1' repeated"},
  };
  for (const auto& [text, message] : cases) {
    const std::string path = with_limits_file(kPanda + "limits: {file: jl.yaml}\n", "jl.yaml", text);
    const std::string e = file_error(path);
    const std::string dir = path.substr(0, path.rfind('/'));
    const std::string head = "limits.file (line 4): " + dir + "/jl.yaml: ";
    EXPECT_EQ(e.rfind(head, 0), 0u) << text << "\n  got: " << e;
    EXPECT_NE(e.find(message), std::string::npos) << text << "\n  got: " << e;
  }
  // The fingers (joints off the chain) are allowed, and ignored.
  const std::string fingers = "joint_limits:\n  panda_finger_joint1: {has_velocity_limits: true, max_velocity: 0.1, "
                              "has_acceleration_limits: false, max_acceleration: 0}\n";
  EXPECT_EQ(file_error(with_limits_file(kPanda + "limits: {file: jl.yaml}\n", "jl.yaml", fingers)), "");
  // did you mean.
  const std::string typo = "joint_limits:\n  panda_jiont1: " + ok + "\n";
  EXPECT_NE(file_error(with_limits_file(kPanda + "limits: {file: jl.yaml}\n", "jl.yaml", typo)).find("did you mean"),
            std::string::npos);
  // A planar arm's joints are joint1..jointm.
  EXPECT_NE(file_error(with_limits_file(kPlanar + "limits: {file: jl.yaml}\n", "jl.yaml",
                                        "joint_limits:\n  joint4: " + ok + "\n"))
                .find("expected a joint of the arm (joint1, joint2, joint3)"),
            std::string::npos);
}

// Missing limits are an error only when a trajectory is asked for, and name the limit.
TEST(TrajectoryIo, MissingLimitsNameTheLimitWhenATrajectoryIsAskedFor) {
  EXPECT_EQ(load_error(kPanda), "");
  EXPECT_EQ(limits_error(kPanda).rfind("limits.acceleration: expected an acceleration limit for every joint", 0), 0u)
      << limits_error(kPanda);
  EXPECT_NE(limits_error(kPanda).find("found none for joint 1 ('panda_joint1')"), std::string::npos);
  EXPECT_EQ(limits_error(kPlanar + "limits: {acceleration: [1, 1, 1]}\n")
                .rfind("limits.velocity: expected a velocity limit for every joint", 0),
            0u);
  EXPECT_EQ(limits_error(kPlanar + "limits: {velocity: [1, 1, 1]}\n").rfind("limits.acceleration: expected", 0), 0u);
  // Jerk for some joints (a MoveIt file) but not all.
  const std::string file = "joint_limits:\n  joint1: {max_velocity: 1, max_acceleration: 2, max_jerk: 3}\n";
  try {
    io::timing_limits(io::load_scenario(with_limits_file(
        kPlanar + "limits: {file: jl.yaml, velocity: [1, 1, 1], acceleration: [1, 1, 1]}\n", "jl.yaml", file)));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "limits.jerk: expected a jerk limit for every joint or for none, found none for joint 2");
  }
}

TEST(TrajectoryIo, LimitsPassThroughAMoveItProblem) {
  // A scenario with moveit: keeps limits: and trajectory:.
  const io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/moveit_problem.yaml");
  EXPECT_FALSE(s.limits.present);
  EXPECT_EQ(s.limits.velocity.size(), static_cast<size_t>(s.arms.dof()));
}

}  // namespace
}  // namespace trajectory_io_test
}  // namespace varm
