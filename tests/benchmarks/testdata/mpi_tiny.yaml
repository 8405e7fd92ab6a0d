# A protocol small enough to run twice in a test (one process, then 2 MPI ranks): 12 episodes of
# the untrained blind network, an odd number per shard so that ranks get unequal shares,
# two levels and two conditions so that both report figures are drawn.
name: mpi_tiny
run_seed: 3
methods: [blind]
terrains: [stairs, beam, barrier]
levels: [0, 9]
conditions:
  - {name: nominal}
  - {name: lidar_off, degradation: {lidar_off: true}}
training_seeds: 1
envs: 1
rollouts: 1
command_vx_mps: 1.0
