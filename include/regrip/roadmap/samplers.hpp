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
/// use a standard deviation of 0.01 m (a few tube radii of the ring: samples land
/// next to the card); each next() makes up to 1000 attempts. The world must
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
