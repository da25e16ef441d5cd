id: dqn
name: Deep Q-Network
aliases: [DQN, Deep Q-Learning]
family: value_based
year: 2013
summary: Q-learning with a neural network, an experience replay buffer and a slowly updated target network.
description: >-
  DQN learns action values with a neural network by regressing on one-step Q-learning targets
  computed with a periodically copied target network, sampling minibatches from a large replay
  buffer of past transitions so that updates are decorrelated and data is reused. It acts
  epsilon-greedily with an annealed epsilon. It is the starting point of the whole deep
  value-based family and remains a sound, cheap baseline for discrete actions.
references:
  - title: Playing Atari with Deep Reinforcement Learning
    authors: [Volodymyr Mnih, Koray Kavukcuoglu, David Silver, Alex Graves, Ioannis Antonoglou, Daan Wierstra, Martin Riedmiller]
    year: 2013
    venue: NIPS Deep Learning Workshop 2013
    arxiv: "1312.5602"
  - title: Human-level control through deep reinforcement learning
    authors: [Volodymyr Mnih, Koray Kavukcuoglu, David Silver, et al.]
    year: 2015
    venue: Nature 518, 529-533
    url: https://www.nature.com/articles/nature14236
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [discrete]
  state_spaces: [large]
ratings:
  stability: 3
  sample_efficiency: 3
  wall_clock: 4
  peak_performance: 3
  compute_efficiency: 5
  parallel_scaling: 2
  exploration: 2
  simplicity: 4
strengths:
  - Reuses every transition many times through replay; more sample-efficient than on-policy methods.
  - Cheap to run on one CPU core for small observation spaces.
  - Simple, well understood, and the base of many improvements (Double, Dueling, Rainbow).
weaknesses:
  - Discrete actions only.
  - Overestimates action values, which can destabilise learning (fixed by Double DQN).
  - Epsilon-greedy exploration fails on sparse rewards.
when_to_use:
  - Discrete actions, one process, limited compute.
  - A baseline before trying Rainbow-style improvements.
pitfalls:
  - Too small a replay buffer or too frequent target updates cause divergence.
  - Learning starts too early on an empty buffer; set learning_starts.
  - Rewards with very different scales need clipping or normalisation.
key_hyperparameters:
  - name: buffer_size
    typical: 1000000
    description: Replay buffer capacity in transitions.
  - name: target_update_interval
    typical: 10000
    description: Steps between copies of the online network into the target network.
  - name: exploration_fraction
    typical: 0.1
    description: Fraction of training over which epsilon is annealed to its final value.
  - name: learning_rate
    typical: 1.0e-4
    description: Adam step size.
implementations:
  - library: stable_baselines3
    path: stable_baselines3.DQN
  - library: rllib
    path: ray.rllib.algorithms.dqn.DQNConfig
  - library: cleanrl
    path: cleanrl/dqn.py
  - library: tianshou
    path: tianshou.algorithm.DQN
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.DQNPolicy.
related:
  - id: ppo
    relation: alternative_to
    note: PPO parallelises better; DQN reuses data and is cheaper per sample.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/dqn.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 100000
      policy: MlpPolicy
    presets:
      CartPole-v1:
        source: "RL Baselines3 Zoo hyperparams/dqn.yml CartPole-v1 (# Almost Tuned); benchmark.md: 500.0 +/- 0.0 after 50k steps"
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
          policy_kwargs: {net_arch: [256, 256]}
      MountainCar-v0:
        source: "RL Baselines3 Zoo hyperparams/dqn.yml MountainCar-v0 (# Tuned); benchmark.md: -100.8 +/- 9.9 after 120k steps"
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
          policy_kwargs: {net_arch: [256, 256]}
      Acrobot-v1:
        source: "RL Baselines3 Zoo hyperparams/dqn.yml Acrobot-v1 (# Tuned); benchmark.md: -76.6 +/- 11.8 after 100k steps"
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
          policy_kwargs: {net_arch: [256, 256]}
      LunarLander-v3:
        source: "RL Baselines3 Zoo hyperparams/dqn.yml LunarLander-v2 (same task; gymnasium 1.0 renamed it v3; # Tuned); benchmark.md: 154.4 +/- 79.2 after 100k steps. Needs Box2D."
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
          policy_kwargs: {net_arch: [256, 256]}
  - runner: rllib
