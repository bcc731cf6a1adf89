# ET-SAC learner, Table 2 (schema: etsac/agent/config.py SACConfig, whose Python defaults are
# these values, resolved for 2D: each value is written here only).
# B, b_s and H0 depend on the dimension (Table 2); an explicit override still wins.
actor_hidden: [320, 320, 160]
critic_hidden: [320, 320, 160, 80]
activation: relu
actor_lr: 3.0e-4  # lambda_omega
critic_lr: 3.0e-4  # lambda_theta
alpha_lr: 3.0e-4  # lambda_alpha
gamma: 0.99
tau: 0.005  # rho of the soft target update
init_alpha: 0.01  # open point: the rewards are of order 0.01 per step (docs/environment.md)
target_entropy: ${by_dim:${scenario.dim},-0.5,-3.0}  # H0
log_std_min: -20.0
log_std_max: 2.0
batch_size: ${by_dim:${scenario.dim},64,128}  # b_s
buffer_capacity: ${by_dim:${scenario.dim},50000,100000}  # B
learning_starts: 0  # 0: when |D| == B (Algorithm 1, line 27)
updates_per_step: 1
bootstrap_on_truncation: false
fused_critic: true
fused_adam: true
cuda_graph: false  # CUDA only: capture the update once as a CUDA graph and replay it (same maths)
actor_average: 0.0  # not in the paper (0: off): the deterministic policy is an average of the actor's weights
