id: dreamerv3
name: DreamerV3
aliases: [Dreamer V3]
family: model_based
year: 2023
summary: General world-model agent that works across domains with one fixed set of hyperparameters, from Atari to Minecraft.
description: >-
  DreamerV3 learns a recurrent world model with categorical latents from replayed experience and
  trains an actor-critic on imagined latent trajectories, like its predecessors, but adds a set
  of robustness techniques (symlog-transformed predictions, two-hot value and reward heads,
  percentile-based return normalisation, free bits and small uniform mixtures in distributions)
  so that the same configuration works on visual and proprioceptive tasks with discrete or
  continuous actions, dense or sparse rewards. Larger models improve both final score and data
  efficiency. It was the first agent to collect diamonds in Minecraft from scratch without human
  data, and is a strong default when samples are limited and you do not want to tune.
references:
  - title: Mastering Diverse Domains through World Models
    authors: [Danijar Hafner, Jurgis Pasukonis, Jimmy Ba, Timothy Lillicrap]
    year: 2023
    arxiv: "2301.04104"
  - title: Mastering diverse control tasks through world models
    authors: [Danijar Hafner, Jurgis Pasukonis, Jimmy Ba, Timothy Lillicrap]
    year: 2025
    venue: Nature
    note: Journal version of the arXiv paper.
properties:
  model_access: learned
  regimes: [off_policy]
  action_spaces: [discrete, continuous]
  state_spaces: [large]
  flags: [recurrent, entropy_regularised, pixels]
ratings:
  stability: 5
  sample_efficiency: 5
  wall_clock: 2
  peak_performance: 5
  compute_efficiency: 2
  parallel_scaling: 3
  exploration: 3
  simplicity: 2
strengths:
  - One fixed hyperparameter set works across very different domains, reducing tuning to choosing a model size.
  - Very sample-efficient on pixel and state inputs, with discrete or continuous actions.
  - Scales predictably; bigger models learn faster and reach higher scores.
weaknesses:
  - Complex implementation; reproducing it from scratch is a large effort.
  - Compute-heavy per environment step; needs a GPU or TPU for reasonable speed.
  - Slower in wall-clock time than model-free methods when the simulator is fast and cheap.
when_to_use:
  - Sample-limited problems, especially from pixels, where you want strong results without tuning.
  - Sparse-reward or long-horizon tasks where a model-free baseline stalls.
pitfalls:
  - Use an existing implementation rather than re-deriving the many robustness details.
  - The replay (train) ratio trades compute for sample efficiency; lower it when the simulator is cheap.
key_hyperparameters:
  - name: model_size
    typical: 12M-400M parameters
    description: Preset size of world model and actor-critic; the main knob, larger is more sample-efficient.
  - name: train_ratio
    typical: task-dependent
    description: Replayed steps trained on per environment step; higher means more compute per sample.
  - name: discount
    typical: 0.997
    description: Fixed discount (horizon of about 333 steps) shared across domains.
  - name: imagination_horizon
    typical: 15
    description: Length of imagined rollouts for actor-critic learning.
  - name: entropy_scale
    typical: 3.0e-4
    description: Fixed actor entropy coefficient, made task-independent by return normalisation.
implementations:
  - library: rllib
    path: ray.rllib.algorithms.dreamerv3.DreamerV3Config
    notes: New API stack; single-agent, discrete and continuous actions.
  - library: other
    path: danijar/dreamerv3
    url: https://github.com/danijar/dreamerv3
    notes: Author's JAX implementation.
  - library: di_engine
    path: ding.policy.mbpolicy.dreamer.DREAMERPolicy
    notes: DI-engine's DreamerV3 policy; the world model lives in ding.world_model.dreamer.
related:
  - id: mbpo
    relation: alternative_to
    note: On state vectors, a dynamics ensemble under SAC learns from fewer samples for far less compute (rlpick runs it).
  - id: dreamerv2
    relation: improves_on
    note: Adds symlog predictions, return normalisation and other fixes so one configuration works everywhere.
  - id: ppo
    relation: alternative_to
    note: Model-free default; simpler and faster per step when samples are cheap.
  - id: muzero
    relation: alternative_to
    note: Learned-model agent that plans with tree search instead of learning in imagination.
  - id: td_mpc2
    relation: alternative_to
    note: Decoder-free latent model with planning, strong on continuous control.
run:
  - runner: dreamer
    note: >-
      TorchRL's DreamerV3 library classes (torchrl>=0.15: RSSM with categorical latents,
      symlog, two-hot heads, return normalisation, slow critic) wired by rlpick.dreamer for
      state vectors and continuous actions, with MLP encoder and decoder and models far
      smaller than the paper's, on CPU. Needs the dreamer extra in its own env (it conflicts
      with the marl extra).
    defaults:
      timesteps: 10000
    presets:
      Pendulum-v1:
        source: >-
          rlpick default, not tuned: small models so that an update takes about 0.3 s on one
          CPU core (hidden 64, latent 4x4 + 32, 48 updates per 200 env steps). The same
          settings did not solve Pendulum in 15,000 steps (final evaluation about -1,170, where
          -200 is good), so read it as a working baseline, not a recommended configuration.
        tuned: false
        values:
          timesteps: 6000
          eval_freq: 1000
          eval_episodes: 3
