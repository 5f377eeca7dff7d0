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
  EXPECT_EQ(nlohmann::json::parse(slurp(f))["format"], "regrip-plan/1");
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
  j["format"] = "regrip-plan/2";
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

TEST(TimeStamps, EachSegmentTakesWhatItsSlowestJointNeeds) {
  const auto& model = *Setup::get().pr.model;
  auto var = [&](const char* joint) { return model.joints()[model.jointIndex(joint)].variable; };
  // URDF limits: shoulder pan 3.48 rad/s, gripper finger 0.2 m/s, wrist roll none (continuous).
  EXPECT_DOUBLE_EQ(model.joints()[model.jointIndex("l_shoulder_pan_joint")].velocity, 3.48);
  EXPECT_DOUBLE_EQ(model.joints()[model.jointIndex("l_gripper_l_finger_joint")].velocity, 0.2);
  EXPECT_FALSE(std::isfinite(model.joints()[model.jointIndex("l_wrist_roll_joint")].velocity));

  const Eigen::VectorXd q0 = model.defaultVariables();
  Eigen::VectorXd q1 = q0, q2, q3, q4;
  q1[var("l_shoulder_pan_joint")] += 0.348;  // 0.1 s at 3.48 rad/s
  q2 = q1;
  q2[var("r_gripper_l_finger_joint")] += 0.01;  // 0.05 s at 0.2 m/s
  q2[var("r_shoulder_pan_joint")] += 0.0348;    // 0.01 s: the finger is slower
  q3 = q2;                                      // no motion: the minimum, 0.01 s
  q4 = q3;
  q4[var("l_wrist_roll_joint")] += 0.5;  // no URDF limit: default 1 rad/s, 0.5 s
  const auto t = timeStamps(model, {q0, q1, q2, q3, q4}, {}, 2.0);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t[0], 2.0);
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
  EXPECT_NEAR(t[2] - t[1], 0.05, 1e-12);
  EXPECT_NEAR(t[3] - t[2], 0.01, 1e-12);
  EXPECT_NEAR(t[4] - t[3], 0.5, 1e-12);
  // Half the speed, twice the time.
  const auto slow = timeStamps(model, {q0, q1}, {.velocity_scale = 0.5});
  EXPECT_NEAR(slow[1], 0.2, 1e-12);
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
