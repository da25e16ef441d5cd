id: trpo
name: Trust Region Policy Optimization
aliases: [TRPO]
family: policy_gradient
year: 2015
summary: On-policy policy gradient that solves for each update under a hard KL-divergence trust-region constraint.
description: >-
  TRPO improves a stochastic policy by maximising a surrogate advantage objective subject to a
  limit on the average KL divergence between the old and the new policy. It approximates the
  constrained step with conjugate gradients on the Fisher information matrix, then backtracks
  with a line search until the constraint and an improvement both hold. The result is
  reliable, monotone-looking progress with few knobs; PPO later reproduced most of its
  stability with first-order updates, but TRPO remains a strong baseline, especially for
  continuous control.
references:
  - title: Trust Region Policy Optimization
    authors: [John Schulman, Sergey Levine, Philipp Moritz, Michael I. Jordan, Pieter Abbeel]
    year: 2015
    venue: ICML 2015
    arxiv: "1502.05477"
properties:
  model_access: none
  regimes: [on_policy]
  action_spaces: [discrete, continuous, multi_discrete]
  state_spaces: [large]
  flags: [trust_region]
ratings:
  stability: 5
  sample_efficiency: 2
  wall_clock: 3
  peak_performance: 3
  compute_efficiency: 4
  parallel_scaling: 4
  exploration: 2
  simplicity: 2
strengths:
  - Very stable updates thanks to the explicit KL constraint.
  - Few hyperparameters matter; the KL limit is easy to reason about.
  - Works with any action space SB3 supports.
weaknesses:
  - Second-order machinery (conjugate gradient, line search) is complex to implement and slower per update.
  - Sample-hungry, like every on-policy method.
when_to_use:
  - When PPO is unstable on a problem and a hard trust region is wanted.
  - Continuous control with many parallel envs.
pitfalls:
  - A too-small target_kl makes progress crawl; a too-large one defeats the point.
  - Hard to combine with shared actor-critic networks or recurrent policies.
key_hyperparameters:
  - name: target_kl
    typical: 0.01
    description: Maximum average KL divergence per update.
  - name: n_steps
    typical: 2048
    description: Rollout length per env before each update.
  - name: cg_max_steps
    typical: 15
    description: Conjugate-gradient iterations per update.
  - name: n_critic_updates
    typical: 10
    description: Value-function gradient steps per rollout.
implementations:
  - library: sb3_contrib
    path: sb3_contrib.TRPO
  - library: tianshou
    path: tianshou.algorithm.TRPO
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.TRPOPolicy.
related:
  - id: natural_policy_gradient
    relation: improves_on
    note: Adds a KL line search to the natural-gradient step.
  - id: ppo
    relation: alternative_to
    note: PPO approximates the trust region with a clipped objective and first-order steps.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/trpo.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 100000
      policy: MlpPolicy
    presets:
      CartPole-v1:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml CartPole-v1 (# Tuned); benchmark.md: 500.0 +/- 0.0 after 100k steps"
        tuned: true
        values:
          n_envs: 2
          n_timesteps: 100000
          n_steps: 512
          batch_size: 512
          cg_damping: 1.0e-3
          gae_lambda: 0.98
          gamma: 0.99
          learning_rate: 1.0e-3
          n_critic_updates: 20
      Pendulum-v1:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml Pendulum-v1 (# Tuned); benchmark.md: -174.6 +/- 127.6 after 100k steps"
        tuned: true
        values:
          n_envs: 2
          n_timesteps: 100000
          n_steps: 1024
          gamma: 0.9
          n_critic_updates: 15
          use_sde: true
          sde_sample_freq: 4
      Acrobot-v1:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml Acrobot-v1 (# Tuned); benchmark.md: -83.1 +/- 18.6 after 100k steps"
        tuned: true
        values:
          normalize: true
          n_envs: 2
          n_timesteps: 100000
          n_steps: 1024
      MountainCar-v0:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml MountainCar-v0 (# Tuned); benchmark.md: -107.3 +/- 13.2 after 100k steps"
        tuned: true
        values:
          normalize: true
          n_envs: 2
          n_timesteps: 100000
          n_steps: 1024
          n_critic_updates: 20
      MountainCarContinuous-v0:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml MountainCarContinuous-v0 (# Tuned); benchmark.md: 92.5 +/- 0.4 after 50k steps"
        tuned: true
        values:
          normalize: true
          n_envs: 2
          n_timesteps: 50000
          use_sde: true
          sde_sample_freq: 4
      LunarLander-v3:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml LunarLander-v2 (same task; gymnasium 1.0 renamed it v3; # Tuned); benchmark.md: 133.2 +/- 112.2 after 200k steps. Needs Box2D."
        tuned: true
        values:
          n_envs: 2
          n_timesteps: 200000
          n_steps: 512
          cg_damping: 0.01
          gae_lambda: 0.98
          gamma: 0.99
          learning_rate: 1.0e-3
          n_critic_updates: 15
      LunarLanderContinuous-v3:
        source: "RL Baselines3 Zoo hyperparams/trpo.yml LunarLanderContinuous-v2 (same task, renamed v3 in gymnasium 1.0; # Tuned); benchmark.md: 262.4 +/- 21.4 after 200k steps. Needs Box2D."
        tuned: true
        values:
          normalize: true
          n_envs: 2
          n_timesteps: 100000
          n_steps: 1024
          n_critic_updates: 20
