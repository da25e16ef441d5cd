id: dreamerv2
name: DreamerV2
aliases: [Dreamer V2]
family: model_based
year: 2020
summary: Dreamer with categorical latent variables and KL balancing; the first world-model agent at human level on Atari.
description: >-
  DreamerV2 keeps Dreamer's recipe of learning behaviour inside a recurrent world model, but
  represents the latent state as a vector of categorical variables trained with straight-through
  gradients and balances the KL term so that the prior is pushed towards the posterior faster
  than the reverse. The actor combines REINFORCE-style and straight-through gradients, which
  lets it handle discrete actions, and uses an entropy bonus. It was the first agent learning
  only inside a world model to reach human-level scores on the Atari benchmark with a single
  GPU, while also working on continuous control.
references:
  - title: Mastering Atari with Discrete World Models
    authors: [Danijar Hafner, Timothy Lillicrap, Mohammad Norouzi, Jimmy Ba]
    year: 2020
    venue: ICLR 2021
    arxiv: "2010.02193"
properties:
  model_access: learned
  regimes: [off_policy]
  action_spaces: [discrete, continuous]
  state_spaces: [large]
  flags: [recurrent, entropy_regularised, pixels]
ratings:
  stability: 4
  sample_efficiency: 5
  wall_clock: 2
  peak_performance: 5
  compute_efficiency: 2
  parallel_scaling: 2
  exploration: 3
  simplicity: 2
strengths:
  - Human-level Atari scores from a world model trained on a single GPU.
  - Handles both discrete and continuous actions.
  - Categorical latents and KL balancing made world-model training markedly more robust than in Dreamer.
weaknesses:
  - Hyperparameters still differ between Atari and continuous control (e.g. KL scale, entropy, actor gradient type).
  - Heavy training loop; slower per environment step than model-free agents.
  - Superseded by DreamerV3, which removes most per-domain tuning.
when_to_use:
  - Pixel-based discrete or continuous tasks where samples are limited and a GPU is available.
  - Reproducing world-model results on Atari.
pitfalls:
  - Using the Atari settings on continuous control (or vice versa) degrades results; switch the per-domain defaults.
  - Reward and value scales are not normalised; very large rewards need clipping or scaling.
key_hyperparameters:
  - name: latent (categoricals x classes)
    typical: [32, 32]
    description: Number of categorical latent variables and classes per variable.
  - name: kl_balance
    typical: 0.8
    description: Share of the KL gradient that trains the prior rather than the posterior.
  - name: imagination_horizon
    typical: 15
    description: Length of imagined rollouts.
  - name: discount
    typical: 0.999
    description: Discount used on Atari.
implementations:
  - library: other
    path: danijar/dreamerv2
    url: https://github.com/danijar/dreamerv2
    notes: Author's TensorFlow 2 implementation; archived.
related:
  - id: mbpo
    relation: alternative_to
    note: On state vectors, a dynamics ensemble under SAC learns from fewer samples for far less compute (rlpick runs it).
  - id: dreamer
    relation: improves_on
    note: Categorical latents, KL balancing and discrete-action support.
  - id: rainbow
    relation: alternative_to
    note: Model-free Atari baseline DreamerV2 matched with a world model.
