#include "regrip/manipulation/verify_sequence.hpp"

#include <cmath>
#include <cstdio>

#include "regrip/core/error.hpp"

namespace regrip::manipulation {

void VerifyParams::validate() const {
  if (!(reach_tolerance >= 0) || !std::isfinite(reach_tolerance))
    throw InputError("", "reach_tolerance", "must be a finite number >= 0");
}

const char* toString(VerifyStatus s) {
  switch (s) {
    case VerifyStatus::kHolds:
      return "holds";
    case VerifyStatus::kEmpty:
      return "empty";
    case VerifyStatus::kBroken:
      return "broken";
    case VerifyStatus::kGraspRefused:
      return "grasp_refused";
    case VerifyStatus::kShortReach:
      return "short_reach";
    case VerifyStatus::kCannotLetGo:
      return "cannot_let_go";
  }
  return "?";
}

namespace {

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

SequenceVerification verifySequence(const SearchModel& model, const std::vector<Hold>& holds,
                                    const VerifyParams& params) {
  params.validate();
  SequenceVerification out;
  if (holds.empty()) {
    out.why = "no holds";
    return out;
  }
  const double L = model.pathLength();
  // Path distances are exact copies between holds (the search sets each `to` to
  // the next `from`); 1e-9 only absorbs printing round trips.
  constexpr double kSame = 1e-9;
  auto fail = [&](VerifyStatus st, int i, std::string why) {
    out.status = st;
    out.failed_hold = i;
    out.why = "hold " + std::to_string(i) + ": " + why;
    return out;
  };
  // The chain first: it needs no model call.
  for (std::size_t i = 0; i < holds.size(); ++i) {
    const Hold& h = holds[i];
    const double start = i == 0 ? 0.0 : holds[i - 1].to;
    if (std::abs(h.from - start) > kSame)
      return fail(VerifyStatus::kBroken, int(i),
                  fmt("starts at %.6f, not where the object is handed over (%.6f)", h.from, start));
    if (!(h.to > h.from)) return fail(VerifyStatus::kBroken, int(i), "makes no progress");
    if (i > 0 && h.arm == holds[i - 1].arm) return fail(VerifyStatus::kBroken, int(i), "the holder hands to itself");
  }
  if (std::abs(holds.back().to - L) > kSame)
    return fail(VerifyStatus::kBroken, int(holds.size()) - 1,
                fmt("ends at %.6f, not at the path's end %.6f", holds.back().to, L));

  ArmOnPath previous;  // the previous holder at the switch, from its verified follow
  for (std::size_t i = 0; i < holds.size(); ++i) {
    const Hold& h = holds[i];
    HoldVerification v;
    v.hold = int(i);
    const GraspCheck c = model.checkGrasp(h.arm, h.grasp, h.from, i == 0 ? nullptr : &previous);
    ++out.grasp_checks;
    v.verdict = c.verdict;
    if (!c.feasible()) {
      out.holds.push_back(v);
      return fail(VerifyStatus::kGraspRefused, int(i),
                  std::string("grasp refused at its start (") + toString(c.verdict) + ")");
    }
    const FollowResult f = model.follow({h.arm, h.grasp, h.from, c.q}, h.to);
    ++out.follows;
    v.reach = f.reach;
    v.stop = f.stop;
    out.holds.push_back(v);
    if (f.reach < h.to - params.reach_tolerance)
      return fail(VerifyStatus::kShortReach, int(i),
                  fmt("reaches %.6f, claims %.6f", f.reach, h.to) + " (" + toString(f.stop) + ")");
    previous = {h.arm, h.grasp, h.to, f.q};
  }
  if (!model.canLetGo(previous))
    return fail(VerifyStatus::kCannotLetGo, int(holds.size()) - 1, "cannot let go at the end of the path");
  out.status = VerifyStatus::kHolds;
  return out;
}

}  // namespace regrip::manipulation
