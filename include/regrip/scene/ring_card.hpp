#pragma once
// The ring-and-card puzzle's own knowledge: where its narrow passages are, as
// keyframe chains an operator would give (paper section III-A). The chains are
// derived from the loaded scene and problems (hole positions from the hooked
// starts, heights from the card's and ridge's geometry), so they follow the
// parameters in scene.yaml rather than repeating them.
#include <vector>

#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::scene {

struct RingCardLayout {
  Eigen::Vector3d hole_a, hole_b;  ///< hole centres [m]
  double ring_radius = 0;          ///< major radius (= metric length L)
  double tube_radius = 0;
  double card_top = 0, card_left = 0, card_right = 0;
  double ridge_top = 0;

  /// @throws InputError when the scene is not shaped like the ring-and-card puzzle
  /// (no 'card', 'ridge' or problem 'change').
  static RingCardLayout fromPuzzle(const Puzzle& puzzle);
};

/// One chain per bundled problem that solves it (start first, goal last), plus
/// alternative routes: "change" (over the ridge), "change_slide" (straight through
/// the material between the holes), "flip", "dhook", "join_regions" (the flat ring
/// of dhook to the upright ring of the others, above the card), "change_obstacle"
/// (out of the side edges and round the front of the card).
std::vector<KeyframeChain> ringCardChains(const Puzzle& puzzle);

}  // namespace regrip::scene
