// SRDF reading and writing with tinyxml2 (docs/robot.md, "SRDF").
#include "regrip/robot/srdf.hpp"

#include <tinyxml2.h>

#include <array>
#include <charconv>
#include <fstream>
#include <string>

#include "regrip/core/error.hpp"

namespace regrip::robot {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

const SrdfGroup* Srdf::group(const std::string& name) const {
  for (const auto& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

namespace {

class SrdfReader {
 public:
  explicit SrdfReader(const fs::path& file) : file_(file.string()) {}

  Srdf read() {
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLError err = doc.LoadFile(file_.c_str());
    if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
      throw InputError(file_, "", "file not found or unreadable");
    if (err != tinyxml2::XML_SUCCESS) throw InputError(file_, "robot", std::string("not valid XML: ") + doc.ErrorStr());
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "robot") throw InputError(file_, "robot", "the root must be <robot>");
    Srdf s;
    s.file = file_;
    s.robot = required(root, "name", "robot");
    for (const XMLElement* g = root->FirstChildElement("group"); g; g = g->NextSiblingElement("group"))
      s.groups.push_back(group(g));
    for (const XMLElement* e = root->FirstChildElement("end_effector"); e; e = e->NextSiblingElement("end_effector")) {
      SrdfEndEffector ee;
      ee.name = required(e, "name", "end_effector");
      const std::string field = "end_effector '" + ee.name + "'";
      ee.parent_link = required(e, "parent_link", field);
      ee.group = required(e, "group", field);
      if (const char* pg = e->Attribute("parent_group")) ee.parent_group = pg;
      s.end_effectors.push_back(ee);
    }
    for (const XMLElement* e = root->FirstChildElement("group_state"); e; e = e->NextSiblingElement("group_state")) {
      SrdfGroupState gs;
      gs.name = required(e, "name", "group_state");
      const std::string field = "group_state '" + gs.name + "'";
      gs.group = required(e, "group", field);
      for (const XMLElement* j = e->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
        const std::string name = required(j, "name", field + ".joint");
        double value = 0;
        if (j->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS)
          throw InputError(file_, field + ".joint '" + name + "'.value", "missing or not a number");
        gs.joints.emplace_back(name, value);
      }
      s.group_states.push_back(gs);
    }
    for (const XMLElement* e = root->FirstChildElement("disable_collisions"); e;
         e = e->NextSiblingElement("disable_collisions")) {
      SrdfDisabledCollision d;
      d.link1 = required(e, "link1", "disable_collisions");
      d.link2 = required(e, "link2", "disable_collisions");
      if (const char* r = e->Attribute("reason")) d.reason = r;
      s.disabled_collisions.push_back(d);
    }
    return s;
  }

 private:
  std::string required(const XMLElement* e, const char* attribute, const std::string& field) const {
    const char* v = e->Attribute(attribute);
    if (!v || !*v)
      throw InputError(file_, field, std::string("<") + e->Name() + "> needs attribute '" + attribute + "'");
    return v;
  }

  SrdfGroup group(const XMLElement* g) const {
    SrdfGroup out;
    out.name = required(g, "name", "group");
    const std::string field = "group '" + out.name + "'";
    for (const XMLElement* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "chain")
        out.chains.emplace_back(required(c, "base_link", field + ".chain"), required(c, "tip_link", field + ".chain"));
      else if (tag == "joint")
        out.joints.push_back(required(c, "name", field + ".joint"));
      else if (tag == "link")
        out.links.push_back(required(c, "name", field + ".link"));
      else if (tag == "group")
        out.subgroups.push_back(required(c, "name", field + ".group"));
    }
    return out;
  }

  std::string file_;
};

}  // namespace

Srdf readSrdf(const fs::path& file) { return SrdfReader(file).read(); }

std::string srdfText(const Srdf& s) {
  tinyxml2::XMLPrinter p;
  p.PushHeader(false, true);
  p.PushComment(
      " Written by regrip robot setup (docs/robot.md, \"SRDF\"). Review the disabled pairs: a 'Never' pair was "
      "only never seen colliding in the sampled configurations. ");
  p.OpenElement("robot");
  p.PushAttribute("name", s.robot.c_str());
  for (const auto& g : s.groups) {
    p.OpenElement("group");
    p.PushAttribute("name", g.name.c_str());
    for (const auto& [base, tip] : g.chains) {
      p.OpenElement("chain");
      p.PushAttribute("base_link", base.c_str());
      p.PushAttribute("tip_link", tip.c_str());
      p.CloseElement();
    }
    for (const auto& [tag, names] : {std::pair{"joint", &g.joints}, {"link", &g.links}, {"group", &g.subgroups}})
      for (const auto& n : *names) {
        p.OpenElement(tag);
        p.PushAttribute("name", n.c_str());
        p.CloseElement();
      }
    p.CloseElement();
  }
  for (const auto& gs : s.group_states) {
    p.OpenElement("group_state");
    p.PushAttribute("name", gs.name.c_str());
    p.PushAttribute("group", gs.group.c_str());
    for (const auto& [name, value] : gs.joints) {
      p.OpenElement("joint");
      p.PushAttribute("name", name.c_str());
      // Shortest text that reads back to the same double (not printf's %.17g).
      std::array<char, 32> buf{};
      const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), value).ptr;
      p.PushAttribute("value", std::string(buf.data(), end).c_str());
      p.CloseElement();
    }
    p.CloseElement();
  }
  for (const auto& e : s.end_effectors) {
    p.OpenElement("end_effector");
    p.PushAttribute("name", e.name.c_str());
    p.PushAttribute("parent_link", e.parent_link.c_str());
    p.PushAttribute("group", e.group.c_str());
    if (!e.parent_group.empty()) p.PushAttribute("parent_group", e.parent_group.c_str());
    p.CloseElement();
  }
  for (const auto& d : s.disabled_collisions) {
    p.OpenElement("disable_collisions");
    p.PushAttribute("link1", d.link1.c_str());
    p.PushAttribute("link2", d.link2.c_str());
    p.PushAttribute("reason", d.reason.c_str());
    p.CloseElement();
  }
  p.CloseElement();
  return p.CStr();
}

void writeSrdf(const Srdf& srdf, const fs::path& file) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string(), "", "cannot be written");
  out << srdfText(srdf);
  if (!out) throw InputError(file.string(), "", "cannot be written");
}

}  // namespace regrip::robot
