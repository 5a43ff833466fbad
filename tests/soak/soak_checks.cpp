// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "soak/soak_checks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace enliven::soak {
namespace {

Quat Mul(const Quat& a, const Quat& b) {
  return {
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
Quat Conjugate(const Quat& q) { return {-q.x, -q.y, -q.z, q.w}; }
Quat Normalized(const Quat& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return n > 0 ? Quat{q.x / n, q.y / n, q.z / n, q.w / n} : Quat{};
}
Quat FromFloats(const float r[4]) { return Normalized({r[0], r[1], r[2], r[3]}); }
void Rotate(const Quat& q, const double v[3], double out[3]) {
  // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z).
  const double u[3] = {q.x, q.y, q.z};
  const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
  const double cc[3] = {u[1] * c[2] - u[2] * c[1], u[2] * c[0] - u[0] * c[2],
                        u[0] * c[1] - u[1] * c[0]};
  for (int k = 0; k < 3; ++k) out[k] = v[k] + 2.0 * (q.w * c[k] + cc[k]);
}
double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The first morph a driven expression moves, from its binding note ("moves blink_left (1),
// blink_right (1)": enl_binding_entry.note), or "".
std::string FirstMovedMorph(const char* note) {
  constexpr const char* kPrefix = "moves ";
  if (std::strncmp(note, kPrefix, std::strlen(kPrefix)) != 0) return "";
  const std::string rest = note + std::strlen(kPrefix);
  const size_t end = rest.find(" (");
  return end == std::string::npos ? "" : rest.substr(0, end);
}

}  // namespace

bool ResolveRigChannels(const enl_context* context, enl_rig rig, enl_character character,
                        RigChannels* out, std::string* error) {
  RigChannels r;
  enl_rig_info info{};
  if (enl_rig_get_info(context, rig, &info) != ENL_OK) {
    *error = std::string("enl_rig_get_info: ").append(enl_last_error());
    return false;
  }
  uint32_t morphs = 0;
  enl_character_get_morph_count(context, character, &morphs);
  for (uint32_t i = 0; i < morphs; ++i) {
    const char* name = nullptr;
    enl_character_get_morph_name(context, character, i, &name);
    r.morph_names.emplace_back(name ? name : "");
  }
  // Blinks: the ARKit channel when the rig has it, else the rig's own per-eye blink
  // expression (VRM's blinkLeft/blinkRight presets), through the morph it moves.
  std::string face[2], expression[2];
  for (uint32_t i = 0; i < info.binding_count; ++i) {
    enl_binding_entry e{};
    if (enl_rig_get_binding_entry(context, rig, i, &e) != ENL_OK) continue;
    for (int eye = 0; eye < 2; ++eye) {
      if (e.kind == ENL_BINDING_FACE &&
          std::strcmp(e.channel, eye == 0 ? "eyeBlinkLeft" : "eyeBlinkRight") == 0)
        face[eye] = e.bound_to;
      if (e.kind == ENL_BINDING_EXPRESSION && e.bound_to[0] != '\0' &&
          std::strcmp(e.channel, eye == 0 ? "expression blinkLeft" : "expression blinkRight") == 0)
        expression[eye] = FirstMovedMorph(e.note);
    }
  }
  for (int eye = 0; eye < 2; ++eye) {
    const std::string& name = !face[eye].empty() ? face[eye] : expression[eye];
    if (name.empty()) continue;
    const auto it = std::find(r.morph_names.begin(), r.morph_names.end(), name);
    if (it != r.morph_names.end()) r.blink[eye] = static_cast<int32_t>(it - r.morph_names.begin());
  }
  // Bones: roles, parents, rest rotations.
  std::vector<enl_rig_bone> bones(info.bone_count);
  int32_t breastbone = -1, chest = -1, neck = -1, head = -1;
  for (uint32_t i = 0; i < info.bone_count; ++i) {
    if (enl_rig_get_bone(context, rig, i, &bones[i]) != ENL_OK) {
      *error = std::string("enl_rig_get_bone: ").append(enl_last_error());
      return false;
    }
    const char* role = bones[i].role;
    const auto index = static_cast<int32_t>(i);
    if (std::strcmp(role, "breastbone") == 0) breastbone = index;
    if (std::strcmp(role, "chest") == 0) chest = index;
    if (std::strcmp(role, "neck") == 0) neck = index;
    if (std::strcmp(role, "head") == 0) head = index;
  }
  if (breastbone >= 0 && bones[breastbone].driven_index >= 0) {
    r.breath = bones[breastbone].driven_index;
    r.breath_is_breastbone = true;
    for (int k = 0; k < 3; ++k) r.breastbone_rest_scale[k] = bones[breastbone].scale[k];
  } else if (chest >= 0 && bones[chest].driven_index >= 0) {
    r.breath = bones[chest].driven_index;
  }
  if (head >= 0 && bones[head].driven_index >= 0) {
    r.head = bones[head].driven_index;
    // The chain starts below the neck's parent when the neck is the head's ancestor.
    int32_t top = bones[head].parent;
    for (int32_t b = head; b >= 0; b = bones[b].parent)
      if (b == neck) top = bones[neck].parent;
    std::vector<int32_t> path;
    for (int32_t b = head; b >= 0 && b != top; b = bones[b].parent) path.push_back(b);
    std::reverse(path.begin(), path.end());
    for (int32_t b : path)
      r.chain.push_back({bones[b].driven_index, FromFloats(bones[b].rotation)});
    // The neck parent's model-space rest rotation, to bring the facing into its frame.
    Quat top_model;
    std::vector<int32_t> up_path;
    for (int32_t b = top; b >= 0; b = bones[b].parent) up_path.push_back(b);
    for (auto it = up_path.rbegin(); it != up_path.rend(); ++it)
      top_model = Normalized(Mul(top_model, FromFloats(bones[*it].rotation)));
    const Quat inverse = Conjugate(top_model);
    const double forward[3] = {info.forward[0], info.forward[1], info.forward[2]};
    const double up[3] = {info.up[0], info.up[1], info.up[2]};
    Rotate(inverse, forward, r.forward);
    Rotate(inverse, up, r.up);
  }
  r.resolved = true;
  *out = std::move(r);
  return true;
}

double HeadYawDeg(const RigChannels& rig, const enl_bone_pose* poses) {
  Quat now, rest;
  for (const RigChannels::ChainBone& b : rig.chain) {
    now = Mul(now, b.slot >= 0 ? FromFloats(poses[b.slot].rotation) : b.rest);
    rest = Mul(rest, b.rest);
  }
  double f[3];
  Rotate(Mul(now, Conjugate(rest)), rig.forward, f);
  const double along = Dot(f, rig.up);
  for (int k = 0; k < 3; ++k) f[k] -= along * rig.up[k];
  const double* a = rig.forward;
  const double cross[3] = {a[1] * f[2] - a[2] * f[1], a[2] * f[0] - a[0] * f[2],
                           a[0] * f[1] - a[1] * f[0]};
  return std::atan2(Dot(cross, rig.up), Dot(a, f)) * (180.0 / 3.14159265358979323846);
}

const char* WatchedChannelName(int channel) {
  switch (channel) {
    case kBlinkLeft:
      return "left eye's blink";
    case kBlinkRight:
      return "right eye's blink";
    case kBreath:
      return "breathing bone";
    case kHead:
      return "head rotation";
    default:
      return "?";
  }
}

int ReadChannel(const RigChannels& rig, int channel, const float* weights,
                const enl_bone_pose* poses, float out[4]) {
  switch (channel) {
    case kBlinkLeft:
    case kBlinkRight: {
      const int32_t m = rig.blink[channel - kBlinkLeft];
      if (m < 0) return 0;
      out[0] = weights[m];
      return 1;
    }
    case kBreath:
      if (rig.breath < 0) return 0;
      if (rig.breath_is_breastbone) {
        std::memcpy(out, poses[rig.breath].scale, 3 * sizeof(float));
        return 3;
      }
      std::memcpy(out, poses[rig.breath].rotation, 4 * sizeof(float));
      return 4;
    case kHead:
      if (rig.head < 0) return 0;
      std::memcpy(out, poses[rig.head].rotation, 4 * sizeof(float));
      return 4;
    default:
      return 0;
  }
}

// ---- First and last hour -----------------------------------------------------------------

HourStats::HourStats(double seconds, const std::vector<uint32_t>& morphs,
                     const std::vector<std::string>& rig_names)
    : seconds_(seconds), rig_names_(rig_names), morph_names_(morphs.size()) {
  figures_ = kFirstWeight;
  for (uint32_t m : morphs) {
    first_weight_.push_back(static_cast<uint32_t>(figures_));
    figures_ += static_cast<int>(m);
  }
  for (std::vector<Cluster>& hour : clusters_)
    hour.resize(static_cast<size_t>(kBlocksPerHour) * static_cast<size_t>(figures_));
}

int HourStats::HourOf(double t) const {
  if (t < 3600.0) return 0;
  if (t >= seconds_ - 3600.0) return 1;
  return -1;
}

void HourStats::Add(const Sample& s) {
  const int hour = HourOf(s.t);
  if (hour < 0) return;
  const double start = hour == 0 ? 0.0 : seconds_ - 3600.0;
  const int block =
      std::clamp(static_cast<int>((s.t - start) / kBlockSeconds), 0, kBlocksPerHour - 1);
  Cluster* c = &clusters_[hour][static_cast<size_t>(block) * static_cast<size_t>(figures_)];
  if (s.shows_blinks) {
    c[kBlinksPerMin].sum += s.blinks;
    c[kBlinksPerMin].n += s.elapsed / 60.0;
  }
  if (s.shows_breaths) {
    c[kBreathsPerMin].sum += s.breaths;
    c[kBreathsPerMin].n += s.elapsed / 60.0;
  }
  if (std::isfinite(s.yaw_deg)) {
    c[kHeadYaw].sum += std::fabs(s.yaw_deg);
    c[kHeadYaw].n += 1;
  }
  Cluster* w = c + first_weight_[s.rig];
  for (uint32_t m = 0; m < s.morphs; ++m) {
    w[m].sum += s.weights[m];
    w[m].n += 1;
  }
}

std::string HourStats::FigureName(int figure) const {
  switch (figure) {
    case kBlinksPerMin:
      return "blinks per minute";
    case kBreathsPerMin:
      return "breaths per minute";
    case kHeadYaw:
      return "|head yaw| (deg)";
    default:
      break;
  }
  for (size_t r = first_weight_.size(); r-- > 0;) {
    if (static_cast<uint32_t>(figure) < first_weight_[r]) continue;
    const size_t m = static_cast<size_t>(figure) - first_weight_[r];
    std::string name = "weight ";
    name.append(rig_names_[r]).append(" '");
    name.append(m < morph_names_[r].size() ? morph_names_[r][m] : std::to_string(m));
    return name.append("'");
  }
  return "?";
}

std::vector<HourComparison> HourStats::Compare(double alpha) const {
  std::vector<HourComparison> out;
  for (int f = 0; f < figures_; ++f) {
    HourComparison c;
    c.name = FigureName(f);
    double var[2] = {};
    bool enough = true;
    for (int h = 0; h < 2; ++h) {
      std::vector<Cluster> clusters;
      for (int b = 0; b < kBlocksPerHour; ++b) {
        const Cluster& k = clusters_[h][static_cast<size_t>(b * figures_ + f)];
        if (k.n > 0) clusters.push_back(k);
      }
      double sum = 0, n = 0;
      for (const Cluster& k : clusters) {
        sum += k.sum;
        n += k.n;
      }
      c.clusters[h] = static_cast<int>(clusters.size());
      if (c.clusters[h] < kMinClusters || !(n > 0)) {
        enough = false;
        continue;
      }
      c.mean[h] = sum / n;
      double ss = 0;
      for (const Cluster& k : clusters) ss += (k.sum - c.mean[h] * k.n) * (k.sum - c.mean[h] * k.n);
      const double k = c.clusters[h];
      var[h] = k / (k - 1.0) * ss / (n * n);
      c.se[h] = std::sqrt(var[h]);
    }
    // Not enough data, or a morph Enliven does not drive (0 throughout in both hours).
    if (!enough || (var[0] == 0 && var[1] == 0 && c.mean[0] == c.mean[1])) {
      out.push_back(c);
      continue;
    }
    c.tested = true;
    const double v = var[0] + var[1];
    c.t = v > 0 ? (c.mean[1] - c.mean[0]) / std::sqrt(v) : std::numeric_limits<double>::infinity();
    const double d0 = var[0] * var[0] / (c.clusters[0] - 1.0);
    const double d1 = var[1] * var[1] / (c.clusters[1] - 1.0);
    c.df = d0 + d1 > 0 ? v * v / (d0 + d1) : c.clusters[0] + c.clusters[1] - 2.0;
    out.push_back(c);
  }
  int tests = 0;
  for (const HourComparison& c : out) tests += c.tested ? 1 : 0;
  for (HourComparison& c : out) {
    if (!c.tested) continue;
    c.bound = StudentUpperQuantile(alpha / (2.0 * tests), c.df);
    c.differs = !(std::fabs(c.t) <= c.bound);
  }
  return out;
}

double NormalUpperQuantile(double p) {
  // Bisection on the exact tail 0.5 erfc(z / sqrt 2): 200 halvings of [-40, 40].
  double lo = -40, hi = 40;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double StudentUpperQuantile(double p, double df) {
  const double z = NormalUpperQuantile(p);
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
  const double g1 = (z3 + z) / 4.0;
  const double g2 = (5 * z5 + 16 * z3 + 3 * z) / 96.0;
  const double g3 = (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / 384.0;
  const double g4 = (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / 92160.0;
  return z + g1 / df + g2 / (df * df) + g3 / (df * df * df) + g4 / (df * df * df * df);
}

}  // namespace enliven::soak
