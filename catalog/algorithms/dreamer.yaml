id: dreamer
name: Dreamer
aliases: [DreamerV1, Dream to Control]
family: model_based
year: 2019
summary: Learns behaviour purely in the latent imagination of a recurrent world model, backpropagating values through imagined rollouts.
description: >-
  Dreamer learns a recurrent state-space model (RSSM) from pixels and rewards stored in a replay
  buffer, then trains an actor and a value function entirely on trajectories imagined in the
  model's compact latent space. The actor is improved by backpropagating analytic gradients of
  lambda-returns through the differentiable imagined dynamics, and the value function lets it
  look beyond the short imagination horizon. On visual continuous-control benchmarks it beat
  earlier model-based and model-free agents in both data efficiency and final score while
  training faster than planning-based PlaNet; its successors DreamerV2 and V3 are now the
  better-supported choices.
references:
  - title: 'Dream to Control: Learning Behaviors by Latent Imagination'
    authors: [Danijar Hafner, Timothy Lillicrap, Jimmy Ba, Mohammad Norouzi]
    year: 2019
    venue: ICLR 2020
    arxiv: "1912.01603"
  - title: "Dream to Control in TensorFlow 2 (the first author's reimplementation; wrappers.py has DMC, Atari and DMLab tasks)"
    authors: [Danijar Hafner]
    year: 2020
    url: https://github.com/danijar/dreamer
properties:
  model_access: learned
  regimes: [off_policy]
  action_spaces: [continuous, discrete]
  state_spaces: [large]
  flags: [recurrent, pixels]
ratings:
  stability: 3
  sample_efficiency: 5
  wall_clock: 2
  peak_performance: 4
  compute_efficiency: 2
  parallel_scaling: 2
  exploration: 2
  simplicity: 2
strengths:
  - Strong data efficiency on pixel-based continuous control.
  - No online planning, so acting is as cheap as running a policy network.
  - Analytic value gradients through the model give low-variance actor updates.
weaknesses:
  - Tuned for continuous control; the authors' code also runs discrete-action Atari and DMLab tasks, but DreamerV2 was the first to do well on Atari.
  - World-model quality limits everything; reconstruction losses spend capacity on irrelevant pixels.
  - Many interacting networks and losses make debugging hard.
when_to_use:
  - Historical baseline or starting point for latent-imagination agents on visual control.
  - Prefer DreamerV3 for new projects.
pitfalls:
  - Action repeat and the imagination horizon strongly affect results; keep the paper's settings as a starting point.
  - Gradients through long imagined rollouts can explode; clip them.
key_hyperparameters:
  - name: imagination_horizon
    typical: 15
    description: Length of imagined latent rollouts used to train actor and value.
  - name: lambda
    typical: 0.95
    description: Lambda of the imagined lambda-returns.
  - name: batch (sequences x length)
    typical: [50, 50]
    description: Replay sequences per batch and their length.
  - name: action_repeat
    typical: 2
    description: Environment steps per agent decision on DeepMind Control tasks.
implementations:
  - library: other
    path: google-research/dreamer
    url: https://github.com/google-research/dreamer
    notes: Original TensorFlow implementation; no longer maintained.
related:
  - id: mbpo
    relation: alternative_to
    note: On state vectors, a dynamics ensemble under SAC learns from fewer samples for far less compute (rlpick runs it).
  - id: world_models
    relation: alternative_to
    note: An earlier world-model agent whose controller is evolved rather than learned by gradients.
  - id: pets
    relation: alternative_to
    note: Plans with a state-space ensemble instead of learning a policy in latent imagination.
  - id: sac
    relation: alternative_to
    note: Model-free baseline; needs many more samples on pixel tasks.
