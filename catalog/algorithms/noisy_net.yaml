id: noisy_net
name: Noisy Networks
aliases: [NoisyNet, Noisy Nets, NoisyNet-DQN]
family: value_based
year: 2017
summary: Exploration by learned, parameter-space noise in the network's linear layers instead of epsilon-greedy dithering.
description: >-
  NoisyNet replaces fully connected layers with noisy versions whose weights are a learned mean
  plus a learned scale times random noise, resampled regularly. The agent acts greedily on the
  noisy network, so exploration is state-dependent and consistent over several steps, and
  gradient descent tunes how much noise each weight keeps, removing the epsilon schedule. It is
  an add-on for DQN-style agents (and, in the paper, A3C) that helps on games where dithering
  exploration fails, and it is part of Rainbow.
references:
  - title: Noisy Networks for Exploration
    authors: [Meire Fortunato, Mohammad Gheshlaghi Azar, Bilal Piot, Jacob Menick, Ian Osband, Alex Graves, Vlad Mnih, Remi Munos, Demis Hassabis, Olivier Pietquin, Charles Blundell, Shane Legg]
    year: 2017
    venue: ICLR 2018
    arxiv: "1706.10295"
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [discrete]
  state_spaces: [large]
ratings:
  stability: 3
  sample_efficiency: 3
  wall_clock: 3
  peak_performance: 4
  compute_efficiency: 4
  parallel_scaling: 2
  exploration: 3
  simplicity: 3
strengths:
  - No epsilon schedule to tune; noise magnitude is learned per weight.
  - State-dependent, temporally consistent exploration beats dithering on several hard games.
  - Drop-in layer replacement for any Q-network.
weaknesses:
  - Roughly doubles the parameters of the noisy layers and adds noise-sampling overhead.
  - Not a substitute for intrinsic-reward methods on very sparse rewards.
when_to_use:
  - DQN-family agents where epsilon-greedy exploration plateaus.
  - As part of a Rainbow-style agent.
pitfalls:
  - Evaluate with the noise switched off (mean weights) or results look worse than they are.
  - Keep the target network's noise independent of the online network's.
key_hyperparameters:
  - name: sigma_init
    typical: 0.5
    description: Initial noise scale (factorised Gaussian noise, scaled by 1/sqrt(fan-in)).
  - name: noisy_layers
    typical: fully connected head
    description: Which layers are noisy; usually only the final fully connected layers.
implementations:
  - library: rllib
    path: ray.rllib.algorithms.dqn.DQNConfig
    notes: noisy=True (off by default).
  - library: cleanrl
    path: cleanrl/rainbow_atari.py
    notes: Noisy layers as part of the Rainbow agent.
  - library: tianshou
    path: tianshou.algorithm.RainbowDQN
    notes: Noisy linear layers inside Tianshou's Rainbow. Tianshou 2.x name; 1.x called it tianshou.policy.RainbowPolicy.
related:
  - id: epsilon_greedy
    relation: alternative_to
  - id: dqn
    relation: combines_with
  - id: rainbow
    relation: combines_with
    note: One of Rainbow's six components.
  - id: bootstrapped_dqn
    relation: alternative_to
    note: Another way to get deep, temporally consistent exploration in DQN.
