// SRDF: arms from chain groups with end effectors, home from group_state, the
// allowed-collision list from disable_collisions, and every pair colliding at home
// reported at once (docs/robot.md, "SRDF"). Fixture: test/data/robot/torso/.
#include "regrip/robot/srdf.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "regrip/core/error.hpp"
#include "regrip/robot/allowed_collisions.hpp"
#include "regrip/robot/model.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;

fs::path torsoDir() { return test::testData() / "robot" / "torso"; }

class SrdfFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("regrip_srdf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST(Srdf, ReadsGroupsEndEffectorsStatesAndDisabledPairs) {
  const Srdf s = readSrdf(torsoDir() / "torso_arms.srdf");
  EXPECT_EQ(s.robot, "torso_arms");
  ASSERT_EQ(s.groups.size(), 5u);
  ASSERT_NE(s.group("left_arm"), nullptr);
  EXPECT_EQ(s.group("left_arm")->chains.at(0), std::make_pair(std::string("torso_link"), std::string("l_tool")));
  EXPECT_EQ(s.group("left_hand")->links, std::vector<std::string>{"l_tool"});
  ASSERT_EQ(s.end_effectors.size(), 2u);
  EXPECT_EQ(s.end_effectors[0].parent_group, "left_arm");
  EXPECT_EQ(s.end_effectors[1].parent_group, "");
  ASSERT_EQ(s.group_states.size(), 1u);
  EXPECT_DOUBLE_EQ(s.group_states[0].joints[0].second, 0.4);
  ASSERT_EQ(s.disabled_collisions.size(), 7u);
  EXPECT_EQ(s.disabled_collisions[6].reason, "hands work together");
}

TEST(Srdf, WrittenTextReadsBackEqual) {
  const Srdf s = readSrdf(torsoDir() / "torso_arms.srdf");
  const fs::path f = fs::temp_directory_path() / ("regrip_srdf_rt_" + std::to_string(::getpid()) + ".srdf");
  writeSrdf(s, f);
  const Srdf t = readSrdf(f);
  fs::remove(f);
  EXPECT_EQ(t.robot, s.robot);
  ASSERT_EQ(t.groups.size(), s.groups.size());
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    EXPECT_EQ(t.groups[i].chains, s.groups[i].chains);
    EXPECT_EQ(t.groups[i].links, s.groups[i].links);
  }
  ASSERT_EQ(t.group_states.size(), 1u);
  EXPECT_EQ(t.group_states[0].joints, s.group_states[0].joints);
  ASSERT_EQ(t.disabled_collisions.size(), s.disabled_collisions.size());
  for (std::size_t i = 0; i < s.disabled_collisions.size(); ++i) {
    EXPECT_EQ(t.disabled_collisions[i].link1, s.disabled_collisions[i].link1);
    EXPECT_EQ(t.disabled_collisions[i].reason, s.disabled_collisions[i].reason);
  }
}

TEST(Srdf, ArmsAreChainGroupsWithEndEffectorsAndTheListIsTheSrdfs) {
  LoadOptions opts;
  opts.srdf = torsoDir() / "torso_arms.srdf";
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "held_only.yaml", opts);
  EXPECT_EQ(m->srdfFile(), opts.srdf);
  // The torso chain has no end effector: two arms, in SRDF order.
  ASSERT_EQ(m->arms().size(), 2u);
  EXPECT_EQ(m->arm(0).name, "left_arm");
  EXPECT_EQ(m->arm(0).end_effector, "left_eef");
  EXPECT_EQ(m->arm(1).name, "right_arm");
  EXPECT_EQ(m->arm(1).end_effector, "right_eef");  // found by parent_link = the chain's tip
  // left_arm's home from group_state "home"; right_arm has none: mid-range (0, 0).
  EXPECT_DOUBLE_EQ(m->arm(0).home[0], 0.4);
  EXPECT_DOUBLE_EQ(m->arm(0).home[1], 0.2);
  EXPECT_DOUBLE_EQ(m->arm(1).home[0], 0.0);
  // Exactly the SRDF's seven pairs, reasons kept; nothing derived.
  ASSERT_EQ(m->allowedCollisions().size(), 7u);
  const int lf = m->linkIndex("l_forearm_link"), rf = m->linkIndex("r_forearm_link");
  EXPECT_TRUE(m->isAllowed(lf, rf));
  EXPECT_FALSE(m->isAllowed(m->linkIndex("base_link"), m->linkIndex("head_link")));  // derivation would allow it
  bool kept = false;
  for (const auto& a : m->allowedCollisions()) kept |= a.reason == "hands work together";
  EXPECT_TRUE(kept);
}

TEST_F(SrdfFiles, TheHomeIsTheNamedGroupStateAndAnUnknownNameListsThoseThatExist) {
  // The SRDF's states are "ready" (left_arm's) and "up" (of a group "arms" holding both
  // arms' joints), as MoveIt configs name them; none is "home".
  std::string srdf = test::readText(torsoDir() / "torso_arms.srdf");
  const std::string home = "<group_state name=\"home\" group=\"left_arm\">";
  ASSERT_NE(srdf.find(home), std::string::npos);
  srdf.replace(srdf.find(home), home.size(), "<group_state name=\"ready\" group=\"left_arm\">");
  const std::string eef = "  <end_effector";
  srdf.insert(srdf.find(eef),
              "  <group_state name=\"up\" group=\"arms\">\n"
              "    <joint name=\"l_shoulder_joint\" value=\"0.3\"/><joint name=\"l_elbow_joint\" value=\"0.1\"/>\n"
              "    <joint name=\"r_shoulder_joint\" value=\"-0.3\"/><joint name=\"r_elbow_joint\" value=\"-0.1\"/>\n"
              "  </group_state>\n");
  LoadOptions opts;
  opts.srdf = write("named.srdf", srdf);
  const fs::path groups = torsoDir() / "held_only.yaml";
  // "home" is asked for by default: refused, naming what there is.
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", groups, opts);
    ADD_FAILURE() << "loaded with no state 'home'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "group_state");
    EXPECT_NE(e.message().find("it has: ready, up"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("home_state"), std::string::npos) << e.message();
  }
  // "up" gives both arms (a state of the group holding them).
  opts.home_state = "up";
  auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", groups, opts);
  EXPECT_DOUBLE_EQ(m->arm(0).home[0], 0.3);
  EXPECT_DOUBLE_EQ(m->arm(1).home[1], -0.1);
  // "ready" has no value for right_arm's joints: refused for that arm.
  opts.home_state = "ready";
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", groups, opts);
    ADD_FAILURE() << "loaded right_arm with no 'ready' state";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("arm 'right_arm'"), std::string::npos) << e.message();
  }
}

TEST_F(SrdfFiles, TheGroupsFileRefinesAnSrdfArm) {
  const fs::path g = write("g.yaml",
                           "format: regrip-groups/1\nheld_joints: {torso_lift_joint: 0.15}\narms:\n"
                           "  - {name: right_arm, home: [-0.5, -0.3]}\n");
  LoadOptions opts;
  opts.srdf = torsoDir() / "torso_arms.srdf";
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", g, opts);
  // The groups file's arms first, then the SRDF's others.
  ASSERT_EQ(m->arms().size(), 2u);
  EXPECT_EQ(m->arm(0).name, "right_arm");
  EXPECT_DOUBLE_EQ(m->arm(0).home[0], -0.5);
  EXPECT_EQ(m->arm(1).name, "left_arm");
  // A base_link that disagrees with the SRDF's chain is refused.
  const fs::path bad = write("bad.yaml",
                             "format: regrip-groups/1\nheld_joints: {torso_lift_joint: 0.15}\narms:\n"
                             "  - {name: right_arm, base_link: base_link, tip_link: r_tool}\n");
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", bad, opts);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arms[0].base_link");
  }
}

TEST_F(SrdfFiles, EveryPairCollidingAtHomeIsReportedInOneError) {
  // No disable_collisions: the four pairs that overlap by construction (each upper
  // arm with the torso at its shoulder, each forearm with its upper arm at the
  // elbow) collide at home, and all four are named at once.
  const fs::path srdf = write("bare.srdf",
                              "<robot name=\"torso_arms\">"
                              "<group name=\"left_arm\"><chain base_link=\"torso_link\" tip_link=\"l_tool\"/></group>"
                              "<group name=\"right_arm\"><chain base_link=\"torso_link\" tip_link=\"r_tool\"/></group>"
                              "<end_effector name=\"l\" parent_link=\"l_tool\" group=\"left_arm\"/>"
                              "<end_effector name=\"r\" parent_link=\"r_tool\" group=\"right_arm\"/>"
                              "</robot>");
  LoadOptions opts;
  opts.srdf = srdf;
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "held_only.yaml", opts);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "home");
    EXPECT_EQ(e.file(), srdf.string());
    const std::string msg = e.message();
    EXPECT_NE(msg.find("4 link pairs"), std::string::npos) << msg;
    for (const char* pair : {"torso_link / l_upper_link", "torso_link / r_upper_link", "l_upper_link / l_forearm_link",
                             "r_upper_link / r_forearm_link"})
      EXPECT_NE(msg.find(pair), std::string::npos) << pair << " in " << msg;
  }
  // check_home off: the model loads (robot setup reports instead).
  opts.check_home = false;
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "held_only.yaml", opts);
  EXPECT_EQ(selfCollisionsAt(*m, m->defaultVariables()).size(), 4u);
}

TEST_F(SrdfFiles, MalformedSrdfNamesTheFileAndTheElement) {
  auto error = [&](const std::string& text) {
    const fs::path f = write("x.srdf", text);
    try {
      (void)readSrdf(f);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), f.string());
      return e.field() + ": " + e.message();
    }
    return std::string("read");
  };
  EXPECT_NE(error("<robot name=\"a\"><group").find("robot: not valid XML"), std::string::npos);
  EXPECT_NE(error("<robt name=\"a\"/>").find("root must be <robot>"), std::string::npos);
  EXPECT_NE(error("<robot name=\"a\"><group name=\"g\"><chain base_link=\"b\"/></group></robot>")
                .find("group 'g'.chain: <chain> needs attribute 'tip_link'"),
            std::string::npos);
  EXPECT_NE(error("<robot name=\"a\"><disable_collisions link1=\"b\"/></robot>").find("'link2'"), std::string::npos);
  // Known elements with unknown links are refused at load, naming the element.
  const fs::path f = write("y.srdf",
                           "<robot name=\"torso_arms\"><disable_collisions link1=\"base_link\" "
                           "link2=\"nope\" reason=\"x\"/></robot>");
  LoadOptions opts;
  opts.srdf = f;
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml", opts);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "disable_collisions[0].link2");
  }
  // Another robot's SRDF.
  opts.srdf = write("z.srdf", "<robot name=\"other\"/>");
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml", opts);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robot");
  }
}

}  // namespace
}  // namespace regrip::robot
