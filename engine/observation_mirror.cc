#include "engine/observation_mirror.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace unipoint {
namespace {

// Builds a row map piece by piece: identity, polar or axial 3-vectors, a joint-space block.
struct Builder {
  SignedPermutation p;
  void same(int n) {
    for (int k = 0; k < n; ++k) put(static_cast<std::int64_t>(p.size()), 1.0f);
  }
  void put(std::int64_t source, float sign) {
    p.source.push_back(source);
    p.sign.push_back(sign);
  }
  void vector3(bool axial) {
    const std::int64_t o = p.size();
    put(o, axial ? -1.0f : 1.0f);
    put(o + 1, axial ? 1.0f : -1.0f);
    put(o + 2, axial ? -1.0f : 1.0f);
  }
  void joints(const JointMirror& j, bool with_sign) {
    const std::int64_t o = p.size();
    for (int i = 0; i < j.size(); ++i)
      put(o + j.partner[static_cast<std::size_t>(i)], with_sign ? j.sign[static_cast<std::size_t>(i)] : 1.0f);
  }
  // An nx x ny grid, x-major, whose y index reverses.
  void grid_flip_y(int nx, int ny) {
    const std::int64_t o = p.size();
    for (int ix = 0; ix < nx; ++ix)
      for (int iy = 0; iy < ny; ++iy) put(o + ix * ny + (ny - 1 - iy), 1.0f);
  }
};

SignedPermutation proprio_frame(const JointMirror& j) {
  Builder b;
  b.vector3(true);    // kAngVel
  b.vector3(false);   // kGravity
  b.joints(j, true);  // kPrevAction
  b.joints(j, true);  // kJointPos (relative to the mirror-symmetric default stance)
  b.joints(j, true);  // kJointVel
  return b.p;
}

SignedPermutation privileged(const JointMirror& j) {
  Builder b;
  b.grid_flip_y(kHeightMapNx, kHeightMapNy);  // kHeightScan
  b.vector3(false);                            // kBaseLinVel
  b.vector3(true);                             // kBaseAngVel
  b.vector3(false);                            // kGravity
  b.same(1);                                   // kBaseHeight
  b.joints(j, true);                           // kJointPos
  b.joints(j, true);                           // kJointVel
  b.same(2);                                   // kBaseMass, kPayload
  b.vector3(false);                            // kComOffset
  b.joints(j, false);                          // kLinkMassScale: a scale has no sign
  b.same(3);                                   // kActionDelay, kObsDelay, kFriction
  b.same(8);                                   // kTerrainFlag
  return b.p;
}

}  // namespace

void SignedPermutation::apply(const float* in, float* out) const {
  for (std::size_t k = 0; k < source.size(); ++k) out[k] = sign[k] * in[static_cast<std::size_t>(source[k])];
}

ObservationMirror::ObservationMirror(const JointMirror& joints, int num_tokens)
    : fields_(kNumObsFields), num_tokens_(num_tokens) {
  if (joints.size() != kNumActions)
    throw std::runtime_error("observation mirror: the joint mirror covers " + std::to_string(joints.size()) +
                             " joints, the observation has " + std::to_string(kNumActions));
  const SignedPermutation frame = proprio_frame(joints);
  auto& history = fields_[static_cast<std::size_t>(ObsField::kProprioHistory)];
  for (int t = 0; t < kProprioHistory; ++t)
    for (std::int64_t k = 0; k < frame.size(); ++k) {
      history.source.push_back(t * ProprioLayout::kSize + frame.source[static_cast<std::size_t>(k)]);
      history.sign.push_back(frame.sign[static_cast<std::size_t>(k)]);
    }
  fields_[static_cast<std::size_t>(ObsField::kCommand)] = {{0, 1, 2}, {1.0f, -1.0f, -1.0f}};
  fields_[static_cast<std::size_t>(ObsField::kGaitClock)] = {{0, 1}, {-1.0f, -1.0f}};
  Builder tokens, mask;
  for (int n = 0; n < num_tokens; ++n) {
    tokens.vector3(false);
    tokens.same(1);  // frame encoding
    mask.same(1);
  }
  fields_[static_cast<std::size_t>(ObsField::kTokens)] = tokens.p;
  fields_[static_cast<std::size_t>(ObsField::kTokenMask)] = mask.p;
  Builder height;
  height.grid_flip_y(kHeightMapNx, kHeightMapNy);
  fields_[static_cast<std::size_t>(ObsField::kHeightMap)] = height.p;
  Builder depth;  // each camera's image, columns reversed
  for (int c = 0; c < kDepthCameras; ++c)
    for (int v = 0; v < kDepthHeight; ++v) depth.grid_flip_y(1, kDepthWidth);
  fields_[static_cast<std::size_t>(ObsField::kDepth)] = depth.p;
  fields_[static_cast<std::size_t>(ObsField::kPrivileged)] = privileged(joints);
  Builder action;
  action.joints(joints, true);
  action_ = action.p;
}

ObservationMirror::ObservationMirror(std::vector<SignedPermutation> fields, SignedPermutation action,
                                     int num_tokens)
    : fields_(std::move(fields)), action_(std::move(action)), num_tokens_(num_tokens) {
  if (fields_.size() != static_cast<std::size_t>(kNumObsFields) || action_.size() != kNumActions)
    throw std::invalid_argument("observation mirror: expected " + std::to_string(kNumObsFields) +
                                " field maps and an action map of " + std::to_string(kNumActions));
}

const SignedPermutation& ObservationMirror::field(ObsField f) const {
  return fields_[static_cast<std::size_t>(f)];
}

void ObservationMirror::mirror(const Observation& in, ObsFieldMask mask, Observation* out) const {
  in.validate(mask, num_tokens_);
  out->allocate(in.batch, mask, num_tokens_);
  for (int f = 0; f < kNumObsFields; ++f) {
    if (!(mask & (1u << f))) continue;
    const FloatTensor& src = in.field(static_cast<ObsField>(f));
    FloatTensor& dst = out->field(static_cast<ObsField>(f));
    const SignedPermutation& map = fields_[static_cast<std::size_t>(f)];
    if (map.size() != src.row_size())
      throw std::runtime_error("observation mirror: field '" + std::string(obs_field_name(static_cast<ObsField>(f))) +
                               "' has rows of " + std::to_string(src.row_size()) + " floats, its map " +
                               std::to_string(map.size()));
    for (int b = 0; b < in.batch; ++b) map.apply(src.row(b).data(), dst.row(b).data());
  }
}

}  // namespace unipoint
