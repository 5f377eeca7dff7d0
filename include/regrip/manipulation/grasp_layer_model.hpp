#pragma once
// The search's model of the real robot on one object path (paper III-B, III-D):
// ranking by suggestion strength from the grasp zones, grasp checks by IK and
// collision (grasps/feasibility.hpp), following by tracking IK.
//
// A grasp check at path distance s, for an arm taking a grasp:
//   1. reach: the tool target further from the arm's shoulder than the chain can
//      reach is refused before any IK (GraspChecker::withinReach; most infeasible
//      grasps end here, cheaply);
//   2. IK + collision with the rest of the robot as it is: every other arm parked
//      at home, or -- at a hand-off -- the holder on its grasp, both on the object;
//   3. the incoming gripper's straight approach from its pre-grasp;
//   4. at a hand-off, the holder's straight retreat once the new arm holds.
// Checking the two straight lines here is cheap and keeps plan extraction from
// failing at a switch (docs/architecture.md, "solve").
//
// Determinism: every check and follow draws from an Rng seeded by (seed, arm,
// grasp, s), so answers do not depend on the order of calls or the thread.
// Thread-safe: each thread has its own GraspWorkspace.
#include <memory>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/suggestions.hpp"
#include "regrip/manipulation/grasp_sequence.hpp"
#include "regrip/roadmap/graph.hpp"

namespace regrip::manipulation {

struct GraspLayerModelParams {
  int k = 5;               ///< nearest roadmap vertices for s(g, y) (paper: 5)
  std::uint64_t seed = 1;  ///< base seed of the per-check generators
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

class GraspLayerModel : public SearchModel {
 public:
  /// `checker` holds the robot, the scene with the problem's obstacles and the
  /// grasp set; `graph` and `zones` give the suggestions. All must outlive the model.
  GraspLayerModel(const grasps::GraspChecker& checker, const roadmap::Graph& graph, const grasps::ZoneTable& zones,
                  std::vector<Configuration> path, GraspLayerModelParams params = {});
  ~GraspLayerModel() override;

  int armCount() const override;
  double pathLength() const override { return length_; }
  std::vector<RankedGrasp> rank(double s, int arm) const override;
  GraspCheck checkGrasp(int arm, int grasp, double s, const ArmOnPath* holder) const override;
  FollowResult follow(const ArmOnPath& from, double until) const override;
  /// Opening the gripper and the straight retreat at the goal, every other arm at home.
  bool canLetGo(const ArmOnPath& at_end) const override;

  const std::vector<Configuration>& path() const { return path_; }
  const grasps::GraspChecker& checker() const { return checker_; }
  Configuration at(double s) const;
  /// A grasp that plan extraction could not reach at s: refused from now on there.
  void exclude(int arm, int grasp, double s);
  /// The joint vector with every arm at home and `holder` (if any) on its grasp.
  Eigen::VectorXd robotWith(const ArmOnPath* holder) const;

 private:
  grasps::GraspWorkspace& workspace() const;
  std::uint64_t seedFor(int arm, int grasp, double s, std::uint64_t salt) const;

  const grasps::GraspChecker& checker_;
  const roadmap::Graph& graph_;
  const grasps::ZoneTable& zones_;
  std::vector<Configuration> path_;
  double length_;
  GraspLayerModelParams params_;
  std::set<std::tuple<int, int, long long>> excluded_;
  struct Workspaces;
  std::unique_ptr<Workspaces> ws_;
};

}  // namespace regrip::manipulation
