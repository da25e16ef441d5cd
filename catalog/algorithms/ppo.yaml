id: ppo
name: Proximal Policy Optimization
aliases: [PPO, PPO-Clip]
family: policy_gradient
year: 2017
summary: On-policy actor-critic that keeps each update in an approximate trust region by clipping the probability ratio.
description: >-
  PPO collects a batch of fresh rollouts, estimates advantages (usually with GAE), and then
  takes several epochs of minibatch gradient steps on a surrogate objective whose probability
  ratio between the new and the old policy is clipped, so that no single update moves the policy
  far. It keeps most of TRPO's stability with only first-order optimisation, works with discrete
  and continuous actions, and scales well with many parallel environments, which is why it is the
  usual first choice when nothing else is known about the problem.
references:
  - title: Proximal Policy Optimization Algorithms
    authors: [John Schulman, Filip Wolski, Prafulla Dhariwal, Alec Radford, Oleg Klimov]
    year: 2017
    arxiv: "1707.06347"
  - title: High-Dimensional Continuous Control Using Generalized Advantage Estimation
    authors: [John Schulman, Philipp Moritz, Sergey Levine, Michael Jordan, Pieter Abbeel]
    year: 2015
    venue: ICLR 2016
    arxiv: "1506.02438"
    note: GAE, the advantage estimator PPO implementations use.
properties:
  model_access: none
  regimes: [on_policy]
  action_spaces: [discrete, continuous, multi_discrete]
  state_spaces: [small, large]
  flags: [trust_region]
ratings:
  stability: 5
  sample_efficiency: 2
  wall_clock: 4
  peak_performance: 4
  parallel_scaling: 5
  simplicity: 4
strengths:
  - Robust across a wide range of tasks with little tuning.
  - Handles discrete, continuous and multi-discrete actions with the same code.
  - Scales almost linearly with the number of parallel environments.
weaknesses:
  - Sample-hungry; every batch is discarded after a few epochs.
  - Sensitive to implementation details (advantage normalisation, value clipping, learning-rate annealing).
when_to_use:
  - The default when you have a fast simulator and no strong reason to choose something else.
  - Many parallel environments, or a cluster.
pitfalls:
  - Unnormalised observations or rewards in continuous control often stall learning; use VecNormalize.
  - Too large n_epochs or learning rate breaks the trust region in practice; watch the approximate KL and the clip fraction.
key_hyperparameters:
  - name: n_steps
    typical: 2048
    description: Rollout length per environment before each update.
  - name: clip_range
    typical: 0.2
    description: How far the probability ratio may move from 1 in one update.
  - name: n_epochs
    typical: 10
    description: Passes over each rollout batch.
  - name: gae_lambda
    typical: 0.95
    description: Bias-variance trade-off of the advantage estimate.
  - name: learning_rate
    typical: 3.0e-4
    description: Adam step size, often annealed linearly to zero.
implementations:
  - library: stable_baselines3
    path: stable_baselines3.PPO
  - library: rllib
    path: ray.rllib.algorithms.ppo.PPOConfig
  - library: cleanrl
    path: cleanrl/ppo.py
  - library: tianshou
    path: tianshou.algorithm.PPO
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.PPOPolicy.
related:
  - id: sac
    relation: alternative_to
    note: SAC is usually more sample-efficient for continuous control; PPO is simpler and parallelises better.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/ppo.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 100000
      policy: MlpPolicy
    presets:
      CartPole-v1:
        source: "RL Baselines3 Zoo hyperparams/ppo.yml CartPole-v1 (# Tuned); benchmark.md: 500.0 +/- 0.0 after 100k steps"
        tuned: true
        values:
          n_envs: 8
          n_timesteps: 100000
          n_steps: 32
          batch_size: 256
          gae_lambda: 0.8
          gamma: 0.98
          n_epochs: 20
          ent_coef: 0.0
          learning_rate: {schedule: linear, start: 1.0e-3}
          clip_range: {schedule: linear, start: 0.2}
      Pendulum-v1:
        source: "RL Baselines3 Zoo hyperparams/ppo.yml Pendulum-v1 (# Tuned); benchmark.md: -172.2 +/- 104.2 after 100k steps"
        tuned: true
        values:
          n_envs: 4
          n_timesteps: 100000
          n_steps: 1024
          gae_lambda: 0.95
          gamma: 0.9
          n_epochs: 10
          ent_coef: 0.0
          learning_rate: 1.0e-3
          clip_range: 0.2
          use_sde: true
          sde_sample_freq: 4
      MountainCar-v0:
        source: "RL Baselines3 Zoo hyperparams/ppo.yml MountainCar-v0 (not labelled); benchmark.md: -110.4 +/- 19.5 after 1M steps"
        tuned: true
        values:
          normalize: true
          n_envs: 16
          n_timesteps: 1000000
          n_steps: 16
          gae_lambda: 0.98
          gamma: 0.99
          n_epochs: 4
          ent_coef: 0.0
      MountainCarContinuous-v0:
        source: "RL Baselines3 Zoo hyperparams/ppo.yml MountainCarContinuous-v0 (# Tuned); benchmark.md: 88.3 +/- 2.6 after 20k steps"
        tuned: true
        values:
          normalize: true
          n_envs: 1
          n_timesteps: 20000
          batch_size: 256
          n_steps: 8
          gamma: 0.9999
          learning_rate: 7.77e-5
          ent_coef: 0.00429
          clip_range: 0.1
          n_epochs: 10
          gae_lambda: 0.9
          max_grad_norm: 5
          vf_coef: 0.19
          use_sde: true
          policy_kwargs: {log_std_init: -3.29, ortho_init: false}
      Acrobot-v1:
        source: "RL Baselines3 Zoo hyperparams/ppo.yml Acrobot-v1 (not labelled); benchmark.md: -73.5 +/- 18.2 after 1M steps"
        tuned: true
        values:
          normalize: true
          n_envs: 16
          n_timesteps: 1000000
          n_steps: 256
          gae_lambda: 0.94
          gamma: 0.99
          n_epochs: 4
          ent_coef: 0.0
      LunarLander-v3:
        source: "RL Baselines3 Zoo hyperparams/ppo.yml LunarLander-v2 (same task; gymnasium 1.0 renamed it v3; not labelled); benchmark.md: 242.1 +/- 31.8 after 1M steps. Needs Box2D."
        tuned: true
        values:
          n_envs: 16
          n_timesteps: 1000000
          n_steps: 1024
          batch_size: 64
          gae_lambda: 0.98
          gamma: 0.999
          n_epochs: 4
          ent_coef: 0.01
  - runner: rllib
