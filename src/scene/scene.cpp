#include "regrip/scene/scene.hpp"

#include <cstdlib>
#include <cstring>

#include "regrip/core/hash.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/geometry/shapes.hpp"
#include "regrip/io/yaml_reader.hpp"

namespace regrip::scene {

const char* toString(Role r) {
  switch (r) {
    case Role::kFixed:
      return "fixed";
    case Role::kObstacle:
      return "obstacle";
    case Role::kMovable:
      return "movable";
  }
  return "?";
}

namespace {

using io::Reader;
namespace fs = std::filesystem;

constexpr const char* kSceneFormat = "regrip-scene/1";
constexpr const char* kProblemsFormat = "regrip-problems/1";

void checkFormat(const Reader& top, const char* expected) {
  const std::string f = top["format"].string();
  if (f != expected) top["format"].fail("unsupported format '" + f + "' (this regrip reads '" + expected + "')");
}

}  // namespace

geometry::Mesh recenteredAtCentroid(geometry::Mesh mesh) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) c += v;
  if (!mesh.vertices.empty()) c /= double(mesh.vertices.size());
  for (auto& v : mesh.vertices) v -= c;
  return mesh;
}

namespace {

geometry::Shape readShape(const Reader& r, const fs::path& baseDir, std::string& type) {
  type = r["type"].string();
  if (type == "box") {
    r.onlyKeys({"type", "size"});
    const Eigen::Vector3d s = r["size"].vec3();
    if ((s.array() <= 0).any()) r["size"].fail("box sides must be positive");
    return geometry::Shape::box(s);
  }
  if (type == "plate_with_holes") {
    r.onlyKeys({"type", "size", "holes", "segments_per_side"});
    geometry::PlateParams P;
    const Eigen::Vector3d s = r["size"].vec3();
    if ((s.array() <= 0).any()) r["size"].fail("plate sizes [width, height, thickness] must be positive");
    P.width = s.x();
    P.height = s.y();
    P.thickness = s.z();
    if (r.has("segments_per_side")) P.hole_segments_per_side = r["segments_per_side"].integer();
    if (r.has("holes")) {
      const Reader holes = r["holes"];
      for (std::size_t i = 0; i < holes.size(); ++i) {
        holes[i].onlyKeys({"center", "radius"});
        P.holes.push_back({holes[i]["center"].vec2(), holes[i]["radius"].positive()});
      }
    }
    try {
      return geometry::Shape::fromMesh(geometry::plateWithHoles(P));
    } catch (const InputError& e) {
      throw InputError(r.file(), r.path() + "." + e.field(), e.message());
    }
  }
  if (type == "torus_arc") {
    r.onlyKeys({"type", "major_radius", "minor_radius", "gap_width", "ring_segments", "tube_segments"});
    geometry::TorusArcParams P;
    P.major_radius = r["major_radius"].positive();
    P.minor_radius = r["minor_radius"].positive();
    if (P.minor_radius >= P.major_radius) r["minor_radius"].fail("must be smaller than major_radius");
    const double w = r.has("gap_width") ? r["gap_width"].number() : 0.0;
    if (w < 0 || w >= 2 * (P.major_radius - P.minor_radius)) r["gap_width"].fail("must be in [0, 2 (major - minor))");
    P.gap_angle = w > 0 ? geometry::gapAngleForWidth(P.major_radius, P.minor_radius, w) : 0.0;
    if (r.has("ring_segments")) P.ring_segments = r["ring_segments"].integer();
    if (r.has("tube_segments")) P.tube_segments = r["tube_segments"].integer();
    if (P.ring_segments < 8) r["ring_segments"].fail("must be at least 8");
    if (P.tube_segments < 6) r["tube_segments"].fail("must be at least 6");
    return geometry::Shape::fromMesh(geometry::torusArc(P));
  }
  if (type == "twisted_bar") {
    r.onlyKeys({"type", "length", "width", "thickness", "twist", "segments", "width_segments", "thickness_segments"});
    geometry::TwistedBarParams P;
    P.length = r["length"].positive();
    P.width = r["width"].positive();
    P.thickness = r["thickness"].positive();
    P.twist = r["twist"].number();
    if (r.has("segments")) P.segments = r["segments"].integer();
    if (r.has("width_segments")) P.width_segments = r["width_segments"].integer();
    if (r.has("thickness_segments")) P.thickness_segments = r["thickness_segments"].integer();
    try {
      return geometry::Shape::fromMesh(geometry::twistedBar(P));
    } catch (const InputError& e) {
      throw InputError(r.file(), r.path() + "." + e.field(), e.message());
    }
  }
  if (type == "mesh") {
    r.onlyKeys({"type", "file", "scale", "recenter", "pose"});
    const fs::path file = baseDir / r["file"].string();
    const double scale = r.has("scale") ? r["scale"].positive() : 1.0;
    geometry::Mesh mesh;
    try {
      mesh = geometry::loadMesh(file, scale);
    } catch (const InputError& e) {
      throw InputError(r.file(), r.path() + ".file", e.message() + " (" + file.string() + ")");
    }
    // The mesh's own frame M placed in the object frame O (docs/formats.md, "Mesh
    // shapes"): first `recenter`, then `pose` (X_OM).
    if (r.has("recenter")) {
      const std::string how = r["recenter"].string();
      if (how != "centroid") r["recenter"].fail("unknown recenter '" + how + "' (centroid)");
      if (mesh.vertices.empty()) r["file"].fail("the mesh has no vertices to recentre");
      mesh = recenteredAtCentroid(mesh);
    }
    if (r.has("pose")) {
      const Configuration X_OM = r["pose"].pose();
      for (auto& v : mesh.vertices) v = X_OM * v;
    }
    return geometry::Shape::fromMesh(std::move(mesh));
  }
  r["type"].fail("unknown shape type '" + type + "' (box, plate_with_holes, torus_arc, twisted_bar, mesh)");
}

SceneObject readObject(const Reader& r, const fs::path& baseDir, bool roleAllowed) {
  r.onlyKeys({"name", "role", "shape", "pose"});
  SceneObject o;
  o.name = r["name"].string();
  if (roleAllowed) {
    const std::string role = r["role"].string();
    if (role == "fixed")
      o.role = Role::kFixed;
    else if (role == "obstacle")
      o.role = Role::kObstacle;
    else if (role == "movable")
      o.role = Role::kMovable;
    else
      r["role"].fail("unknown role '" + role + "' (fixed, obstacle, movable)");
  } else {
    o.role = Role::kObstacle;
  }
  o.shape = readShape(r["shape"], baseDir, o.shape_type);
  if (r.has("pose")) o.pose = r["pose"].pose();
  return o;
}

// The bytes of the values that decide validity, through the one FNV-1a of
// regrip/core/hash.hpp. The start, order and encoding (a string's bytes then its
// length as a double) are fixed: stores record the value (docs/formats.md).
struct Hasher {
  Fnv1a h;
  void num(double v) { h.add(v); }
  void str(const std::string& s) {
    h.add(std::string_view(s));
    num(double(s.size()));
  }
  void vec(const Eigen::Vector3d& v) {
    num(v.x());
    num(v.y());
    num(v.z());
  }
  void pose(const Configuration& X) {
    vec(X.p);
    num(X.q.w());
    num(X.q.x());
    num(X.q.y());
    num(X.q.z());
  }
  void shape(const geometry::Shape& s) {
    num(double(s.kind));
    vec(s.box_size);
    for (const auto& v : s.mesh->vertices) vec(v);
    for (const auto& t : s.mesh->triangles) h.add(t.data(), sizeof(int) * 3);
  }
};

}  // namespace

collision::CollisionWorld Scene::world() const { return world({}); }

namespace {

/// The movable object, the workspace, the scene's fixed objects if asked, and `extra`.
collision::CollisionWorld makeWorld(const Scene& s, bool with_fixed, const std::vector<SceneObject>& extra) {
  collision::CollisionWorld w(Metric(s.metric_length), s.motion_resolution);
  w.setMovable(s.movable.name, s.movable.shape);
  if (with_fixed)
    for (const auto& o : s.fixed) w.addFixed(o.name, o.shape, o.pose, o.role == Role::kObstacle);
  for (const auto& o : extra) w.addFixed(o.name, o.shape, o.pose, true);
  w.setWorkspace(s.workspace_min, s.workspace_max);
  return w;
}

}  // namespace

collision::CollisionWorld Scene::world(const std::vector<SceneObject>& extra) const {
  return makeWorld(*this, true, extra);
}

collision::CollisionWorld Scene::obstacleWorld(const std::vector<SceneObject>& obstacles) const {
  return makeWorld(*this, false, obstacles);
}

std::string Scene::geometryHash() const {
  Hasher h;
  h.num(metric_length);
  h.num(motion_resolution);
  h.vec(workspace_min);
  h.vec(workspace_max);
  h.str(movable.name);
  h.shape(movable.shape);
  for (const auto& o : fixed) {
    h.str(o.name);
    h.num(double(o.role));
    h.shape(o.shape);
    h.pose(o.pose);
  }
  return h.h.hex();
}

std::string problemHash(const Problem& problem) {
  Hasher h;
  h.pose(problem.start);
  h.pose(problem.goal);
  h.num(double(problem.obstacles.size()));
  for (const auto& o : problem.obstacles) {
    h.str(o.name);
    h.shape(o.shape);
    h.pose(o.pose);
  }
  return h.h.hex();
}

Scene loadScene(const fs::path& file) {
  const Reader top = Reader::loadFile(file.string());
  top.onlyKeys(
      {"format", "name", "description", "robot", "metric_length", "motion_resolution", "workspace", "objects"});
  checkFormat(top, kSceneFormat);
  Scene s;
  s.file = file;
  s.name = top["name"].string();
  s.description = top.stringOr("description", "");
  s.robot = top.stringOr("robot", "");
  s.metric_length = top["metric_length"].positive();
  s.motion_resolution = top["motion_resolution"].positive();
  const Reader ws = top["workspace"];
  ws.onlyKeys({"min", "max"});
  s.workspace_min = ws["min"].vec3();
  s.workspace_max = ws["max"].vec3();
  if (!((s.workspace_min.array() < s.workspace_max.array()).all())) ws.fail("min must be below max on every axis");
  const Reader objs = top["objects"];
  bool haveMovable = false;
  const fs::path base = file.parent_path();
  for (std::size_t i = 0; i < objs.size(); ++i) {
    SceneObject o = readObject(objs[i], base, true);
    for (const auto& f : s.fixed)
      if (f.name == o.name) objs[i]["name"].fail("duplicate object name '" + o.name + "'");
    if (o.role == Role::kMovable) {
      if (haveMovable) objs[i]["role"].fail("a scene has exactly one movable object");
      if (objs[i].has("pose")) objs[i]["pose"].fail("the movable object's pose comes from the problems, not the scene");
      haveMovable = true;
      s.movable = std::move(o);
    } else {
      s.fixed.push_back(std::move(o));
    }
  }
  if (!haveMovable) objs.fail("no object has role 'movable'");
  if (s.movable.name.empty()) objs.fail("the movable object needs a name");
  for (const auto& f : s.fixed)
    if (f.name == s.movable.name) objs.fail("duplicate object name '" + f.name + "'");
  // The metric bounds point displacement only if the object fits in radius L.
  double rmax = 0;
  for (const auto& v : s.movable.shape.mesh->vertices) rmax = std::max(rmax, v.norm());
  if (rmax > 1.5 * s.metric_length)
    top["metric_length"].fail("the movable object reaches " + std::to_string(rmax) +
                              " m from its origin; L should be about its radius");
  return s;
}

ProblemSet loadProblems(const fs::path& file) {
  const Reader top = Reader::loadFile(file.string());
  top.onlyKeys({"format", "problems"});
  checkFormat(top, kProblemsFormat);
  ProblemSet set;
  set.file = file;
  const Reader list = top["problems"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Reader r = list[i];
    r.onlyKeys({"name", "description", "start", "goal", "obstacles"});
    Problem p;
    p.name = r["name"].string();
    for (const auto& q : set.problems)
      if (q.name == p.name) r["name"].fail("duplicate problem name '" + p.name + "'");
    p.description = r.stringOr("description", "");
    p.start = r["start"].pose();
    p.goal = r["goal"].pose();
    if (r.has("obstacles")) {
      const Reader obs = r["obstacles"];
      for (std::size_t k = 0; k < obs.size(); ++k) p.obstacles.push_back(readObject(obs[k], file.parent_path(), false));
    }
    set.problems.push_back(std::move(p));
  }
  if (set.problems.empty()) list.fail("no problems");
  return set;
}

const Problem& ProblemSet::get(const std::string& name) const { return problems[indexOf(name)]; }

std::vector<std::string> ProblemSet::names() const {
  std::vector<std::string> n;
  for (const auto& p : problems) n.push_back(p.name);
  return n;
}

std::size_t ProblemSet::indexOf(const std::string& name) const {
  std::string names;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (problems[i].name == name) return i;
    names += (names.empty() ? "" : ", ") + problems[i].name;
  }
  throw InputError(file.string(), "problems", "no problem named '" + name + "' (have: " + names + ")");
}

Puzzle loadPuzzle(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "puzzle directory not found");
  Puzzle p;
  p.dir = dir;
  p.scene = loadScene(dir / "scene.yaml");
  p.problems = loadProblems(dir / "problems.yaml");
  for (const auto& pr : p.problems.problems)
    for (const auto& o : pr.obstacles)
      if (o.name == p.scene.movable.name || std::any_of(p.scene.fixed.begin(), p.scene.fixed.end(),
                                                        [&](const SceneObject& f) { return f.name == o.name; }))
        throw InputError(p.problems.file.string(), "problems." + pr.name + ".obstacles",
                         "obstacle name '" + o.name + "' is already a scene object's");
  return p;
}

namespace {

std::string whyInvalid(const collision::StateReport& rep) {
  using Reason = collision::StateReport::Reason;
  switch (rep.reason) {
    case Reason::kFree:
      return "is valid";
    case Reason::kCollision:
      return "is in collision with '" + rep.hit + "'";
    case Reason::kWorkspaceBounds:
      return "is outside the workspace bounds";
    case Reason::kNotFinite:
      return "is not a finite pose";
  }
  return "is invalid";
}

}  // namespace

void validateProblem(const Puzzle& puzzle, const Problem& problem) {
  const auto world = puzzle.worldFor(problem);
  const std::size_t i = puzzle.problems.indexOf(problem.name);
  for (const char* which : {"start", "goal"}) {
    const Configuration& X = std::strcmp(which, "start") == 0 ? problem.start : problem.goal;
    const auto rep = world.check(X);
    if (!rep.valid)
      throw InputError(puzzle.problems.file.string(), "problems[" + std::to_string(i) + "]." + which,
                       "problem '" + problem.name + "': " + which + " " + whyInvalid(rep));
  }
}

fs::path bundledPuzzleDir(const std::string& name) {
  if (const char* env = std::getenv("REGRIP_DATA_DIR")) return fs::path(env) / "puzzles" / name;
  return fs::path(REGRIP_DATA_DIR) / "puzzles" / name;
}

}  // namespace regrip::scene
