#pragma once
// Certified motion checking (docs/collision.md): a motion between two states is
// accepted only when no point of any checked body can be in collision anywhere on
// it -- not only at sampled states. The rule, after Schwarzer, Saha and Latombe,
// "Adaptive dynamic collision checking for single and multiple articulated
// robots in complex environments" (IEEE T-RO 21(3), 2005), and the progressive /
// dichotomy continuous validation of HPP:
//
//   For a pair of bodies, let d0 and d1 be their separations at the ends of an
//   interval and D an upper bound on how far any point of one body moves relative
//   to the other over the interval. Every point in between is at least
//   (d0 + d1 - D) / 2 away (each end's separation shrinks at most by the distance
//   covered from it), so the interval is free of that pair when d0 + d1 > D.
//   Otherwise it is split in the middle, the separation measured there, and each
//   half judged the same way.
//
// A checked state where a pair is closer than `clearance` is a collision: so every
// bisection ends after at most log2(D / (2 clearance)) splits, and "free" means the
// bodies never touch along the motion. The displacement bounds are the caller's
// (robot/motion_bounds.hpp for joint motions: each joint's change times the largest
// distance from its axis of the bodies it moves, summed along the chain; for the
// object's own SE(3) motions |dp| + r dtheta); they must grow linearly along a
// straight motion, as both do (constant joint rates, constant-speed slerp).
//
// The driver walks a polyline of straight segments and carries, per pair, the
// separation still guaranteed since its last measurement: a pair 5 cm apart
// certifies many 5 mm segments with one distance query. Pairs are measured with a
// hint of how much separation would be enough, so a caller can answer from a
// bounding-sphere bound without FCL's narrow phase.
#include <cstdint>
#include <string>

namespace regrip::collision {

struct CertifyParams {
  /// Two bodies closer than this at a checked state count as touching [m]. FCL's
  /// distances are exact for primitives to its GJK tolerance (1e-6 m) and exact on
  /// meshes' triangles; 0.01 mm stays well above both and far below any gap a
  /// planner relies on (the ring's 1.5 mm in the card's holes).
  double clearance = 1e-5;
  /// Bisection depth guard per segment: an interval still unresolved after this
  /// many halvings is not certified (never reached while clearance > 0 and the
  /// displacement bound is below 2^max_depth * clearance, about 10 km).
  int max_depth = 40;
  /// @throws std::logic_error unless clearance > 0 and max_depth > 0.
  void validate() const;
};

/// A polyline of straight motions seen by the certifier: body pairs whose separation
/// can be measured at any state of a segment and whose relative displacement over a
/// segment is bounded. Implementations keep the current state (setState) and are
/// used from one thread.
class CertifiablePath {
 public:
  virtual ~CertifiablePath() = default;
  virtual int pairCount() const = 0;
  virtual int segmentCount() const = 0;
  /// Whether pair `pair` is checked on segment `segment` (an allowed contact is not:
  /// a gripper's fingers on the object it holds). A pair unchecked on a segment is
  /// measured afresh where it is checked again.
  virtual bool checked(int segment, int pair) const = 0;
  /// Whether the pair's bodies at the first state of `segment` (> 0) are exactly
  /// where they were at the last state of segment - 1. When not (a pose computed
  /// another way from there on), the pair is measured afresh.
  virtual bool continuesFrom(int segment, int pair) const = 0;
  /// Upper bound [m] on how far any point of one body of the pair moves relative to
  /// the other over the whole segment; over a fraction [s0, s1] of it the certifier
  /// uses (s1 - s0) times this value.
  virtual double displacement(int segment, int pair) const = 0;
  /// Puts the system at fraction s in [0, 1] of segment `segment` (0: its first
  /// state, 1: its last, which is the next segment's first).
  virtual void setState(int segment, double s) = 0;
  /// A lower bound [m] on the pair's separation at the current state; <= 0 when the
  /// bodies overlap. It may return any lower bound that is at least `enough` (a
  /// broad-phase bound) instead of the exact distance.
  virtual double separation(int pair, double enough) = 0;
  /// The pair's body names, for reports.
  virtual std::string pairName(int pair) const = 0;
};

struct [[nodiscard]] Certification {
  bool free = true;
  /// Where it failed: the segment, the fraction along it and the pair. A failure is
  /// a checked state whose separation is below clearance (`separation` holds it), or
  /// an interval left unresolved at max_depth (`unresolved`).
  int segment = -1;
  double s = 0;
  int pair = -1;
  double separation = 0;
  bool unresolved = false;
  std::uint64_t queries = 0;  ///< separation() calls
  std::uint64_t states = 0;   ///< setState() calls
};

/// Certifies every segment of `path` in order; stops at the first failure.
/// @throws std::logic_error from params.validate().
Certification certifyPath(CertifiablePath& path, const CertifyParams& params = {});

}  // namespace regrip::collision
