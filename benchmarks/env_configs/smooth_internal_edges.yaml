# The paper's default environment with Bullet's internal-edge correction on the terrain
# (engine/internal_edge_contacts.h). `unipoint bench --env-config
# benchmarks/env_configs/smooth_internal_edges.yaml` beside a plain bench of the same protocol and
# policy pairs every episode with its twin (same seeds): the difference is what the correction
# changes in the contacts (session 22).
smooth_internal_edges: true
