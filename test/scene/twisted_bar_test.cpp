// The bundled twisted-bar puzzle (docs/puzzle.md, "The twisted-bar puzzle"): a bar
// twisted a quarter turn along its length passes the wall's window only by screwing
// through it. The expected values come from the geometry, not from the planner: the
// screw that keeps the bar's section in the wall plane still (translate along the
// window's normal x while turning about x at the twist rate) is the proof that the
// puzzle is solvable; straight passes, untwisted or with the wrong hand, collide.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/geometry/shapes.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::scene {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// The puzzle's dimensions (data/puzzles/twisted_bar/scene.yaml, docs/puzzle.md).
constexpr double kBarLength = 0.2;  // L = 0.1 is half of it
constexpr double kBarWidth = 0.08, kBarThickness = 0.01;
constexpr double kTwist = kPi / 2;                             // over the whole length
constexpr double kWallThickness = 0.01;                        // the wall fills |x| <= 0.005 around the window
constexpr double kStandOff = 0.2;                              // |x| of the problems' starts and goals
constexpr double kWindowHalfY = 0.056, kWindowHalfZ = 0.0225;  // half the window's width and height

Eigen::Quaterniond aboutX(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
}

/// The bar's origin at x on the window's axis, turned about x so that its section
/// in every plane x' = const is the one the twist puts there at x = 0 turned by
/// twist * x' / length: the section in the window's plane stays upright (width along
/// y, as the window). `hand` -1 turns the wrong way.
Configuration screw(double x, double hand = 1.0) {
  return {Eigen::Vector3d(x, 0, 0), aboutX(hand * kTwist * x / kBarLength)};
}

/// The index of the first state of the chain's motions (every state at the scene's
/// resolution, each end included) that is invalid, or -1 when all are valid.
int firstInvalidState(const collision::CollisionWorld& w, const std::vector<Configuration>& chain) {
  int index = 0;
  if (!w.isValid(chain.front())) return 0;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    for (const auto& X : discretize(w.metric(), chain[i], chain[i + 1], w.resolution())) {
      if (!w.isValid(X)) return index;
      ++index;
    }
  return -1;
}

/// A solution of problem `through` (or `back`, reversed: from +x to -x) by hand:
/// turn in place, well clear of the wall, to the screw's orientation at x = -/+0.2,
/// screw through in pieces of 0.05 (each a straight motion of the interpolation,
/// which follows the screw exactly: linear in x, slerp about the fixed axis x),
/// then turn in place to the goal.
std::vector<Configuration> screwSolution(const Problem& pr, double hand = 1.0) {
  const double from = pr.start.p.x() < 0 ? -kStandOff : kStandOff;
  std::vector<Configuration> chain{pr.start};
  Configuration first = screw(from, hand);
  first.p = pr.start.p;  // turn in place first
  chain.push_back(first);
  for (int k = 0; k <= 8; ++k) chain.push_back(screw(from - from * k / 4.0, hand));
  Configuration last = chain.back();
  last.p = pr.goal.p;  // then slide to the goal's place on the axis side, and turn there
  chain.push_back(last);
  chain.push_back(pr.goal);
  return chain;
}

class TwistedBar : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { puzzle_ = new Puzzle(loadPuzzle(bundledPuzzleDir("twisted_bar"))); }
  static void TearDownTestSuite() { delete puzzle_; }
  static const Puzzle& pz() { return *puzzle_; }

 private:
  static Puzzle* puzzle_;
};
Puzzle* TwistedBar::puzzle_ = nullptr;

TEST_F(TwistedBar, LoadsWithoutRobotQueriesOrGrasps) {
  EXPECT_FALSE(fs::exists(pz().dir / "queries.yaml"));
  EXPECT_TRUE(pz().scene.robot.empty());
  EXPECT_EQ(pz().scene.movable.shape_type, "twisted_bar");
  EXPECT_EQ(pz().scene.movable.shape.kind, geometry::Shape::Kind::kMesh);
  EXPECT_TRUE(pz().scene.movable.shape.mesh->isWatertight());
  // segments: 48 slabs of 2 (8 + 2) quads a side, and two caps of 2 (8 + 2) triangles.
  EXPECT_EQ(pz().scene.movable.shape.mesh->triangleCount(), std::size_t(48 * 2 * 20 + 2 * 20));
  EXPECT_NEAR(pz().scene.metric_length, kBarLength / 2, 1e-15);
  const auto [lo, hi] = pz().scene.movable.shape.mesh->bounds();
  EXPECT_NEAR(hi.x() - lo.x(), kBarLength, 1e-12);
  EXPECT_GE(pz().problems.problems.size(), 1u);
  EXPECT_NO_THROW(pz().problems.get("through"));
}

TEST_F(TwistedBar, StartsAndGoalsAreValidOnEitherSide) {
  for (const auto& pr : pz().problems.problems) {
    const auto w = pz().worldFor(pr);
    EXPECT_TRUE(w.isValid(pr.start)) << pr.name << " start hits " << w.check(pr.start).hit;
    EXPECT_TRUE(w.isValid(pr.goal)) << pr.name << " goal hits " << w.check(pr.goal).hit;
    EXPECT_NO_THROW(validateProblem(pz(), pr));
    // On opposite sides of the wall, and clear of it whatever the orientation (the
    // bar reaches at most about L from its origin).
    EXPECT_LT(pr.start.p.x() * pr.goal.p.x(), 0.0) << pr.name;
    EXPECT_GT(std::abs(pr.start.p.x()) - kWallThickness / 2, 1.04 * kBarLength / 2) << pr.name;
    EXPECT_GT(std::abs(pr.goal.p.x()) - kWallThickness / 2, 1.04 * kBarLength / 2) << pr.name;
  }
}

TEST_F(TwistedBar, TheStraightMotionFromStartToGoalCollides) {
  for (const auto& pr : pz().problems.problems) {
    const auto w = pz().worldFor(pr);
    EXPECT_FALSE(w.isMotionValid(pr.start, pr.goal)) << pr.name;
  }
}

TEST_F(TwistedBar, TheScrewThroughTheWindowIsValidStateByState) {
  for (const auto& pr : pz().problems.problems) {
    const auto w = pz().worldFor(pr);
    const auto chain = screwSolution(pr);
    EXPECT_EQ(firstInvalidState(w, chain), -1) << pr.name;
    // The screw proper, at x = -0.2 .. 0.2 on the axis, in one chain.
    std::vector<Configuration> through;
    for (int k = -8; k <= 8; ++k) through.push_back(screw(kStandOff * k / 8.0));
    EXPECT_EQ(firstInvalidState(w, through), -1) << pr.name;
  }
}

TEST_F(TwistedBar, NoStraightOrWrongHandedPassGetsThrough) {
  const auto w = pz().scene.world();
  // The wrong hand: the section in the window's plane turns twice the twist rate.
  std::vector<Configuration> wrong;
  for (int k = -8; k <= 8; ++k) wrong.push_back(screw(kStandOff * k / 8.0, -1.0));
  EXPECT_NE(firstInvalidState(w, wrong), -1);
  // Untwisted passes: a straight translation along x at any fixed roll, and any
  // offset of the axis, hits the wall (the bar's ends are turned 45 degrees from its
  // middle, so no roll fits both through the window).
  for (int r = 0; r < 36; ++r)
    for (const double y : {-0.004, 0.0, 0.004}) {
      const Eigen::Quaterniond q = aboutX(kPi * r / 36);
      EXPECT_FALSE(w.isMotionValid({Eigen::Vector3d(-kStandOff, y, 0), q}, {Eigen::Vector3d(kStandOff, y, 0), q}))
          << "roll " << 180.0 * r / 36 << " deg, y " << y;
    }
}

TEST_F(TwistedBar, TheWindowFitsTheScrewButNoStraightPass) {
  // From the bar's section (half sides a, b) and the wall's thickness: across the
  // wall the screwing bar's section turns by +-alpha = twist * thickness / (2 length),
  // so the window must hold the rectangles turned by up to alpha; a straight pass
  // would need it to hold a section turned by 45 degrees, (a + b) / sqrt 2 high.
  const double a = kBarWidth / 2, b = kBarThickness / 2;
  const double alpha = kTwist * kWallThickness / (2 * kBarLength);
  const double swept_y = a * std::cos(alpha) + b * std::sin(alpha), swept_z = a * std::sin(alpha) + b * std::cos(alpha);
  EXPECT_NEAR(kWindowHalfY - swept_y, 0.0158, 0.0001);  // the clearances a side
  EXPECT_NEAR(kWindowHalfZ - swept_z, 0.0159, 0.0001);
  EXPECT_LT(kWindowHalfZ, (a + b) / std::sqrt(2.0) - 0.009);  // 9 mm short of it, a side
  const auto [lo, hi] = pz().scene.movable.shape.mesh->bounds();
  EXPECT_NEAR(hi.z(), (a + b) / std::sqrt(2.0), 1e-12);  // the ends' sections, turned 45 degrees
}

TEST_F(TwistedBar, TheWallSpansTheWorkspaceSoTheWindowIsTheOnlyWay) {
  // Every point of the bar lies within its reach R of its origin, and the origin
  // within the workspace: the bar meets the wall's slab |x| <= 0.005 only inside the
  // workspace's y-z rectangle grown by R. Every point of that rectangle must be wall,
  // through the wall's whole thickness, except the window's.
  const Scene& s = pz().scene;
  double reach = 0;
  for (const auto& v : s.movable.shape.mesh->vertices) reach = std::max(reach, v.norm());
  EXPECT_LT(reach, 1.1 * kBarLength / 2);
  const Eigen::Vector3d lo = s.workspace_min.array() - reach, hi = s.workspace_max.array() + reach;
  // The workspace lets the bar's origin stand off the wall far enough to turn.
  EXPECT_LT(s.workspace_min.x(), -kStandOff);
  EXPECT_GT(s.workspace_max.x(), kStandOff);
  auto inWall = [&](const Eigen::Vector3d& p) {
    for (const auto& o : s.fixed) {
      EXPECT_EQ(o.shape.kind, geometry::Shape::Kind::kBox) << o.name;
      EXPECT_TRUE(o.pose.q.isApprox(Eigen::Quaterniond::Identity())) << o.name;
      if (((p - o.pose.p).cwiseAbs().array() <= o.shape.box_size.array() / 2 + 1e-12).all()) return true;
    }
    return false;
  };
  int window = 0, wall = 0;
  const int n = 241;  // odd: the grid has no point on the window's edges
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double y = lo.y() + (hi.y() - lo.y()) * i / n, z = lo.z() + (hi.z() - lo.z()) * j / n;
      const bool open = std::abs(y) < kWindowHalfY && std::abs(z) < kWindowHalfZ;
      for (const double x : {-kWallThickness / 2, 0.0, kWallThickness / 2})
        EXPECT_EQ(inWall({x, y, z}), !open) << x << " " << y << " " << z;
      // And nothing beyond the wall's faces.
      EXPECT_FALSE(inWall({kWallThickness / 2 + 1e-6, y, z}));
      EXPECT_FALSE(inWall({-kWallThickness / 2 - 1e-6, y, z}));
      (open ? window : wall)++;
    }
  EXPECT_GT(window, 0);
  EXPECT_GT(wall, window);
}

TEST_F(TwistedBar, AnStlOfTheBarGivesTheSameValidity) {
  // The bar as a mesh file (the mesh objects): the generated mesh written
  // to STL, the puzzle copied with `type: mesh, file: bar.stl`; validity agrees on
  // the screw's states and on seeded random configurations near the window.
  const fs::path dir = fs::temp_directory_path() /
                       ("regrip_twisted_stl_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  geometry::writeStl(dir / "bar.stl", *pz().scene.movable.shape.mesh, "twisted bar");
  std::ifstream in(pz().dir / "scene.yaml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string from = "shape: {type: twisted_bar";
  const auto b = text.find(from);
  ASSERT_NE(b, std::string::npos);
  const auto e = text.find('}', b);
  text.replace(b, e + 1 - b, "shape: {type: mesh, file: bar.stl}");
  std::ofstream(dir / "scene.yaml") << text;
  fs::copy(pz().dir / "problems.yaml", dir / "problems.yaml");
  const Puzzle copy = loadPuzzle(dir);
  EXPECT_EQ(copy.scene.movable.shape_type, "mesh");
  EXPECT_EQ(copy.scene.movable.shape.mesh->triangleCount(), pz().scene.movable.shape.mesh->triangleCount());
  const auto w = pz().scene.world(), wm = copy.scene.world();
  std::vector<Configuration> states;
  for (int k = -40; k <= 40; ++k) states.push_back(screw(kStandOff * k / 40.0));
  Rng rng(7);
  const Eigen::Vector3d lo(-0.12, -0.03, -0.03), hi(0.12, 0.03, 0.03);
  for (int k = 0; k < 400; ++k) states.push_back(rng.configuration(lo, hi));
  int valid = 0, invalid = 0;
  for (const auto& X : states) {
    const bool v = w.isValid(X);
    EXPECT_EQ(v, wm.isValid(X)) << X.p.transpose();
    (v ? valid : invalid)++;
  }
  EXPECT_GT(valid, 81);  // the screw's states and some random ones
  EXPECT_GT(invalid, 100);
  // And the STL bar screws through too.
  EXPECT_EQ(firstInvalidState(wm, screwSolution(copy.problems.get("through"))), -1);
  fs::remove_all(dir);
}

TEST_F(TwistedBar, ABadShapeFieldIsNamed) {
  const fs::path dir = fs::temp_directory_path() /
                       ("regrip_twisted_bad_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(pz().dir / "scene.yaml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const auto i = text.find("segments: 48");
  ASSERT_NE(i, std::string::npos);
  text.replace(i, 12, "segments: 47");
  std::ofstream(dir / "scene.yaml") << text;
  try {
    loadScene(dir / "scene.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "scene.yaml").string());
    EXPECT_EQ(e.field(), "objects[4].shape.segments");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regrip::scene
