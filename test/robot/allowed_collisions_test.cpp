// The allowed-collision list derived as MoveIt's setup assistant derives it, on the
// torso fixture (test/data/robot/torso/torso_arms.urdf), whose pairs are known by
// construction: six adjacent pairs, the base and head out of the arms' plane.
#include "regrip/robot/allowed_collisions.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>

#include "regrip/core/error.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/workspace.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;

fs::path torsoDir() { return test::testData() / "robot" / "torso"; }

std::map<std::pair<std::string, std::string>, std::string> byName(const RobotModel& m,
                                                                  const std::vector<AllowedCollision>& list) {
  std::map<std::pair<std::string, std::string>, std::string> out;
  for (const auto& a : list) {
    std::string x = m.links()[a.a].name, y = m.links()[a.b].name;
    if (y < x) std::swap(x, y);
    out[{x, y}] = a.reason;
  }
  return out;
}

TEST(AllowedCollisions, AdjacentPairsAreTheJointNeighboursOnly) {
  AclParams p;
  p.always_samples = 0;
  p.default_state = false;
  // Torso lift free (no groups file): each link's neighbours across one joint.
  const std::map<std::pair<std::string, std::string>, std::string> neighbours{
      {{"base_link", "torso_link"}, "Adjacent"},        {{"head_link", "torso_link"}, "Adjacent"},
      {{"l_upper_link", "torso_link"}, "Adjacent"},     {{"r_upper_link", "torso_link"}, "Adjacent"},
      {{"l_forearm_link", "l_upper_link"}, "Adjacent"}, {{"r_forearm_link", "r_upper_link"}, "Adjacent"}};
  LoadOptions opts;
  opts.check_home = false;
  const auto free = RobotModel::load(torsoDir() / "torso_arms.urdf", {}, opts);
  EXPECT_EQ(byName(*free, deriveAllowedCollisions(*free, p)), neighbours);
  // Torso lift held: base and torso are one rigid body, so its neighbours (head,
  // upper arms) are the base's too.
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml");
  auto expected = neighbours;
  for (const char* l : {"head_link", "l_upper_link", "r_upper_link"}) expected[{"base_link", l}] = "Adjacent";
  EXPECT_EQ(byName(*m, deriveAllowedCollisions(*m, p)), expected);
}

TEST(AllowedCollisions, TheLoadedListAddsNothingHereAndHomeIsFree) {
  // At the default state (all zeros) the arms lie parallel, 0.4 m apart: no
  // "Default" pair; no pair other than the 9 adjacent ones collides in 95 % of states.
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml");
  EXPECT_EQ(m->allowedCollisions().size(), 9u);
  for (const auto& a : m->allowedCollisions()) EXPECT_EQ(a.reason, "Adjacent");
  EXPECT_TRUE(selfCollisionsAt(*m, m->defaultVariables()).empty());
}

// Two 0.3 m bars on revolute z joints of the root, their axes 0.03 m apart, 0.04 m
// wide: they overlap by 0.01 m at the default state (both joints 0).
std::string twoBars(bool root_has_geometry) {
  auto bar = [](const char* j, const char* l, double y) {
    return std::string("<joint name=\"") + j + "\" type=\"revolute\"><parent link=\"root\"/><child link=\"" + l +
           "\"/><origin xyz=\"0 " + std::to_string(y) +
           " 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
           "<link name=\"" +
           l +
           "\"><collision><origin xyz=\"0.15 0 0\"/><geometry><box size=\"0.3 0.04 0.04\"/></geometry></collision>"
           "</link>";
  };
  return std::string("<robot name=\"bars\"><link name=\"root\">") +
         (root_has_geometry ? "<collision><origin xyz=\"-1 0 0\"/><geometry><sphere radius=\"0.01\"/></geometry>"
                              "</collision>"
                            : "") +
         "</link>" + bar("ja", "a", 0) + bar("jb", "b", 0.03) + "</robot>";
}

TEST(AllowedCollisions, DefaultStateCollisionsAreAllowedAndGeometryLessLinksContracted) {
  const fs::path f = fs::temp_directory_path() / ("regrip_bars_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(f) << twoBars(true);
  LoadOptions opts;
  opts.check_home = false;  // without groups the home is the default state, where they overlap
  auto m = RobotModel::load(f, {}, opts);
  const int a = m->linkIndex("a"), b = m->linkIndex("b");
  AclParams p;
  p.always_samples = 0;
  auto list = byName(*m, deriveAllowedCollisions(*m, p));
  EXPECT_EQ(list.at({"a", "b"}), "Default");
  EXPECT_TRUE(m->isAllowed(a, b));  // the loaded list derives it too
  // Without the Default pass the bars are not allowed (they are not neighbours:
  // the root between them has geometry).
  p.default_state = false;
  list = byName(*m, deriveAllowedCollisions(*m, p));
  EXPECT_EQ(list.count({"a", "b"}), 0u);
  // A root without geometry is contracted, as MoveIt does: its two children become
  // neighbours, "Adjacent".
  std::ofstream(f) << twoBars(false);
  m = RobotModel::load(f, {}, opts);
  list = byName(*m, deriveAllowedCollisions(*m, p));
  fs::remove(f);
  EXPECT_EQ(list.at({"a", "b"}), "Adjacent");
}

TEST(AllowedCollisions, NeverPairsAreThoseOutOfReachOfEachOther) {
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml");
  AclParams p;
  p.never_samples = 2000;
  const auto list = byName(*m, deriveAllowedCollisions(*m, p));
  // The base (z <= 0.1) never meets the forearms, nor the head (z >= 0.9) any arm
  // link (z = 0.75 +- 0.02): "Never", whatever the samples. (The base's other pairs
  // are adjacent: base and torso are one rigid body with the torso lift held.)
  for (const char* arm_link : {"l_upper_link", "l_forearm_link", "r_upper_link", "r_forearm_link"})
    EXPECT_EQ(list.at({"head_link", arm_link}), "Never") << arm_link;
  EXPECT_EQ(list.at({"base_link", "l_forearm_link"}), "Never");
  EXPECT_EQ(list.at({"base_link", "r_forearm_link"}), "Never");
  // The upper arms cross when both point inwards by 1.2 rad (shoulders 0.4 m apart:
  // they meet 0.2 / sin 1.2 = 0.21 m out, within the 0.3 m upper arm): seen
  // colliding, so checked.
  Workspace ws(*m);
  ws.q.setZero();
  ArmVector l = ArmVector::Zero(), r = ArmVector::Zero();
  l[0] = -1.2;
  r[0] = 1.2;
  setArm(*m, 0, l, ws);
  setArm(*m, 1, r, ws);
  updateKinematics(*m, Configuration::identity(), ws);
  ASSERT_TRUE(linksCollide(*m, ws, m->linkIndex("l_upper_link"), m->linkIndex("r_upper_link")));
  EXPECT_EQ(list.count({"l_upper_link", "r_upper_link"}), 0u);
  // Same seed, same list.
  EXPECT_EQ(byName(*m, deriveAllowedCollisions(*m, p)), list);
}

TEST(AllowedCollisions, NeverSparesThePairsAHandOffBringsTogether) {
  // On the PR2 model, 1,000 uniform samples of both arms never bring the two
  // grippers together, yet every hand-off does: no "Never" pair may join links the
  // two arms move, nor include a fingertip. Pairs within one arm or with the body
  // still get "Never" (the head against the forearms, for one).
  const auto m = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  AclParams p;
  p.never_samples = 1000;
  std::vector<int> arm_of(m->links().size(), -1);
  std::vector<char> touch(m->links().size(), 0);
  for (int a = 0; a < int(m->arms().size()); ++a) {
    for (int l : m->arm(a).moved_links) arm_of[l] = a;
    for (int l : m->arm(a).touch_links) touch[l] = 1;
  }
  int never = 0;
  for (const auto& c : deriveAllowedCollisions(*m, p)) {
    if (c.reason != "Never") continue;
    ++never;
    const std::string pair = m->links()[c.a].name + " / " + m->links()[c.b].name;
    EXPECT_FALSE(arm_of[c.a] >= 0 && arm_of[c.b] >= 0 && arm_of[c.a] != arm_of[c.b]) << pair;
    EXPECT_FALSE(touch[c.a] || touch[c.b]) << pair;
  }
  EXPECT_GT(never, 10);
  const auto list = byName(*m, deriveAllowedCollisions(*m, p));
  EXPECT_EQ(list.count({"l_gripper_l_finger_link", "r_gripper_l_finger_link"}), 0u);
}

TEST(AllowedCollisions, TooFewNeverSamplesAreRefused) {
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml");
  AclParams p;
  p.never_samples = 100;
  try {
    (void)deriveAllowedCollisions(*m, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "samples");
  }
}

TEST(AllowedCollisions, SetupSrdfLoadsBackToTheSameList) {
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml");
  AclParams p;
  p.never_samples = 1000;
  const RobotSetup setup = setupSrdf(*m, p);
  EXPECT_TRUE(setup.home_collisions.empty());
  ASSERT_EQ(setup.srdf.groups.size(), 2u);  // the arms have no hand links: no end effector groups
  EXPECT_EQ(setup.srdf.groups[0].chains.at(0).first, "torso_link");
  const fs::path f = fs::temp_directory_path() / ("regrip_setup_" + std::to_string(::getpid()) + ".srdf");
  writeSrdf(setup.srdf, f);
  LoadOptions opts;
  opts.srdf = f;
  const auto m2 = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml", opts);
  fs::remove(f);
  EXPECT_EQ(byName(*m2, m2->allowedCollisions()), byName(*m, deriveAllowedCollisions(*m, p)));
  EXPECT_EQ(m2->selfCollisionPairs().size(), 21u - m2->allowedCollisions().size());
  // The homes come back from group_state "home" (the groups file gives them too).
  EXPECT_EQ(m2->arm(0).home, m->arm(0).home);
}

}  // namespace
}  // namespace regrip::robot
