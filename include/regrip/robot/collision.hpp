#pragma once
// Robot collision (paper section III-B: "the arm should not collide with
// obstacles"; docs/robot.md: fixed object, obstacles, the other arm, the object
// except at the grasp contact). Checks the robot, posed in a Workspace, against
//   - itself: every link pair not on the model's allowed-collision list,
//   - the environment: the fixed bodies of a collision::CollisionWorld (fixed
//     object, stand, obstacles), at their poses in the world,
//   - the held object (the world's movable body) at a given pose, except the
//     touch links of the arms that hold it (HoldingArms: during a hand-off both
//     arms hold it, each allowed its own finger contact; every other link of
//     every arm, the holding ones included, must stay clear of it).
// A bounding-sphere test per pair skips FCL's narrow phase for pairs far apart.
// Immutable; check() is const and thread-safe (each thread its own Workspace).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "regrip/collision/certified_motion.hpp"
#include "regrip/collision/world.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/robot/motion_bounds.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::robot {

/// The set of arms that hold the object, each allowed its touch-link contact with
/// it (docs/robot.md, "Robot collision"). A distinct type, not an int, so an arm
/// index cannot be passed where the set is meant (or the reverse) by accident.
struct HoldingArms {
  std::uint32_t mask = 0;  ///< bit i: arm i holds the object

  static HoldingArms none() { return {}; }
  /// @throws std::logic_error for an arm index outside [0, 32).
  static HoldingArms of(int arm) { return HoldingArms{}.with(arm); }
  HoldingArms with(int arm) const;
  bool has(int arm) const { return arm >= 0 && arm < 32 && (mask >> arm & 1u) != 0; }
  bool empty() const { return mask == 0; }
  bool operator==(const HoldingArms&) const = default;
};

struct [[nodiscard]] CollisionReport {
  bool free = true;
  std::string a, b;  ///< the colliding pair: a robot link, and a link or body name
  std::string str() const { return free ? "free" : a + " with " + b; }
};

/// A polyline of robot states for the certified motion check: what moves, what is
/// checked against the object, and how the object moves, per segment.
struct RobotPath {
  std::vector<Eigen::VectorXd> q;  ///< states (full joint vectors); segment k is q[k] -> q[k + 1]
  /// The object's pose at each state, or empty when the object is not checked.
  std::vector<Configuration> object;
  /// Per segment: the arms whose touch links may touch the object on it.
  std::vector<HoldingArms> holding;
  /// Per segment: the arm that carries the object (its pose follows that arm's tool
  /// frame rigidly, X_WO = X_WT * X_TO[k]), or -1 when the object rests (it is then
  /// interpolated between its poses at the segment's ends).
  std::vector<int> carrier;
  std::vector<Configuration> X_TO;  ///< per segment: the object in the carrier's tool frame
  /// The first state is known to be free (a state check passed there): pairs whose
  /// bodies move on no segment are then not measured at all.
  bool start_checked = false;
};

/// What failed a certified check (RobotCollisionChecker::certify).
struct [[nodiscard]] RobotPathCertification {
  collision::Certification result;
  CollisionReport pair;  ///< the pair that failed (free when the path is certified)
  bool free() const { return result.free; }
};

class RobotPathSystem;

class RobotCollisionChecker {
 public:
  /// The environment is `world`'s fixed bodies; the held object is its movable body.
  RobotCollisionChecker(std::shared_ptr<const RobotModel> model, const collision::CollisionWorld& world);

  const RobotModel& model() const { return *model_; }
  const std::shared_ptr<const RobotModel>& modelPtr() const { return model_; }

  /// @param ws          the robot after updateKinematics
  /// @param X_WO        pose of the held object, or nullptr when the object is not checked
  /// @param holding     arms whose touch links may touch the object (their grasp
  ///                    contact); all their other links, and every link of the
  ///                    other arms, are checked against it
  /// @param moving_arm  when >= 0, only pairs that this arm's joints can change
  ///                    are checked, plus every link against the object (which
  ///                    moves with the grasp): the rest was checked before.
  CollisionReport check(const Workspace& ws, const Configuration* X_WO = nullptr, HoldingArms holding = {},
                        int moving_arm = -1) const;

  /// The robot's links against the environment only (no self, no object).
  CollisionReport checkEnvironment(const Workspace& ws) const;

  /// Certifies every straight segment of `path` (collision/certified_motion.hpp;
  /// docs/collision.md): the pairs check() tests -- self, environment, the object
  /// except the holding arms' touch links -- and the object against the environment,
  /// free at every instant, not only at sampled states. The robot's root is at X_WR.
  /// @throws std::logic_error on inconsistent sizes.
  RobotPathCertification certify(const RobotPath& path, const Configuration& X_WR,
                                 const collision::CertifyParams& params = {}) const;
  /// One straight joint motion q_a -> q_b from a state that check() passed, with the
  /// object at rest at X_WO (nullptr: not checked), `holding` arms' touch links
  /// allowed on it: only the pairs with a moving body are measured.
  RobotPathCertification certifyMotion(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                                       const Configuration& X_WR, const Configuration* X_WO, HoldingArms holding,
                                       const collision::CertifyParams& params = {}) const;
  const LinkMotionBounds& motionBounds() const { return bounds_; }

 private:
  struct Body {
    std::string name;
    const fcl::CollisionGeometry<double>* geom;
    Frame X_WB;
    Eigen::Vector3d center;  ///< bounding sphere centre (world for fixed bodies, object frame for the object)
    double radius;
  };
  bool linkHits(const Workspace& ws, int link, const Body& body, const Frame& X_WB, const Eigen::Vector3d& c_W) const;
  friend class RobotPathSystem;

  std::shared_ptr<const RobotModel> model_;
  LinkMotionBounds bounds_;
  std::shared_ptr<const collision::CollisionShape> object_shape_;  // keeps the held object's FCL geometry alive
  std::vector<std::shared_ptr<const collision::CollisionShape>> env_shapes_;
  std::vector<Body> env_;
  std::optional<Body> object_;
  std::vector<int> collision_links_;               // links with geometry
  std::vector<std::vector<char>> arm_moves_link_;  // [arm][link]
  std::vector<std::vector<int>> arm_touch_links_;  // [arm]: sorted touch links
};

/// True when link `a` and link `b` of the workspace's robot overlap (narrow phase only).
bool linksCollide(const RobotModel& model, const Workspace& ws, int a, int b);

}  // namespace regrip::robot
