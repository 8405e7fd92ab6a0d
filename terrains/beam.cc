#include "terrains/beam.h"

#include <stdexcept>

namespace unipoint {

TrackSection build_beam(const BeamParams& p, const TrackLayout& layout, double x0) {
  require_positive("beam", "beam_width", p.beam_width_m);
  require_positive("beam", "beam_length", p.beam_length_m);
  if (p.beam_width_m > layout.width_m) {
    throw std::runtime_error("beam: beam_width exceeds the track width");
  }
  const double x1 = x0 + p.beam_length_m;
  const double w = 0.5 * p.beam_width_m;
  TrackSection s;
  s.has_pit = true;
  s.blocks.push_back(pit_floor(layout, x0, x1));
  s.blocks.push_back(make_box(x0, x1, -w, w, layout.base_z_m, 0.0));
  s.length_m = p.beam_length_m;
  s.geometry = {{"beam_length", p.beam_length_m}, {"pit_depth", -layout.base_z_m}};
  return s;
}

}  // namespace unipoint
