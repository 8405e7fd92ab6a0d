#pragma once
// The observation a policy reads, as one batch over B environments (DESIGN.md, data flow step 5).
// Torch-free on purpose: the engine fills it, policies, plug-ins and the CLI read it, and only
// policies/*.cc turn it into torch tensors. Names, shapes, units and frames are documented in
// docs/observation.md; a change of any of them bumps kObservationSpecVersion.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace unipoint {

// Bumped whenever a field's name, shape, unit, frame or layout changes; checkpoints and plug-ins
// record the version they were made for and are refused when it differs.
inline constexpr std::uint32_t kObservationSpecVersion = 1;

// Sizes fixed by the paper (Method section) and by this spec.
inline constexpr int kNumActions = 23;         // 12 leg, 3 waist, 8 arm joints
inline constexpr int kProprioDim = 75;         // see ProprioLayout
inline constexpr int kProprioHistory = 5;      // H, oldest first
inline constexpr int kCommandDim = 3;          // v_x, v_y (m/s, base yaw frame), yaw rate (rad/s)
inline constexpr int kTokensPerFrame = 80;     // K at 0.1 m voxels
inline constexpr int kTokenFrames = 5;         // G
inline constexpr int kNumTokens = kTokensPerFrame * kTokenFrames;  // 400
inline constexpr int kTokenDim = 4;            // x, y, z in base frame (m), frame encoding
inline constexpr int kHeightMapNx = 17;        // along base x, -0.8 .. 0.8 m
inline constexpr int kHeightMapNy = 11;        // along base y, -0.5 .. 0.5 m
inline constexpr float kHeightMapSpacing = 0.1f;  // m
inline constexpr int kDepthCameras = 2;        // front, rear
inline constexpr int kDepthHeight = 64;        // rows
inline constexpr int kDepthWidth = 88;         // columns
inline constexpr float kDepthMaxRange = 3.0f;  // m; no return and beyond range read this value
// The gait clock (not in the paper; an optional input for policies trained with a contact
// schedule, policies/configs/blind_gait_clock.yaml): (sin, cos) of 2 pi * phase, where
// phase = (episode time / kGaitPeriodS) mod 1 starts at 0 with every episode. Adding this field
// left every other field as it was, so kObservationSpecVersion stayed 1.
inline constexpr int kGaitClockDim = 2;
inline constexpr double kGaitPeriodS = 0.8;  // one left + right stride (s)
// phase in [0, 1) at episode time `time_s`
double gait_phase(double time_s);

// Offsets inside one proprio frame x_t (75 floats), in this order.
struct ProprioLayout {
  static constexpr int kAngVel = 0;          // base angular velocity w_B (rad/s), 3
  static constexpr int kGravity = 3;         // projected gravity g_B (unit vector), 3
  static constexpr int kPrevAction = 6;      // previous action a_{t-1} (policy units), 23
  static constexpr int kJointPos = 29;       // joint position minus default stance (rad), 23
  static constexpr int kJointVel = 52;       // joint velocity (rad/s), 23
  static constexpr int kSize = 75;
};

// Offsets inside the privileged (critic-only) vector, in this order.
struct PrivilegedLayout {
  static constexpr int kHeightScan = 0;       // ground z - base z on the height-map grid (m), 187
  static constexpr int kBaseLinVel = 187;     // v_B, noise-free (m/s), 3
  static constexpr int kBaseAngVel = 190;     // w_B, noise-free (rad/s), 3
  static constexpr int kGravity = 193;        // g_B, noise-free, 3
  static constexpr int kBaseHeight = 196;     // base z above the terrain below it (m), 1
  static constexpr int kJointPos = 197;       // noise-free, relative to default stance (rad), 23
  static constexpr int kJointVel = 220;       // noise-free (rad/s), 23
  static constexpr int kBaseMass = 243;       // torso mass incl. payload (kg), 1
  static constexpr int kPayload = 244;        // added payload (kg), 1
  static constexpr int kComOffset = 245;      // base centre-of-mass offset, base frame (m), 3
  static constexpr int kLinkMassScale = 248;  // mass factor of each actuated joint's child link, 23
  static constexpr int kActionDelay = 271;    // true action delay (s), 1
  static constexpr int kObsDelay = 272;       // true observation delay (s), 1
  static constexpr int kFriction = 273;       // ground friction coefficient, 1
  static constexpr int kTerrainFlag = 274;    // one-hot terrain type (8 types), 8
  static constexpr int kSize = 282;
};
inline constexpr int kPrivilegedDim = PrivilegedLayout::kSize;

// The fields. Values are stable (they are bit positions in plug-in masks and wire ids).
enum class ObsField : std::uint32_t {
  kProprioHistory = 0,  // [B, 5, 75]
  kCommand = 1,         // [B, 3]
  kTokens = 2,          // [B, N, 4], N = 400 at 0.1 m voxels
  kTokenMask = 3,       // [B, N], 1 valid, 0 padding
  kHeightMap = 4,       // [B, 17, 11]
  kDepth = 5,           // [B, 2, 64, 88]
  kPrivileged = 6,      // [B, 282]
  kGaitClock = 7,       // [B, 2] sin, cos of 2 pi * gait_phase(episode time)
};
inline constexpr int kNumObsFields = 8;

// A set of fields as a bit mask (bit i = ObsField i).
using ObsFieldMask = std::uint32_t;
constexpr ObsFieldMask field_bit(ObsField f) { return 1u << static_cast<std::uint32_t>(f); }
inline constexpr ObsFieldMask kAllObsFields = (1u << kNumObsFields) - 1;

// "proprio_history", "command", ...; the names used in docs, TorchScript dicts and the CLI.
std::string_view obs_field_name(ObsField f);
// Inverse of obs_field_name; throws std::runtime_error listing the valid names.
ObsField obs_field_from_name(std::string_view name);
// "proprio_history, command, tokens".
std::string describe_fields(ObsFieldMask mask);

// One named field: a contiguous row-major float buffer and its shape (shape[0] = B).
struct FloatTensor {
  std::vector<std::int64_t> shape;
  std::vector<float> data;

  // Resizes to `shape`, zero-filled.
  void resize(std::vector<std::int64_t> new_shape);
  std::int64_t numel() const;
  bool empty() const { return data.empty(); }
  // Floats per batch row (product of shape[1:]).
  std::int64_t row_size() const;
  std::span<float> row(std::int64_t b);
  std::span<const float> row(std::int64_t b) const;
  // "[1, 400, 4]"
  std::string shape_string() const;
};

// The batch. Fields a policy does not read may stay empty.
struct Observation {
  int batch = 0;
  FloatTensor proprio_history;  // [B, 5, 75] oldest frame first; ProprioLayout per frame
  FloatTensor command;          // [B, 3]
  FloatTensor tokens;           // [B, N, 4] (x, y, z)_B in m, frame encoding (see docs)
  FloatTensor token_mask;       // [B, N] 1 valid, 0 padding
  FloatTensor height_map;       // [B, 17, 11] ground z - base z (m), x-major
  FloatTensor depth;            // [B, 2, 64, 88] metric depth (m), front then rear camera
  FloatTensor privileged;       // [B, 282] PrivilegedLayout (critic only)
  FloatTensor gait_clock;       // [B, 2] sin, cos of 2 pi * gait phase

  FloatTensor& field(ObsField f);
  const FloatTensor& field(ObsField f) const;

  // Allocates (zero-filled) the fields in `mask` for `batch` environments; `num_tokens` is the
  // token count N (400 unless a voxel-size variant asks for another).
  void allocate(int batch, ObsFieldMask mask, int num_tokens = kNumTokens);
  // Throws std::runtime_error naming the first field in `mask` whose shape differs from the
  // spec ("observation field 'tokens': expected [2, 400, 4], got [2, 300, 4]").
  void validate(ObsFieldMask mask, int num_tokens = kNumTokens) const;
  // Number of tokens N (0 when tokens are absent).
  int num_tokens() const;
};

// The spec's shape of a field for `batch` environments.
std::vector<std::int64_t> expected_shape(ObsField f, int batch, int num_tokens = kNumTokens);

// Frame encoding of the token channel 3 for frame slot j (0 = oldest .. G-1 = newest):
// j / (G-1), i.e. 0 for the oldest frame and 1 for the current one (as sensors/token_stack.h).
float token_frame_encoding(int frame_slot, int frames = kTokenFrames);

}  // namespace unipoint
