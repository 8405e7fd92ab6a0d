#include "terrains/barrier.h"

#include <stdexcept>

namespace unipoint {

TrackSection build_barrier(const BarrierParams& p, const TrackLayout& layout, double x0) {
  require_positive("barrier", "barrier_height", p.barrier_height_m);
  require_positive("barrier", "thickness", p.thickness_m);
  require_positive("barrier", "spacing", p.spacing_m);
  require_positive("barrier", "lead", p.lead_m);
  if (p.barriers < 1) throw std::runtime_error("barrier: barriers must be at least 1");
  if (p.thickness_m >= p.spacing_m || p.thickness_m >= p.lead_m) {
    throw std::runtime_error("barrier: thickness must be below spacing and lead");
  }
  const double half = 0.5 * layout.width_m;
  TrackSection s;
  s.length_m = 2.0 * p.lead_m + (p.barriers - 1) * p.spacing_m;
  s.blocks.push_back(track_column(layout, x0, x0 + s.length_m, 0.0, SurfaceKind::kGround));
  for (int i = 0; i < p.barriers; ++i) {
    const double xc = x0 + p.lead_m + i * p.spacing_m;
    s.blocks.push_back(make_box(xc - 0.5 * p.thickness_m, xc + 0.5 * p.thickness_m, -half, half,
                                0.0, p.barrier_height_m));
  }
  s.geometry = {{"barrier_thickness", p.thickness_m},
                {"barriers", static_cast<double>(p.barriers)},
                {"barrier_spacing", p.spacing_m},
                {"barrier_lead", p.lead_m}};
  return s;
}

}  // namespace unipoint
