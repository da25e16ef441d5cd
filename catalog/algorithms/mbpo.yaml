id: mbpo
name: Model-Based Policy Optimization
aliases: [MBPO]
family: model_based
year: 2019
summary: Dyna-style SAC trained on short model rollouts branched from real states of a probabilistic ensemble.
description: >-
  MBPO fits a PETS-style ensemble of probabilistic dynamics models to real transitions, then
  generates many short imagined rollouts (a few steps) that branch from states in the real
  replay buffer, and trains SAC mostly on that synthetic data. Keeping rollouts short bounds the
  compounding of model error while still multiplying the effective data, and the paper's
  analysis motivates growing the rollout length as the model improves. It matches the
  asymptotic performance of SAC on MuJoCo tasks with several times fewer real samples and is a
  solid choice when samples are expensive and there is GPU time to spare.
references:
  - title: 'When to Trust Your Model: Model-Based Policy Optimization'
    authors: [Michael Janner, Justin Fu, Marvin Zhang, Sergey Levine]
    year: 2019
    venue: NeurIPS 2019
    arxiv: "1906.08253"
properties:
  model_access: learned
  regimes: [off_policy]
  action_spaces: [continuous]
  state_spaces: [large]
  flags: [entropy_regularised]
ratings:
  stability: 3
  sample_efficiency: 5
  wall_clock: 1
  peak_performance: 4
  compute_efficiency: 2
  parallel_scaling: 2
  exploration: 3
  simplicity: 2
strengths:
  - Several times fewer real samples than SAC for similar final performance on standard benchmarks.
  - Short branched rollouts keep model error under control.
  - The policy learner is a standard SAC, so its tuning knowledge carries over.
weaknesses:
  - Slow in wall-clock time because of the many policy updates and periodic ensemble retraining per real step.
  - Needs a termination function for imagined rollouts (usually hand-written per task).
  - Gains shrink on tasks where the dynamics are hard to model, such as contact-rich or pixel-based ones.
when_to_use:
  - State-based continuous control where real samples are the bottleneck.
  - When you already use SAC and want more sample efficiency without changing the policy learner.
pitfalls:
  - Rollouts that are too long let SAC exploit model errors; start with 1 step and increase slowly.
  - Keep a small fraction of real data in every SAC batch; training on model data alone drifts.
key_hyperparameters:
  - name: rollout_length
    typical: [1, 15]
    description: Length of branched model rollouts, usually increased linearly over training between these bounds.
  - name: ensemble_size / elites
    typical: [7, 5]
    description: Networks trained, and the best ones on held-out data used for rollouts.
  - name: real_ratio
    typical: 0.05
    description: Fraction of real transitions in each policy batch.
  - name: policy_updates_per_step
    typical: 20
    description: SAC gradient steps per real environment step.
implementations:
  - library: di_engine
    path: ding.world_model.mbpo.MBPOWorldModel
    notes: The MBPO ensemble world model, combined with DI-engine's SAC through its dyna/dream training entries.
  - library: other
    path: mbrl.algorithms.mbpo
    url: https://github.com/facebookresearch/mbrl-lib
    notes: mbrl-lib (pip package mbrl), module with a train() entry point; built on the older gym API.
related:
  - id: sac
    relation: uses
    note: The policy learner trained on mixed real and imagined data.
  - id: pets
    relation: uses
    note: Borrows the probabilistic ensemble dynamics model.
  - id: dyna_q
    relation: variant_of
    note: The same Dyna idea (learn from real and simulated experience) with deep models.
  - id: redq
    relation: alternative_to
    note: Matches MBPO's sample efficiency model-free, by updating the critic many times per step.
run:
  - runner: sb3
    note: >-
      SB3's SAC trained on real and imagined transitions: a replay buffer that mixes them in
      real_ratio and a callback that refits rlpick's dynamics ensemble and branches model
      rollouts (rlpick.backends.sb3.mbpo). Model settings default to the paper's (appendix C);
      SAC's are SB3's, with the paper's 20 policy updates per env step.
    defaults:
      n_timesteps: 20000
      policy: MlpPolicy
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 20
    presets:
      Pendulum-v1:
        source: >-
          rlpick default, not tuned: the paper has no Pendulum. SAC's Zoo learning rate
          (1.0e-3) with 64x64 networks (a third of the update time of 256x256 on a CPU, which
          matters at 20 updates per step), a 200-step warm-up, a model refit every 100 steps,
          1-step rollouts and a rollout batch sized for a CPU (benchmarks/mbrl.py).
        tuned: false
        values:
          n_timesteps: 2000
          learning_rate: 1.0e-3
          learning_starts: 200
          model_train_freq: 100
          gradient_steps: 20
          policy_kwargs: {net_arch: [64, 64]}
          rollout_schedule: [1, 1, 1, 1]
          rollout_batch_size: 20000
