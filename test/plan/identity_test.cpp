// A self-contained plan (docs/formats.md, "Plan", regrip-plan/2): the robot's
// description, placement and file, the grasps it uses and the set's hash, the
// problem's hash, written and read back; and checkPlanIdentity refusing a plan made
// for another placement, robot description, grasp or grasp set, or problem, naming
// the field and the option to pass.
#include "regrip/plan/identity.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "plan/plan_fixture.hpp"
#include "regrip/core/error.hpp"

namespace regrip::plan::test {
namespace {

namespace fs = std::filesystem;

const Plan& validPlan() {
  static const Plan p = buildHandoffPlan();
  return p;
}

fs::path tempFile(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("regrip_plan_identity_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The InputError validatePlan throws for `p` against the fixture's inputs.
InputError refusal(const Plan& p, const ValidationInputs& in = Setup::get().in) {
  try {
    (void)validatePlan(p, in);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", "", "");
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(PlanIdentity, SetPlanIdentityListsTheGraspsHeldInTheOrderOfFirstUse) {
  const Plan& p = validPlan();
  const PlanIdentityInputs& id = Setup::get().in.identity;
  ASSERT_EQ(p.grasps.size(), 2u);  // the left arm's side grasp, then the right arm's top grasp
  EXPECT_EQ(p.grasps[0].arm, "left");
  EXPECT_EQ(p.grasps[0].id, "side");
  EXPECT_EQ(p.grasps[1].arm, "right");
  EXPECT_EQ(p.grasps[1].id, "top");
  // As the grasp set gives them (test/data/plan_box/grasps.yaml).
  const auto& top = Setup::get().pr.grasps.grasps[1];
  ASSERT_EQ(top.id, "top");
  EXPECT_TRUE(p.grasps[1].X_OT.q.isApprox(top.grasp_pose.q));
  EXPECT_DOUBLE_EQ(p.grasps[1].opening, 0.03);
  EXPECT_DOUBLE_EQ(p.grasps[1].pre_grasp_opening, 0.06);
  EXPECT_EQ(p.grasp_set_hash, Setup::get().pr.grasps.hash());
  EXPECT_EQ(p.robot.name, "pr2_arms");
  EXPECT_EQ(p.robot.description_hash, robot::descriptionHash(*Setup::get().pr.model));
  EXPECT_EQ(p.robot.robot_file, (puzzleDir() / "robot.yaml").string());
  EXPECT_EQ(p.puzzle.problem_hash, scene::problemHash(Setup::get().pz.problems.get("carry")));
  EXPECT_EQ(p.puzzle.problem_hash.size(), 16u);
  EXPECT_EQ(id.grasps.size(), 2u);  // each grasp of the set is for one arm only
}

TEST(PlanIdentity, TheNewFieldsSurviveAWriteAndARead) {
  Plan p = validPlan();
  p.robot.base_pose = Configuration(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5));
  p.robot.robot_file = "somewhere/robot_far.yaml";
  p.grasps[0].X_OT = Configuration(Eigen::Vector3d(0.01, 0.02, 1.0 / 3.0), Eigen::Quaterniond(0.6, 0.8, 0, 0));
  p.grasps[0].opening = 0.0123456789;
  const fs::path f = tempFile("round_trip.json");
  writePlan(p, f);
  const Plan back = readPlan(f);
  EXPECT_TRUE(back == p);
  EXPECT_EQ(back.robot.robot_file, "somewhere/robot_far.yaml");
  EXPECT_EQ(back.robot.description_hash, p.robot.description_hash);
  EXPECT_EQ(back.robot.base_pose.p, p.robot.base_pose.p);
  EXPECT_EQ(back.grasps.size(), 2u);
  EXPECT_EQ(back.grasps[0].X_OT.p, p.grasps[0].X_OT.p);
  EXPECT_EQ(back.grasps[0].opening, 0.0123456789);
  EXPECT_EQ(back.grasp_set_hash, p.grasp_set_hash);
  EXPECT_EQ(back.puzzle.problem_hash, p.puzzle.problem_hash);
  // In the file as docs/formats.md shows it.
  std::ifstream in(f);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "regrip-plan/2");
  EXPECT_EQ(j["robot"]["name"], "pr2_arms");
  EXPECT_EQ(j["robot"]["base_pose"]["p"][2], 0.3);
  EXPECT_EQ(j["grasps"][1]["id"], "top");
  EXPECT_EQ(j["grasps"][1]["arm"], "right");
  EXPECT_EQ(j["grasps"][1]["X_OT"]["q"].size(), 4u);
  EXPECT_EQ(j["puzzle"]["problem_hash"], p.puzzle.problem_hash);
  fs::remove_all(f.parent_path());
}

TEST(PlanIdentity, AVersionOnePlanIsRefusedNamingTheFormatAndSayingToSolveAgain) {
  // A regrip-plan/1 file as version 1 wrote it: a robot name, grasps by id only.
  nlohmann::json j = toJson(validPlan());
  j["format"] = "regrip-plan/1";
  j["robot"] = "pr2_arms";
  j.erase("grasps");
  j.erase("grasp_set_hash");
  j["puzzle"].erase("problem_hash");
  const fs::path f = tempFile("version_one.json");
  std::ofstream(f) << j.dump();
  try {
    (void)readPlan(f);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), f.string());
    EXPECT_EQ(e.field(), "format");
    EXPECT_TRUE(contains(e.message(), "regrip-plan/1")) << e.what();
    EXPECT_TRUE(contains(e.message(), "regrip solve")) << e.what();
  }
  fs::remove_all(f.parent_path());
}

TEST(PlanIdentity, AHeldGraspMissingFromGraspsAndAGraspListedTwiceAreRefusedOnRead) {
  const fs::path f = tempFile("grasps.json");
  nlohmann::json j = toJson(validPlan());
  j["grasps"].erase(1);  // the right arm's top grasp, which later points hold
  std::ofstream(f) << j.dump();
  try {
    (void)readPlan(f);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.field(), ".holding[")) << e.what();
    EXPECT_TRUE(contains(e.message(), "'top'")) << e.what();
  }
  j = toJson(validPlan());
  j["grasps"].push_back(j["grasps"][0]);
  std::ofstream(f) << j.dump();
  try {
    (void)readPlan(f);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "grasps[2]") << e.what();
  }
  fs::remove_all(f.parent_path());
}

TEST(PlanIdentity, TheUnchangedPlanPassesTheCheck) {
  EXPECT_NO_THROW(checkPlanIdentity(validPlan(), Setup::get().in.identity));
}

TEST(PlanIdentity, AGraspWhoseTransformDiffersFromTheSetsIsRefusedNamingIt) {
  Plan p = validPlan();
  p.grasps[1].X_OT.p.x() += 0.001;  // 1 mm: a grasp of another set
  const InputError e = refusal(p);
  EXPECT_EQ(e.field(), "grasps[1].X_OT") << e.what();
  EXPECT_TRUE(contains(e.message(), "'top'")) << e.what();
  EXPECT_TRUE(contains(e.message(), "--grasps")) << e.what();
  Plan q = validPlan();
  q.grasps[0].X_OT.q = Eigen::Quaterniond(Eigen::AngleAxisd(1e-6, Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(refusal(q).field(), "grasps[0].X_OT");
  Plan r = validPlan();
  r.grasps[0].opening = 0.031;
  EXPECT_EQ(refusal(r).field(), "grasps[0].opening");
  Plan s = validPlan();
  s.grasps[1].pre_grasp_opening = 0.05;
  EXPECT_EQ(refusal(s).field(), "grasps[1].pre_grasp_opening");
  Plan t = validPlan();
  t.grasps[1].arm = "left";  // top is for the right arm only
  EXPECT_EQ(refusal(t).field(), "grasps[1].id");
}

TEST(PlanIdentity, AnotherGraspSetIsRefusedEvenWhenTheGraspsUsedAgree) {
  Plan p = validPlan();
  p.grasp_set_hash = "0123456789abcdef";
  const InputError e = refusal(p);
  EXPECT_EQ(e.field(), "grasp_set_hash") << e.what();
  EXPECT_TRUE(contains(e.message(), "--grasps")) << e.what();
}

TEST(PlanIdentity, AnotherPlacementOrDescriptionOfTheRobotIsRefusedSayingWhichRobotFileToPass) {
  Plan p = validPlan();
  p.robot.base_pose.p.y() += 0.2;
  p.robot.robot_file = "data/puzzles/ring_card/robot_far.yaml";
  InputError e = refusal(p);
  EXPECT_EQ(e.field(), "robot.base_pose") << e.what();
  EXPECT_TRUE(contains(e.message(), "pass --robot data/puzzles/ring_card/robot_far.yaml")) << e.what();
  Plan q = validPlan();
  q.robot.description_hash = "0123456789abcdef";
  e = refusal(q);
  EXPECT_EQ(e.field(), "robot.description_hash") << e.what();
  EXPECT_TRUE(contains(e.message(), "--robot")) << e.what();
  Plan r = validPlan();
  r.robot.name = "another_robot";
  EXPECT_EQ(refusal(r).field(), "robot.name");
  // The robot file's name is informational: another name, the same robot and place, passes.
  Plan s = validPlan();
  s.robot.robot_file = "elsewhere/robot.yaml";
  EXPECT_NO_THROW(checkPlanIdentity(s, Setup::get().in.identity));
}

TEST(PlanIdentity, APlanForTheProblemBeforeItChangedIsRefused) {
  // The loaded problem moved its goal 1 cm: its hash differs from the plan's.
  scene::Problem moved = Setup::get().pz.problems.get("carry");
  moved.goal.p.y() += 0.01;
  ValidationInputs in = Setup::get().in;
  in.identity.puzzle.problem_hash = scene::problemHash(moved);
  EXPECT_NE(in.identity.puzzle.problem_hash, validPlan().puzzle.problem_hash);
  const InputError e = refusal(validPlan(), in);
  EXPECT_EQ(e.field(), "puzzle.problem_hash") << e.what();
  EXPECT_TRUE(contains(e.message(), "solve it again")) << e.what();
}

TEST(PlanIdentity, TheProblemHashCoversStartGoalAndObstaclesNotTheName) {
  const scene::Problem& carry = Setup::get().pz.problems.get("carry");
  const std::string h = scene::problemHash(carry);
  scene::Problem p = carry;
  p.name = "renamed";
  p.description = "another description";
  EXPECT_EQ(scene::problemHash(p), h);
  p.start.p.x() += 1e-9;
  EXPECT_NE(scene::problemHash(p), h);
  scene::Problem q = carry;
  q.obstacles.push_back(Setup::get().pz.scene.fixed.front());
  EXPECT_NE(scene::problemHash(q), h);
}

}  // namespace
}  // namespace regrip::plan::test
