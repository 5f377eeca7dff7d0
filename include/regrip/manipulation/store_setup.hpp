#pragma once
// The store a manipulation query runs on (docs/architecture.md, "solve"): a
// roadmap grown from the puzzle's operator queries (paper Algorithm 1) and the
// grasp zones of the puzzle's robot on it (paper III-B). `regrip solve` without
// --store prepares one in the user's cache, once, and reuses it; with --store it
// only checks that the store fits. Growth and zones are resumable and stop cleanly
// on the cancel flag, as `roadmap build` and `zones build` do.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/suggestions.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::manipulation {

/// <cache>/regrip/<scene name>-<geometry hash>.db for the puzzle's own robot.yaml
/// (`robot_file` empty or that very file), else
/// <cache>/regrip/<scene name>-<geometry hash>-<robot file stem>-<8 hex digits>.db,
/// the hex digits hashing the robot file's absolute, normalised path: one store per
/// robot file, so switching placements does not recompute the zones of the other
/// (their inputs hash includes the robot file; docs/solve.md, "Stores").
/// <cache> = $XDG_CACHE_HOME, else $HOME/.cache, else ./.cache.
std::filesystem::path defaultStorePath(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {});
/// The store for `robot`: defaultStorePath(puzzle, robot.file) when it holds the
/// puzzle's own grasp set (<puzzle dir>/grasps.yaml), else that name with
/// -zones-<zone inputs hash> added, so that another grasp set (`--grasps`) gets
/// zones of its own and leaves the puzzle's store as it is.
std::filesystem::path defaultStorePath(const scene::Puzzle& puzzle, const grasps::PuzzleRobot& robot);

/// Progress lines for people (stderr in the CLI).
using SetupReport = std::function<void(const std::string& line)>;

enum class StoreSetupStatus { kReady, kCancelled };

/// Grows the roadmap from <puzzle>/queries.yaml when the store has none, and builds
/// the zones of `robot` where they are missing or stale (grasps::buildZones).
/// @throws InputError for a store of another scene or version, invalid keyframes.
StoreSetupStatus prepareStore(const scene::Puzzle& puzzle, const grasps::PuzzleRobot& robot,
                              const std::filesystem::path& file, std::uint64_t seed, const SetupReport& report = {},
                              const std::atomic<bool>* cancel = nullptr);

/// A store's content for a query.
struct QueryStore {
  roadmap::Graph graph;
  roadmap::LearnedCosts costs;
  grasps::ZoneTable zones;
};

/// Loads the graph, the learned costs and the zones.
/// @throws InputError (file, field "zones") when the zones are missing or were
/// computed for other inputs than `robot` (run `regrip zones build`).
QueryStore loadQueryStore(const roadmap::RoadmapStore& store, const scene::Puzzle& puzzle,
                          const grasps::PuzzleRobot& robot);

}  // namespace regrip::manipulation
