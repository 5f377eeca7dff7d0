#pragma once
// The Semantic Robot Description Format (SRDF) as MoveIt writes it: planning
// groups (chains by base and tip link), end effectors, named group states and the
// link pairs whose collision checking is disabled (docs/robot.md, "SRDF"). Only
// the elements regrip uses are kept; the others (virtual_joint, passive_joint,
// link_sphere_approximation, ...) are read past. Parsed with tinyxml2.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace regrip::robot {

struct SrdfGroup {
  std::string name;
  /// <chain base_link tip_link/> elements, in file order.
  std::vector<std::pair<std::string, std::string>> chains;
  std::vector<std::string> joints, links, subgroups;  ///< <joint name>, <link name>, <group name>
};

struct SrdfEndEffector {
  std::string name, parent_link, group;
  std::string parent_group;  ///< empty when the attribute is absent
};

struct SrdfGroupState {
  std::string name, group;
  std::vector<std::pair<std::string, double>> joints;  ///< <joint name value>, in file order
};

struct SrdfDisabledCollision {
  std::string link1, link2;
  std::string reason;  ///< "Adjacent", "Default", "Always", "Never", "User", or anything
};

struct Srdf {
  std::filesystem::path file;  ///< where it was read from (empty when built in code)
  std::string robot;           ///< <robot name>
  std::vector<SrdfGroup> groups;
  std::vector<SrdfEndEffector> end_effectors;
  std::vector<SrdfGroupState> group_states;
  std::vector<SrdfDisabledCollision> disabled_collisions;

  const SrdfGroup* group(const std::string& name) const;  ///< nullptr when unknown
};

/// Reads an SRDF file.
/// @throws InputError(file, field, ...) for unreadable or malformed XML, a root that
/// is not <robot name=...>, or an element missing a required attribute (field: the
/// element's path, e.g. "group 'left_arm'.chain").
Srdf readSrdf(const std::filesystem::path& file);

/// The SRDF as XML text (what writeSrdf writes), readable by readSrdf and MoveIt.
std::string srdfText(const Srdf& srdf);

/// Writes srdfText(srdf) to `file`. @throws InputError when the file cannot be written.
void writeSrdf(const Srdf& srdf, const std::filesystem::path& file);

}  // namespace regrip::robot
