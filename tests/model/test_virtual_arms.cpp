#include "varm/model/virtual_arms.hpp"

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

TEST(VirtualArms, ActualEndPointIsLast) {
  const VirtualArms arms(test::paper_arm(), test::paper_points(5), Task::planar_xy());
  EXPECT_EQ(arms.num_points(), 10);  // the paper's n = 10
  EXPECT_EQ(arms.rows(), 20);
  EXPECT_EQ(arms.point(9).link0, 4);
  EXPECT_DOUBLE_EQ(arms.point(9).offset.x(), 0.4);
  EXPECT_DOUBLE_EQ(arms.arc_length(9), 2.0);
  // Arc lengths grow along the arm for the paper's ordering.
  for (int i = 1; i < arms.num_points(); ++i) EXPECT_GT(arms.arc_length(i), arms.arc_length(i - 1));
}

TEST(VirtualArms, JointPointLiesOnPreviousLinksTip) {
  const VirtualArms arms(test::paper_arm(), {PointSpec::on_joint(3)}, Task::planar_xyphi());
  EXPECT_EQ(arms.point(0).link0, 1);  // link 2
  EXPECT_DOUBLE_EQ(arms.point(0).offset.x(), 0.4);
  EXPECT_DOUBLE_EQ(arms.arc_length(0), 0.8);
}

TEST(VirtualArms, InvalidPointsNameTheField) {
  auto field_of = [](const std::vector<PointSpec>& pts, const Task& task) {
    try {
      VirtualArms(test::paper_arm(), pts, task);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  const Task xy = Task::planar_xy();
  EXPECT_EQ(field_of({PointSpec::on_joint(1)}, xy), "points[1].joint");
  EXPECT_EQ(field_of({PointSpec::on_joint(2), PointSpec::on_joint(6)}, xy), "points[2].joint");
  EXPECT_EQ(field_of({PointSpec::on_link(0, 0.5)}, xy), "points[1].link");
  EXPECT_EQ(field_of({PointSpec::on_link(6, 0.5)}, xy), "points[1].link");
  EXPECT_EQ(field_of({PointSpec::on_link(2, 0.0)}, xy), "points[1].at");
  EXPECT_EQ(field_of({PointSpec::on_link(2, 1.01)}, xy), "points[1].at");
  EXPECT_EQ(field_of({PointSpec::at_offset(2, Eigen::Vector3d(0, 0, 0.1))}, xy), "points[1].offset");
  EXPECT_EQ(field_of({PointSpec::at_offset(2, Eigen::Vector3d(2e6, 0, 0))}, xy), "points[1].offset");  // beyond 1e6 m
  EXPECT_EQ(field_of({PointSpec::at_offset(2, Eigen::Vector3d(1e6, -1e6, 0))}, xy), "no error");
  EXPECT_EQ(field_of({}, Task::spatial_xyz()), "task[3]");
  EXPECT_THROW(Task({TaskAxis::X, TaskAxis::X}), InputError);
  EXPECT_THROW(Task({}), InputError);
}

}  // namespace
}  // namespace varm
