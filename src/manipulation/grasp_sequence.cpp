#include "regrip/manipulation/grasp_sequence.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "regrip/core/error.hpp"

namespace regrip::manipulation {

const char* toString(GraspVerdict v) {
  switch (v) {
    case GraspVerdict::kFeasible:
      return "feasible";
    case GraspVerdict::kOutOfReach:
      return "out of reach";
    case GraspVerdict::kNoIk:
      return "no IK";
    case GraspVerdict::kCollision:
      return "collision";
    case GraspVerdict::kApproachBlocked:
      return "approach blocked";
    case GraspVerdict::kRetreatBlocked:
      return "retreat blocked";
    case GraspVerdict::kExcluded:
      return "excluded";
  }
  return "?";
}

const char* toString(FollowStop s) {
  switch (s) {
    case FollowStop::kEndOfPath:
      return "end of path";
    case FollowStop::kLimit:
      return "limit";
    case FollowStop::kNoIk:
      return "no IK";
    case FollowStop::kIkJump:
      return "IK jump";
    case FollowStop::kCollision:
      return "collision";
  }
  return "?";
}

const char* toString(SearchStatus s) {
  switch (s) {
    case SearchStatus::kComplete:
      return "complete";
    case SearchStatus::kDeadEnds:
      return "dead_ends";
    case SearchStatus::kExhausted:
      return "exhausted";
  }
  return "?";
}

void SearchParams::validate() const {
  if (m < 0) throw InputError("", "m", "must be >= 0 (0: all grasps)");
  if (max_dead_ends < 1) throw InputError("", "max_dead_ends", "must be at least 1");
  if (threads < 0) throw InputError("", "threads", "must be >= 0 (0: all cores)");
  if (!(lockstep_chunk > 0) || !std::isfinite(lockstep_chunk))
    throw InputError("", "lockstep_chunk", "must be a positive number");
  if (!(min_progress > 0) || !std::isfinite(min_progress))
    throw InputError("", "min_progress", "must be a positive number");
  if (handoff_backoffs < 0) throw InputError("", "handoff_backoffs", "must be >= 0");
  if (!(handoff_backoff_step > 0) || !std::isfinite(handoff_backoff_step))
    throw InputError("", "handoff_backoff_step", "must be a positive number");
}

namespace {

/// A tested grasp that continues: where it was taken, its check and how far it goes.
struct Option {
  RankedGrasp grasp;
  int rank = 0;   ///< position in its point's ranking (ties go to the better rank)
  int point = 0;  ///< index of the hand-off point it was taken at
  double y = 0;   ///< that point's path distance
  GraspCheck check;
  FollowResult follow;
};

/// A point where the object may change hands: y, and the holder there (none at
/// the start of the path).
struct HandoffPoint {
  double y = 0;
  std::optional<ArmOnPath> holder;
  std::vector<RankedGrasp> ranked;  ///< filled when first needed
  bool ranked_done = false;
  std::size_t tested = 0;  ///< ranked[0, tested) have been evaluated
};

/// A moment where a grasp had to be chosen (paper III-D: "the previous moment
/// where a grasp selection was needed"): the holder's last feasible state and
/// the points backed off from it along its track.
struct Selection {
  double reach = 0;  ///< the holder's reach: a continuation must go beyond it
  std::vector<HandoffPoint> points;
  std::size_t cursor = 0;       ///< the next point to evaluate in this round (a block of m at each point)
  std::vector<Option> options;  ///< continuing options, in the order they are taken
  std::size_t next = 0;         ///< options[0, next) have been taken
};

/// Appends `more` to `into` (the first state of `more` repeats the last of `into`).
void appendTrack(Track& into, const Track& more) {
  const std::size_t first = into.s.empty() ? 0 : 1;
  for (std::size_t i = first; i < more.s.size(); ++i) {
    into.s.push_back(more.s[i]);
    into.q.push_back(more.q[i]);
  }
}

class Search {
 public:
  Search(const SearchModel& model, const SearchParams& params, const DeadEndFn& on_dead_end)
      : model_(model), params_(params), on_dead_end_(on_dead_end), L_(model.pathLength()) {
    params_.validate();
    if (params_.threads != 1) arena_.emplace(params_.threads > 0 ? params_.threads : int(tbb::task_arena::automatic));
  }

  SearchResult run() {
    openStart();
    while (true) {
      Selection& sel = stack_.back();
      const Option* opt = nextOption(sel);
      if (!opt) {
        // No grasp continues here: a dead end. Back to the previous selection point.
        const double y = sel.points.front().y;
        ++out_.stats.dead_ends;
        out_.dead_ends.push_back(y);
        if (on_dead_end_) on_dead_end_(y);
        stack_.pop_back();
        if (int(out_.dead_ends.size()) >= params_.max_dead_ends) return finish(SearchStatus::kDeadEnds);
        if (stack_.empty()) return finish(SearchStatus::kExhausted);
        continue;
      }
      if (opt->follow.reach >= L_ - 1e-12) return finish(SearchStatus::kComplete);
      // The holder cannot go on past its reach: hand off there, or a little before.
      openAfter(*opt);
    }
  }

 private:
  /// Opens the selection at the start of the path (no holder).
  void openStart() {
    Selection sel;
    HandoffPoint p;
    p.y = 0;
    sel.points.push_back(std::move(p));
    ++out_.stats.selections;
    stack_.push_back(std::move(sel));
  }

  /// Opens the selection after `o`: hand-off at its last feasible state, then at
  /// points backed off along its track (the holder at its last state is often at
  /// a joint limit or the edge of its reach, where its retreat is impossible).
  void openAfter(const Option& o) {
    Selection sel;
    sel.reach = o.follow.reach;
    const Track& t = o.follow.track;
    auto add = [&](double y, const ArmVector& q) {
      HandoffPoint p;
      p.y = y;
      p.holder = ArmOnPath{o.grasp.arm, o.grasp.grasp, y, q};
      sel.points.push_back(std::move(p));
    };
    add(o.follow.reach, o.follow.q);
    for (int k = 1; k <= params_.handoff_backoffs; ++k) {
      const double want = o.follow.reach - k * params_.handoff_backoff_step;
      if (want <= o.y + params_.min_progress) break;
      // The last tracked state at or before `want` (the holder's joints are known there).
      std::size_t i = t.s.size();
      while (i > 0 && t.s[i - 1] > want + 1e-9) --i;
      if (i == 0 || t.s[i - 1] <= o.y + params_.min_progress || t.s[i - 1] >= sel.points.back().y) continue;
      add(t.s[i - 1], t.q[i - 1]);
    }
    ++out_.stats.selections;
    stack_.push_back(std::move(sel));
  }

  std::vector<RankedGrasp> rankAt(const HandoffPoint& p) const {
    if (!p.holder) return model_.rank(p.y, -1);
    // Every other arm may take over; with two arms, the other one.
    std::vector<RankedGrasp> r;
    for (int a = 0; a < model_.armCount(); ++a)
      if (a != p.holder->arm) {
        auto ra = model_.rank(p.y, a);
        r.insert(r.end(), ra.begin(), ra.end());
      }
    if (model_.armCount() > 2)
      std::stable_sort(r.begin(), r.end(),
                       [](const RankedGrasp& a, const RankedGrasp& b) { return a.strength > b.strength; });
    return r;
  }

  /// The next option of `sel`, evaluating more candidates when those in hand are
  /// spent: the first m at each hand-off point in turn, then (only if those are
  /// spent) the next m in rank at each point in turn, and so on (paper III-D: "if
  /// they fail to continue on the trajectory, we inspect other grasps"; Table I:
  /// "only test more if these fail"). In blocks of m, not the whole rest at once:
  /// with many grasps the first m are often near neighbours on the object that fail
  /// together, and testing every other grasp then made m = 8 as slow as m = all
  /// (docs/benchmarks.md, "Scaling with the number of grasps").
  const Option* nextOption(Selection& sel) {
    while (sel.next >= sel.options.size()) {
      if (sel.cursor >= sel.points.size()) {
        if (params_.m == 0 || !untestedLeft(sel)) return nullptr;
        sel.cursor = 0;
      }
      HandoffPoint& p = sel.points[sel.cursor];
      if (!p.ranked_done) {
        p.ranked = rankAt(p);
        p.ranked_done = true;
      }
      const std::size_t end =
          params_.m > 0 ? std::min(p.ranked.size(), p.tested + std::size_t(params_.m)) : p.ranked.size();
      auto fresh = evaluate(sel, int(sel.cursor), p.tested, end);
      p.tested = end;
      ++sel.cursor;
      // Longest continuation first; equal reaches in rank order.
      std::stable_sort(fresh.begin(), fresh.end(), [](const Option& a, const Option& b) {
        return a.follow.reach != b.follow.reach ? a.follow.reach > b.follow.reach : a.rank < b.rank;
      });
      sel.options.insert(sel.options.end(), fresh.begin(), fresh.end());
    }
    return &sel.options[sel.next++];
  }

  /// Whether some point of `sel` has grasps not yet evaluated (every point is ranked
  /// by the end of the first round).
  static bool untestedLeft(const Selection& sel) {
    for (const HandoffPoint& p : sel.points)
      if (!p.ranked_done || p.tested < p.ranked.size()) return true;
    return false;
  }

  /// Runs f(i) for i in [0, n), on the arena when there is one; each i writes only its own slot.
  template <typename F>
  void forEach(std::size_t n, const F& f) {
    if (!arena_ || n < 2) {
      for (std::size_t i = 0; i < n; ++i) f(i);
      return;
    }
    arena_->execute([&] { tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { f(i); }); });
  }

  std::vector<Option> evaluate(const Selection& sel, int point, std::size_t begin, std::size_t end) {
    const HandoffPoint& p = sel.points[point];
    const std::size_t n = end - begin;
    std::vector<Option> cand(n);
    const ArmOnPath* holder = p.holder ? &*p.holder : nullptr;
    forEach(n, [&](std::size_t i) {
      Option& o = cand[i];
      o.grasp = p.ranked[begin + i];
      o.rank = int(begin + i);
      o.point = point;
      o.y = p.y;
      o.check = model_.checkGrasp(o.grasp.arm, o.grasp.grasp, p.y, holder);
    });
    out_.stats.grasps_tested += int(n);
    for (const Option& o : cand) ++out_.stats.verdicts[std::size_t(o.check.verdict)];
    std::vector<std::size_t> feasible;
    for (std::size_t i = 0; i < n; ++i)
      if (cand[i].check.feasible()) feasible.push_back(i);
    if (params_.evaluation == Evaluation::kLockstep)
      followLockstep(p.y, cand, feasible);
    else
      followEach(p.y, cand, feasible);
    // At the end of the path the holder must be able to let go; one that cannot
    // stops one state short, so that the other arm takes over before the end.
    for (std::size_t i : feasible) {
      FollowResult& f = cand[i].follow;
      if (f.reach < L_ - 1e-12 || model_.canLetGo({cand[i].grasp.arm, cand[i].grasp.grasp, f.reach, f.q})) continue;
      ++out_.stats.cannot_let_go;
      if (f.track.s.size() >= 2) {
        f.track.s.pop_back();
        f.track.q.pop_back();
        f.reach = f.track.s.back();
        f.q = f.track.q.back();
      } else {
        f.reach = p.y;
      }
      f.stop = FollowStop::kLimit;
    }
    // A continuation must go beyond the holder's reach: every hold makes progress.
    std::vector<Option> out;
    for (std::size_t i : feasible)
      if (cand[i].follow.reach > std::max(sel.reach, p.y) + params_.min_progress) out.push_back(std::move(cand[i]));
    return out;
  }

  ArmOnPath startOf(const Option& o, double y) const { return {o.grasp.arm, o.grasp.grasp, y, o.check.q}; }

  void followEach(double y, std::vector<Option>& cand, const std::vector<std::size_t>& idx) {
    forEach(idx.size(), [&](std::size_t k) { cand[idx[k]].follow = model_.follow(startOf(cand[idx[k]], y), L_); });
    for (std::size_t i : idx) {
      ++out_.stats.follows;
      out_.stats.followed += cand[i].follow.reach - y;
    }
  }

  // Every live candidate advances one chunk a round; a candidate that stops short
  // of the round's frontier is finished. Once at most one is live, the longest is
  // decided: the live one. It is followed on to its end (it becomes the hold). The
  // others are never followed past the frontier where the decision fell.
  void followLockstep(double y, std::vector<Option>& cand, const std::vector<std::size_t>& idx) {
    std::vector<std::size_t> live = idx;
    for (std::size_t i : live) {
      cand[i].follow.reach = y;
      cand[i].follow.q = cand[i].check.q;
      cand[i].follow.track = {};
    }
    double frontier = y;
    while (!live.empty()) {
      const bool decided = live.size() == 1;
      frontier = decided ? L_ : std::min(L_, frontier + params_.lockstep_chunk);
      std::vector<FollowResult> step(live.size());
      forEach(live.size(), [&](std::size_t k) {
        const Option& o = cand[live[k]];
        step[k] = model_.follow({o.grasp.arm, o.grasp.grasp, o.follow.reach, o.follow.q}, frontier);
      });
      std::vector<std::size_t> still;
      for (std::size_t k = 0; k < live.size(); ++k) {
        Option& o = cand[live[k]];
        ++out_.stats.follows;
        out_.stats.followed += step[k].reach - o.follow.reach;
        appendTrack(o.follow.track, step[k].track);
        o.follow.reach = step[k].reach;
        o.follow.q = step[k].q;
        o.follow.stop = step[k].stop;
        if (step[k].stop == FollowStop::kLimit && step[k].reach < L_ - 1e-12) still.push_back(live[k]);
      }
      // Several candidates at the end of the path: all tie at the end; nothing is
      // left to decide, and they stop together.
      live = std::move(still);
    }
  }

  SearchResult finish(SearchStatus status) {
    out_.status = status;
    if (status == SearchStatus::kComplete) {
      for (const Selection& sel : stack_) {
        const Option& o = sel.options[sel.next - 1];
        Hold h;
        h.arm = o.grasp.arm;
        h.grasp = o.grasp.grasp;
        h.from = o.y;
        h.to = o.follow.reach;
        h.q_from = o.check.q;
        h.stop = o.follow.stop;
        h.track = o.follow.track;
        out_.holds.push_back(std::move(h));
      }
      // A hold ends where the next one takes over, which may be before its reach.
      for (std::size_t i = 0; i + 1 < out_.holds.size(); ++i) {
        Hold& h = out_.holds[i];
        h.to = out_.holds[i + 1].from;
        std::size_t keep = 0;
        while (keep < h.track.s.size() && h.track.s[keep] <= h.to + 1e-12) ++keep;
        h.track.s.resize(keep);
        h.track.q.resize(keep);
      }
    }
    return std::move(out_);
  }

  const SearchModel& model_;
  SearchParams params_;
  const DeadEndFn& on_dead_end_;
  const double L_;
  std::optional<tbb::task_arena> arena_;
  std::vector<Selection> stack_;
  SearchResult out_;
};

}  // namespace

SearchResult searchGraspSequence(const SearchModel& model, const SearchParams& params, const DeadEndFn& on_dead_end) {
  return Search(model, params, on_dead_end).run();
}

}  // namespace regrip::manipulation
