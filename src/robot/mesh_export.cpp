#include "regrip/robot/mesh_export.hpp"

#include <fstream>
#include <regex>
#include <sstream>

#include "regrip/core/error.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::robot {

namespace fs = std::filesystem;

namespace {

geometry::Mesh tessellate(const CollisionPrimitive& p, const geometry::TessellationParams& t) {
  switch (p.kind) {
    case CollisionPrimitive::Kind::kBox:
      return geometry::tessellatedBox(p.box_size, t);
    case CollisionPrimitive::Kind::kSphere:
      return geometry::tessellatedSphere(p.radius, t);
    case CollisionPrimitive::Kind::kCylinder:
      return geometry::tessellatedCylinder(p.radius, p.length, t);
    case CollisionPrimitive::Kind::kMesh:
      break;
  }
  return *p.mesh;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "file not found or unreadable");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

MeshTwinResult writeMeshTwin(const fs::path& urdf, const fs::path& out_dir, const MeshTwinParams& params) {
  params.tessellation.validate();
  LoadOptions load;
  load.acl.always_samples = 0;  // only the geometry is needed
  load.acl.default_state = false;
  load.check_home = false;
  const auto model = RobotModel::load(urdf, {}, load);
  fs::create_directories(out_dir / "urdf");
  fs::create_directories(out_dir / "meshes");
  MeshTwinResult result;
  result.urdf = out_dir / "urdf" / (model->name() + ".urdf");
  std::string text = readText(urdf);
  for (const auto& link : model->links()) {
    if (!link.hasCollision()) continue;
    geometry::Mesh merged;
    for (const auto& p : link.collision) merged.append(tessellate(p, params.tessellation), p.X_LG);
    const fs::path file = out_dir / "meshes" / (link.name + ".stl");
    geometry::writeStl(file, merged, "regrip mesh twin: " + model->name() + " " + link.name);
    result.meshes.push_back({link.name, file, merged.triangleCount()});
    result.triangles += merged.triangleCount();
    // This link's element: its <collision> blocks become one naming the mesh. URDF links do
    // not nest, so the element is the text from <link name="..."> to the next </link>.
    const std::regex open("<link\\s+name\\s*=\\s*\"" + link.name + "\"\\s*>");
    std::smatch m;
    if (!std::regex_search(text, m, open))
      throw InputError(urdf.string(), "link '" + link.name + "'", "cannot find its <link> element in the text");
    const std::size_t begin = std::size_t(m.position(0) + m.length(0));
    const std::size_t end = text.find("</link>", begin);
    std::string body = text.substr(begin, end - begin);
    const std::string uri = params.package.empty() ? "../meshes/" + link.name + ".stl"
                                                   : "package://" + params.package + "/meshes/" + link.name + ".stl";
    const std::string element = "<collision><geometry><mesh filename=\"" + uri + "\"/></geometry></collision>";
    const std::regex collision("<collision[\\s\\S]*?</collision>\\s*");
    bool first = true;
    std::string rewritten;
    std::sregex_iterator it(body.begin(), body.end(), collision), last;
    std::size_t pos = 0;
    for (; it != last; ++it) {
      rewritten += body.substr(pos, std::size_t(it->position(0)) - pos);
      if (first) rewritten += element + "\n  ";
      first = false;
      pos = std::size_t(it->position(0) + it->length(0));
    }
    rewritten += body.substr(pos);
    text.replace(begin, end - begin, rewritten);
  }
  // Say what the file is, after the XML declaration.
  std::ostringstream note;
  note << "\n<!-- The mesh twin of " << urdf.filename().string()
       << ", written by `regrip robot export-meshes` (robot/mesh_export.hpp): its collision primitives as "
       << (params.tessellation.fit == geometry::Fit::kCircumscribed ? "circumscribed" : "inscribed")
       << " STL meshes, chord tolerance " << params.tessellation.chord_tolerance * 1e3 << " mm, flat edges at most "
       << params.tessellation.max_edge * 1e3 << " mm, " << result.triangles
       << " triangles in all. Links, frames and joints are the original's. -->";
  const std::size_t decl = text.rfind("?>", text.find("<robot"));
  text.insert(decl == std::string::npos ? 0 : decl + 2, note.str());
  writeText(result.urdf, text);
  if (!params.groups.empty()) {
    fs::create_directories(out_dir / "config");
    fs::copy_file(params.groups, out_dir / "config" / "groups.yaml", fs::copy_options::overwrite_existing);
  }
  return result;
}

}  // namespace regrip::robot
