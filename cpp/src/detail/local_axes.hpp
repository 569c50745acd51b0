// The local-axis form of a screw list (private header, not installed), mr::Model's
// forward kinematics and space Jacobian: the form of the Rust crate's Model.
//
// Each joint i gets a frame Xᵢ whose z axis is its screw axis (the origin a point of the
// axis), so that e^{[Sᵢ]θ} = Xᵢ Z(wᵢθ) Xᵢ⁻¹ with Z(φ) the rotation about z by φ together
// with the translation hφ along z (a revolute joint of pitch h), or the translation φ along
// z (a prismatic one). Then (Eq. 4.14)
//
//   e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M = X₁ Z₁ C₁ Z₂ C₂ ⋯ Zₙ Cₙ,   Cᵢ = Xᵢ⁻¹ Xᵢ₊₁,  Cₙ = Xₙ⁻¹ M,
//
// so each joint costs one sincos, the rotation of two columns and one constant product,
// instead of a Rodrigues exponential and a general product. The running product before
// joint i, Pᵢ = X₁ Z₁ C₁ ⋯ Zᵢ₋₁ Cᵢ₋₁ = (e^{[S₁]θ₁} ⋯ e^{[Sᵢ₋₁]θᵢ₋₁}) Xᵢ, carries joint i's
// axis in its third column and a point of it in its translation, which is all that the
// space Jacobian's column i (Eq. 5.11) needs: Jᵢ = wᵢ(z, p × z + h z).
//
// An axis whose v/‖ω‖ overflows (screw_of's near_prismatic) has no finite point to put Xᵢ
// on: such a joint keeps its own exponential (Xᵢ = I), as in the crate.
#ifndef MODERN_ROBOTICS_DETAIL_LOCAL_AXES_HPP
#define MODERN_ROBOTICS_DETAIL_LOCAL_AXES_HPP

#include <cmath>
#include <cstddef>
#include <vector>

#include "detail/chain.hpp"
#include "detail/spatial.hpp"
#include "detail/spatial_pair.hpp"

namespace mr::detail {

/// One joint of LocalAxes: it moves about (revolute, pitch `h`) or along (prismatic) the z
/// axis of its frame Xᵢ at `w` units per unit of θ; `c` = Cᵢ = Xᵢ⁻¹Xᵢ₊₁ (Cₙ = Xₙ⁻¹M).
struct LocalJoint {
  Rp c;
  double w = 1.0;
  double h = 0.0;
  bool revolute = true;
  bool general = false;  ///< near_prismatic: Xᵢ = I and the joint's own exponential
};

/// A screw list in the local-axis form, with the home frame M folded into the last joint.
struct LocalAxes {
  Rp first;                       ///< X₁ (M when there is no joint)
  std::vector<LocalJoint> joints;
  std::vector<Screw> general;     ///< per joint, prepared screws; empty unless one is general
};

/// A frame whose z axis is the unit vector u (x and y any right-handed orthonormal
/// completion) and whose origin is p.
inline Rp frame_about(const V3& u, const V3& p) {
  const V3 a = std::fabs(u.x) < 0.9 ? V3{1.0, 0.0, 0.0} : V3{0.0, 1.0, 0.0};
  V3 e1 = a - u * dot(a, u);
  e1 = e1 * (1.0 / norm3(e1));
  const V3 e2 = cross(u, e1);
  Rp x;
  const V3 cols[3] = {e1, e2, u};
  for (int j = 0; j < 3; ++j) {
    x.r.a[0][j] = cols[j].x;
    x.r.a[1][j] = cols[j].y;
    x.r.a[2][j] = cols[j].z;
  }
  x.p = p;
  return x;
}

/// The local form of the 6×n screw list `slist` (column-major), `tail` multiplied in after
/// the last joint. Allocates (once, when a Model is built).
inline LocalAxes local_axes(const double* slist, std::size_t n, const Rp& tail) {
  struct Part {
    Rp x;
    double w, h;
    bool revolute, general;
  };
  std::vector<Part> parts(n);
  bool any_general = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Screw e = screw_of(v6_of(slist + 6 * i));
    Part& p = parts[i];
    if (e.near_prismatic) {
      p = {Rp{}, e.w, 0.0, false, true};
      any_general = true;
    } else if (norm3(e.s.w) == 0.0) {
      // Prismatic: z along v/‖v‖ at speed ‖v‖ (a zero axis does not move).
      const double speed = norm3(e.s.v);
      const V3 u = speed > 0.0 ? e.s.v * (1.0 / speed) : V3{0.0, 0.0, 1.0};
      p = {frame_about(u, V3{}), speed, 0.0, false, false};
    } else {
      // Revolute, S = w(ω̂, v̂): pitch ω̂·v̂, and ω̂ × v̂ is a point of the axis.
      p = {frame_about(e.w_hat, cross(e.w_hat, e.v_hat)), e.w, dot(e.w_hat, e.v_hat), true,
           false};
    }
  }
  LocalAxes ax;
  ax.first = n > 0 ? parts[0].x : tail;
  ax.joints.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Rp& next = i + 1 < n ? parts[i + 1].x : tail;
    LocalJoint& j = ax.joints[i];
    j.c = parts[i].x.inv() * next;
    j.w = parts[i].w;
    j.h = parts[i].h;
    j.revolute = parts[i].revolute;
    j.general = parts[i].general;
  }
  if (any_general) {
    ax.general.reserve(n);
    for (std::size_t i = 0; i < n; ++i) ax.general.push_back(screw_of(v6_of(slist + 6 * i)));
  }
  return ax;
}

/// The running product of local_product and local_jacobian_space, column by column: the
/// rotation's three columns and the translation, each as its (x, y) entries in the two
/// lanes of a D2 and its z entry apart, so that a step's arithmetic is packed.
struct LocalFrame {
  D2 xy[4];
  double z[4];
};

MR_SPATIAL_INLINE LocalFrame local_frame(const Rp& t) {
  LocalFrame f;
  for (int k = 0; k < 3; ++k) {
    f.xy[k] = d2(t.r.a[0][k], t.r.a[1][k]);
    f.z[k] = t.r.a[2][k];
  }
  f.xy[3] = d2(t.p.x, t.p.y);
  f.z[3] = t.p.z;
  return f;
}

MR_SPATIAL_INLINE Rp rp_of(const LocalFrame& f) {
  Rp t;
  for (int k = 0; k < 3; ++k) {
    t.r.a[0][k] = f.xy[k][0];
    t.r.a[1][k] = f.xy[k][1];
    t.r.a[2][k] = f.z[k];
  }
  t.p = {f.xy[3][0], f.xy[3][1], f.z[3]};
  return t;
}

/// The running product after joint i from the one before it: P Z(wᵢθ) Cᵢ.
MR_SPATIAL_INLINE LocalFrame local_step(const LocalAxes& ax, std::size_t i, const LocalFrame& t,
                                        double theta) {
  const LocalJoint& j = ax.joints[i];
  if (j.general) return local_frame(rp_of(t) * screw_exp(ax.general[i], theta) * j.c);
  const double phi = j.w * theta;
  D2 xy0 = t.xy[0], xy1 = t.xy[1], pxy = t.xy[3];
  double z0 = t.z[0], z1 = t.z[1], pz = t.z[3];
  const D2 xy2 = t.xy[2];
  const double z2 = t.z[2];
  if (j.revolute) {
    double s, c;
    sin_cos(phi, s, c);
    const D2 a = xy0 * c + xy1 * s, b = xy1 * c - xy0 * s;
    const double az = z0 * c + z1 * s, bz = z1 * c - z0 * s;
    xy0 = a;
    xy1 = b;
    z0 = az;
    z1 = bz;
    const double hp = j.h * phi;
    pxy = pxy + xy2 * hp;
    pz = pz + z2 * hp;
  } else {
    pxy = pxy + xy2 * phi;
    pz = pz + z2 * phi;
  }
  const M3& cr = j.c.r;
  LocalFrame out;
  for (int k = 0; k < 3; ++k) {
    out.xy[k] = xy0 * cr.a[0][k] + xy1 * cr.a[1][k] + xy2 * cr.a[2][k];
    out.z[k] = z0 * cr.a[0][k] + z1 * cr.a[1][k] + z2 * cr.a[2][k];
  }
  const V3& cp = j.c.p;
  out.xy[3] = xy0 * cp.x + xy1 * cp.y + xy2 * cp.z + pxy;
  out.z[3] = z0 * cp.x + z1 * cp.y + z2 * cp.z + pz;
  return out;
}

/// Column i of the space Jacobian (Eq. 5.11) from the running product before joint i.
MR_SPATIAL_INLINE V6 local_space_column(const LocalAxes& ax, std::size_t i, const LocalFrame& t) {
  const LocalJoint& j = ax.joints[i];
  if (j.general) return rp_of(t).ad(ax.general[i].s);
  const V3 z{t.xy[2][0], t.xy[2][1], t.z[2]};
  const V3 p{t.xy[3][0], t.xy[3][1], t.z[3]};
  if (j.revolute) return {z * j.w, (cross(p, z) + z * j.h) * j.w};
  return {V3{}, z * j.w};
}

/// e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M (Eq. 4.14).
inline Rp local_product(const LocalAxes& ax, VecView theta) {
  LocalFrame t = local_frame(ax.first);
  for (std::size_t i = 0; i < ax.joints.size(); ++i) t = local_step(ax, i, t, theta[i]);
  return rp_of(t);
}

/// The space Jacobian (Eq. 5.11) into J (6×n column-major).
inline void local_jacobian_space(const LocalAxes& ax, VecView theta, double* J) {
  const std::size_t n = ax.joints.size();
  LocalFrame t = local_frame(ax.first);
  for (std::size_t i = 0; i < n; ++i) {
    store6(local_space_column(ax, i, t), J + 6 * i);
    if (i + 1 < n) t = local_step(ax, i, t, theta[i]);
  }
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_LOCAL_AXES_HPP
