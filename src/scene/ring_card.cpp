#include "regrip/scene/ring_card.hpp"

#include <numbers>

#include "regrip/core/error.hpp"

namespace regrip::scene {

namespace {

constexpr double kPi = std::numbers::pi;
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY(), kZ = Eigen::Vector3d::UnitZ();

const SceneObject& objectNamed(const Scene& s, const std::string& name) {
  for (const auto& o : s.fixed)
    if (o.name == name) return o;
  throw InputError(s.file.string(), "objects", "the ring-and-card layout needs an object named '" + name + "'");
}

/// The chain, its last frame replaced by `goal` after checking the chain really
/// arrived there (so no chain ends in a jump).
KeyframeChain endAt(const ChainBuilder& c, const Configuration& goal) {
  KeyframeChain k = c.build();
  const double d = (k.frames.back().p - goal.p).norm() + rotationAngle(k.frames.back().q.conjugate() * goal.q);
  REGRIP_CHECK(d < 1e-6, "keyframe chain '" + k.name + "' misses its goal by " + std::to_string(d));
  k.frames.back() = goal;
  return k;
}

}  // namespace

RingCardLayout RingCardLayout::fromPuzzle(const Puzzle& pz) {
  RingCardLayout L;
  const Problem& change = pz.problems.get("change");
  L.ring_radius = pz.scene.metric_length;
  // Hooked: the ring's lowest point passes through the hole's centre.
  L.hole_a = change.start.p - L.ring_radius * kZ;
  L.hole_b = change.goal.p - L.ring_radius * kZ;
  const auto [rlo, rhi] = pz.scene.movable.shape.mesh->bounds();
  L.tube_radius = rhi.z();  // the ring lies in its local x-y plane
  const auto& card = objectNamed(pz.scene, "card");
  const auto [clo, chi] = card.shape.mesh->transformed(card.pose).bounds();
  L.card_top = chi.z();
  L.card_left = clo.x();
  L.card_right = chi.x();
  const auto& ridge = objectNamed(pz.scene, "ridge");
  L.ridge_top = ridge.shape.mesh->transformed(ridge.pose).bounds().second.z();
  return L;
}

std::vector<KeyframeChain> ringCardChains(const Puzzle& pz) {
  const RingCardLayout L = RingCardLayout::fromPuzzle(pz);
  const double outer = L.ring_radius + L.tube_radius;
  // Lengths tuned on the bundled puzzle, scaled with its L (scene.hpp, lengthScale).
  const double scale = lengthScale(pz.scene.metric_length);
  const double margin = 0.008 * scale;
  const double z_hooked = L.hole_a.z() + L.ring_radius;
  const double z_over_ridge = L.ridge_top + outer + margin;  // centre height that clears the ridge
  std::vector<KeyframeChain> out;

  // change: spin the gap down onto the card (a quarter turn about the ring's own
  // axis), slide the bridge above hole A through the gap, pass over the ridge,
  // slide down into hole B, spin back.
  {
    const Problem& p = pz.problems.get("change");
    ChainBuilder c("change", p.start);
    c.spin(kZ, -kPi / 2).moveTo({L.hole_a.x(), 0, z_over_ridge}).moveTo({L.hole_b.x(), 0, z_over_ridge});
    c.moveTo({L.hole_b.x(), 0, z_hooked}).spin(kZ, kPi / 2);
    out.push_back(endAt(c, p.goal));
  }
  // change_slide: slide the card's material between the holes through the gap.
  {
    const Problem& p = pz.problems.get("change");
    ChainBuilder c("change_slide", p.start);
    c.spin(kZ, -kPi / 2).moveTo({L.hole_b.x(), 0, z_hooked}).spin(kZ, kPi / 2);
    out.push_back(endAt(c, p.goal));
  }
  // flip: out over the top, turn half a turn about the vertical above the ridge,
  // back in, spin the gap to where the goal has it.
  {
    const Problem& p = pz.problems.get("flip");
    ChainBuilder c("flip", p.start);
    c.spin(kZ, -kPi / 2).moveTo({L.hole_a.x(), 0, z_over_ridge}).rotate(kZ, kPi).moveTo({L.hole_a.x(), 0, z_hooked});
    c.spin(kZ, kPi / 2);
    out.push_back(endAt(c, p.goal));
  }
  // dhook: the ring lies through both holes. Spin its gap into hole A, swing it up
  // about hole B (the bridge above hole A passes through the gap), spin the gap
  // round into hole B, lift it off; the same from the goal; join the two high up.
  {
    const Problem& p = pz.problems.get("dhook");
    const double swing = 20.0 * kPi / 180.0;
    auto release = [&](const Configuration& from, double first_spin, const std::string& name) {
      ChainBuilder c(name, from);
      c.rotate(kZ, first_spin).rotateAbout(kY, swing, L.hole_b);
      c.spin(kZ, kPi / 2).spin(kZ, kPi / 2);
      c.translate({0, 0, L.card_top + L.tube_radius + margin - L.hole_b.z()});
      c.moveTo({c.current().p.x(), 0, L.ridge_top + outer + 0.05 * scale});
      return c.build();
    };
    const KeyframeChain from_start = release(p.start, kPi / 2, "dhook");
    const KeyframeChain from_goal = release(p.goal, -kPi / 2, "dhook_goal_side");
    ChainBuilder c("dhook", p.start);
    for (std::size_t i = 1; i < from_start.frames.size(); ++i) c.append(from_start.frames[i]);
    c.appendReversed(from_goal);
    out.push_back(c.build());
    // join_regions: from the flat ring high above the card to the upright ring above
    // hole A (out of change), so the roadmap is one component: any hooked state can
    // reach any other. High enough that no turn on the way comes near the ridge.
    ChainBuilder j("join_regions", from_start.frames.back());
    j.append(out.front().frames[2]);
    out.push_back(j.build());
  }
  // change_obstacle: the block stops every route over the card, so leave hole A
  // by sliding out of the left edge, pass in front of the card, and slide into
  // hole B from the right edge.
  {
    const Problem& p = pz.problems.get("change_obstacle");
    const double x_left = L.card_left - L.tube_radius - margin, x_right = L.card_right + L.tube_radius + margin;
    const double y_front = 0.10 * scale;
    ChainBuilder c("change_obstacle", p.start);
    c.spin(kZ, -kPi / 2).moveTo({x_left, 0, z_hooked}).moveTo({x_left, y_front, z_hooked});
    c.moveTo({x_right, y_front, z_hooked}).moveTo({x_right, 0, z_hooked}).moveTo({L.hole_b.x(), 0, z_hooked});
    c.spin(kZ, kPi / 2);
    out.push_back(endAt(c, p.goal));
  }
  return out;
}

}  // namespace regrip::scene
