#include "regrip/collision/certified_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "regrip/core/error.hpp"

namespace regrip::collision {

void CertifyParams::validate() const {
  REGRIP_CHECK(clearance > 0 && std::isfinite(clearance), "CertifyParams::clearance must be positive");
  REGRIP_CHECK(max_depth > 0, "CertifyParams::max_depth must be positive");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The separation that makes `d_other + d > D` hold, and at least the clearance.
inline double needed(double D, double d_other, double clearance) {
  return std::max(clearance, D - d_other + 1e-12 * (1 + std::abs(D)));
}

class Certifier {
 public:
  Certifier(CertifiablePath& path, const CertifyParams& params)
      : path_(path), params_(params), n_(path.pairCount()), margin_(n_, 0), known_(n_, 0), exact_(n_, 0) {}

  Certification run() {
    for (int k = 0; k < path_.segmentCount() && out_.free; ++k) segment(k);
    return out_;
  }

 private:
  struct Item {
    int pair;
    double d0, d1;
  };

  void set(int k, double s) {
    path_.setState(k, s);
    ++out_.states;
  }
  double measure(int pair, double enough) {
    ++out_.queries;
    return path_.separation(pair, enough);
  }
  bool fail(int k, double s, int pair, double d, bool unresolved = false) {
    out_.free = false;
    out_.segment = k;
    out_.s = s;
    out_.pair = pair;
    out_.separation = d;
    out_.unresolved = unresolved;
    return false;
  }

  // One segment: pairs measured where they are first checked, carried one-sided
  // while their margin covers the displacement, then judged two-sided at the
  // segment's end, then bisected.
  void segment(int k) {
    start_.clear();
    for (int p = 0; p < n_; ++p) {
      if (!path_.checked(k, p)) {
        known_[p] = 0;
        continue;
      }
      if (k > 0 && !path_.continuesFrom(k, p)) known_[p] = 0;
      if (!known_[p]) start_.push_back(p);
    }
    if (!start_.empty()) {
      set(k, 0);
      for (int p : start_) {
        const double d = measure(p, path_.displacement(k, p) + params_.clearance);
        if (d < params_.clearance) {
          fail(k, 0, p, d);
          return;
        }
        margin_[p] = d;
        known_[p] = 1;
        exact_[p] = 1;  // measured at this segment's first state
      }
    }
    end_.clear();
    for (int p = 0; p < n_; ++p) {
      if (!known_[p]) continue;
      const double D = path_.displacement(k, p);
      if (margin_[p] > D) {
        margin_[p] -= D;  // one-sided: every state of the segment is still apart
        exact_[p] = 0;
      } else {
        end_.push_back(p);
      }
    }
    if (end_.empty()) return;
    set(k, 1);
    items_.clear();
    for (int p : end_) {
      const double D = path_.displacement(k, p);
      const double d1 = measure(p, needed(D, margin_[p], params_.clearance));
      if (d1 < params_.clearance) {
        fail(k, 1, p, d1);
        return;
      }
      if (margin_[p] + d1 > D) {
        margin_[p] = d1;
        exact_[p] = 0;  // a value at the next segment's first state, maybe a broad-phase bound
      } else {
        items_.push_back({p, margin_[p], d1});
      }
    }
    if (items_.empty()) return;
    // The margin at the start may be a carried bound: measure it there.
    std::vector<Item> bisect;
    bool at_start = false;
    for (Item& it : items_) {
      const double D = path_.displacement(k, it.pair);
      if (!exact_[it.pair]) {
        if (!at_start) set(k, 0), at_start = true;
        it.d0 = measure(it.pair, needed(D, it.d1, params_.clearance));
      }
      margin_[it.pair] = it.d1;
      exact_[it.pair] = 0;
      if (!(it.d0 + it.d1 > D)) bisect.push_back(it);
    }
    if (!bisect.empty()) split(k, 0.0, 1.0, bisect, 1);
  }

  // The pairs of `items` are not certified on [s0, s1] of segment k: halve it.
  void split(int k, double s0, double s1, const std::vector<Item>& items, int depth) {
    if (!out_.free) return;
    const double mid = 0.5 * (s0 + s1), half = 0.5 * (s1 - s0);
    set(k, mid);
    std::vector<Item> left, right;
    for (const Item& it : items) {
      const double D = path_.displacement(k, it.pair) * half;
      const double dm = measure(it.pair, needed(D, std::min(it.d0, it.d1), params_.clearance));
      if (dm < params_.clearance) {
        fail(k, mid, it.pair, dm);
        return;
      }
      if (!(it.d0 + dm > D)) left.push_back({it.pair, it.d0, dm});
      if (!(dm + it.d1 > D)) right.push_back({it.pair, dm, it.d1});
    }
    if ((!left.empty() || !right.empty()) && depth >= params_.max_depth) {
      const Item& it = left.empty() ? right.front() : left.front();
      fail(k, mid, it.pair, std::min(it.d0, it.d1), true);
      return;
    }
    if (!left.empty()) split(k, s0, mid, left, depth + 1);
    if (!right.empty()) split(k, mid, s1, right, depth + 1);
  }

  CertifiablePath& path_;
  const CertifyParams& params_;
  const int n_;
  std::vector<double> margin_;  // per pair: separation still guaranteed at the current segment's start
  std::vector<char> known_;     // per pair: margin_ holds (the pair was checked without a break)
  std::vector<char> exact_;     // per pair: margin_ was measured at the current segment's first state
  std::vector<int> start_, end_;
  std::vector<Item> items_;
  Certification out_;
};

}  // namespace

Certification certifyPath(CertifiablePath& path, const CertifyParams& params) {
  params.validate();
  return Certifier(path, params).run();
}

}  // namespace regrip::collision
