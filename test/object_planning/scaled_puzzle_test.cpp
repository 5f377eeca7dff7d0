// Every length scales with the scene (docs/formats.md, "Lengths that scale with
// the scene"): the ring-and-card puzzle with every length in its files written
// 1000 times larger (millimetres instead of metres) grows the same roadmap from its
// operator queries and plans the same object paths, learning costs 1000 times
// larger; its keyframes, samples and perturbations are the original's scaled.
// Why the same: d = |dp| + L angle scales by k when positions and L do, so every
// comparison of a distance with a length of the planners (connect and near radii,
// bump radii, sampler spread, offsets: all multiples of L) and every motion
// check's step count (distance / resolution) is unchanged, up to rounding.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "regrip/core/rng.hpp"
#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/samplers.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/perturb.hpp"
#include "regrip/scene/ring_card.hpp"

namespace regrip::object_planning {
namespace {

namespace fs = std::filesystem;

constexpr double kScale = 1000;

/// Multiplies every length in a scene, problems or queries file by kScale: the
/// values under the keys that hold lengths (positions `p`, sizes, radii, the
/// workspace, L and the resolution); quaternions, angles and counts stay.
void scaleLengths(YAML::Node node, bool length = false) {
  static const std::set<std::string> kLengthKeys{
      "metric_length", "motion_resolution", "min",      "max", "size", "center", "radius", "p",
      "major_radius",  "minor_radius",      "gap_width"};
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      scaleLengths(it->second, kLengthKeys.count(it->first.as<std::string>()) > 0);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) scaleLengths(node[i], length);
  } else if (node.IsScalar() && length) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", node.as<double>() * kScale);
    node = std::string(buf);
  }
}

struct Grown {
  scene::Puzzle puzzle;
  roadmap::Graph graph;
  std::vector<std::string> hows;  ///< how each query was answered (GrowResult::how)
};

Grown grow(const fs::path& dir) {
  scene::Puzzle pz = scene::loadPuzzle(dir);
  const auto world = pz.scene.world();
  roadmap::Graph graph(world.metric());
  roadmap::GrowQueries q;
  q.file = (dir / "queries.yaml").string();
  q.chains = scene::loadQueries(q.file);
  roadmap::seedOmpl(1);
  std::vector<std::string> hows;
  roadmap::growRoadmap(world, roadmap::GrowParams{}, graph, q,
                       [&](const roadmap::Graph&, const roadmap::GrowStep& s) { hows.push_back(s.result.how); });
  return {std::move(pz), std::move(graph), hows};
}

class ScaledPuzzle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("regrip_scaled_puzzle_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    for (const char* f : {"scene.yaml", "problems.yaml", "queries.yaml"}) {
      YAML::Node n = YAML::LoadFile((scene::bundledPuzzleDir() / f).string());
      scaleLengths(n);
      YAML::Emitter out;
      out << n;
      std::ofstream(*dir_ / f) << out.c_str() << "\n";
    }
    original_ = new Grown(grow(scene::bundledPuzzleDir()));
    scaled_ = new Grown(grow(*dir_));
  }
  static void TearDownTestSuite() {
    delete scaled_;
    delete original_;
    fs::remove_all(*dir_);
    delete dir_;
  }
  /// Whether b is a scaled by kScale: positions kScale times (relative 1e-9), the same rotation.
  static bool scaledPose(const Configuration& a, const Configuration& b) {
    return (b.p - kScale * a.p).norm() <= 1e-9 * kScale * std::max(1.0, a.p.norm()) && a.q.angularDistance(b.q) < 1e-9;
  }
  static fs::path* dir_;
  static Grown *original_, *scaled_;
};
fs::path* ScaledPuzzle::dir_ = nullptr;
Grown* ScaledPuzzle::original_ = nullptr;
Grown* ScaledPuzzle::scaled_ = nullptr;

TEST_F(ScaledPuzzle, TheFilesScaleAndNothingElse) {
  const scene::Scene &a = original_->puzzle.scene, &b = scaled_->puzzle.scene;
  EXPECT_DOUBLE_EQ(b.metric_length, 50.0);
  EXPECT_DOUBLE_EQ(b.motion_resolution, 0.5);
  EXPECT_DOUBLE_EQ(scene::lengthScale(b.metric_length), kScale);
  EXPECT_EQ(scene::lengthScale(a.metric_length), 1.0);  // exactly: the tuned values themselves
  ASSERT_EQ(a.movable.shape.mesh->vertices.size(), b.movable.shape.mesh->vertices.size());
  for (std::size_t i = 0; i < a.movable.shape.mesh->vertices.size(); ++i)
    EXPECT_LT((b.movable.shape.mesh->vertices[i] - kScale * a.movable.shape.mesh->vertices[i]).norm(), 1e-9) << i;
}

TEST_F(ScaledPuzzle, ParameterDefaultsAreMultiplesOfL) {
  // The bundled puzzle keeps the values tuned on it bit for bit.
  const LazyPlannerParams a = LazyPlannerParams{}.resolved(0.05), b = LazyPlannerParams{}.resolved(50.0);
  EXPECT_EQ(*a.connect_radius, 0.15);
  EXPECT_EQ(*a.bump_height, 1.0);
  EXPECT_EQ(*a.bump_radius, 0.03);
  EXPECT_EQ(*a.unbump_radius, 0.01);
  EXPECT_EQ(*roadmap::GrowParams{}.resolved(0.05).radius, 0.06);
  EXPECT_EQ(*scene::PerturbParams{}.resolved(0.05).offset_m, 0.005);
  // 3 L, 20 L, 0.6 L, 0.2 L, 1.2 L, 0.1 L.
  EXPECT_NEAR(*b.connect_radius, 150, 1e-9);
  EXPECT_NEAR(*b.bump_height, 1000, 1e-9);
  EXPECT_NEAR(*b.bump_radius, 30, 1e-9);
  EXPECT_NEAR(*b.unbump_radius, 10, 1e-9);
  EXPECT_NEAR(*roadmap::GrowParams{}.resolved(50.0).radius, 60, 1e-9);
  EXPECT_NEAR(*scene::PerturbParams{}.resolved(50.0).offset_m, 5, 1e-9);
  // A length set by hand is the caller's, in metric units: never scaled.
  LazyPlannerParams own;
  own.bump_radius = 0.5;
  EXPECT_EQ(*own.resolved(50.0).bump_radius, 0.5);
}

TEST_F(ScaledPuzzle, KeyframeChainsAreTheOriginalsScaled) {
  const auto a = scene::ringCardChains(original_->puzzle), b = scene::ringCardChains(scaled_->puzzle);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t c = 0; c < a.size(); ++c) {
    ASSERT_EQ(a[c].frames.size(), b[c].frames.size()) << a[c].name;
    for (std::size_t k = 0; k < a[c].frames.size(); ++k)
      EXPECT_TRUE(scaledPose(a[c].frames[k], b[c].frames[k])) << a[c].name << " " << k;
  }
}

TEST_F(ScaledPuzzle, TheSameRoadmapGrows) {
  const roadmap::Graph &a = original_->graph, &b = scaled_->graph;
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.edgeCount(), b.edgeCount());
  EXPECT_EQ(original_->hows, scaled_->hows);  // the same queries needed the planner
  for (roadmap::VertexId v = 0; v < a.vertexCount(); ++v) EXPECT_TRUE(scaledPose(a.vertex(v), b.vertex(v))) << v;
  for (roadmap::EdgeId e = 0; e < a.edgeCount(); ++e) {
    EXPECT_EQ(a.edge(e).a, b.edge(e).a) << e;
    EXPECT_EQ(a.edge(e).b, b.edge(e).b) << e;
  }
}

TEST_F(ScaledPuzzle, EveryProblemPlansTheSamePathAndLearnsScaledCosts) {
  roadmap::LearnedCosts ca = roadmap::LearnedCosts::zeros(original_->graph),
                        cb = roadmap::LearnedCosts::zeros(scaled_->graph);
  // One cost table kept over all problems, change_obstacle included: its blocked
  // candidates bump (bump_radius, bump_height), the valid ones unbump.
  for (const auto& pa : original_->puzzle.problems.problems) {
    const scene::Problem& pb = scaled_->puzzle.problems.get(pa.name);
    const auto ra =
        runObjectQuery(ProblemWorlds(original_->puzzle, pa), pa, original_->graph, ca, LazyPlannerParams{}, false);
    const auto rb =
        runObjectQuery(ProblemWorlds(scaled_->puzzle, pb), pb, scaled_->graph, cb, LazyPlannerParams{}, false);
    ASSERT_TRUE(ra.plan.solved()) << pa.name;
    EXPECT_EQ(rb.plan.status, ra.plan.status) << pa.name;
    EXPECT_EQ(rb.plan.vertices, ra.plan.vertices) << pa.name;
    EXPECT_EQ(rb.plan.stats.candidates, ra.plan.stats.candidates) << pa.name;
    EXPECT_EQ(rb.plan.stats.bumps, ra.plan.stats.bumps) << pa.name;
    EXPECT_NEAR(rb.length, kScale * ra.length, 1e-9 * kScale * ra.length) << pa.name;
  }
  ASSERT_GT(*std::max_element(ca.vertex.begin(), ca.vertex.end()), 0.0);  // change_obstacle bumped
  for (std::size_t v = 0; v < ca.vertex.size(); ++v) EXPECT_NEAR(cb.vertex[v], kScale * ca.vertex[v], 1e-6) << v;
  for (std::size_t e = 0; e < ca.edge.size(); ++e) EXPECT_NEAR(cb.edge[e], kScale * ca.edge[e], 1e-6) << e;
}

TEST_F(ScaledPuzzle, GaussianAndBridgeSamplesAreTheOriginalsScaled) {
  const auto wa = original_->puzzle.scene.world(), wb = scaled_->puzzle.scene.world();
  for (const auto kind : {roadmap::SamplerKind::kGaussian, roadmap::SamplerKind::kBridge}) {
    int found = 0;
    roadmap::seedOmpl(7);
    roadmap::ValidConfigurationSampler sa(wa, kind);
    std::vector<std::optional<Configuration>> a;
    for (int i = 0; i < 10; ++i) a.push_back(sa.next());
    roadmap::seedOmpl(7);
    roadmap::ValidConfigurationSampler sb(wb, kind);
    for (int i = 0; i < 10; ++i) {
      const auto b = sb.next();
      ASSERT_EQ(a[i].has_value(), b.has_value()) << roadmap::toString(kind) << " " << i;
      if (a[i]) EXPECT_TRUE(scaledPose(*a[i], *b)) << roadmap::toString(kind) << " " << i;
      found += a[i].has_value();
    }
    EXPECT_GE(found, kind == roadmap::SamplerKind::kGaussian ? 10 : 1) << roadmap::toString(kind);
  }
}

TEST_F(ScaledPuzzle, PerturbationsAreTheOriginalsScaled) {
  const scene::Problem& pa = original_->puzzle.problems.get("change");
  const scene::Problem& pb = scaled_->puzzle.problems.get("change");
  const auto a = scene::perturbProblem(original_->puzzle, pa, 8, {}, 3);
  const auto b = scene::perturbProblem(scaled_->puzzle, pb, 8, {}, 3);
  ASSERT_EQ(a.problems.size(), b.problems.size());
  EXPECT_EQ(a.start.draws, b.start.draws);
  for (std::size_t i = 0; i < a.problems.size(); ++i) {
    EXPECT_TRUE(scaledPose(a.problems[i].start, b.problems[i].start)) << i;
    EXPECT_TRUE(scaledPose(a.problems[i].goal, b.problems[i].goal)) << i;
  }
}

}  // namespace
}  // namespace regrip::object_planning
