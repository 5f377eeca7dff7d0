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
//
// From a known start state the bound tightens (displacementFrom): at the start, a
// point of a body within radius r of its sphere centre c is at most
// dist(c, axis_J) + r from J's axis, and over the motion that distance grows only by
// what the joints below J move the body relative to J -- their configuration-
// independent bound above. So J's lever is
//     min(rho_J(L) + e_L,  dist(c, axis_J) + r + sum_{K below J} bound_K),
// which for an arm holding a ring in front of it is a fraction of the first: the
// upper-arm and forearm rolls turn about axes that pass near the ring.
#include <Eigen/Core>
#include <vector>

#include "regrip/robot/model.hpp"
#include "regrip/robot/workspace.hpp"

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
  /// The bound from the motion's start state `start` (updateKinematics at q_a) for a
  /// body rigidly attached to `link` whose points lie within `radius` of `center_W`
  /// (world, at the start): never above displacement(link, dq_abs, reach) for the
  /// same body, and it holds over every part of the motion scaled by its fraction.
  double displacementFrom(const Workspace& start, int link, const Eigen::VectorXd& dq_abs,
                          const Eigen::Vector3d& center_W, double radius, double reach) const;
  /// The same for L's own collision geometry (its bounding sphere).
  double displacementFrom(const Workspace& start, int link, const Eigen::VectorXd& dq_abs) const;

 private:
  // The moving joints above a link, nearest first.
  struct ChainJoint {
    int child;        // the joint's child link: its frame is the joint frame
    int variable;     // the variable driving it
    double m;         // |mimic multiplier|, 1 otherwise
    double rho;       // rho_J(L)
    bool prismatic;
    Eigen::Vector3d axis;  // in the joint frame
  };
  std::vector<std::vector<ChainJoint>> chain_;
  std::vector<Eigen::Vector3d> sphere_center_;
  std::vector<double> sphere_radius_;

  int variables_ = 0;
  // Per link, per variable: sum of |m| * rho over the revolute joints above it (plus
  // |m| for prismatic ones), and sum of |m| over the revolute joints; the bound is
  // dq . (offset + reach * lever).
  std::vector<Eigen::VectorXd> offset_, lever_;
  std::vector<double> reach_;
};

}  // namespace regrip::robot
