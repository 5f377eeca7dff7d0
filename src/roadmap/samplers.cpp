#include "regrip/roadmap/samplers.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>

#include "regrip/core/error.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/scene/scene.hpp"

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

namespace {

/// OMPL's SE(3) sampler with the Gaussian spread made scale-free. OMPL's compound
/// sampler gives each subspace stdDev * w_i / (w_0 + w_1), w = (1, 2 L) the
/// metric's weights (ompl_adapter.cpp): on a scene k times larger the position
/// spread would not grow k times and the rotation spread would. Here the
/// importances are those at the reference L (kReferenceMetricLength), the
/// position's times lengthScale(L): on the ring-and-card puzzle exactly OMPL's, and
/// elsewhere the same samples scaled. Sub-samplers are made in OMPL's order (the
/// compound first, then each subspace's), so the seeds they draw are OMPL's too.
void useScaleFreeGaussian(ob::StateSpace& space, double metric_length) {
  const double w_rot = 2.0 * scene::kReferenceMetricLength, sum = 1.0 + w_rot;
  const double position = (1.0 / sum) * scene::lengthScale(metric_length), rotation = w_rot / sum;
  space.setStateSamplerAllocator([position, rotation](const ob::StateSpace* s) {
    auto sampler = std::make_shared<ob::CompoundStateSampler>(s);
    const auto* c = s->as<ob::CompoundStateSpace>();
    sampler->addSampler(c->getSubspace(0)->allocStateSampler(), position);
    sampler->addSampler(c->getSubspace(1)->allocStateSampler(), rotation);
    return sampler;
  });
}

}  // namespace

ValidConfigurationSampler::ValidConfigurationSampler(const collision::CollisionWorld& world, SamplerKind kind)
    : impl_(std::make_unique<Impl>()) {
  // OMPL's stdDev, split over position and rotation as above: at L = 0.05 a position
  // spread of 0.0091 m (a few tube radii) and a rotation spread of 0.00091 rad.
  constexpr double kStdDev = 0.01;
  impl_->si = makeSpaceInformation(world);
  useScaleFreeGaussian(*impl_->si->getStateSpace(), world.metric().L());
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
