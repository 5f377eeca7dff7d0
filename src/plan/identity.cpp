#include "regrip/plan/identity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "regrip/core/error.hpp"

namespace regrip::plan {

namespace {

// What a JSON round trip keeps (17 significant digits; a quaternion normalized on
// read moves by an ulp), and far below any real difference of placement or grasp.
constexpr double kPoseTolerance = 1e-9;      // [m] and [rad]
constexpr double kOpeningTolerance = 1e-12;  // [m]

bool samePose(const Configuration& a, const Configuration& b) {
  return (a.p - b.p).norm() <= kPoseTolerance && rotationAngle(a.q.inverse() * b.q) <= kPoseTolerance;
}

// Enough digits to show two openings that differ apart.
std::string metres(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g m", x);
  return buf;
}

[[noreturn]] void refuse(const std::string& field, const std::string& what) { throw InputError("", field, what); }

const PlanGrasp* findGrasp(const std::vector<PlanGrasp>& grasps, const std::string& arm, const std::string& id) {
  const auto it =
      std::find_if(grasps.begin(), grasps.end(), [&](const PlanGrasp& g) { return g.arm == arm && g.id == id; });
  return it == grasps.end() ? nullptr : &*it;
}

void checkRobot(const RobotIdentity& plan, const RobotIdentity& in) {
  const std::string pass = "pass --robot " + plan.robot_file + " (the robot file the plan was made with)";
  if (plan.name != in.name)
    refuse("robot.name", "the plan is for robot '" + plan.name + "', the loaded robot file " + in.robot_file +
                             " is for '" + in.name + "': " + pass);
  if (plan.description_hash != in.description_hash)
    refuse("robot.description_hash", "the plan was made with another description of robot '" + plan.name + "' (hash " +
                                         plan.description_hash + ", robot file " + plan.robot_file +
                                         "); the URDF, groups file, SRDF or a mesh of the loaded robot file " +
                                         in.robot_file + " differ (hash " + in.description_hash + "): " + pass +
                                         " with the files it names as they were, or solve again");
  if (!samePose(plan.base_pose, in.base_pose))
    refuse("robot.base_pose", "the plan was made with robot file " + plan.robot_file + ", the robot at " +
                                  plan.base_pose.str() + "; the loaded robot file " + in.robot_file + " places it at " +
                                  in.base_pose.str() + ": " + pass);
}

void checkGrasps(const Plan& plan, const PlanIdentityInputs& in) {
  const std::string pass = "pass --grasps with the grasp set the plan was made with (hash " + plan.grasp_set_hash + ")";
  for (std::size_t i = 0; i < plan.grasps.size(); ++i) {
    const PlanGrasp& g = plan.grasps[i];
    const std::string field = "grasps[" + std::to_string(i) + "]";
    const std::string which = "grasp '" + g.id + "' of arm '" + g.arm + "'";
    const PlanGrasp* set = findGrasp(in.grasps, g.arm, g.id);
    if (!set) refuse(field + ".id", which + " is not in the loaded grasp set " + in.grasp_set_file + ": " + pass);
    if (!samePose(g.X_OT, set->X_OT))
      refuse(field + ".X_OT", which + " is " + g.X_OT.str() + " in the plan, " + set->X_OT.str() +
                                  " in the loaded grasp set " + in.grasp_set_file + ": " + pass);
    for (const auto& [name, a, b] : {std::tuple{"opening", g.opening, set->opening},
                                     std::tuple{"pre_grasp_opening", g.pre_grasp_opening, set->pre_grasp_opening}})
      if (!(std::abs(a - b) <= kOpeningTolerance))
        refuse(field + "." + name, which + " has " + name + " " + metres(a) + " in the plan, " + metres(b) +
                                       " in the loaded grasp set " + in.grasp_set_file + ": " + pass);
  }
  // The grasps used agree; the set must still be the one the plan was made with
  // (its other grasps decided the search, and a later validation should see the same set).
  if (plan.grasp_set_hash != in.grasp_set_hash)
    refuse("grasp_set_hash", "the plan was made with another grasp set (hash " + plan.grasp_set_hash +
                                 ") than the loaded " + in.grasp_set_file + " (hash " + in.grasp_set_hash +
                                 "), though the grasps it uses agree: " + pass);
}

}  // namespace

nlohmann::json toJson(const PlanIdentityInputs& in) {
  nlohmann::json grasps = nlohmann::json::array();
  for (const auto& g : in.grasps) grasps.push_back(toJson(g));
  return {{"problem", in.problem},
          {"puzzle", toJson(in.puzzle)},
          {"robot", toJson(in.robot)},
          {"grasps", grasps},
          {"grasp_set_hash", in.grasp_set_hash}};
}

void setPlanIdentity(Plan& plan, const PlanIdentityInputs& in) {
  plan.problem = in.problem;
  plan.puzzle = in.puzzle;
  plan.robot = in.robot;
  plan.grasp_set_hash = in.grasp_set_hash;
  plan.grasps.clear();
  for (const auto& p : plan.points)
    for (const auto& h : p.holding) {
      if (findGrasp(plan.grasps, h.arm, h.grasp)) continue;
      const PlanGrasp* g = findGrasp(in.grasps, h.arm, h.grasp);
      REGRIP_CHECK(g != nullptr, "the plan holds a grasp the identity's grasp set lacks");
      plan.grasps.push_back(*g);
    }
}

void checkPuzzle(const Plan& plan, const PuzzleIdentity& puzzle) {
  if (plan.puzzle.scene != puzzle.scene || plan.puzzle.geometry_hash != puzzle.geometry_hash)
    throw InputError("", "puzzle",
                     "the plan is for scene '" + plan.puzzle.scene + "' (geometry " + plan.puzzle.geometry_hash +
                         "), the puzzle's scene is '" + puzzle.scene + "' (geometry " + puzzle.geometry_hash + ")");
}

void checkPlanIdentity(const Plan& plan, const PlanIdentityInputs& in) {
  checkPuzzle(plan, in.puzzle);
  if (plan.problem != in.problem)
    refuse("problem", "the plan solves '" + plan.problem + "', the inputs are for '" + in.problem + "'");
  if (plan.puzzle.problem_hash != in.puzzle.problem_hash)
    refuse("puzzle.problem_hash",
           "the plan was made for problem '" + plan.problem + "' with another start, goal or obstacles (problem hash " +
               plan.puzzle.problem_hash + ", the loaded problem's is " + in.puzzle.problem_hash + "): solve it again");
  checkRobot(plan.robot, in.robot);
  checkGrasps(plan, in);
}

}  // namespace regrip::plan
