id: td3
name: Twin Delayed DDPG
aliases: [TD3, Twin Delayed Deep Deterministic Policy Gradient]
family: off_policy_actor_critic
year: 2018
summary: DDPG with twin critics, delayed actor updates and target-action smoothing to curb overestimation.
description: >-
  TD3 keeps DDPG's deterministic actor and replay buffer but makes three changes that remove
  most of its instability: it learns two critics and bootstraps from the smaller estimate,
  updates the actor and the target networks less often than the critics, and adds clipped
  noise to the target action so the critic cannot exploit sharp peaks. It is a strong, simple
  baseline for continuous control, usually on par with SAC, and is deterministic at test time.
references:
  - title: Addressing Function Approximation Error in Actor-Critic Methods
    authors: [Scott Fujimoto, Herke van Hoof, David Meger]
    year: 2018
    venue: ICML 2018
    arxiv: "1802.09477"
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [continuous]
  state_spaces: [large]
  flags: [deterministic_policy]
ratings:
  stability: 4
  sample_efficiency: 4
  wall_clock: 3
  peak_performance: 4
  compute_efficiency: 4
  parallel_scaling: 2
  exploration: 2
  simplicity: 4
strengths:
  - Much more stable than DDPG at the same cost.
  - Sample-efficient through replay; competitive with SAC on standard benchmarks.
  - Few moving parts; no entropy temperature to tune.
weaknesses:
  - Exploration relies on hand-set action noise.
  - Continuous actions only.
when_to_use:
  - Continuous control with expensive samples, when a deterministic policy is wanted.
  - A second opinion next to SAC.
pitfalls:
  - Too little exploration noise on sparse-reward tasks; TD3 has no entropy bonus to help.
  - Long learning_starts with a short budget means most of the run is random actions.
key_hyperparameters:
  - name: policy_delay
    typical: 2
    description: Critic updates per actor (and target) update.
  - name: target_policy_noise
    typical: 0.2
    description: Std of the smoothing noise added to target actions.
  - name: action_noise
    typical: normal, sigma 0.1
    description: Exploration noise added while collecting data.
  - name: learning_rate
    typical: 1.0e-3
    description: Adam step size of actor and critics.
implementations:
  - library: stable_baselines3
    path: stable_baselines3.TD3
  - library: cleanrl
    path: cleanrl/td3_continuous_action.py
  - library: tianshou
    path: tianshou.algorithm.TD3
    notes: Tianshou 2.x name; 1.x called it tianshou.policy.TD3Policy.
  - library: d3rlpy
    path: d3rlpy.algos.TD3Config
related:
  - id: ddpg
    relation: improves_on
    note: Twin critics, delayed updates and target smoothing on top of DDPG.
  - id: sac
    relation: alternative_to
    note: SAC explores by itself through its entropy term; TD3 is deterministic and has no temperature.
run:
  - runner: sb3
    note: Presets are RL Baselines3 Zoo's hyperparams/td3.yml blocks; tuned means the Zoo marks the block tuned or published an agent trained with it (benchmark.md).
    defaults:
      n_timesteps: 50000
      policy: MlpPolicy
      action_noise: {type: normal, sigma: 0.1}
    presets:
      Pendulum-v1:
        source: "RL Baselines3 Zoo hyperparams/td3.yml Pendulum-v1 (not labelled; same values as the published sb3/td3-Pendulum-v1 agent); benchmark.md: -151.9 +/- 90.2 after 20k steps"
        tuned: true
        values:
          n_timesteps: 20000
          gamma: 0.98
          buffer_size: 200000
          learning_starts: 10000
          action_noise: {type: normal, sigma: 0.1}
          gradient_steps: -1
          train_freq: [1, episode]
          learning_rate: 1.0e-3
          policy_kwargs: {net_arch: [400, 300]}
      MountainCarContinuous-v0:
        source: "RL Baselines3 Zoo hyperparams/td3.yml MountainCarContinuous-v0 (# Tuned); benchmark.md: 93.5 +/- 0.1 after 300k steps"
        tuned: true
        values:
          n_timesteps: 300000
          action_noise: {type: ornstein_uhlenbeck, sigma: 0.5}
      LunarLanderContinuous-v3:
        source: "RL Baselines3 Zoo hyperparams/td3.yml LunarLanderContinuous-v2 (same task, renamed v3 in gymnasium 1.0; not labelled); benchmark.md: 207.5 +/- 67.6 after 300k steps. Needs Box2D."
        tuned: true
        values:
          n_timesteps: 300000
          gamma: 0.98
          buffer_size: 200000
          learning_starts: 10000
          action_noise: {type: normal, sigma: 0.1}
          gradient_steps: -1
          train_freq: [1, episode]
          learning_rate: 1.0e-3
          policy_kwargs: {net_arch: [400, 300]}
