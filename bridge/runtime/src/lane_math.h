// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Vectors and quaternions on lanes across characters (simd_lanes.h), for the runtime's
// passes (gaze_pose_pass.h, look_at_batch_pass.h): each operation is the one glm and
// pose_math.h do on floats, in the same order, so a pass gives the same bits on every width.

#include "enliven/animation/fast_trig.h"
#include "enliven/animation/simd_lanes.h"

namespace enliven::runtime::lane_math {

using animation::SinCosSmall;

template <class L>
struct V3 {
  L x, y, z;
};
template <class L>
struct Q {
  L w, x, y, z;
};

template <class L>
V3<L> Add(const V3<L>& a, const V3<L>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class L>
V3<L> Sub(const V3<L>& a, const V3<L>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class L>
V3<L> Scale(L s, const V3<L>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class L>
L Dot(const V3<L>& a, const V3<L>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class L>
V3<L> Cross(const V3<L>& x, const V3<L>& y) {
  return {x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y};
}
template <class L>
Q<L> Mul(const Q<L>& p, const Q<L>& q) {
  return {
      p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
      p.w * q.y + p.y * q.w + p.z * q.x - p.x * q.z, p.w * q.z + p.z * q.w + p.x * q.y - p.y * q.x};
}
template <class L>
Q<L> Conj(const Q<L>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}
// glm's quat * vec3: v + ((uv * w) + uuv) * 2 with uv = u x v, uuv = u x uv.
template <class L>
V3<L> Rotate(const Q<L>& q, const V3<L>& v) {
  const V3<L> u{q.x, q.y, q.z};
  const V3<L> uv = Cross(u, v);
  const V3<L> uuv = Cross(u, uv);
  // (Scale(s, v) is v * s bit for bit: float multiplication commutes.)
  return Add(v, Scale(L::Set(2.0f), Add(Scale(q.w, uv), uuv)));
}
template <class L>
Q<L> Select(typename L::Mask m, const Q<L>& a, const Q<L>& b) {
  return {Select(m, a.w, b.w), Select(m, a.x, b.x), Select(m, a.y, b.y), Select(m, a.z, b.z)};
}

// gaze_stage.cpp's TanSmall.
template <class L>
L TanSmall(L x) {
  const auto k = [](float v) { return L::Set(v); };
  const L x2 = x * x;
  return x * (k(1.0f) +
              x2 * (k(1.0f / 3.0f) +
                    x2 * (k(2.0f / 15.0f) + x2 * (k(17.0f / 315.0f) + x2 * k(62.0f / 2835.0f)))));
}

// pose_math.h's SmallRotation (see there why the series), on lanes.
template <class L>
Q<L> SmallRotation(L x, L y, L z) {
  const auto k = [](float v) { return L::Set(v); };
  const L hx = k(0.5f) * x, hy = k(0.5f) * y, hz = k(0.5f) * z;
  const L e = hx * hx + hy * hy + hz * hz;
  const L inv = k(1.0f) - e * (k(0.5f) - e * (k(0.375f) - e * k(0.3125f)));
  return {inv, hx * inv, hy * inv, hz * inv};
}

// animation::YawPitchRotation without libm, for |yaw|, |pitch| <= pi: yaw about up, then
// pitch (> 0 up) about the turned side axis.
template <class L>
Q<L> YawPitchRotation(L yaw, L pitch, const V3<L>& up, const V3<L>& side) {
  L sy, cy, sp, cp;
  SinCosSmall(L::Set(0.5f) * yaw, &sy, &cy);
  SinCosSmall(L::Set(-0.5f) * pitch, &sp, &cp);
  const Q<L> a{cy, up.x * sy, up.y * sy, up.z * sy};
  const Q<L> b{cp, side.x * sp, side.y * sp, side.z * sp};
  return Mul(a, b);
}

// The unit direction at yaw/pitch from `forward` (the forward axis of that rotation). The
// double angles from the half angles keep SinCosSmall in its range for |angle| <= pi.
template <class L>
V3<L> YawPitchDirection(L yaw, L pitch, const V3<L>& forward, const V3<L>& up, const V3<L>& side) {
  L sy, cy, sp, cp;
  SinCosSmall(L::Set(0.5f) * yaw, &sy, &cy);
  SinCosSmall(L::Set(0.5f) * pitch, &sp, &cp);
  const L s_yaw = L::Set(2.0f) * sy * cy, c_yaw = cy * cy - sy * sy;
  const L s_pitch = L::Set(2.0f) * sp * cp, c_pitch = cp * cp - sp * sp;
  return Add(Scale(c_pitch, Add(Scale(s_yaw, side), Scale(c_yaw, forward))), Scale(s_pitch, up));
}

}  // namespace enliven::runtime::lane_math
