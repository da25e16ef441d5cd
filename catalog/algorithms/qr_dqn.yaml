id: qr_dqn
name: Quantile Regression DQN
aliases: [QR-DQN, QRDQN]
family: value_based
year: 2017
summary: Distributional DQN that learns a fixed set of return quantiles per action with quantile regression.
description: >-
  QR-DQN replaces DQN's single action value with a distribution over returns, represented by
  a fixed number of quantiles per action and trained with an asymmetric Huber loss (quantile
  regression). Acting is still greedy on the mean of the quantiles, but learning the whole
  distribution gives a richer training signal and is usually more sample-efficient than DQN.
  It is the distributional method in sb3-contrib and a sensible upgrade from DQN for discrete
  actions.
references:
  - title: Distributional Reinforcement Learning with Quantile Regression
    authors: [Will Dabney, Mark Rowland, Marc G. Bellemare, Remi Munos]
    year: 2017
    venue: AAAI 2018
    arxiv: "1710.10044"
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [discrete]
  state_spaces: [large]
  flags: [distributional]
ratings:
  stability: 4
  sample_efficiency: 4
  wall_clock: 3
  peak_performance: 4
  compute_efficiency: 4
  parallel_scaling: 2
  exploration: 2
  simplicity: 3
strengths:
  - More sample-efficient than DQN on most benchmarks for little extra code.
  - No fixed support to choose, unlike C51.
  - The SB3 tips guide's recommendation for discrete actions in a single process.
weaknesses:
  - Discrete actions only.
  - Slower per step than DQN (one output per quantile and action).
when_to_use:
  - Discrete actions, one process, and samples that cost something.
  - A stronger baseline than DQN with the same interface.
pitfalls:
  - Too few quantiles lose the benefit; too many slow every step.
  - Shares DQN's exploration weakness on sparse rewards.
key_hyperparameters:
  - name: n_quantiles
    typical: 200
    description: Quantiles per action (a policy_kwargs entry in sb3-contrib).
  - name: target_update_interval
    typical: 10000
    description: Steps between target-network copies.
  - name: exploration_fraction
    typical: 0.005
    description: Share of training over which epsilon is annealed.
implementations:
  - library: sb3_contrib
    path: sb3_contrib.QRDQN
  - library: tianshou
    path: tianshou.algorithm.QRDQN
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.QRDQNPolicy.
related:
  - id: dqn
    relation: improves_on
    note: Learns the return distribution instead of its mean.
  - id: c51
    relation: alternative_to
    note: C51 uses a fixed support of atoms; QR-DQN learns the quantile locations.
  - id: iqn
    relation: alternative_to
    note: IQN samples quantile fractions instead of fixing them.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/qrdqn.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 100000
      policy: MlpPolicy
    presets:
      CartPole-v1:
        source: "RL Baselines3 Zoo hyperparams/qrdqn.yml CartPole-v1 (# Tuned); benchmark.md: 500.0 +/- 0.0 after 50k steps"
        tuned: true
        values:
          n_timesteps: 50000
          learning_rate: 2.3e-3
          batch_size: 64
          buffer_size: 100000
          learning_starts: 1000
          gamma: 0.99
          target_update_interval: 10
          train_freq: 256
          gradient_steps: 128
          exploration_fraction: 0.16
          exploration_final_eps: 0.04
          policy_kwargs: {net_arch: [256, 256], n_quantiles: 10}
      MountainCar-v0:
        source: "RL Baselines3 Zoo hyperparams/qrdqn.yml MountainCar-v0 (# Tuned); benchmark.md: -106.0 +/- 15.5 after 120k steps"
        tuned: true
        values:
          n_timesteps: 120000
          learning_rate: 4.0e-3
          batch_size: 128
          buffer_size: 10000
          learning_starts: 1000
          gamma: 0.98
          target_update_interval: 600
          train_freq: 16
          gradient_steps: 8
          exploration_fraction: 0.2
          exploration_final_eps: 0.07
          policy_kwargs: {net_arch: [256, 256], n_quantiles: 25}
      Acrobot-v1:
        source: "RL Baselines3 Zoo hyperparams/qrdqn.yml Acrobot-v1 (# Tuned); benchmark.md: -69.1 +/- 10.0 after 100k steps"
        tuned: true
        values:
          n_timesteps: 100000
          learning_rate: 6.3e-4
          batch_size: 128
          buffer_size: 50000
          learning_starts: 0
          gamma: 0.99
          target_update_interval: 250
          train_freq: 4
          gradient_steps: -1
          exploration_fraction: 0.12
          exploration_final_eps: 0.1
          policy_kwargs: {net_arch: [256, 256], n_quantiles: 25}
      LunarLander-v3:
        source: "RL Baselines3 Zoo hyperparams/qrdqn.yml LunarLander-v2 (same task; gymnasium 1.0 renamed it v3; # Tuned); benchmark.md: 70.2 +/- 225.5 after 100k steps. Needs Box2D."
        tuned: true
        values:
          n_timesteps: 100000
          learning_rate: {schedule: linear, start: 1.5e-3}
          batch_size: 128
          buffer_size: 100000
          learning_starts: 10000
          gamma: 0.995
          target_update_interval: 1
          train_freq: 256
          gradient_steps: -1
          exploration_fraction: 0.24
          exploration_final_eps: 0.18
          policy_kwargs: {net_arch: [256, 256], n_quantiles: 170}
