// Loading a RobotModel: URDF through urdfdom, the groups file through the
// io layer's strict YAML reader, the SRDF (srdf.hpp), held joints, and the
// allowed-collision list (docs/robot.md, "SRDF", "Held joints", "Allowed collisions").
#include "regrip/robot/model.hpp"

#include <console_bridge/console.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "detail/primitive_mesh.hpp"
#include "regrip/core/error.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/geometry/shapes.hpp"
#include "regrip/io/yaml_reader.hpp"
#include "regrip/robot/allowed_collisions.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/ros_packages.hpp"
#include "regrip/robot/srdf.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::robot {

namespace fs = std::filesystem;
using io::Reader;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kGroupsFormat = "regrip-groups/1";

// urdfdom reports parse errors through console_bridge. While parsing we collect
// them, so the InputError can say what urdfdom said instead of printing to stderr.
// (Loading is not meant to run concurrently; the handler is process-global.)
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Configuration toConfiguration(const urdf::Pose& P) {
  double x, y, z, w;
  P.rotation.getQuaternion(x, y, z, w);
  return {Eigen::Vector3d(P.position.x, P.position.y, P.position.z), Eigen::Quaterniond(w, x, y, z).normalized()};
}

}  // namespace

/// Builds a RobotModel step by step; a friend of RobotModel.
class ModelBuilder {
 public:
  ModelBuilder(const fs::path& urdf, const LoadOptions& options) : file_(urdf.string()), options_(options) {
    m_.reset(new RobotModel());
    m_->urdf_file_ = urdf;
    m_->mesh_collision_ = options.mesh_collision;
  }

  std::shared_ptr<const RobotModel> build(const fs::path& groups) {
    parseUrdf();
    std::optional<Reader> top;
    if (!groups.empty()) {
      m_->groups_file_ = groups;
      top = Reader::loadFile(groups.string());
      top->onlyKeys({"format", "robot", "arms", "held_joints", "allowed_collisions"});
      const std::string f = (*top)["format"].string();
      if (f != kGroupsFormat)
        (*top)["format"].fail("unsupported format '" + f + "' (this regrip reads '" + kGroupsFormat + "')");
      if (top->has("robot") && (*top)["robot"].string() != m_->name_)
        (*top)["robot"].fail("names robot '" + (*top)["robot"].string() + "' but the URDF is robot '" + m_->name_ +
                             "'");
    }
    if (!options_.srdf.empty()) {
      srdf_ = readSrdf(options_.srdf);
      m_->srdf_file_ = options_.srdf;
      if (srdf_->robot != m_->name_)
        throw InputError(options_.srdf.string(), "robot",
                         "names robot '" + srdf_->robot + "' but the URDF is robot '" + m_->name_ + "'");
    }
    if (top && top->has("held_joints")) holdJoints((*top)["held_joints"]);
    if (!options_.joint_limits_file.empty()) readJointLimits(options_.joint_limits_file);
    defaultLimits();
    assignVariables();
    readArms(top ? &*top : nullptr);
    reportOnlyPlannedDefaults();
    if (top && top->has("allowed_collisions")) readExplicitAllowed((*top)["allowed_collisions"]);
    buildAllowedCollisions();
    if (options_.check_home) checkHome();
    return std::move(m_);
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file_, field, what);
  }

  void parseUrdf() {
    std::ifstream in(file_);
    if (!in) fail("", "file not found or unreadable");
    std::stringstream ss;
    ss << in.rdbuf();
    // A xacro file is a macro template, not a URDF: urdfdom would fail on its first
    // ${...} or macro call with a message that does not say so (docs/robot.md, "URDF support").
    if (std::filesystem::path(file_).extension() == ".xacro" || usesXacro(ss.str()))
      fail("robot", "is a xacro file, not a URDF: expand it first with ROS's xacro, `xacro " + file_ + " > " +
                        std::filesystem::path(file_).stem().replace_extension(".urdf").string() +
                        "` (its arguments as name:=value), and name the .urdf");
    CapturingHandler handler;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&handler);
    urdf::ModelInterfaceSharedPtr model;
    try {
      model = urdf::parseURDF(ss.str());
    } catch (const std::exception& e) {
      handler.messages += (handler.messages.empty() ? "" : "; ") + std::string(e.what());
    }
    console_bridge::useOutputHandler(previous);
    if (!model) fail("robot", "not a valid URDF" + (handler.messages.empty() ? "" : ": " + handler.messages));
    m_->name_ = model->getName();
    if (options_.soft_limits) readSoftLimits(ss.str());
    // Depth-first from the root: every parent link comes before its children, so
    // one pass over joints in index order is forward kinematics.
    addLink(model->getRoot());
    for (std::size_t j = 0; j < m_->joints_.size(); ++j) m_->joint_order_.push_back(int(j));
  }

  // Whether the XML still holds xacro: an element <xacro:...> or a ${...} / $(...)
  // substitution in an attribute. A declared xmlns:xacro alone is not enough: files
  // expanded by xacro keep it (the PR2's does).
  static bool usesXacro(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return false;
    std::function<bool(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
      if (std::string(e->Name()).rfind("xacro:", 0) == 0) return true;
      for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
        const std::string v = a->Value();
        if (v.find("${") != std::string::npos || v.find("$(") != std::string::npos) return true;
      }
      for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        if (walk(c)) return true;
      return false;
    };
    return walk(doc.RootElement());
  }

  // urdfdom fills an absent soft_lower_limit / soft_upper_limit with 0, which would
  // read as a bound; the attributes actually present are read from the XML here.
  void readSoftLimits(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return;  // urdfdom accepted it
    for (const auto* j = doc.RootElement()->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const auto* sc = j->FirstChildElement("safety_controller");
      if (!sc || !j->Attribute("name")) continue;
      SoftLimits& sl = soft_[j->Attribute("name")];
      double v = 0;
      if (sc->QueryDoubleAttribute("soft_lower_limit", &v) == tinyxml2::XML_SUCCESS) sl.lower = v;
      if (sc->QueryDoubleAttribute("soft_upper_limit", &v) == tinyxml2::XML_SUCCESS) sl.upper = v;
    }
  }

  int addLink(const urdf::LinkConstSharedPtr& ul) {
    const int index = int(m_->links_.size());
    m_->links_.push_back({});
    Link link;
    link.name = ul->name;
    const std::string field = "link '" + ul->name + "'.collision";
    for (const auto& c : ul->collision_array) {
      if (!c || !c->geometry) continue;
      link.collision.push_back(primitive(*c, field));
    }
    boundLink(link);
    m_->links_[index] = std::move(link);
    for (const auto& uj : ul->child_joints) {
      Joint j = joint(*uj);
      j.parent = index;
      m_->joints_.push_back(j);
      const int ji = int(m_->joints_.size()) - 1;
      const urdf::LinkConstSharedPtr child = findChild(ul, uj->child_link_name);
      const int ci = addLink(child);
      m_->joints_[ji].child = ci;
      m_->links_[ci].parent_joint = ji;
    }
    return index;
  }

  static urdf::LinkConstSharedPtr findChild(const urdf::LinkConstSharedPtr& parent, const std::string& name) {
    for (const auto& c : parent->child_links)
      if (c->name == name) return c;
    return nullptr;
  }

  Joint joint(const urdf::Joint& uj) {
    Joint j;
    j.name = uj.name;
    const std::string field = "joint '" + uj.name + "'";
    j.X_PJ = toConfiguration(uj.parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
    switch (uj.type) {
      case urdf::Joint::FIXED:
        j.type = JointType::kFixed;
        break;
      case urdf::Joint::REVOLUTE:
        j.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::kPrismatic;
        break;
      default:
        fail(field + ".type", "unsupported joint type (regrip supports fixed, revolute, continuous, prismatic)");
    }
    if (j.type != JointType::kFixed) {
      if (!(j.axis.norm() > 1e-9)) fail(field + ".axis", "must be non-zero");
      j.axis.normalize();
    }
    if (j.type == JointType::kContinuous) {
      j.lower = -kInf;
      j.upper = kInf;
    } else if (j.type != JointType::kFixed) {
      if (!uj.limits) fail(field + ".limit", "missing");
      j.lower = uj.limits->lower;
      j.upper = uj.limits->upper;
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper)
        fail(field + ".limit", "lower must be <= upper, both finite");
      // Soft limits narrow the range (never widen it), as MoveIt and TRAC-IK use them.
      if (const auto it = soft_.find(uj.name); it != soft_.end()) {
        if (it->second.lower) j.lower = std::max(j.lower, *it->second.lower);
        if (it->second.upper) j.upper = std::min(j.upper, *it->second.upper);
        if (!(j.lower <= j.upper))
          fail(field + ".safety_controller", "the soft limits leave no range within the <limit>");
      }
    }
    if (j.type != JointType::kFixed && uj.limits) {
      j.velocity = uj.limits->velocity;
      if (!(j.velocity > 0) || !std::isfinite(j.velocity))
        fail(field + ".limit.velocity", "must be positive and finite");
    }
    if (uj.mimic) {
      mimic_names_[m_->joints_.size()] = uj.mimic->joint_name;
      j.mimic_multiplier = uj.mimic->multiplier;
      j.mimic_offset = uj.mimic->offset;
    }
    return j;
  }

  // A map from joint names of this URDF (a groups file's held_joints, a
  // joint_limits.yaml's joint_limits): `f(entry, joint index)` for each, an unknown
  // name an error naming its field.
  template <typename F>
  void forEachNamedJoint(const Reader& map, F&& f) const {
    map.expectMap();
    for (auto it = map.node().begin(); it != map.node().end(); ++it) {
      const std::string name = it->first.as<std::string>();
      const Reader r = map[name];
      const int j = m_->jointIndex(name);
      if (j < 0) r.fail("no joint '" + name + "' in " + file_);
      f(r, j);
    }
  }

  // A MoveIt-style joint_limits.yaml: per joint, has_velocity_limits / max_velocity
  // and has_acceleration_limits / max_acceleration override the URDF's. Position
  // limits stay the URDF's (has_position_limits is accepted and ignored).
  void readJointLimits(const fs::path& file) {
    m_->joint_limits_file_ = file;
    const Reader top = Reader::loadFile(file.string());
    top.onlyKeys({"joint_limits", "default_velocity_scaling_factor", "default_acceleration_scaling_factor"});
    forEachNamedJoint(top["joint_limits"], [&](const Reader& r, int j) {
      Joint& J = m_->joints_[j];
      r.onlyKeys({"has_velocity_limits", "max_velocity", "has_acceleration_limits", "max_acceleration",
                  "has_position_limits", "min_position", "max_position", "has_effort_limits", "max_effort"});
      auto limit = [&](const char* has, const char* max, double& out) {
        if (!r.has(has) || !r[has].boolean()) return;
        const double v = r[max].number();
        if (!(v > 0) || !std::isfinite(v)) r[max].fail("must be positive and finite, not " + std::to_string(v));
        out = v;
      };
      limit("has_velocity_limits", "max_velocity", J.velocity);
      limit("has_acceleration_limits", "max_acceleration", J.acceleration);
    });
  }

  // Every moving joint ends with finite limits: the defaults where no file gave one.
  void defaultLimits() {
    auto& d = m_->defaulted_;
    d.default_velocity = options_.default_velocity;
    d.default_acceleration = options_.default_acceleration;
    REGRIP_CHECK(d.default_velocity > 0 && std::isfinite(d.default_velocity), "default_velocity must be positive");
    REGRIP_CHECK(d.default_acceleration > 0 && std::isfinite(d.default_acceleration),
                 "default_acceleration must be positive");
    for (Joint& J : m_->joints_) {
      if (J.type == JointType::kFixed) continue;
      if (!std::isfinite(J.velocity)) {
        J.velocity = d.default_velocity;
        d.velocity.push_back(J.name);
      }
      if (!std::isfinite(J.acceleration)) {
        J.acceleration = d.default_acceleration;
        d.acceleration.push_back(J.name);
      }
    }
  }

  // The defaulted limits worth a word are those of joints a plan moves: the arms'
  // chains and grippers, and the joints that mimic them. A caster or a head keeps its
  // default silently: no plan moves it.
  void reportOnlyPlannedDefaults() {
    std::vector<char> moves(m_->variableCount(), 0);
    for (const Arm& a : m_->arms_) {
      for (int v : a.variables) moves[v] = 1;
      if (a.gripper_variable >= 0) moves[a.gripper_variable] = 1;
    }
    auto planned = [&](const std::string& name) {
      const Joint& J = m_->joints_[m_->jointIndex(name)];
      const int v = J.variable >= 0 ? J.variable : J.mimic;
      return v >= 0 && moves[v];
    };
    for (auto* list : {&m_->defaulted_.velocity, &m_->defaulted_.acceleration})
      list->erase(std::remove_if(list->begin(), list->end(), [&](const std::string& n) { return !planned(n); }),
                  list->end());
  }

  // Held joints (groups file `held_joints: {joint: value}`) become fixed joints
  // with their motion folded into X_PJ, so they are at their value for everything
  // (FK, collision, plans) and an arm may start above them. A mimic of a held joint
  // is held at the value it follows.
  void holdJoints(const Reader& held) {
    forEachNamedJoint(held, [&](const Reader& r, int j) {
      const Joint& J = m_->joints_[j];
      if (J.type == JointType::kFixed) r.fail("joint '" + J.name + "' is fixed already");
      if (mimic_names_.count(std::size_t(j))) r.fail("joint '" + J.name + "' is a mimic joint: hold its leader");
      const double v = r.number();
      if (v < J.lower || v > J.upper)
        r.fail("value " + std::to_string(v) + " is outside the limits [" + std::to_string(J.lower) + ", " +
               std::to_string(J.upper) + "]");
      hold(j, v);
    });
    for (const auto& [ji, leader] : mimic_names_) {
      const int li = m_->jointIndex(leader);
      if (li >= 0 && m_->joints_[li].held) {
        const Joint& J = m_->joints_[ji];
        hold(int(ji), J.mimic_multiplier * m_->joints_[li].held_value + J.mimic_offset);
      }
    }
  }

  void hold(int j, double v) {
    Joint& J = m_->joints_[j];
    Frame X(J.X_PJ);
    if (J.type == JointType::kPrismatic)
      X.p += X.R * (J.axis * v);
    else
      X.R = X.R * Eigen::AngleAxisd(v, J.axis).toRotationMatrix();
    J.X_PJ = X.configuration();
    J.held = true;
    J.held_value = v;
    J.held_type = J.type;
    J.type = JointType::kFixed;
    J.lower = J.upper = v;
  }

  void assignVariables() {
    for (std::size_t j = 0; j < m_->joints_.size(); ++j)
      if (m_->joints_[j].type != JointType::kFixed && !mimic_names_.count(j)) {
        m_->joints_[j].variable = int(m_->variable_joints_.size());
        m_->variable_joints_.push_back(int(j));
      }
    for (const auto& [ji, leader] : mimic_names_) {
      if (m_->joints_[ji].held) continue;
      const int li = m_->jointIndex(leader);
      const std::string field = "joint '" + m_->joints_[ji].name + "'.mimic";
      if (li < 0) fail(field, "mimics unknown joint '" + leader + "'");
      if (m_->joints_[li].variable < 0) fail(field, "mimics '" + leader + "', which is fixed or itself a mimic joint");
      m_->joints_[ji].mimic = m_->joints_[li].variable;
    }
  }

  fs::path resolveMesh(const std::string& uri, const std::string& field) const {
    const fs::path urdf_dir = fs::path(file_).parent_path();
    const std::string pkg_prefix = "package://", file_prefix = "file://";
    if (uri.rfind(pkg_prefix, 0) == 0) {
      const std::string rest = uri.substr(pkg_prefix.size());
      const auto slash = rest.find('/');
      if (slash == std::string::npos) fail(field, "malformed package URI '" + uri + "'");
      const std::string pkg = rest.substr(0, slash);
      const fs::path rel = rest.substr(slash + 1);
      // The robot file's package_path first, then the environment (ros_packages.hpp),
      // then the URDF's own ancestors (a URDF inside its package needs no path).
      std::vector<fs::path> roots = options_.package_path;
      if (options_.use_environment) {
        const auto env = packagePathFromEnvironment();
        roots.insert(roots.end(), env.begin(), env.end());
      }
      if (const auto dir = findPackage(pkg, roots)) {
        if (fs::exists(*dir / rel)) return *dir / rel;
        fail(field, "cannot resolve '" + uri + "': package '" + pkg + "' is " + dir->string() + ", which has no " +
                        rel.string());
      }
      for (fs::path d = fs::absolute(urdf_dir); !d.empty() && d != d.root_path(); d = d.parent_path())
        if (isPackage(d, pkg) && fs::exists(d / rel)) return d / rel;
      std::string searched;
      for (const auto& dir : roots) searched += (searched.empty() ? "" : ", ") + dir.string();
      fail(field, "cannot resolve '" + uri + "': package '" + pkg +
                      "' (by package.xml <name> or folder name) not found in [" + searched +
                      "] (the robot file's package_path, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH/share) nor among the "
                      "URDF's ancestor directories");
    }
    if (uri.rfind(file_prefix, 0) == 0) return fs::path(uri.substr(file_prefix.size()));
    if (uri.find("://") != std::string::npos) fail(field, "unsupported URI scheme in '" + uri + "'");
    const fs::path p(uri);
    return p.is_absolute() ? p : urdf_dir / p;
  }

  CollisionPrimitive primitive(const urdf::Collision& c, const std::string& field) {
    CollisionPrimitive p;
    p.X_LG = toConfiguration(c.origin);
    geometry::Mesh mesh;
    switch (c.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c.geometry);
        p.kind = CollisionPrimitive::Kind::kBox;
        p.box_size = {b.dim.x, b.dim.y, b.dim.z};
        if ((p.box_size.array() <= 0).any()) fail(field + ".box", "sizes must be positive");
        p.fcl = std::make_shared<const fcl::Boxd>(p.box_size);
        mesh = geometry::boxMesh(p.box_size);
        break;
      }
      case urdf::Geometry::SPHERE: {
        p.kind = CollisionPrimitive::Kind::kSphere;
        p.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
        if (!(p.radius > 0)) fail(field + ".sphere", "radius must be positive");
        p.fcl = std::make_shared<const fcl::Sphered>(p.radius);
        mesh = detail::sphereMesh(p.radius);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
        p.kind = CollisionPrimitive::Kind::kCylinder;
        p.radius = cy.radius;
        p.length = cy.length;
        if (!(p.radius > 0 && p.length > 0)) fail(field + ".cylinder", "radius and length must be positive");
        p.fcl = std::make_shared<const fcl::Cylinderd>(p.radius, p.length);
        mesh = detail::cylinderMesh(p.radius, p.length);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& um = static_cast<const urdf::Mesh&>(*c.geometry);
        p.kind = CollisionPrimitive::Kind::kMesh;
        const fs::path path = resolveMesh(um.filename, field + ".mesh.filename");
        if (std::find(m_->mesh_files_.begin(), m_->mesh_files_.end(), path) == m_->mesh_files_.end())
          m_->mesh_files_.push_back(path);
        try {
          mesh = geometry::loadMesh(path, 1.0);
        } catch (const InputError& e) {
          fail(field + ".mesh.filename", e.message() + " (" + path.string() + ")");
        }
        for (auto& v : mesh.vertices) v = v.cwiseProduct(Eigen::Vector3d(um.scale.x, um.scale.y, um.scale.z));
        // Hull or triangles (mesh_collision.hpp); a flat mesh keeps its triangles, said once.
        auto g = meshCollisionGeometry(mesh, options_.mesh_collision);
        p.fcl = std::move(g.fcl);
        p.hull = std::move(g.hull);
        p.hull_deviation = g.hull_deviation;
        p.bound = std::move(g.bound);
        break;
      }
    }
    p.mesh = std::make_shared<const geometry::Mesh>(std::move(mesh));
    return p;
  }

  // A conservative bounding sphere of all of a link's collision geometry.
  static void boundLink(Link& link) {
    if (link.collision.empty()) return;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = -lo;
    for (const auto& p : link.collision)
      for (const auto& v : p.mesh->vertices) {
        const Eigen::Vector3d w = p.X_LG * v;
        lo = lo.cwiseMin(w);
        hi = hi.cwiseMax(w);
      }
    link.sphere_center = 0.5 * (lo + hi);
    double r = 0;
    for (const auto& p : link.collision) {
      // Exact extents of the primitives (the picture meshes are inscribed).
      double extent = 0;
      switch (p.kind) {
        case CollisionPrimitive::Kind::kBox:
          extent = 0.5 * p.box_size.norm();
          break;
        case CollisionPrimitive::Kind::kSphere:
          extent = p.radius;
          break;
        case CollisionPrimitive::Kind::kCylinder:
          extent = std::hypot(p.radius, 0.5 * p.length);
          break;
        case CollisionPrimitive::Kind::kMesh:
          for (const auto& v : p.mesh->vertices) r = std::max(r, (p.X_LG * v - link.sphere_center).norm());
          continue;
      }
      r = std::max(r, (p.X_LG.p - link.sphere_center).norm() + extent);
    }
    link.sphere_radius = r * (1 + 1e-9) + 1e-9;
  }

  // ---- arms: groups file and SRDF ----------------------------------------------------

  [[noreturn]] void failSrdf(const std::string& field, const std::string& what) const {
    throw InputError(options_.srdf.string(), field, what);
  }

  // Fails at `key` of the groups file's entry when it has one (else at the entry),
  // or at the SRDF group when the arm has no entry there.
  [[noreturn]] void failArm(const Reader* r, const std::string& srdf_group, const std::string& key,
                            const std::string& what) const {
    if (r && r->has(key)) (*r)[key].fail(what);
    if (r) r->fail(key + ": " + what);
    failSrdf("group '" + srdf_group + "'", what);
  }

  // An SRDF arm: a group of one chain. Without a groups-file entry naming it, it
  // must also carry an end effector (parent_group = the group, or no parent_group
  // and parent_link = the chain's tip), so that a torso or head chain is no arm.
  struct SrdfArm {
    const SrdfGroup* group = nullptr;
    const SrdfEndEffector* end_effector = nullptr;
  };

  std::optional<SrdfArm> srdfArm(const std::string& name) const {
    if (!srdf_) return std::nullopt;
    const SrdfGroup* g = srdf_->group(name);
    if (!g || g->chains.size() != 1) return std::nullopt;
    SrdfArm out{g, nullptr};
    for (const auto& e : srdf_->end_effectors)
      if (e.parent_group == name || (e.parent_group.empty() && e.parent_link == g->chains[0].second))
        out.end_effector = &e;
    return out;
  }

  // Arms in the groups file's order, then the SRDF's arms it does not name, in SRDF order.
  void readArms(const Reader* top) {
    if (top && (top->has("arms") || !srdf_)) {
      const Reader arms = (*top)["arms"];
      if (arms.size() == 0 && !srdf_) arms.fail("at least one arm is needed");
      for (std::size_t i = 0; i < arms.size(); ++i) {
        const Reader entry = arms[i];
        readArm(&entry);
      }
    }
    if (srdf_)
      for (const auto& g : srdf_->groups) {
        if (m_->armIndex(g.name) >= 0) continue;
        const auto sa = srdfArm(g.name);
        if (sa && sa->end_effector) addArm(nullptr, g.name, &*sa);
      }
  }

  void readArm(const Reader* r) {
    r->onlyKeys({"name", "base_link", "tip_link", "gripper", "home"});
    const std::string name = (*r)["name"].string();
    if (m_->armIndex(name) >= 0) (*r)["name"].fail("duplicate arm name '" + name + "'");
    const auto sa = srdfArm(name);
    if (!sa && srdf_ && !r->has("base_link"))
      r->fail("base_link: missing, and the SRDF has no chain group '" + name + "'");
    addArm(r, name, sa ? &*sa : nullptr);
  }

  // One arm from its groups-file entry `r` (may be null) and its SRDF group `sa`
  // (may be null): the SRDF gives the chain, the entry may move the tip down to the
  // tool frame (fixed joints only below the SRDF's tip), and adds gripper and home.
  void addArm(const Reader* r, const std::string& name, const SrdfArm* sa) {
    Arm arm;
    arm.name = name;
    const std::string srdf_group = sa ? sa->group->name : "";
    auto srdfLink = [&](const std::string& link, const char* what) {
      const int l = m_->linkIndex(link);
      if (l < 0)
        failSrdf("group '" + srdf_group + "'.chain", std::string(what) + ": no link '" + link + "' in " + file_);
      return l;
    };
    if (sa) {
      arm.srdf_group = srdf_group;
      if (sa->end_effector) arm.end_effector = sa->end_effector->name;
      arm.base_link = srdfLink(sa->group->chains[0].first, "base_link");
      if (r && r->has("base_link") && linkOf((*r)["base_link"]) != arm.base_link)
        (*r)["base_link"].fail("differs from the SRDF group '" + srdf_group + "', whose chain starts at '" +
                               sa->group->chains[0].first + "'");
    } else {
      arm.base_link = linkOf((*r)["base_link"]);
    }
    arm.tip_link = r && r->has("tip_link") ? linkOf((*r)["tip_link"])
                   : sa                    ? srdfLink(sa->group->chains[0].second, "tip_link")
                                           : linkOf((*r)["tip_link"]);
    const std::vector<int> path = chainPath(r, srdf_group, arm);
    if (sa && r && r->has("tip_link")) {
      // The SRDF's tip must lie on the path, with only fixed joints below it.
      const int srdf_tip = srdfLink(sa->group->chains[0].second, "tip_link");
      bool below = srdf_tip == arm.base_link;
      for (int j : path) {
        if (below && m_->joints_[j].type != JointType::kFixed)
          (*r)["tip_link"].fail("joint '" + m_->joints_[j].name + "' lies between the SRDF group's tip '" +
                                m_->links_[srdf_tip].name + "' and this tip: the SRDF chain would not be the arm");
        if (m_->joints_[j].child == srdf_tip) below = true;
      }
      if (!below) (*r)["tip_link"].fail("is not at or below the SRDF group's tip '" + m_->links_[srdf_tip].name + "'");
    }
    buildChain(r, srdf_group, path, arm);
    if (r && r->has("gripper")) readGripper((*r)["gripper"], arm);
    readHome(r, srdf_group, arm);
    m_->arms_.push_back(std::move(arm));
  }

  void readExplicitAllowed(const Reader& acl) {
    for (std::size_t i = 0; i < acl.size(); ++i) {
      const Reader e = acl[i];
      e.onlyKeys({"links", "reason"});
      const Reader ls = e["links"];
      if (ls.size() != 2) ls.fail("expected two link names");
      const int a = linkOf(ls[0]), b = linkOf(ls[1]);
      if (a == b) ls.fail("the two links must differ");
      explicit_allowed_.push_back({std::min(a, b), std::max(a, b), e.stringOr("reason", "groups file")});
    }
  }

  int linkOf(const Reader& r) const {
    const std::string name = r.string();
    const int l = m_->linkIndex(name);
    if (l < 0) r.fail("no link '" + name + "' in " + file_);
    return l;
  }

  // The joints from base_link down to tip_link, base first. The base must be
  // rigidly attached to the root — through fixed joints and held joints (which are
  // fixed at their value by now) — so its pose does not depend on any variable
  // (IK targets are expressed in it).
  std::vector<int> chainPath(const Reader* r, const std::string& srdf_group, const Arm& arm) const {
    std::vector<int> path;
    int l = arm.tip_link;
    while (l != arm.base_link) {
      const int j = m_->links_[l].parent_joint;
      if (j < 0)
        failArm(r, srdf_group, "tip_link",
                "link '" + m_->links_[arm.tip_link].name + "' is not below base_link '" +
                    m_->links_[arm.base_link].name + "'");
      path.push_back(j);
      l = m_->joints_[j].parent;
    }
    std::reverse(path.begin(), path.end());
    for (int b = arm.base_link; m_->links_[b].parent_joint >= 0; b = m_->joints_[m_->links_[b].parent_joint].parent)
      if (m_->joints_[m_->links_[b].parent_joint].type != JointType::kFixed)
        failArm(r, srdf_group, "base_link",
                "must be attached to the root link through fixed or held joints only (joint '" +
                    m_->joints_[m_->links_[b].parent_joint].name +
                    "' moves it; hold it at a value with the groups file's held_joints)");
    return path;
  }

  // The kinematic chain of the path's actuated joints (fixed joints folded into
  // the next one's X_prev), the arm's variables and the links its joints move.
  void buildChain(const Reader* r, const std::string& srdf_group, const std::vector<int>& path, Arm& arm) const {
    std::vector<ChainJoint> chain;
    Frame pending;  // fixed transforms since the last actuated joint
    for (int j : path) {
      const Joint& J = m_->joints_[j];
      pending = pending * Frame(J.X_PJ);
      if (J.type == JointType::kFixed) continue;
      if (J.mimic >= 0)
        failArm(r, srdf_group, "tip_link", "the chain contains mimic joint '" + J.name + "' (unsupported)");
      ChainJoint c;
      c.name = J.name;
      c.type = J.type == JointType::kPrismatic ? ChainJointType::kPrismatic : ChainJointType::kRevolute;
      c.X_prev = pending;
      c.axis = J.axis;
      c.continuous = J.type == JointType::kContinuous;
      c.lower = J.lower;
      c.upper = J.upper;
      chain.push_back(c);
      arm.variables.push_back(J.variable);
      pending = Frame();
    }
    if (chain.empty()) failArm(r, srdf_group, "tip_link", "no actuated joint between base_link and tip_link");
    if (int(chain.size()) > kMaxArmDof)
      failArm(r, srdf_group, "tip_link",
              "the chain has " + std::to_string(chain.size()) + " actuated joints; at most " +
                  std::to_string(kMaxArmDof) + " are supported");
    arm.chain = KinematicChain(std::move(chain), pending);
    // Links moved by the chain: the subtree below its first actuated joint.
    const auto first =
        std::find_if(path.begin(), path.end(), [&](int j) { return m_->joints_[j].type != JointType::kFixed; });
    collectSubtree(m_->joints_[*first].child, arm.moved_links);
  }

  void readGripper(const Reader& g, Arm& arm) const {
    g.onlyKeys({"joint", "joint_per_opening", "touch_links"});
    const std::string jn = g["joint"].string();
    const int j = m_->jointIndex(jn);
    if (j < 0) g["joint"].fail("no joint '" + jn + "' in " + file_);
    if (m_->joints_[j].variable < 0) g["joint"].fail("joint '" + jn + "' is fixed or a mimic joint");
    if (std::find(arm.variables.begin(), arm.variables.end(), m_->joints_[j].variable) != arm.variables.end())
      g["joint"].fail("joint '" + jn + "' belongs to the arm chain");
    arm.gripper_variable = m_->joints_[j].variable;
    arm.joint_per_opening = g.has("joint_per_opening") ? g["joint_per_opening"].positive() : 0.5;
    arm.max_opening = m_->joints_[j].upper / arm.joint_per_opening;
    if (g.has("touch_links")) {
      const Reader t = g["touch_links"];
      for (std::size_t i = 0; i < t.size(); ++i) arm.touch_links.push_back(linkOf(t[i]));
    }
  }

  // Why `home` is outside the chain's limits: every joint out of them, with its value
  // and its limits (which may be the soft ones, docs/robot.md "Joint limits"); empty
  // when within.
  static std::string outsideLimits(const Arm& arm) {
    std::string why;
    const double tol = 1e-9;
    for (int i = 0; i < arm.chain.dof(); ++i) {
      const double v = arm.home[i], lo = arm.chain.lower()[i], hi = arm.chain.upper()[i];
      if (v >= lo - tol && v <= hi + tol) continue;
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s%s = %.6g is outside its limits [%.6g, %.6g]", why.empty() ? "" : "; ",
                    arm.chain.joint(i).name.c_str(), v, lo, hi);
      why += buf;
    }
    return why.empty() ? why : why + " (joint_limits: soft takes the URDF's safety_controller limits)";
  }

  // The groups file's `home`, else the SRDF's group_state "home" of the arm's
  // group, else mid-range.
  void readHome(const Reader* r, const std::string& srdf_group, Arm& arm) const {
    if (r && r->has("home")) {
      const Reader h = (*r)["home"];
      if (int(h.size()) != arm.chain.dof())
        h.fail("expected " + std::to_string(arm.chain.dof()) + " joint values (the chain's joints, base to tip)");
      for (int i = 0; i < arm.chain.dof(); ++i) arm.home[i] = h[std::size_t(i)].number();
      if (!arm.chain.withinLimits(arm.home)) h.fail(outsideLimits(arm));
      return;
    }
    arm.home = arm.chain.middle();
    if (!srdf_) return;
    // The named state (LoadOptions::home_state): of the arm's own group, else of any
    // group whose state gives every chain joint a value (a state of "arms" holds both).
    const std::string& wanted = options_.home_state;
    auto value = [](const SrdfGroupState& gs, const std::string& joint) {
      return std::find_if(gs.joints.begin(), gs.joints.end(), [&](const auto& p) { return p.first == joint; });
    };
    auto covers = [&](const SrdfGroupState& gs) {
      for (int i = 0; i < arm.chain.dof(); ++i)
        if (value(gs, arm.chain.joint(i).name) == gs.joints.end()) return false;
      return true;
    };
    const SrdfGroupState* state = nullptr;
    std::vector<std::string> names;  // the states that give some chain joint a value
    for (const auto& gs : srdf_->group_states) {
      bool touches = gs.group == srdf_group && !srdf_group.empty();
      for (int i = 0; i < arm.chain.dof() && !touches; ++i) touches = value(gs, arm.chain.joint(i).name) != gs.joints.end();
      if (!touches) continue;
      if (std::find(names.begin(), names.end(), gs.name) == names.end()) names.push_back(gs.name);
      if (gs.name != wanted || state) continue;
      if (gs.group == srdf_group && !srdf_group.empty()) {
        state = &gs;  // the arm's own group: every chain joint must be there
        for (int i = 0; i < arm.chain.dof(); ++i)
          if (value(gs, arm.chain.joint(i).name) == gs.joints.end())
            failSrdf("group_state '" + wanted + "' of group '" + gs.group + "'",
                     "no value for chain joint '" + arm.chain.joint(i).name + "'");
      } else if (covers(gs)) {
        state = &gs;
      }
    }
    if (!state) {
      // A state the user named must exist; the default "home" may be absent when the
      // SRDF names no state for this arm at all (mid-range then).
      if (names.empty() && wanted == "home") return;
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      failSrdf("group_state",
               "no state '" + wanted + "' with a value for every joint of arm '" + arm.name + "'" +
                   (names.empty() ? std::string(" (it names none for this arm)") : "; it has: " + list) +
                   " (choose one with home_state: in the robot file, or give home in the groups file)");
    }
    for (int i = 0; i < arm.chain.dof(); ++i) arm.home[i] = value(*state, arm.chain.joint(i).name)->second;
    if (!arm.chain.withinLimits(arm.home))
      failSrdf("group_state '" + wanted + "' of group '" + state->group + "'", outsideLimits(arm));
  }

  void collectSubtree(int link, std::vector<int>& out) const {
    out.push_back(link);
    for (std::size_t j = 0; j < m_->joints_.size(); ++j)
      if (m_->joints_[j].parent == link) collectSubtree(m_->joints_[j].child, out);
  }

  // ---- allowed collisions (docs/robot.md) ------------------------------------------

  // With an SRDF its disable_collisions are the list (as in MoveIt); without one
  // the list is derived (allowed_collisions.hpp). The groups file's pairs are added
  // either way, first, so their reasons are kept.
  void buildAllowedCollisions() {
    auto allow = [&](int a, int b, const std::string& reason) {
      if (a == b) return;
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      if (m_->allowed_set_.insert(key).second) m_->allowed_.push_back({key.first, key.second, reason});
    };
    for (const auto& e : explicit_allowed_) allow(e.a, e.b, e.reason);
    if (srdf_) {
      for (std::size_t i = 0; i < srdf_->disabled_collisions.size(); ++i) {
        const auto& d = srdf_->disabled_collisions[i];
        const std::string field = "disable_collisions[" + std::to_string(i) + "]";
        const int a = m_->linkIndex(d.link1), b = m_->linkIndex(d.link2);
        if (a < 0) failSrdf(field + ".link1", "no link '" + d.link1 + "' in " + file_);
        if (b < 0) failSrdf(field + ".link2", "no link '" + d.link2 + "' in " + file_);
        allow(a, b, d.reason.empty() ? "SRDF" : d.reason);
      }
    } else {
      for (const auto& e : deriveAllowedCollisions(*m_, options_.acl)) allow(e.a, e.b, e.reason);
    }
    const int n = int(m_->links_.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (m_->links_[a].hasCollision() && m_->links_[b].hasCollision() && !m_->allowed_set_.count({a, b}))
          m_->self_pairs_.push_back({a, b});
  }

  // Every pair colliding at home in one error, so a robot is fixed in one round.
  void checkHome() const {
    const auto hits = selfCollisionsAt(*m_, m_->defaultVariables());
    if (hits.empty()) return;
    std::string list;
    for (const auto& [a, b] : hits)
      list += (list.empty() ? "" : ", ") + m_->links_[a].name + " / " + m_->links_[b].name;
    const std::string where = !m_->srdf_file_.empty()     ? m_->srdf_file_.string()
                              : !m_->groups_file_.empty() ? m_->groups_file_.string()
                                                          : file_;
    throw InputError(where, "home",
                     std::to_string(hits.size()) + " link pair" + (hits.size() == 1 ? "" : "s") +
                         " collide at the home configuration: " + list +
                         ". Allow them (the groups file's allowed_collisions, the SRDF's disable_collisions, "
                         "or an SRDF from `regrip robot setup`) or change the home");
  }

  std::string file_;
  LoadOptions options_;
  std::unique_ptr<RobotModel> m_;
  std::map<std::size_t, std::string> mimic_names_;
  std::vector<AllowedCollision> explicit_allowed_;
  struct SoftLimits {
    std::optional<double> lower, upper;
  };
  std::map<std::string, SoftLimits> soft_;  ///< <safety_controller> attributes present, by joint
  std::optional<Srdf> srdf_;
};

std::shared_ptr<const RobotModel> RobotModel::load(const fs::path& urdf, const fs::path& groups,
                                                   const LoadOptions& options) {
  return ModelBuilder(urdf, options).build(groups);
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return int(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return int(i);
  return -1;
}

int RobotModel::armIndex(const std::string& name) const {
  for (std::size_t i = 0; i < arms_.size(); ++i)
    if (arms_[i].name == name) return int(i);
  return -1;
}

bool RobotModel::isAllowed(int a, int b) const { return allowed_set_.count({std::min(a, b), std::max(a, b)}) > 0; }

Eigen::VectorXd RobotModel::defaultVariables() const {
  Eigen::VectorXd q(variableCount());
  for (int v = 0; v < variableCount(); ++v) {
    const Joint& J = variableJoint(v);
    q[v] = std::min(std::max(0.0, J.lower), J.upper);
  }
  for (const auto& arm : arms_)
    for (std::size_t i = 0; i < arm.variables.size(); ++i) q[arm.variables[i]] = arm.home[int(i)];
  return q;
}

std::vector<int> gripperLinks(const RobotModel& model, int arm_index) {
  const Arm& arm = model.arm(arm_index);
  if (arm.chain.dof() == 0) return {};
  const int last = model.jointIndex(arm.chain.joint(arm.chain.dof() - 1).name);
  if (last < 0) return {};
  std::vector<char> in(model.links().size(), 0);
  in[std::size_t(model.joints()[last].child)] = 1;
  // jointOrder() puts every parent link before its children: one pass marks the subtree.
  for (int j : model.jointOrder()) {
    const auto& J = model.joints()[j];
    if (in[std::size_t(J.parent)]) in[std::size_t(J.child)] = 1;
  }
  std::vector<int> out;
  for (int l = 0; l < int(model.links().size()); ++l)
    if (in[std::size_t(l)] && model.links()[l].hasCollision()) out.push_back(l);
  return out;
}

Configuration RobotModel::linkPose(const Eigen::VectorXd& q, int link) const {
  Workspace ws(*this);
  ws.q = q;
  updateKinematics(*this, Configuration::identity(), ws);
  return ws.X_WL.at(link).configuration();
}

void addDescription(Fnv1a& h, const RobotModel& model) {
  h.addFile(model.urdfFile());
  for (const auto& m : model.meshFiles()) h.addFile(m);
  h.addFile(model.groupsFile());
  // Absent before SRDF support, so stores of a robot without one keep their zone inputs hash.
  if (!model.srdfFile().empty()) h.addFile(model.srdfFile());
  if (!model.jointLimitsFile().empty()) h.addFile(model.jointLimitsFile());
}

std::string descriptionHash(const RobotModel& model) {
  Fnv1a h;
  addDescription(h, model);
  return h.hex();
}

}  // namespace regrip::robot
