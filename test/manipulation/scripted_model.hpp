#pragma once
// A scripted SearchModel for the manipulation tests: feasibility intervals per
// grasp, hand-off clashes, every call recorded.
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

#include "regrip/manipulation/grasp_sequence.hpp"

namespace regrip::manipulation::mock {

/// Grasp g of arm a is feasible on [lo, hi] of the path and, once taken at s,
/// can be followed up to hi. Hand-offs between the pairs in `clash` are refused
/// (the two arms would collide). Strength: scripted per grasp, constant along
/// the path. Every call is recorded.
class ScriptedModel : public SearchModel {
 public:
  struct Script {
    double lo, hi, strength;
  };
  double length = 1.0;
  int arms = 2;
  std::map<std::pair<int, int>, Script> grasps;              // (arm, grasp) -> script
  std::set<std::pair<int, int>> clash;                       // (holder grasp, incoming grasp), arms 0 / 1 in that order
  std::set<std::tuple<int, int, double>> refuse_at;          // (arm, grasp, s): refused at exactly that point
  std::set<std::pair<int, int>> cannot_let_go;               // (arm, grasp) that cannot release at the end
  std::set<std::tuple<int, int, long long>> excluded;        // (arm, grasp, s in micro-units)
  mutable std::vector<std::tuple<int, int, double>> checks;  // (arm, grasp, s) of every checkGrasp
  mutable std::vector<std::pair<int, int>> holders;          // (holder arm, holder grasp) seen at each hand-off check
  mutable double followed = 0;
  /// Calls may come from several threads (SearchParams::threads); a copy of the
  /// model gets a mutex of its own.
  struct Mutex {
    std::mutex m;
    Mutex() = default;
    Mutex(const Mutex&) {}
    Mutex& operator=(const Mutex&) { return *this; }
  };
  mutable Mutex mutex;

  int armCount() const override { return arms; }
  double pathLength() const override { return length; }
  std::vector<RankedGrasp> rank(double, int arm) const override {
    std::vector<RankedGrasp> r;
    for (const auto& [key, sc] : grasps)
      if (arm < 0 || key.first == arm) r.push_back({key.first, key.second, sc.strength});
    std::stable_sort(r.begin(), r.end(),
                     [](const RankedGrasp& a, const RankedGrasp& b) { return a.strength > b.strength; });
    return r;
  }
  GraspCheck checkGrasp(int arm, int grasp, double s, const ArmOnPath* holder) const override {
    std::lock_guard<std::mutex> lock(mutex.m);
    checks.emplace_back(arm, grasp, s);
    if (holder) holders.emplace_back(holder->arm, holder->grasp);
    GraspCheck c;
    if (excluded.count({arm, grasp, std::llround(s * 1e6)})) {
      c.verdict = GraspVerdict::kExcluded;
      return c;
    }
    for (const auto& [ra, rg, rs] : refuse_at)
      if (ra == arm && rg == grasp && std::abs(rs - s) < 1e-9) {
        c.verdict = GraspVerdict::kRetreatBlocked;
        return c;
      }
    const Script& sc = grasps.at({arm, grasp});
    if (s < sc.lo - 1e-12 || s > sc.hi + 1e-12) return c;  // kNoIk
    if (holder && (clash.count({holder->grasp, grasp}) || clash.count({grasp, holder->grasp}))) {
      c.verdict = GraspVerdict::kCollision;
      return c;
    }
    c.verdict = GraspVerdict::kFeasible;
    c.q[0] = s;  // joints encode where the grasp was taken, for the holder checks
    return c;
  }
  FollowResult follow(const ArmOnPath& from, double until) const override {
    const Script& sc = grasps.at({from.arm, from.grasp});
    FollowResult f;
    const double end = std::min(sc.hi, length);
    f.reach = std::min(end, until);
    f.stop = f.reach >= length ? FollowStop::kEndOfPath : f.reach >= until ? FollowStop::kLimit : FollowStop::kNoIk;
    f.q = from.q;
    f.q[0] = f.reach;
    // States every 0.01 of the path, as a real follow at its resolution.
    for (int k = 0; from.s + 0.01 * k < f.reach - 1e-9; ++k) {
      const double x = from.s + 0.01 * k;
      f.track.s.push_back(x);
      f.track.q.push_back(from.q);
      f.track.q.back()[0] = x;
    }
    f.track.s.push_back(f.reach);
    f.track.q.push_back(f.q);
    std::lock_guard<std::mutex> lock(mutex.m);
    followed += f.reach - from.s;
    return f;
  }
  bool canLetGo(const ArmOnPath& at_end) const override { return !cannot_let_go.count({at_end.arm, at_end.grasp}); }
  int checksAt(double s) const {
    int n = 0;
    for (const auto& c : checks) n += std::abs(std::get<2>(c) - s) < 1e-12;
    return n;
  }
};

}  // namespace regrip::manipulation::mock
