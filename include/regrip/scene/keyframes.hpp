#pragma once
// Building keyframe chains by hand: the operator's way of showing the planner a
// narrow passage (paper section III-A, human-assisted roadmap construction).
// Rotations are applied in the world frame about a pivot; a rotation whose pivot
// is not the object's origin is split into small steps, so the straight
// interpolation between keyframes (which moves the origin on a chord) stays
// within `max_step_rad` of the true arc.
#include <filesystem>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"

namespace regrip::scene {

struct KeyframeChain {
  std::string name;
  std::vector<Configuration> frames;
};

class ChainBuilder {
 public:
  ChainBuilder(std::string name, const Configuration& start, double max_step_rad = 0.0873 /* 5 deg */);
  const Configuration& current() const { return chain_.frames.back(); }
  ChainBuilder& moveTo(const Eigen::Vector3d& p);
  ChainBuilder& translate(const Eigen::Vector3d& d);
  /// Rotation by `angle` [rad] about the world-frame `axis` through `pivot`.
  ChainBuilder& rotateAbout(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& pivot);
  /// Rotation about the world-frame axis through the object's origin (one keyframe
  /// per quarter turn at most, so slerp never takes the other way round).
  ChainBuilder& rotate(const Eigen::Vector3d& axis, double angle);
  /// Spin about the object's own local axis through its origin.
  ChainBuilder& spin(const Eigen::Vector3d& local_axis, double angle);
  ChainBuilder& append(const Configuration& X);
  /// Appends the frames of `other` in reverse order (its last frame first).
  ChainBuilder& appendReversed(const KeyframeChain& other);
  KeyframeChain build() const { return chain_; }

 private:
  KeyframeChain chain_;
  double max_step_;
};

}  // namespace regrip::scene

namespace regrip::scene {

/// Reads a queries file (format regrip-queries/1, docs/formats.md): named chains of
/// keyframes; Algorithm 1 runs on each consecutive pair.
/// @throws InputError naming the file and field.
std::vector<KeyframeChain> loadQueries(const std::filesystem::path& file);
/// Writes chains as a queries file, atomically.
void writeQueries(const std::filesystem::path& file, const std::vector<KeyframeChain>& chains,
                  const std::string& header_comment = "");

}  // namespace regrip::scene
