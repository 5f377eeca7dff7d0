#pragma once
// Random valid configurations of the movable object, for automatic roadmap growth
// (`regrip roadmap build --random N`): OMPL's valid-state samplers on the object's
// SE(3) space (roadmap/ompl_adapter.hpp), checked against the fixed object.
// Their random choices come from OMPL's process-wide generator: seed it once with
// roadmap::seedOmpl before making a sampler (roadmap/grow_session.hpp, "Seeding").
#include <memory>
#include <optional>
#include <string>

#include "regrip/collision/world.hpp"
#include "regrip/core/configuration.hpp"

namespace regrip::roadmap {

enum class SamplerKind {
  kUniform,   ///< uniform in the workspace bounds and SO(3), rejected when invalid
  kGaussian,  ///< pairs at a Gaussian distance, one valid and one not: samples next to obstacles
  kBridge,    ///< the middle of an invalid pair that is valid: samples in narrow passages
};
const char* toString(SamplerKind kind);
/// "uniform", "gaussian" or "bridge". @throws InputError naming `field` for another name.
SamplerKind samplerKindFromName(const std::string& name, const std::string& field = "sampler");

/// Draws valid configurations of `world`'s movable object. Gaussian and bridge
/// draw the second state of a pair at a Gaussian offset with standard deviations
/// 0.18 L in position (0.0091 m on the ring-and-card puzzle, L = 0.05: a few tube
/// radii, so samples land next to the card) and 0.00091 rad in rotation -- OMPL's
/// split of its stdDev 0.01 over the SE(3) weights (1, 2 L) there, kept scale-free
/// (docs/formats.md, "Lengths that scale with the scene"); each next() makes up to
/// 1000 attempts. The world must
/// outlive the sampler. Not thread-safe (one per thread).
class ValidConfigurationSampler {
 public:
  ValidConfigurationSampler(const collision::CollisionWorld& world, SamplerKind kind);
  ~ValidConfigurationSampler();
  ValidConfigurationSampler(const ValidConfigurationSampler&) = delete;
  ValidConfigurationSampler& operator=(const ValidConfigurationSampler&) = delete;

  /// A valid configuration, or nullopt when 1000 attempts found none.
  std::optional<Configuration> next();

 private:
  struct Impl;  // OMPL's shared pointers stay in the .cpp (docs/architecture.md, "Conventions")
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrip::roadmap
