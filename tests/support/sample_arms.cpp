#include "sample_arms.hpp"

#include "random.hpp"

namespace varm::test {

Chain paper_arm() { return make_planar_chain(std::vector<PlanarLink>(5, {0.4, 0.5, 0.2, 0.0067})); }

std::vector<PointSpec> paper_points(int links) {
  std::vector<PointSpec> pts;
  for (int k = 1; k <= links; ++k) {
    pts.push_back(PointSpec::on_link(k, 0.5));
    if (k < links) pts.push_back(PointSpec::on_joint(k + 1));
  }
  return pts;
}

Chain planar_arm(int links, double length) {
  return make_planar_chain(std::vector<PlanarLink>(static_cast<size_t>(links), {length, 1.0, length / 2, 0.01}));
}

Chain random_chain(std::mt19937& rng, int links, bool planar) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> len(0.1, 0.6);
  std::vector<LinkSpec> specs;
  for (int k = 0; k < links; ++k) {
    LinkSpec s;
    s.length = len(rng);
    s.mass = 0.5 + 0.5 * (u(rng) + 1);
    s.com = Eigen::Vector3d(s.length * 0.5 * (u(rng) + 1), planar ? 0.0 : 0.05 * u(rng), 0.0);
    const Eigen::Matrix3d a = random_matrix(rng, 3, 3) * 0.05;
    s.inertia = a * a.transpose() + 1e-3 * Eigen::Matrix3d::Identity();
    if (planar) {
      s.axis = Eigen::Vector3d::UnitZ();
      s.origin = Eigen::Isometry3d::Identity();
    } else {
      s.joint = u(rng) > 0.6 ? JointType::Prismatic : JointType::Revolute;
      s.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      s.origin = Eigen::Isometry3d::Identity();
      s.origin.linear() =
          Eigen::AngleAxisd(u(rng) * 3.0, Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
              .toRotationMatrix();
      s.origin.translation() = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    specs.push_back(s);
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << u(rng), u(rng), planar ? 0.0 : u(rng);
  if (planar) base.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return Chain(specs, base);
}

std::vector<PointSpec> random_points(std::mt19937& rng, int links, int count, bool planar) {
  std::uniform_int_distribution<int> kind(0, 2), link(1, links);
  std::uniform_real_distribution<double> frac(0.01, 1.0), u(-0.3, 0.3);
  std::vector<PointSpec> pts;
  for (int i = 0; i < count; ++i) {
    const int k = kind(rng);
    if (k == 0 && links >= 2) {
      pts.push_back(PointSpec::on_joint(std::uniform_int_distribution<int>(2, links)(rng)));
    } else if (k == 1) {
      pts.push_back(PointSpec::on_link(link(rng), frac(rng)));
    } else {
      pts.push_back(PointSpec::at_offset(link(rng), Eigen::Vector3d(u(rng), u(rng), planar ? 0.0 : u(rng))));
    }
  }
  return pts;
}

Eigen::VectorXd random_q(std::mt19937& rng, int n, double scale) { return random_vector(rng, n, -scale, scale); }

Chain panda_like_chain() {
  const double pi = 3.14159265358979323846;
  const double a[7] = {0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};
  const double d[7] = {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
  const double alpha[7] = {0.0, -pi / 2, pi / 2, pi / 2, -pi / 2, pi / 2, pi / 2};
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  std::vector<LinkSpec> links(7);
  for (size_t i = 0; i < 7; ++i) {
    LinkSpec& s = links[i];
    s.length = 0.0;
    s.axis = Eigen::Vector3d::UnitZ();
    s.origin = Eigen::Translation3d(a[i], 0.0, 0.0) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()) *
               Eigen::Translation3d(0.0, 0.0, d[i]);
    s.limits = JointLimits{lower[i], upper[i]};
  }
  const Eigen::Isometry3d tip = Eigen::Translation3d(0.0, 0.0, 0.107) *
                                Eigen::AngleAxisd(-pi / 4, Eigen::Vector3d::UnitZ()) *
                                Eigen::Translation3d(0.0, 0.0, 0.1034);
  return Chain(links, Eigen::Isometry3d::Identity(), tip);
}

}  // namespace varm::test

#include "panda_params.hpp"

namespace varm::test {

Chain panda_chain() {
  std::vector<LinkSpec> specs(panda::kDof);
  for (int i = 0; i < panda::kDof; ++i) {
    LinkSpec& s = specs[static_cast<size_t>(i)];
    const panda::Inertial& in = panda::links[i];
    s.length = 0.0;
    s.axis = Eigen::Vector3d::UnitZ();
    s.origin = Eigen::Translation3d(panda::a[i], 0, 0) *
               Eigen::AngleAxisd(panda::alpha[i], Eigen::Vector3d::UnitX()) *
               Eigen::Translation3d(0, 0, panda::d[i]);
    s.mass = in.mass;
    s.com = Eigen::Vector3d(in.com[0], in.com[1], in.com[2]);
    s.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    s.limits = JointLimits{panda::lower[i], panda::upper[i]};
  }
  const Eigen::Isometry3d tip(Eigen::Translation3d(0, 0, panda::flange_d) *
                              Eigen::AngleAxisd(panda::tcp_yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::Translation3d(0, 0, panda::tcp_d));
  return Chain(specs, Eigen::Isometry3d::Identity(), tip);
}

std::vector<PointSpec> panda_points() {
  std::vector<PointSpec> pts;
  for (int k = 2; k <= 7; ++k) pts.push_back(PointSpec::on_joint(k));
  for (int k = 1; k <= 7; ++k) pts.push_back(PointSpec::on_link(k, 0.5));
  pts.push_back(PointSpec::on_link(3, 0.25));
  return pts;
}

Eigen::VectorXd panda_random_q(std::mt19937& rng) {
  Eigen::VectorXd q(panda::kDof);
  for (int i = 0; i < panda::kDof; ++i)
    q[i] = std::uniform_real_distribution<double>(panda::lower[i], panda::upper[i])(rng);
  return q;
}

}  // namespace varm::test
