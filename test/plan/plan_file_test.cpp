// The plan file (docs/formats.md, "Plan"), the object path file, and time stamps.
#include <gtest/gtest.h>

#include <fstream>

#include "plan/plan_fixture.hpp"
#include "regrip/core/error.hpp"
#include "regrip/plan/object_path_file.hpp"

namespace regrip::plan::test {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const auto dir = fs::temp_directory_path() / "regrip_plan_file_test";
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Expects readPlan(file) to throw an InputError naming `field`.
void expectInputError(const fs::path& file, const std::string& field) {
  try {
    (void)readPlan(file);
    ADD_FAILURE() << "expected InputError for " << file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

const Plan& samplePlan() {
  static const Plan p = [] {
    Plan p = buildHandoffPlan();
    p.summary = {"solved", 0.25, 0.125, 1.5, 2, 1, 0, 17};
    return p;
  }();
  return p;
}

TEST(PlanFile, WriteThenReadGivesTheSamePlan) {
  const fs::path f = tempDir() / "round_trip.json";
  writePlan(samplePlan(), f);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));  // the temporary was renamed
  const Plan back = readPlan(f);
  EXPECT_TRUE(back == samplePlan());
  EXPECT_EQ(back.summary.grasps_tested, 17);
  EXPECT_EQ(back.segments.size(), samplePlan().segments.size());
  EXPECT_EQ(nlohmann::json::parse(slurp(f))["format"], "regrip-plan/2");
}

TEST(PlanFile, JointNamesAreEveryActuatedJointInVariableOrder) {
  const auto& model = *Setup::get().pr.model;
  const auto names = jointNames(model);
  // pr2_arms: 7 arm joints and one gripper joint per arm (the other finger mimics it).
  ASSERT_EQ(names.size(), 16u);
  EXPECT_EQ(names.front(), "l_shoulder_pan_joint");
  EXPECT_NE(std::find(names.begin(), names.end(), "r_gripper_l_finger_joint"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "r_gripper_r_finger_joint"), names.end());
}

TEST(PlanFile, ATruncatedFileIsAnInputError) {
  const fs::path f = tempDir() / "truncated.json";
  writePlan(samplePlan(), f);
  const std::string text = slurp(f);
  std::ofstream(f) << text.substr(0, text.size() * 2 / 3);
  EXPECT_THROW((void)readPlan(f), InputError);
  expectInputError(tempDir() / "missing.json", "");
}

TEST(PlanFile, AWrongVersionAMissingFieldANanAreInputErrorsNamingTheField) {
  const fs::path f = tempDir() / "bad.json";
  auto write = [&](const nlohmann::json& j) { std::ofstream(f) << j.dump(); };
  nlohmann::json j = toJson(samplePlan());
  j["format"] = "regrip-plan/3";
  write(j);
  expectInputError(f, "format");

  j = toJson(samplePlan());
  j["points"][3].erase("time_from_start");
  write(j);
  expectInputError(f, "points[3].time_from_start");

  j = toJson(samplePlan());
  j["summary"].erase("dead_ends");
  write(j);
  expectInputError(f, "summary.dead_ends");

  // JSON has no NaN: nlohmann writes it as null, which is not a finite number.
  j = toJson(samplePlan());
  j["points"][2]["positions"][4] = std::nan("");
  write(j);
  expectInputError(f, "points[2].positions[4]");

  j = toJson(samplePlan());
  j["points"][1]["positions"].erase(0);
  write(j);
  expectInputError(f, "points[1].positions");

  j = toJson(samplePlan());
  j["points"][2]["time_from_start"] = -1.0;
  write(j);
  expectInputError(f, "points[2].time_from_start");

  j = toJson(samplePlan());
  j["segments"][0]["label"] = "teleport";
  write(j);
  expectInputError(f, "segments[0].label");

  j = toJson(samplePlan());
  j["points"][0]["object"]["q"] = {1, 1, 0, 0};
  write(j);
  expectInputError(f, "points[0].object.q");
}

TEST(Timing, LimitsComeFromTheUrdfAndTheJointLimitsFile) {
  const auto& model = *Setup::get().pr.model;
  // URDF limits: shoulder pan 3.48 rad/s, gripper finger 0.2 m/s; the wrist roll has
  // none in the URDF and 3.6 rad/s in data/robots/pr2_arms/joint_limits.yaml, found
  // beside its groups file; every acceleration is that file's 2.
  EXPECT_DOUBLE_EQ(model.joints()[model.jointIndex("l_shoulder_pan_joint")].velocity, 3.48);
  EXPECT_DOUBLE_EQ(model.joints()[model.jointIndex("l_gripper_l_finger_joint")].velocity, 0.2);
  EXPECT_DOUBLE_EQ(model.joints()[model.jointIndex("l_wrist_roll_joint")].velocity, 3.6);
  EXPECT_DOUBLE_EQ(model.joints()[model.jointIndex("l_shoulder_pan_joint")].acceleration, 2.0);
  EXPECT_TRUE(model.defaultedLimits().velocity.empty());
  EXPECT_TRUE(model.defaultedLimits().acceleration.empty());
}

TEST(Timing, ARunFromRestToRestFollowsTheTrapezoid) {
  const auto& model = *Setup::get().pr.model;
  auto var = [&](const char* joint) { return model.joints()[model.jointIndex(joint)].variable; };
  const int pan = var("l_shoulder_pan_joint");
  const double A = model.joints()[model.jointIndex("l_shoulder_pan_joint")].acceleration;  // 2 rad/s^2
  const Eigen::VectorXd q0 = model.defaultVariables();
  // One segment of 0.348 rad alone: the smooth step, 6 L / T^2 <= A and 1.5 L / T <= V:
  // T = max(1.5 * 0.348 / 3.48, sqrt(6 * 0.348 / A)).
  Eigen::VectorXd q1 = q0;
  q1[pan] += 0.348;
  const Timing one = timeTrajectory(model, {q0, q1}, {}, 2.0);
  EXPECT_DOUBLE_EQ(one.time[0], 2.0);
  EXPECT_NEAR(one.time[1] - 2.0, std::max(0.15, std::sqrt(6 * 0.348 / A)), 1e-12);
  EXPECT_EQ(one.velocity[0].norm(), 0.0);
  EXPECT_EQ(one.velocity[1].norm(), 0.0);
  // 1 rad in 10 equal steps: the triangle (1 rad < V^2 / A), accelerating at A to
  // sqrt(A * 1 rad) at the middle and braking: T = 2 sqrt(1 / A).
  std::vector<Eigen::VectorXd> line;
  for (int k = 0; k <= 10; ++k) {
    line.push_back(q0);
    line.back()[pan] += 0.1 * k;
  }
  const Timing tri = timeTrajectory(model, line);
  EXPECT_NEAR(tri.time.back(), 2 * std::sqrt(1 / A), 1e-9);
  EXPECT_NEAR(tri.velocity[5][pan], std::sqrt(A), 1e-9);
  EXPECT_NEAR(tri.time[5], std::sqrt(1 / A), 1e-9);  // the peak half-way in time too
  EXPECT_EQ(tri.velocity.back().norm(), 0.0);
  // A corner (the next step turns the lift joint instead) is a stop: velocity 0 there.
  std::vector<Eigen::VectorXd> corner = {line[0], line[1], line[2]};
  corner.push_back(line[2]);
  corner.back()[var("l_shoulder_lift_joint")] += 0.1;
  const Timing c = timeTrajectory(model, corner);
  EXPECT_GT(c.velocity[1].norm(), 0.0);
  EXPECT_EQ(c.velocity[2].norm(), 0.0);
  // A pause takes the minimum segment time.
  const Timing pause = timeTrajectory(model, {q0, q0});
  EXPECT_NEAR(pause.time[1], TimingParams{}.min_segment_s, 1e-15);
  // Half the acceleration: sqrt(2) x the time of the triangle.
  const Timing slow = timeTrajectory(model, line, {.acceleration_scale = 0.5});
  EXPECT_NEAR(slow.time.back(), 2 * std::sqrt(2 / A), 1e-9);
}

TEST(ObjectPathFile, RoundTripAndErrorsNameTheField) {
  const std::vector<Configuration> path{{Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5)},
                                        {Eigen::Vector3d(0, 0, 0.05), Eigen::Quaterniond::Identity()}};
  const auto back = objectPathFromJson(toJson(path), "x.json");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].p, path[0].p);
  EXPECT_TRUE(back[0].q.coeffs().isApprox(path[0].q.coeffs(), 1e-15));

  const fs::path f = tempDir() / "path.json";
  nlohmann::json j{{"status", "solved"}, {"problem", "change"}, {"path", toJson(path)}};
  std::ofstream(f) << j.dump();
  const ObjectPathFile file = readObjectPathFile(f);
  EXPECT_EQ(file.status, "solved");
  EXPECT_EQ(file.problem, "change");
  EXPECT_EQ(file.path.size(), 2u);

  j["path"][1]["q"] = {1, 0, 0, 0.5};
  std::ofstream(f) << j.dump();
  try {
    (void)readObjectPathFile(f);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "path[1].q");
  }
  j.erase("path");
  std::ofstream(f) << j.dump();
  EXPECT_THROW((void)readObjectPathFile(f), InputError);
}

}  // namespace
}  // namespace regrip::plan::test
