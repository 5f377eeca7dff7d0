#include "regrip/robot/workspace.hpp"

#include <Eigen/Geometry>

#include "regrip/core/error.hpp"

namespace regrip::robot {

Workspace::Workspace(const RobotModel& model)
    : q(model.defaultVariables()), X_WL(model.links().size()), sphere_W(model.links().size()) {}

void setArm(const RobotModel& model, int arm, const ArmVector& q_arm, Eigen::VectorXd& q) {
  const Arm& a = model.arm(arm);
  for (std::size_t i = 0; i < a.variables.size(); ++i) q[a.variables[i]] = q_arm[int(i)];
}

ArmVector getArm(const RobotModel& model, int arm, const Eigen::VectorXd& q) {
  const Arm& a = model.arm(arm);
  ArmVector q_arm = ArmVector::Zero();
  for (std::size_t i = 0; i < a.variables.size(); ++i) q_arm[int(i)] = q[a.variables[i]];
  return q_arm;
}

void setGripperOpening(const RobotModel& model, int arm, double opening, Eigen::VectorXd& q) {
  const Arm& a = model.arm(arm);
  if (a.gripper_variable < 0) return;
  const Joint& j = model.variableJoint(a.gripper_variable);
  q[a.gripper_variable] = std::min(std::max(opening * a.joint_per_opening, j.lower), j.upper);
}

void setArm(const RobotModel& model, int arm, const ArmVector& q_arm, Workspace& ws) {
  setArm(model, arm, q_arm, ws.q);
}
ArmVector getArm(const RobotModel& model, int arm, const Workspace& ws) { return getArm(model, arm, ws.q); }
void setGripperOpening(const RobotModel& model, int arm, double opening, Workspace& ws) {
  setGripperOpening(model, arm, opening, ws.q);
}

double jointValue(const RobotModel& model, int j, const Eigen::VectorXd& q) {
  const Joint& J = model.joints()[j];
  if (J.variable >= 0) return q[J.variable];
  if (J.mimic >= 0) return J.mimic_multiplier * q[J.mimic] + J.mimic_offset;
  return 0.0;
}

void updateKinematics(const RobotModel& model, const Configuration& X_WR, Workspace& ws) {
  REGRIP_CHECK(ws.q.size() == model.variableCount(), "workspace of another robot");
  const auto& links = model.links();
  const auto& joints = model.joints();
  ws.X_WL[model.rootLink()] = Frame(X_WR);
  for (int j : model.jointOrder()) {
    const Joint& J = joints[j];
    Frame X = ws.X_WL[J.parent] * Frame(J.X_PJ);
    if (J.type != JointType::kFixed) {
      const double v = jointValue(model, j, ws.q);
      if (J.type == JointType::kPrismatic)
        X.p += X.R * (J.axis * v);
      else
        X.R = X.R * Eigen::AngleAxisd(v, J.axis).toRotationMatrix();
    }
    ws.X_WL[J.child] = X;
  }
  for (std::size_t l = 0; l < links.size(); ++l) ws.sphere_W[l] = ws.X_WL[l].p + ws.X_WL[l].R * links[l].sphere_center;
}

}  // namespace regrip::robot
