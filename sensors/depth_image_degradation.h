#pragma once
// The training degradation of the points (sensors/degradation.h) applied to a depth image that a
// policy reads (the depth-CNN baseline), so that one DegradationConfig degrades every policy's
// camera input alike: a protocol's test-time point loss or camera failure reaches the depth CNN as
// it reaches UniPoint, and training sees the paper's degradation on either input.
//
// Per image, in degrade_cloud()'s order:
//   failed camera -> every pixel invalid (0);
//   dropout       -> each valid pixel invalid with probability `dropout` (one draw per valid pixel);
//   noise         -> N(0, noise_sigma_m^2) added to each valid pixel's depth: the point noise of
//                    the camera's points along the optical axis (a depth image has only that axis);
//   outliers      -> round(outlier_fraction x valid pixels after dropout) pixels, drawn uniformly
//                    over the image, set to a depth uniform in [min_depth_m, max_depth_m] ("flying
//                    pixels"; the points' outliers are uniform in the crop box, the region the
//                    policy sees, and [min, max] is the image's counterpart: what the encoder reads).
// The frame lag is the sensor rig's (the image a policy reads is as many frames old as the points).
// The noise never takes a pixel below min_depth_m: 0 means invalid, and nearer than the minimum
// the camera cannot measure.

#include <cstdint>

#include "sensors/camera_d435i.h"
#include "sensors/degradation.h"

namespace unipoint {

// The streams of one episode's image degradation: separate from the points' (switching the image
// operators leaves the tokens' draws unchanged), one per operator as there.
DegradationStreams make_depth_image_streams(std::uint64_t run_seed, std::uint64_t env,
                                            std::uint64_t episode);

// Degrades `image` in place as above. `camera_off`: this camera's modality failure.
void degrade_depth_image(const DegradationConfig& config, bool camera_off, float min_depth_m,
                         float max_depth_m, DegradationStreams* rng, DepthImage* image);

}  // namespace unipoint
