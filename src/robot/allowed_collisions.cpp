// The allowed-collision list as MoveIt's setup assistant computes it
// (compute_default_collisions: adjacent links, collisions at the default state,
// pairs always and never in collision over random states; docs/robot.md,
// "Allowed collisions").
#include "regrip/robot/allowed_collisions.hpp"

#include <algorithm>

#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "regrip/core/error.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::robot {

void AclParams::validate() const {
  if (never_samples != 0 && never_samples < kMinNeverSamples)
    throw InputError("", "samples",
                     "the 'Never' pass needs at least " + std::to_string(kMinNeverSamples) +
                         " samples (0 turns it off): with fewer, pairs merely not seen colliding are disabled");
  REGRIP_CHECK(always_samples >= 0 && never_samples >= 0, "sample counts must not be negative");
  REGRIP_CHECK(always_fraction > 0 && always_fraction <= 1, "always_fraction must be in (0, 1]");
}

Eigen::VectorXd moveitDefaultVariables(const RobotModel& model) {
  Eigen::VectorXd q(model.variableCount());
  for (int v = 0; v < model.variableCount(); ++v) {
    const Joint& J = model.variableJoint(v);
    q[v] = (J.lower <= 0 && 0 <= J.upper) ? 0.0 : 0.5 * (J.lower + J.upper);
  }
  return q;
}

namespace {

// Uniform within the limits; continuous joints over one turn.
void randomVariables(const RobotModel& model, Rng& rng, Eigen::VectorXd& q) {
  for (int v = 0; v < model.variableCount(); ++v) {
    const Joint& J = model.variableJoint(v);
    q[v] = J.type == JointType::kContinuous ? rng.uniform(-M_PI, M_PI) : rng.uniform(J.lower, J.upper);
  }
}

bool pairCollides(const RobotModel& model, const Workspace& ws, int a, int b) {
  const auto& la = model.links()[a];
  const auto& lb = model.links()[b];
  if ((ws.sphere_W[a] - ws.sphere_W[b]).norm() > la.sphere_radius + lb.sphere_radius) return false;
  return linksCollide(model, ws, a, b);
}

}  // namespace

std::vector<AllowedCollision> deriveAllowedCollisions(const RobotModel& model, const AclParams& params) {
  params.validate();
  const int n = int(model.links().size());
  std::vector<AllowedCollision> out;
  std::set<std::pair<int, int>> done;
  auto allow = [&](int a, int b, const char* reason) {
    if (a == b) return;
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (done.insert(key).second) out.push_back({key.first, key.second, reason});
  };
  std::vector<int> geo;
  for (int l = 0; l < n; ++l)
    if (model.links()[l].hasCollision()) geo.push_back(l);

  // 1. Adjacent. Links joined by fixed joints only form one rigid body (a group);
  // groups joined by one moving joint are neighbours; as in MoveIt, a group
  // without collision geometry is contracted: its neighbours become neighbours of
  // each other, until nothing changes.
  std::vector<int> group(n);
  std::iota(group.begin(), group.end(), 0);
  std::function<int(int)> find = [&](int x) { return group[x] == x ? x : group[x] = find(group[x]); };
  for (const auto& j : model.joints())
    if (j.type == JointType::kFixed) group[find(j.child)] = find(j.parent);
  std::vector<char> group_has_geo(n, 0);
  for (int l : geo) group_has_geo[find(l)] = 1;
  std::map<int, std::set<int>> neighbours;
  for (const auto& j : model.joints())
    if (j.type != JointType::kFixed && find(j.parent) != find(j.child)) {
      neighbours[find(j.parent)].insert(find(j.child));
      neighbours[find(j.child)].insert(find(j.parent));
    }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [g, ns] : neighbours) {
      if (group_has_geo[g]) continue;
      const std::vector<int> list(ns.begin(), ns.end());
      for (int x : list)
        for (int y : list)
          if (x != y) changed |= neighbours[x].insert(y).second;
    }
  }
  for (int a : geo)
    for (int b : geo)
      if (a < b && (find(a) == find(b) || neighbours[find(a)].count(find(b)))) allow(a, b, "Adjacent");

  std::vector<std::pair<int, int>> candidates;
  auto refresh = [&] {
    candidates.clear();
    for (int a : geo)
      for (int b : geo)
        if (a < b && !done.count({a, b})) candidates.push_back({a, b});
  };
  refresh();
  Workspace ws(model);

  // 2. Default: pairs colliding at MoveIt's default configuration.
  if (params.default_state) {
    ws.q = moveitDefaultVariables(model);
    updateKinematics(model, Configuration::identity(), ws);
    for (const auto& [a, b] : candidates)
      if (pairCollides(model, ws, a, b)) allow(a, b, "Default");
    refresh();
  }

  // 3. Always: colliding in more than always_fraction of the samples (MoveIt
  // repeats rounds because its contact count is capped; counting every pair in one
  // round gives what its rounds converge to).
  Rng rng(params.seed);
  if (params.always_samples > 0) {
    std::vector<int> hits(candidates.size(), 0);
    for (int s = 0; s < params.always_samples; ++s) {
      randomVariables(model, rng, ws.q);
      updateKinematics(model, Configuration::identity(), ws);
      for (std::size_t c = 0; c < candidates.size(); ++c)
        if (pairCollides(model, ws, candidates[c].first, candidates[c].second)) ++hits[c];
    }
    const double limit = params.always_fraction * params.always_samples;
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (hits[c] >= limit) allow(candidates[c].first, candidates[c].second, "Always");
    refresh();
  }

  // 4. Never: not one collision in never_samples random configurations. An
  // optimisation that sampling cannot prove (docs/robot.md). Unlike MoveIt, never for
  // a pair of links that two different arms move, nor for a pair with a touch link:
  // uniform samples of both arms seldom bring the hands together, and a hand-off does
  // exactly that (the left fingers against the right ones, a forearm against the
  // other gripper) -- and a finger is what touches the held object.
  if (params.never_samples > 0) {
    std::vector<int> arm_of(n, -1);
    std::vector<char> touch(n, 0);
    for (int a = 0; a < int(model.arms().size()); ++a) {
      for (int l : model.arm(a).moved_links) arm_of[l] = a;
      for (int l : model.arm(a).touch_links) touch[l] = 1;
    }
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const std::pair<int, int>& c) {
                                      const int a = arm_of[c.first], b = arm_of[c.second];
                                      return touch[c.first] || touch[c.second] || (a >= 0 && b >= 0 && a != b);
                                    }),
                     candidates.end());
    std::vector<char> seen(candidates.size(), 0);
    for (int s = 0; s < params.never_samples; ++s) {
      randomVariables(model, rng, ws.q);
      updateKinematics(model, Configuration::identity(), ws);
      for (std::size_t c = 0; c < candidates.size(); ++c)
        if (!seen[c] && pairCollides(model, ws, candidates[c].first, candidates[c].second)) seen[c] = 1;
    }
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (!seen[c]) allow(candidates[c].first, candidates[c].second, "Never");
  }
  return out;
}

namespace {

std::vector<std::pair<int, int>> collisionsAt(const RobotModel& model, const Eigen::VectorXd& q,
                                              const std::vector<std::pair<int, int>>& pairs) {
  Workspace ws(model);
  ws.q = q;
  updateKinematics(model, Configuration::identity(), ws);
  std::vector<std::pair<int, int>> out;
  for (const auto& [a, b] : pairs)
    if (pairCollides(model, ws, a, b)) out.push_back({a, b});
  return out;
}

bool derivedReason(const std::string& r) { return r == "Adjacent" || r == "Default" || r == "Always" || r == "Never"; }

}  // namespace

std::vector<std::pair<int, int>> selfCollisionsAt(const RobotModel& model, const Eigen::VectorXd& q) {
  return collisionsAt(model, q, model.selfCollisionPairs());
}

RobotSetup setupSrdf(const RobotModel& model, const AclParams& params) {
  RobotSetup out;
  Srdf& s = out.srdf;
  s.robot = model.name();
  const auto& links = model.links();
  for (int a = 0; a < int(model.arms().size()); ++a) {
    const Arm& arm = model.arm(a);
    const std::string group = arm.srdf_group.empty() ? arm.name : arm.srdf_group;
    SrdfGroup g;
    g.name = group;
    g.chains.emplace_back(links[arm.base_link].name, links[arm.tip_link].name);
    s.groups.push_back(g);
    // The hand: links moved with the last joint that are not on the chain itself.
    std::vector<char> on_chain(links.size(), 0);
    for (int l = arm.tip_link; l >= 0 && l != arm.base_link;) {
      on_chain[std::size_t(l)] = 1;
      const int j = links[l].parent_joint;
      l = j < 0 ? -1 : model.joints()[j].parent;
    }
    SrdfGroup hand;
    hand.name = group + "_hand";
    for (int l : gripperLinks(model, a))
      if (!on_chain[std::size_t(l)]) hand.links.push_back(links[l].name);
    if (!hand.links.empty()) {
      s.groups.push_back(hand);
      s.end_effectors.push_back(
          {arm.end_effector.empty() ? group + "_eef" : arm.end_effector, links[arm.tip_link].name, hand.name, group});
    }
    SrdfGroupState home{"home", group, {}};
    for (int i = 0; i < arm.chain.dof(); ++i) home.joints.emplace_back(arm.chain.joint(i).name, arm.home[i]);
    s.group_states.push_back(home);
  }
  std::set<std::pair<int, int>> disabled;
  for (const auto& e : model.allowedCollisions())
    if (!derivedReason(e.reason) && disabled.insert({e.a, e.b}).second)
      s.disabled_collisions.push_back({links[e.a].name, links[e.b].name, e.reason});
  for (const auto& e : deriveAllowedCollisions(model, params))
    if (disabled.insert({e.a, e.b}).second)
      s.disabled_collisions.push_back({links[e.a].name, links[e.b].name, e.reason});
  std::vector<std::pair<int, int>> checked;
  for (int a = 0; a < int(links.size()); ++a)
    for (int b = a + 1; b < int(links.size()); ++b)
      if (links[a].hasCollision() && links[b].hasCollision() && !disabled.count({a, b})) checked.push_back({a, b});
  out.home_collisions = collisionsAt(model, model.defaultVariables(), checked);
  return out;
}

}  // namespace regrip::robot
