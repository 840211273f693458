// Builds a planar 2R arm with the installed rodyn and checks its tip position.
#include <cmath>
#include <cstdio>
#include <rodyn/rodyn.hpp>  // the umbrella header must be self-contained when installed

int main() {
  using namespace rodyn;
  ModelBuilder b("consumer_2r");
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Matrix3::Identity() * 1e-3);
  const int b1 = b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1", I);
  const int b2 = b.add_joint(b1, JointType::Revolute, "j2",
                             Transform(Matrix3::Identity(), Vector3(1, 0, 0)), Vector3::UnitZ(),
                             "l2", I);
  b.add_frame("tip", b2, Transform(Matrix3::Identity(), Vector3(1, 0, 0)));
  const Model model = b.build();
  Data data(model);
  Eigen::VectorXd q(2);
  q << 0.3, 0.4;
  forward_kinematics(model, data, q);
  const Vector3 p = frame_placement(model, data, model.frame_id("tip")).r;
  const double x = std::cos(0.3) + std::cos(0.7), y = std::sin(0.3) + std::sin(0.7);
  std::printf("tip (%.6f, %.6f), expected (%.6f, %.6f)\n", p.x(), p.y(), x, y);
  return std::abs(p.x() - x) + std::abs(p.y() - y) < 1e-12 ? 0 : 1;
}
