#include "policies/network_kind.h"

#include <stdexcept>

namespace unipoint {
namespace {

constexpr ObsFieldMask kProprio = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand);
constexpr ObsFieldMask kPoints = kProprio | field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);

}  // namespace

const std::vector<NetworkKindInfo>& network_kinds() {
  static const std::vector<NetworkKindInfo> kinds = {
      {NetworkKind::kUniPoint, "unipoint",
       "UniPoint: linear self-attention point encoder, proprio-queried cross-attention, 0.1 m voxels",
       kPoints, kNumTokens},
      {NetworkKind::kUniPointSoftmax, "unipoint_softmax",
       "UniPoint with standard softmax self-attention", kPoints, kNumTokens},
      {NetworkKind::kUniPointVoxel005, "unipoint_voxel005",
       "UniPoint on 0.05 m voxels (K = 640 per frame, 3200 tokens)", kPoints,
       8 * kNumTokens},
      {NetworkKind::kUniPointVoxel02, "unipoint_voxel02",
       "UniPoint on 0.2 m voxels (400 tokens)", kPoints, kNumTokens},
      {NetworkKind::kBlind, "blind", "Blind: proprio history + command only", kProprio, 0},
      {NetworkKind::kHeightSampling, "height_sampling",
       "Height sampling: 17 x 11 base-frame height map (0.1 m) + proprio",
       kProprio | field_bit(ObsField::kHeightMap), 0},
      {NetworkKind::kDepthCnn, "depth_cnn",
       "Depth-image CNN (DPL-style): front and rear 64 x 88 depth images + proprio",
       kProprio | field_bit(ObsField::kDepth), 0},
      {NetworkKind::kConcat, "concat",
       "Concat: UniPoint's point features through an MLP instead of cross-attention", kPoints,
       kNumTokens},
  };
  return kinds;
}

const NetworkKindInfo& network_kind_info(NetworkKind kind) {
  for (const auto& k : network_kinds())
    if (k.kind == kind) return k;
  throw std::runtime_error("unknown network kind id");
}

bool is_network_kind_name(std::string_view name) {
  for (const auto& k : network_kinds())
    if (k.name == name) return true;
  return false;
}

ObsFieldMask actor_fields(const NetworkConfig& config) {
  return network_kind_info(config.kind).actor_fields |
         (config.gait_clock ? field_bit(ObsField::kGaitClock) : 0u);
}

NetworkKind network_kind_from_name(std::string_view name) {
  std::string valid;
  for (const auto& k : network_kinds()) {
    if (k.name == name) return k.kind;
    valid += (valid.empty() ? "" : ", ") + std::string(k.name);
  }
  throw std::runtime_error("unknown network '" + std::string(name) + "': expected one of " +
                           valid);
}

NetworkKind policy_kind_from_name(std::string_view name) {
  if (name == "height") return NetworkKind::kHeightSampling;
  if (name == "cnn") return NetworkKind::kDepthCnn;
  try {
    return network_kind_from_name(name);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (or the short names height, cnn)");
  }
}

}  // namespace unipoint
