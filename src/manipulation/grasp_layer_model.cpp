#include "regrip/manipulation/grasp_layer_model.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <cmath>

#include "regrip/core/error.hpp"
#include "regrip/core/path.hpp"

namespace regrip::manipulation {

void GraspLayerModelParams::validate() const {
  if (k < 1) throw InputError("", "k", "must be at least 1");
}

struct GraspLayerModel::Workspaces {
  explicit Workspaces(const grasps::GraspChecker& c) : local([&c] { return grasps::GraspWorkspace(c); }) {}
  tbb::enumerable_thread_specific<grasps::GraspWorkspace> local;
  std::mutex exclude_mutex;
};

namespace {

GraspVerdict verdictOf(grasps::Stop s) {
  return s == grasps::Stop::kCollision    ? GraspVerdict::kCollision
         : s == grasps::Stop::kOutOfReach ? GraspVerdict::kOutOfReach
                                          : GraspVerdict::kNoIk;
}

FollowStop stopOf(grasps::Stop s) {
  switch (s) {
    case grasps::Stop::kEndOfPath:
      return FollowStop::kEndOfPath;
    case grasps::Stop::kLimit:
      return FollowStop::kLimit;
    case grasps::Stop::kNoIk:
      return FollowStop::kNoIk;
    case grasps::Stop::kCollision:
      return FollowStop::kCollision;
    case grasps::Stop::kIkJump:
      return FollowStop::kIkJump;
    case grasps::Stop::kOutOfReach:
      return FollowStop::kNoIk;
  }
  return FollowStop::kNoIk;
}

/// Path distances are doubles; a key of micro-units identifies "the same point".
long long pointKey(double s) { return std::llround(s * 1e6); }

}  // namespace

GraspLayerModel::GraspLayerModel(const grasps::GraspChecker& checker, const roadmap::Graph& graph,
                                 const grasps::ZoneTable& zones, std::vector<Configuration> path,
                                 GraspLayerModelParams params)
    : checker_(checker),
      graph_(graph),
      zones_(zones),
      path_(std::move(path)),
      length_(regrip::pathLength(checker.metric(), path_)),
      params_(params),
      ws_(std::make_unique<Workspaces>(checker)) {
  params_.validate();
  REGRIP_CHECK(!path_.empty(), "empty object path");
}

GraspLayerModel::~GraspLayerModel() = default;

int GraspLayerModel::armCount() const { return int(checker_.model().arms().size()); }

Configuration GraspLayerModel::at(double s) const { return pointAlong(checker_.metric(), path_, s); }

grasps::GraspWorkspace& GraspLayerModel::workspace() const { return ws_->local.local(); }

std::uint64_t GraspLayerModel::seedFor(int arm, int grasp, double s, std::uint64_t salt) const {
  // splitmix64 over the call's coordinates: the same question, the same draws.
  std::uint64_t x = params_.seed ^ (std::uint64_t(pointKey(s)) * 0x9E3779B97F4A7C15ULL) ^ (std::uint64_t(arm) << 56) ^
                    (std::uint64_t(grasp) << 40) ^ (salt << 32);
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::vector<RankedGrasp> GraspLayerModel::rank(double s, int arm) const {
  grasps::GraspSelectionParams p;
  p.k = params_.k;
  std::vector<RankedGrasp> out;
  for (const auto& g : grasps::suggestGrasps(graph_, zones_, at(s), p, arm))
    if (checker_.graspForArm(g.arm, g.grasp)) out.push_back({g.arm, g.grasp, g.strength});
  return out;
}

Eigen::VectorXd GraspLayerModel::robotWith(const ArmOnPath* holder) const {
  Eigen::VectorXd q = checker_.homeVariables();
  if (!holder) return q;
  robot::setArm(checker_.model(), holder->arm, holder->q, q);
  robot::setGripperOpening(checker_.model(), holder->arm, checker_.grasps().grasps[holder->grasp].opening, q);
  return q;
}

void GraspLayerModel::exclude(int arm, int grasp, double s) {
  std::lock_guard<std::mutex> lock(ws_->exclude_mutex);
  excluded_.insert({arm, grasp, pointKey(s)});
}

GraspCheck GraspLayerModel::checkGrasp(int arm, int grasp, double s, const ArmOnPath* holder) const {
  GraspCheck out;
  {
    std::lock_guard<std::mutex> lock(ws_->exclude_mutex);
    if (excluded_.count({arm, grasp, pointKey(s)})) {
      out.verdict = GraspVerdict::kExcluded;
      return out;
    }
  }
  const Configuration X_WO = at(s);
  grasps::GraspWorkspace& ws = workspace();
  Rng rng(seedFor(arm, grasp, s, 1));
  grasps::RobotContext ctx;
  ctx.q = robotWith(holder);
  if (holder) ctx.holding = robot::HoldingArms::of(holder->arm);
  const grasps::PoseFeasibility at = grasps::checkAtPose(checker_, ws, arm, grasp, X_WO, rng, ctx);
  if (!at.feasible) {
    out.verdict = verdictOf(at.reason);
    out.detail = at.hit.free ? "" : at.hit.str();
    return out;
  }
  const auto approach =
      grasps::followToolLine(checker_, ws, arm, grasp, X_WO, at.q, grasps::ToolLine::kApproach, rng, ctx);
  if (!approach.acceptable()) {
    out.verdict = GraspVerdict::kApproachBlocked;
    out.detail = approach.hit.free ? grasps::toString(approach.status) : approach.hit.str();
    return out;
  }
  if (holder) {
    // The holder lets go once the incoming arm holds: its retreat, with the new arm on its grasp.
    const ArmOnPath incoming{arm, grasp, s, at.q};
    grasps::RobotContext after;
    after.q = robotWith(&incoming);
    after.holding = robot::HoldingArms::of(arm);
    const auto retreat = grasps::followToolLine(checker_, ws, holder->arm, holder->grasp, X_WO, holder->q,
                                                grasps::ToolLine::kRetreat, rng, after);
    if (!retreat.acceptable()) {
      out.verdict = GraspVerdict::kRetreatBlocked;
      out.detail = retreat.hit.free ? grasps::toString(retreat.status) : retreat.hit.str();
      return out;
    }
  }
  out.verdict = GraspVerdict::kFeasible;
  out.q = at.q;
  return out;
}

FollowResult GraspLayerModel::follow(const ArmOnPath& from, double until) const {
  grasps::GraspWorkspace& ws = workspace();
  Rng rng(seedFor(from.arm, from.grasp, from.s, 2));
  grasps::RobotContext ctx;
  ctx.q = robotWith(nullptr);  // the other arm parked at home (docs/architecture.md, "solve")
  grasps::FollowedStates states;
  const auto f =
      grasps::followPath(checker_, ws, from.arm, from.grasp, path_, from.s, from.q, rng, until - from.s, ctx, &states);
  FollowResult out;
  out.reach = std::min(length_, from.s + f.distance);
  out.stop = stopOf(f.stop);
  out.q = f.q;
  out.track.s = std::move(states.s);
  out.track.q = std::move(states.q);
  return out;
}

bool GraspLayerModel::canLetGo(const ArmOnPath& at_end) const {
  grasps::GraspWorkspace& ws = workspace();
  Rng rng(seedFor(at_end.arm, at_end.grasp, at_end.s, 3));
  grasps::RobotContext ctx;
  ctx.q = robotWith(nullptr);
  return grasps::followToolLine(checker_, ws, at_end.arm, at_end.grasp, at(at_end.s), at_end.q,
                                grasps::ToolLine::kRetreat, rng, ctx)
      .acceptable();
}

}  // namespace regrip::manipulation
