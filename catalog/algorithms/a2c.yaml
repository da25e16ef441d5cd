id: a2c
name: Advantage Actor-Critic
aliases: [A2C, Synchronous Advantage Actor-Critic]
family: policy_gradient
year: 2016
summary: Synchronous on-policy actor-critic that takes one gradient step per short rollout from many parallel envs.
description: >-
  A2C runs several environment copies in lockstep, collects a few steps from each, and takes a
  single gradient step on a policy-gradient loss weighted by advantages from a learned value
  function, plus a value loss and an entropy bonus. It is the synchronous, batched form of the
  asynchronous A3C method and has no replay buffer, clipping or inner epochs, which makes it
  cheap per update and easy to read. It learns fast in wall-clock time on cheap simulators but
  wastes samples and is more sensitive to its learning rate than PPO.
references:
  - title: Asynchronous Methods for Deep Reinforcement Learning
    authors: [Volodymyr Mnih, Adria Puigdomenech Badia, Mehdi Mirza, Alex Graves, Timothy Lillicrap, Tim Harley, David Silver, Koray Kavukcuoglu]
    year: 2016
    venue: ICML 2016
    arxiv: "1602.01783"
    note: Introduces A3C; A2C is its synchronous variant, as implemented in SB3.
properties:
  model_access: none
  regimes: [on_policy]
  action_spaces: [discrete, continuous, multi_discrete]
  state_spaces: [large]
ratings:
  stability: 3
  sample_efficiency: 1
  wall_clock: 4
  peak_performance: 3
  compute_efficiency: 5
  parallel_scaling: 4
  exploration: 2
  simplicity: 5
strengths:
  - Very little machinery; each update is one gradient step on a small batch.
  - Cheap per step and happy on a laptop CPU.
  - Handles discrete, continuous and multi-discrete actions.
weaknesses:
  - Sample-hungry; every rollout is used once.
  - Less stable than PPO; a too-large learning rate can collapse the policy.
when_to_use:
  - A fast, simple on-policy baseline on a cheap simulator.
  - Teaching or debugging actor-critic code before moving to PPO.
pitfalls:
  - The default n_steps of 5 per env gives noisy gradients with few envs; use 8 or more parallel envs.
  - Continuous control without observation normalisation (VecNormalize) often stalls.
key_hyperparameters:
  - name: n_steps
    typical: 5
    description: Steps collected per env before each update.
  - name: learning_rate
    typical: 7.0e-4
    description: RMSprop step size in SB3's default setup.
  - name: ent_coef
    typical: 0.0
    description: Weight of the entropy bonus that keeps the policy exploring.
  - name: gae_lambda
    typical: 1.0
    description: Advantage estimator's bias-variance trade-off (1.0 is plain n-step returns).
implementations:
  - library: stable_baselines3
    path: stable_baselines3.A2C
  - library: tianshou
    path: tianshou.algorithm.A2C
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.A2CPolicy.
related:
  - id: a3c
    relation: variant_of
    note: A2C is the synchronous, batched form of A3C.
  - id: ppo
    relation: alternative_to
    note: PPO reuses each rollout for several epochs and is more stable; A2C is simpler and cheaper per update.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/a2c.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 200000
      policy: MlpPolicy
    presets:
      CartPole-v1:
        source: "RL Baselines3 Zoo hyperparams/a2c.yml CartPole-v1 (not labelled); benchmark.md: 500.0 +/- 0.0 after 500k steps"
        tuned: true
        values:
          n_envs: 8
          n_timesteps: 500000
          ent_coef: 0.0
      Acrobot-v1:
        source: "RL Baselines3 Zoo hyperparams/a2c.yml Acrobot-v1 (not labelled); benchmark.md: -83.4 +/- 17.2 after 500k steps"
        tuned: true
        values:
          normalize: true
          n_envs: 16
          n_timesteps: 500000
          ent_coef: 0.0
      MountainCar-v0:
        source: "RL Baselines3 Zoo hyperparams/a2c.yml MountainCar-v0 (not labelled); benchmark.md: -111.3 +/- 24.1 after 1M steps"
        tuned: true
        values:
          normalize: true
          n_envs: 16
          n_timesteps: 1000000
          ent_coef: 0.0
      Pendulum-v1:
        source: "RL Baselines3 Zoo hyperparams/a2c.yml Pendulum-v1 (# Tuned); benchmark.md: -163.0 +/- 103.2 after 1M steps"
        tuned: true
        values:
          normalize: true
          n_envs: 8
          n_timesteps: 1000000
          ent_coef: 0.0
          max_grad_norm: 0.5
          n_steps: 8
          gae_lambda: 0.9
          vf_coef: 0.4
          gamma: 0.9
          use_rms_prop: true
          normalize_advantage: false
          learning_rate: {schedule: linear, start: 7.0e-4}
          use_sde: true
          policy_kwargs: {log_std_init: -2, ortho_init: false}
      MountainCarContinuous-v0:
        source: "RL Baselines3 Zoo hyperparams/a2c.yml MountainCarContinuous-v0 (# Tuned); benchmark.md: 91.2 +/- 0.3 after 100k steps"
        tuned: true
        values:
          normalize: true
          n_envs: 4
          n_steps: 100
          n_timesteps: 100000
          ent_coef: 0.0
          use_sde: true
          sde_sample_freq: 16
          policy_kwargs: {log_std_init: 0.0, ortho_init: false}
      LunarLander-v3:
        source: "RL Baselines3 Zoo hyperparams/a2c.yml LunarLander-v2 (same task; gymnasium 1.0 renamed it v3; not labelled); benchmark.md: 155.8 +/- 80.4 after 200k steps. Needs Box2D."
        tuned: true
        values:
          n_envs: 8
          n_timesteps: 200000
          gamma: 0.995
          n_steps: 5
          learning_rate: {schedule: linear, start: 8.3e-4}
          ent_coef: 1.0e-5
