#pragma once
// Per-thread state of the robot: the joint vector and every link's pose in the
// world, filled by updateKinematics. One Workspace per thread; the model is
// shared read-only (docs/architecture.md, "Conventions").
#include <Eigen/Core>
#include <vector>

#include "regrip/robot/kinematics.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::robot {

struct Workspace {
  explicit Workspace(const RobotModel& model);

  Eigen::VectorXd q;                      ///< the joint vector (RobotModel's variables)
  std::vector<Frame> X_WL;                ///< pose of every link in the world, after updateKinematics
  std::vector<Eigen::Vector3d> sphere_W;  ///< centre of each link's bounding sphere in the world
};

/// Writes an arm's chain joints into a joint vector (RobotModel's variables).
void setArm(const RobotModel& model, int arm, const ArmVector& q_arm, Eigen::VectorXd& q);
ArmVector getArm(const RobotModel& model, int arm, const Eigen::VectorXd& q);
/// Sets the arm's gripper in a joint vector to a finger opening [m] (clamped to its range).
void setGripperOpening(const RobotModel& model, int arm, double opening, Eigen::VectorXd& q);
/// The same on a workspace's joint vector.
void setArm(const RobotModel& model, int arm, const ArmVector& q_arm, Workspace& ws);
ArmVector getArm(const RobotModel& model, int arm, const Workspace& ws);
void setGripperOpening(const RobotModel& model, int arm, double opening, Workspace& ws);

/// Forward kinematics of the whole tree: X_WL of every link, the robot's root
/// link at X_WR in the world.
void updateKinematics(const RobotModel& model, const Configuration& X_WR, Workspace& ws);

/// The value of joint j (mimic joints follow their leader) under joint vector q.
double jointValue(const RobotModel& model, int j, const Eigen::VectorXd& q);

}  // namespace regrip::robot
