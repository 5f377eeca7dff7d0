#include "regrip/roadmap/samplers.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>

#include "regrip/core/error.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"

namespace regrip::roadmap {

namespace ob = ompl::base;

const char* toString(SamplerKind kind) {
  switch (kind) {
    case SamplerKind::kUniform:
      return "uniform";
    case SamplerKind::kGaussian:
      return "gaussian";
    case SamplerKind::kBridge:
      return "bridge";
  }
  return "unknown";
}

SamplerKind samplerKindFromName(const std::string& name, const std::string& field) {
  for (const auto k : {SamplerKind::kUniform, SamplerKind::kGaussian, SamplerKind::kBridge})
    if (name == toString(k)) return k;
  throw InputError("", field, "unknown sampler '" + name + "' (uniform, gaussian, bridge)");
}

struct ValidConfigurationSampler::Impl {
  std::shared_ptr<ob::SpaceInformation> si;
  std::shared_ptr<ob::ValidStateSampler> sampler;
  ob::State* state = nullptr;
};

ValidConfigurationSampler::ValidConfigurationSampler(const collision::CollisionWorld& world, SamplerKind kind)
    : impl_(std::make_unique<Impl>()) {
  constexpr double kStdDev = 0.01;  // [m]: a few tube radii, see the header
  impl_->si = makeSpaceInformation(world);
  switch (kind) {
    case SamplerKind::kUniform:
      impl_->sampler = std::make_shared<ob::UniformValidStateSampler>(impl_->si.get());
      break;
    case SamplerKind::kGaussian: {
      auto g = std::make_shared<ob::GaussianValidStateSampler>(impl_->si.get());
      g->setStdDev(kStdDev);
      impl_->sampler = g;
      break;
    }
    case SamplerKind::kBridge: {
      auto b = std::make_shared<ob::BridgeTestValidStateSampler>(impl_->si.get());
      b->setStdDev(kStdDev);
      impl_->sampler = b;
      break;
    }
  }
  REGRIP_CHECK(impl_->sampler, "unknown sampler kind");
  impl_->sampler->setNrAttempts(1000);
  impl_->state = impl_->si->allocState();
}

ValidConfigurationSampler::~ValidConfigurationSampler() {
  if (impl_ && impl_->state) impl_->si->freeState(impl_->state);
}

std::optional<Configuration> ValidConfigurationSampler::next() {
  if (!impl_->sampler->sample(impl_->state)) return std::nullopt;
  return fromState(impl_->state);
}

}  // namespace regrip::roadmap
