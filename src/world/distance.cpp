#include "slopenav/world/distance.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::world {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Classify p against the Voronoi regions of the triangle's vertices, edges and face.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double sum = va + vb + vc;
  if (sum > 0.0) return a + ab * (vb / sum) + ac * (vc / sum);
  // Degenerate (collinear) triangle: the closest of its three edges.
  Vec3 best = a + ab * closestParameterOnSegment(p, a, b);
  for (const Vec3& q : {Vec3(a + ac * closestParameterOnSegment(p, a, c)),
                        Vec3(b + (c - b) * closestParameterOnSegment(p, b, c))}) {
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

double closestParameterOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

double segmentDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  const Vec3 da = a1 - a0, db = b1 - b0, r = a0 - b0;
  const double aa = da.squaredNorm(), bb = db.squaredNorm(), f = db.dot(r);
  constexpr double kTiny = 1e-18;
  double s = 0.0, t = 0.0;
  if (aa <= kTiny && bb <= kTiny) return r.norm();
  if (aa <= kTiny) {
    t = std::clamp(f / bb, 0.0, 1.0);
  } else {
    const double c = da.dot(r);
    if (bb <= kTiny) {
      s = std::clamp(-c / aa, 0.0, 1.0);
    } else {
      const double ab = da.dot(db);
      const double denom = aa * bb - ab * ab;
      s = denom > 0.0 ? std::clamp((ab * f - c * bb) / denom, 0.0, 1.0) : 0.0;
      t = (ab * s + f) / bb;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((ab - c) / aa, 0.0, 1.0);
      }
    }
  }
  return ((a0 + da * s) - (b0 + db * t)).norm();
}

namespace {

SurfacePoint closestOnSphere(const Vec3& p, const Vec3& center, double radius) {
  const Vec3 v = p - center;
  const double len = v.norm();
  const Vec3 dir = len > 0.0 ? Vec3(v / len) : Vec3::UnitZ();
  return {len - radius, center + dir * radius};
}

Vec3 anyPerpendicular(const Vec3& w) {
  const Vec3 helper = std::fabs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return w.cross(helper).normalized();
}

}  // namespace

SurfacePoint closestOnRoundCone(const Vec3& p, const Vec3& a, double ra, const Vec3& b, double rb) {
  const Vec3 ab = b - a;
  const double d = ab.norm();
  // One sphere swallows the other: the hull is the bigger sphere.
  if (d <= std::fabs(ra - rb)) return ra >= rb ? closestOnSphere(p, a, ra) : closestOnSphere(p, b, rb);
  // In the plane of the axis and p: a at the origin, b at (d, 0), p at (x, y) with y >= 0. The
  // hull's boundary there is an arc of each circle joined by the common tangent, whose
  // outward normal is n = (sin th, cos th) with sin th = (ra - rb) / d.
  const Vec3 w = ab / d;
  const Vec3 q = p - a;
  const double x = q.dot(w);
  const Vec3 radial = q - x * w;
  const double y = radial.norm();
  const Vec3 e_radial = y > 1e-12 ? Vec3(radial / y) : anyPerpendicular(w);
  const double sin_th = (ra - rb) / d;
  const double cos_th = std::sqrt(std::max(0.0, 1.0 - sin_th * sin_th));
  // Position of p along the tangent line, measured from its touching point on sphere a.
  const double s = x * cos_th - y * sin_th;
  if (s <= 0.0) return closestOnSphere(p, a, ra);
  if (s >= d * cos_th) return closestOnSphere(p, b, rb);
  const double dist = x * sin_th + y * cos_th - ra;
  const Vec3 n = sin_th * w + cos_th * e_radial;
  return {dist, p - dist * n};
}

std::optional<double> intersectRaySphere(const Vec3& origin, const Vec3& unit_dir, const Vec3& center,
                                         double radius, double t_max) {
  const Vec3 oc = origin - center;
  const double b = oc.dot(unit_dir);
  const double c = oc.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;  // starts inside
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t < 0.0 || t > t_max) return std::nullopt;
  return t;
}

std::optional<double> intersectRayCapsule(const Vec3& origin, const Vec3& unit_dir, const Capsule& capsule,
                                          double t_max) {
  const Vec3 ba = capsule.b - capsule.a;
  const Vec3 oa = origin - capsule.a;
  const double r = capsule.radius;
  if ((oa - ba * closestParameterOnSegment(origin, capsule.a, capsule.b)).squaredNorm() <= r * r) return 0.0;
  // The capsule is the union of its lateral cylinder and its two end spheres, so its first hit
  // is the earliest first hit of the three (flat cylinder caps lie inside the spheres).
  std::optional<double> best;
  auto consider = [&](std::optional<double> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  const double baba = ba.squaredNorm();
  const double bard = ba.dot(unit_dir);
  const double baoa = ba.dot(oa);
  const double k2 = baba - bard * bard;
  if (baba > 0.0 && k2 > 1e-12 * baba) {
    const double k1 = baba * oa.dot(unit_dir) - baoa * bard;
    const double k0 = baba * oa.squaredNorm() - baoa * baoa - r * r * baba;
    const double h = k1 * k1 - k2 * k0;
    if (h < 0.0) return std::nullopt;  // misses the infinite cylinder, hence the capsule
    const double t = (-k1 - std::sqrt(h)) / k2;
    const double axial = baoa + t * bard;
    if (t >= 0.0 && t <= t_max && axial >= 0.0 && axial <= baba) consider(t);
  }
  consider(intersectRaySphere(origin, unit_dir, capsule.a, r, t_max));
  consider(intersectRaySphere(origin, unit_dir, capsule.b, r, t_max));
  return best;
}

}  // namespace slopenav::world
