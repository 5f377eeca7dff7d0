#pragma once
// Strict YAML reading: every value read through a Reader carries the file and a
// field path ("problems[2].start.q"), unknown keys are errors, numbers must be
// finite. The one YAML reader of every layer that reads what people write (scene,
// robot, grasps; docs/architecture.md, docs/formats.md).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>

#include "regrip/core/configuration.hpp"
#include "regrip/core/error.hpp"

namespace regrip::io {

class Reader {
 public:
  Reader(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  /// Parses a whole file. @throws InputError when missing or malformed.
  static Reader loadFile(const std::string& file);

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_, path_, what); }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }
  Reader operator[](const std::string& key) const;  ///< @throws when missing
  Reader operator[](std::size_t i) const;
  std::size_t size() const;

  void expectMap() const;
  void expectSequence() const;
  /// @throws InputError on a key not in `allowed`.
  void onlyKeys(std::initializer_list<const char*> allowed) const;

  double number() const;  ///< finite
  double positive() const;
  int integer() const;
  std::string string() const;
  bool boolean() const;  ///< true or false
  Eigen::Vector3d vec3() const;
  Eigen::Vector2d vec2() const;
  /// {p: [x, y, z], q: [w, x, y, z]} or {p: ..., rpy: [roll, pitch, yaw]} (radians,
  /// URDF's convention). q must have unit norm within 1e-3; it is then normalized.
  Configuration pose() const;

  double numberOr(const std::string& key, double fallback) const { return has(key) ? (*this)[key].number() : fallback; }
  std::string stringOr(const std::string& key, const std::string& fallback) const {
    return has(key) ? (*this)[key].string() : fallback;
  }

 private:
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace regrip::io
