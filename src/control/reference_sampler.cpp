#include "slopenav/control/reference_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slopenav::control {

const char* toString(ReferenceSampling::Stop stop) {
  switch (stop) {
    case ReferenceSampling::Stop::HorizonFilled:
      return "horizon_filled";
    case ReferenceSampling::Stop::PathEnd:
      return "path_end";
    case ReferenceSampling::Stop::CorridorBorder:
      return "corridor_border";
  }
  return "unknown";
}

namespace {

bool insideCorridor(const msgs::Corridor& corridor, const Vec3& p, double tolerance) {
  for (const msgs::Halfspace& f : corridor.faces) {
    if (f.signedDistance(p) > tolerance) return false;
  }
  return true;
}

/// A point on a polyline: the segment it lies on and the distance travelled along that segment.
class PolylineWalker {
 public:
  explicit PolylineWalker(const std::vector<Vec3>& path) : path_(path), segments_(path.size() - 1) {}

  /// Moves to the point of the polyline closest to p.
  void moveToClosest(const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < segments_; ++s) {
      const Vec3 d = path_[s + 1] - path_[s];
      const double length2 = d.squaredNorm();
      const double t = length2 > 0.0 ? std::clamp((p - path_[s]).dot(d) / length2, 0.0, 1.0) : 0.0;
      const double dist2 = (path_[s] + t * d - p).squaredNorm();
      if (dist2 < best) {
        best = dist2;
        segment_ = s;
        along_ = t * std::sqrt(length2);
      }
    }
  }

  /// Moves `distance` further along the polyline, stopping at its end.
  void advance(double distance) {
    while (segments_ > 0) {
      const double length = segmentLength();
      if (along_ + distance <= length) {
        along_ += distance;
        return;
      }
      if (segment_ + 1 == segments_) {
        along_ = length;
        return;
      }
      distance -= length - along_;
      ++segment_;
      along_ = 0.0;
    }
  }

  bool atEnd() const { return segments_ == 0 || (segment_ + 1 == segments_ && along_ >= segmentLength()); }

  Vec3 point() const {
    if (segments_ == 0) return path_[0];
    const double length = segmentLength();
    if (length <= 0.0) return path_[segment_];
    return path_[segment_] + (along_ / length) * (path_[segment_ + 1] - path_[segment_]);
  }

 private:
  double segmentLength() const { return (path_[segment_ + 1] - path_[segment_]).norm(); }

  const std::vector<Vec3>& path_;
  std::size_t segments_;
  std::size_t segment_ = 0;
  double along_ = 0.0;
};

}  // namespace

ReferenceSampling sampleReferences(const std::vector<Vec3>& path, const msgs::Corridor& corridor,
                                   const Vec3& position, double spacing, std::vector<Vec3>& out,
                                   double tolerance) {
  ReferenceSampling result;
  PolylineWalker walker(path);
  walker.moveToClosest(position);
  bool entered = false;  // an earlier sample was inside the corridor
  bool stopped = false;
  Vec3 last_valid = walker.point();
  for (std::size_t n = 0; n < out.size(); ++n) {
    if (stopped) {
      out[n] = last_valid;
      continue;
    }
    if (n > 0) walker.advance(spacing);
    const Vec3 sample = walker.point();
    const bool inside = insideCorridor(corridor, sample, tolerance);
    if (!inside && entered) {
      result.stop = ReferenceSampling::Stop::CorridorBorder;
      stopped = true;
      out[n] = last_valid;
      continue;
    }
    entered = entered || inside;
    out[n] = last_valid = sample;
    ++result.valid;
    if (walker.atEnd() && n + 1 < out.size()) {
      result.stop = ReferenceSampling::Stop::PathEnd;
      stopped = true;
    }
  }
  return result;
}

}  // namespace slopenav::control
