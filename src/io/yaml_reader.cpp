#include "regrip/io/yaml_reader.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>

namespace regrip::io {

Reader Reader::loadFile(const std::string& file) {
  if (!std::filesystem::exists(file)) throw InputError(file, "", "file not found");
  try {
    YAML::Node n = YAML::LoadFile(file);
    if (!n.IsMap()) throw InputError(file, "", "expected a YAML mapping at the top level");
    return Reader(n, file, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, "",
                     "malformed YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                         std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

Reader Reader::operator[](const std::string& key) const {
  expectMap();
  YAML::Node c = node_[key];
  if (!c.IsDefined() || c.IsNull()) throw InputError(file_, child(key), "missing");
  return Reader(c, file_, child(key));
}

Reader Reader::operator[](std::size_t i) const {
  expectSequence();
  if (i >= node_.size()) fail("index out of range");
  return Reader(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::size_t Reader::size() const {
  expectSequence();
  return node_.size();
}

void Reader::expectMap() const {
  if (!node_.IsMap()) fail("expected a mapping");
}

void Reader::expectSequence() const {
  if (!node_.IsSequence()) fail("expected a list");
}

void Reader::onlyKeys(std::initializer_list<const char*> allowed) const {
  expectMap();
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || k == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) throw InputError(file_, child(k), "unknown key (allowed here: " + list + ")");
  }
}

double Reader::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.as<std::string>() + "'");
  }
  if (!std::isfinite(v)) fail("must be a finite number (got " + node_.as<std::string>() + ")");
  return v;
}

double Reader::positive() const {
  const double v = number();
  if (!(v > 0)) fail("must be positive");
  return v;
}

int Reader::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected an integer");
  return int(v);
}

bool Reader::boolean() const {
  // YAML 1.2's core schema: true / false (any case), nothing else.
  if (node_.IsScalar()) {
    std::string v = node_.as<std::string>();
    for (char& c : v) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (v == "true") return true;
    if (v == "false") return false;
  }
  fail("expected true or false");
}

std::string Reader::string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.as<std::string>();
}

Eigen::Vector3d Reader::vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers");
  return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
}

Eigen::Vector2d Reader::vec2() const {
  if (!node_.IsSequence() || node_.size() != 2) fail("expected a list of 2 numbers");
  return {(*this)[0].number(), (*this)[1].number()};
}

Configuration Reader::pose() const {
  onlyKeys({"p", "q", "rpy"});
  Configuration X;
  if (has("p")) X.p = (*this)["p"].vec3();
  if (has("q") && has("rpy")) fail("give either q or rpy, not both");
  if (has("q")) {
    const Reader r = (*this)["q"];
    if (!r.node().IsSequence() || r.node().size() != 4) r.fail("expected [w, x, y, z]");
    const Eigen::Quaterniond q(r[0].number(), r[1].number(), r[2].number(), r[3].number());
    if (std::abs(q.norm() - 1.0) > 1e-3)
      r.fail("quaternion [w, x, y, z] must have unit norm (norm is " + std::to_string(q.norm()) + ")");
    X.q = q.normalized();
  } else if (has("rpy")) {
    const Eigen::Vector3d rpy = (*this)["rpy"].vec3();
    X.q = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
  }
  return X;
}

}  // namespace regrip::io
