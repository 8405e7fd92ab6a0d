#pragma once
// The observation and the action of the robot reflected in its base's sagittal (x-z) plane: what
// the mirror-image robot, in the mirror-image world, would observe and do. Each field's row is
// mapped by a signed permutation (out[k] = sign[k] * in[source[k]]):
//  - polar vectors (velocities, positions, gravity, offsets): y flips;
//  - axial vectors (angular velocities): x and z flip;
//  - joint-space vectors (actions, angles, velocities, per-link scales): robots/sagittal_mirror.h;
//  - the command (vx, vy, yaw rate): vy and the yaw rate flip;
//  - the gait clock: half a period on, so the left foot's schedule becomes the right's
//    (sin, cos of 2 pi (phase + 1/2) = -sin, -cos);
//  - the height map and the privileged height scan: the y index reverses (the grid is symmetric
//    about y = 0, engine/observation.h);
//  - tokens: each point's y flips (the frame encoding stays);
//  - depth images: columns reverse (both cameras sit on the sagittal plane looking along +-x, and
//    their principal point is the image centre, sensors/camera_d435i.cc).
// Each map is its own inverse (tested). The trainer's symmetry loss compares a policy's action with
// the mirror of its action on the mirrored observation (policies/, ppo.symmetry_loss_weight).

#include <cstdint>
#include <vector>

#include "engine/observation.h"
#include "robots/sagittal_mirror.h"

namespace unipoint {

struct SignedPermutation {
  std::vector<std::int64_t> source;
  std::vector<float> sign;

  std::int64_t size() const { return static_cast<std::int64_t>(source.size()); }
  void apply(const float* in, float* out) const;
};

class ObservationMirror {
 public:
  // `joints` must cover kNumActions joints; `num_tokens` is the token count N of the tokens field.
  explicit ObservationMirror(const JointMirror& joints, int num_tokens = kNumTokens);
  // A task's own maps (a test's control task): `fields` by ObsField value (kNumObsFields of them,
  // an empty one for a field the task does not fill), `action` over kNumActions.
  ObservationMirror(std::vector<SignedPermutation> fields, SignedPermutation action,
                    int num_tokens = kNumTokens);

  // The map of one row of field `f` (its row_size() floats).
  const SignedPermutation& field(ObsField f) const;
  // The map of one action (kNumActions floats).
  const SignedPermutation& action() const { return action_; }

  // Writes the mirror of the fields of `in` named in `mask` into `out` (allocated as `in`);
  // throws std::runtime_error naming a field whose shape is not the spec's.
  void mirror(const Observation& in, ObsFieldMask mask, Observation* out) const;

 private:
  std::vector<SignedPermutation> fields_;  // by ObsField value
  SignedPermutation action_;
  int num_tokens_;
};

}  // namespace unipoint
