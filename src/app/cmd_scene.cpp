// regrip scene check | export
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/scene/ring_card.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

int sceneCheck(const std::filesystem::path& dir) {
  const scene::Puzzle pz = scene::loadPuzzle(dir);
  const auto& s = pz.scene;
  std::printf("puzzle %s  (scene '%s', geometry hash %s)\n", dir.string().c_str(), s.name.c_str(),
              s.geometryHash().c_str());
  std::printf(
      "metric length L = %g m, motion resolution = %g, workspace of the movable origin [%g %g %g] .. [%g %g %g]\n",
      s.metric_length, s.motion_resolution, s.workspace_min.x(), s.workspace_min.y(), s.workspace_min.z(),
      s.workspace_max.x(), s.workspace_max.y(), s.workspace_max.z());
  std::printf("objects:\n");
  auto row = [](const scene::SceneObject& o) {
    std::printf("  %-10s %-9s %-17s %6zu triangles%s\n", o.name.c_str(), scene::toString(o.role), o.shape_type.c_str(),
                o.shape.mesh->triangleCount(), o.shape.mesh->isWatertight() ? "" : "  (not watertight)");
  };
  for (const auto& o : s.fixed) row(o);
  row(s.movable);
  std::printf("problems:\n");
  const scene::Problem* firstInvalid = nullptr;
  for (const auto& p : pz.problems.problems) {
    const auto world = pz.worldFor(p);
    const auto a = world.check(p.start), b = world.check(p.goal);
    std::string obstacles;
    for (const auto& o : p.obstacles) obstacles += (obstacles.empty() ? "" : ", ") + o.name;
    auto verdict = [](const collision::StateReport& r) {
      return r.valid ? std::string("valid") : "INVALID (" + r.hit + ")";
    };
    std::printf("  %-16s start %-8s goal %-8s obstacles: %s\n", p.name.c_str(), verdict(a).c_str(), verdict(b).c_str(),
                obstacles.empty() ? "none" : obstacles.c_str());
    if ((!a.valid || !b.valid) && !firstInvalid) firstInvalid = &p;
  }
  // The report is printed whole; then the first bad problem is the error (exit 2).
  if (firstInvalid) scene::validateProblem(pz, *firstInvalid);
  return 0;
}

// scene.obj: the fixed objects, and with `problem` that problem's obstacles too (the
// scene its plans move in); then the scene with the object at each start and goal,
// of every problem or of `problem` alone.
void sceneExport(const std::filesystem::path& dir, const std::filesystem::path& out, const std::string& problem) {
  const scene::Puzzle pz = scene::loadPuzzle(dir);
  const scene::Problem* only = problem.empty() ? nullptr : &pz.problems.get(problem);  // unknown: InputError now
  std::filesystem::create_directories(out);
  std::vector<std::pair<std::string, geometry::Mesh>> fixed;
  for (const auto& o : pz.scene.fixed) fixed.push_back({o.name, o.shape.mesh->transformed(o.pose)});
  auto withObstacles = [&](const scene::Problem& p) {
    auto objs = fixed;
    for (const auto& o : p.obstacles) objs.push_back({o.name, o.shape.mesh->transformed(o.pose)});
    return objs;
  };
  geometry::writeObj(out / "scene.obj", only ? withObstacles(*only) : fixed);
  std::printf("wrote %s\n", (out / "scene.obj").string().c_str());
  for (const auto& p : pz.problems.problems) {
    if (only && p.name != only->name) continue;
    for (const char* which : {"start", "goal"}) {
      auto objs = withObstacles(p);
      const Configuration& X = std::string(which) == "start" ? p.start : p.goal;
      objs.push_back({pz.scene.movable.name, pz.scene.movable.shape.mesh->transformed(X)});
      const auto file = out / (p.name + "_" + which + ".obj");
      geometry::writeObj(file, objs);
      std::printf("wrote %s\n", file.string().c_str());
    }
  }
}

}  // namespace

void addPuzzleOption(CLI::App& cmd, std::string& dir) {
  cmd.add_option("--puzzle", dir,
                 "puzzle directory (scene.yaml, problems.yaml); default: the bundled ring-and-card puzzle");
}

std::filesystem::path puzzleDirOrDefault(const std::string& dir) {
  return dir.empty() ? scene::bundledPuzzleDir() : std::filesystem::path(dir);
}

void addSceneCommands(CLI::App& app) {
  auto* sc = app.add_subcommand("scene", "inspect and export puzzle scenes");
  sc->require_subcommand(1);
  static std::string dir, out;
  auto* check = sc->add_subcommand(
      "check", "load a puzzle; print its objects and whether each problem's start and goal are valid");
  addPuzzleOption(*check, dir);
  check->callback([] { sceneCheck(puzzleDirOrDefault(dir)); });
  static std::string exp_problem;
  auto* exp = sc->add_subcommand("export", "write OBJ files of the scene at each problem's start and goal");
  addPuzzleOption(*exp, dir);
  exp->add_option("-o,--out", out, "output directory")->required();
  exp->add_option("--problem", exp_problem,
                  "only this problem: scene.obj holds its obstacles too, and only its start and goal are written");
  exp->callback([] { sceneExport(puzzleDirOrDefault(dir), out, exp_problem); });
  static std::string kfOut;
  auto* kf = sc->add_subcommand(
      "keyframes", "write the ring-and-card puzzle's operator queries (keyframe chains through its narrow passages)");
  addPuzzleOption(*kf, dir);
  kf->add_option("-o,--out", kfOut, "queries file to write (YAML)")->required();
  kf->callback([] {
    const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(dir));
    const auto chains = scene::ringCardChains(pz);
    scene::writeQueries(kfOut, chains,
                        "Operator queries of the ring-and-card puzzle (paper section III-A): keyframe chains\n"
                        "through its narrow passages, one per problem plus alternatives. Written by\n"
                        "`regrip scene keyframes` from the scene's parameters (src/scene/ring_card.cpp);\n"
                        "`regrip roadmap build` runs Algorithm 1 on each consecutive pair.");
    std::printf("wrote %zu chains to %s\n", chains.size(), kfOut.c_str());
  });
}

}  // namespace regrip::app
