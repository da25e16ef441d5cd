id: sac
name: Soft Actor-Critic
aliases: [SAC]
family: off_policy_actor_critic
year: 2018
summary: Off-policy maximum-entropy actor-critic with twin Q-functions and an automatically tuned temperature.
description: >-
  SAC trains a stochastic policy to maximise return plus the entropy of its actions, learning
  two Q-functions from a replay buffer and using the smaller of their estimates as the target.
  The entropy temperature is tuned automatically to hit a target entropy, so exploration needs
  little hand tuning. It is the usual first choice for continuous control when environment
  samples are expensive.
references:
  - title: "Soft Actor-Critic: Off-Policy Maximum Entropy Deep Reinforcement Learning with a Stochastic Actor"
    authors: [Tuomas Haarnoja, Aurick Zhou, Pieter Abbeel, Sergey Levine]
    year: 2018
    venue: ICML 2018
    arxiv: "1801.01290"
  - title: Soft Actor-Critic Algorithms and Applications
    authors: [Tuomas Haarnoja, Aurick Zhou, Kristian Hartikainen, George Tucker, Sehoon Ha, Jie Tan, Vikash Kumar, Henry Zhu, Abhishek Gupta, Pieter Abbeel, Sergey Levine]
    year: 2018
    arxiv: "1812.05905"
    note: Adds the automatic temperature adjustment most implementations use.
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [continuous]
  state_spaces: [large]
  flags: [entropy_regularised]
ratings:
  stability: 4
  sample_efficiency: 4
  wall_clock: 3
  peak_performance: 5
  compute_efficiency: 3
  parallel_scaling: 2
  exploration: 3
  simplicity: 3
strengths:
  - Among the most sample-efficient model-free methods for continuous control.
  - Robust to hyperparameters thanks to the automatic entropy temperature.
  - Stochastic policy explores by itself; no action noise to tune.
weaknesses:
  - Continuous actions only in SB3 (discrete variants exist elsewhere).
  - Slower per environment step than on-policy methods (a gradient step per step).
  - Gains little from many parallel environments.
when_to_use:
  - Continuous actions and expensive samples (robots, slow simulators).
  - Goal-conditioned tasks together with HER.
pitfalls:
  - Actions must be scaled to [-1, 1]; SB3 squashes with tanh and rescales to the Box bounds.
  - A huge or unbounded action space makes the target entropy meaningless.
  - Setting train_freq and gradient_steps badly (e.g. one update per 100 steps) wastes its efficiency.
key_hyperparameters:
  - name: learning_rate
    typical: 3.0e-4
    description: Adam step size for actor, critics and temperature.
  - name: buffer_size
    typical: 1000000
    description: Replay buffer capacity.
  - name: tau
    typical: 0.005
    description: Polyak averaging rate of the target critics.
  - name: ent_coef
    typical: auto
    description: Entropy temperature; 'auto' learns it towards the target entropy.
implementations:
  - library: stable_baselines3
    path: stable_baselines3.SAC
  - library: rllib
    path: ray.rllib.algorithms.sac.SACConfig
  - library: cleanrl
    path: cleanrl/sac_continuous_action.py
  - library: tianshou
    path: tianshou.algorithm.SAC
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.SACPolicy.
related:
  - id: ppo
    relation: alternative_to
    note: PPO is simpler and parallelises better; SAC needs far fewer samples in continuous control.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/sac.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 50000
      policy: MlpPolicy
    presets:
      Pendulum-v1:
        source: "RL Baselines3 Zoo hyperparams/sac.yml Pendulum-v1 (not labelled); benchmark.md: -157.0 +/- 88.7 after 20k steps"
        tuned: true
        values:
          n_timesteps: 20000
          learning_rate: 1.0e-3
      MountainCarContinuous-v0:
        source: "RL Baselines3 Zoo hyperparams/sac.yml MountainCarContinuous-v0 (# Tuned); benchmark.md: 94.7 +/- 1.1 after 50k steps"
        tuned: true
        values:
          n_timesteps: 50000
          learning_rate: 3.0e-4
          buffer_size: 50000
          batch_size: 512
          ent_coef: 0.1
          train_freq: 32
          gradient_steps: 32
          gamma: 0.9999
          tau: 0.01
          learning_starts: 0
          use_sde: true
          policy_kwargs: {log_std_init: -3.67, net_arch: [64, 64]}
      LunarLanderContinuous-v3:
        source: "RL Baselines3 Zoo hyperparams/sac.yml LunarLanderContinuous-v2 (same task, renamed v3 in gymnasium 1.0; not labelled); benchmark.md: 260.4 +/- 65.5 after 500k steps. Needs Box2D."
        tuned: true
        values:
          n_timesteps: 500000
          batch_size: 256
          learning_rate: {schedule: linear, start: 7.3e-4}
          buffer_size: 1000000
          ent_coef: auto
          gamma: 0.99
          tau: 0.01
          train_freq: 1
          gradient_steps: 1
          learning_starts: 10000
          policy_kwargs: {net_arch: [400, 300]}
  - runner: rllib
