#pragma once
// OMPL's one process-wide seed (docs/architecture.md, "Determinism and budgets").
#include <cstdint>

namespace regrip::ompl_support {

/// Seeds OMPL's global generator and quiets its console to warnings. Call it
/// before any other OMPL use in the process: OMPL derives every later
/// generator's seed from it. Calling it again reseeds: the OMPL calls after it
/// repeat what they drew after an earlier call with the same seed (regrip keeps no
/// OMPL generator between calls).
void seedOmpl(std::uint32_t seed);

}  // namespace regrip::ompl_support
