#pragma once
// How far a robot link can move for given joint changes, independent of the
// configuration (Schwarzer, Saha and Latombe, IEEE T-RO 2005; docs/collision.md,
// "Certified motion"): what the certified motion check (collision/certified_motion.hpp)
// needs beside the distances.
//
// On a straight joint motion q -> q + dq, a point x of link L moves with velocity
// sum_J (omega_J x (x - o_J)) for the revolute joints J above L and the axis
// directions of the prismatic ones, so it covers at most
//     sum_J |m_J| |dq_v(J)| * (rho_J(L) + e_L)     (revolute J)
//   + sum_J |m_J| |dq_v(J)|                        (prismatic J)
// where v(J) is the variable driving J (m_J its mimic multiplier, 1 otherwise),
// rho_J(L) bounds the distance from J's origin (on its axis) to L's frame origin
// over every configuration -- the lengths of the fixed offsets between them plus
// the strokes of the prismatic joints between them, since rotations keep lengths --
// and e_L is how far L's geometry reaches from its frame origin. A body rigidly
// attached to L (the object a gripper holds) uses its own reach instead of e_L.
#include <Eigen/Core>
#include <vector>

#include "regrip/robot/model.hpp"

namespace regrip::robot {

class LinkMotionBounds {
 public:
  explicit LinkMotionBounds(const RobotModel& model);

  /// How far L's collision geometry reaches from L's frame origin [m] (its bounding
  /// sphere's centre distance plus radius; 0 without geometry).
  double reach(int link) const { return reach_[link]; }
  /// Upper bound [m] on how far any point of link L's collision geometry moves on
  /// the straight joint motion by |dq| (dq_abs: |q_b - q_a| per variable).
  double displacement(int link, const Eigen::VectorXd& dq_abs) const {
    return displacement(link, dq_abs, reach_[link]);
  }
  /// The same for a body rigidly attached to L whose points are at most `reach` [m]
  /// from L's frame origin.
  double displacement(int link, const Eigen::VectorXd& dq_abs, double reach) const;

 private:
  int variables_ = 0;
  // Per link, per variable: sum of |m| * rho over the revolute joints above it (plus
  // |m| for prismatic ones), and sum of |m| over the revolute joints; the bound is
  // dq . (offset + reach * lever).
  std::vector<Eigen::VectorXd> offset_, lever_;
  std::vector<double> reach_;
};

}  // namespace regrip::robot
