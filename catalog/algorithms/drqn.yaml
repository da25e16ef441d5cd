id: drqn
name: Deep Recurrent Q-Network
aliases: [DRQN]
family: value_based
year: 2015
summary: DQN with an LSTM layer so the Q-network can integrate observations over time in partially observable tasks.
description: >-
  DRQN replaces the first fully connected layer of DQN with an LSTM and trains on sequences
  sampled from replay, unrolling the recurrent state through each sequence. The network can
  then remember information that a single frame (or a short frame stack) does not show, which
  makes it more robust when observations are flickering, occluded or otherwise incomplete. It
  is the simplest recurrent value-based agent; R2D2 later fixed its main weakness, how to
  initialise the recurrent state of replayed sequences, and scaled the idea up.
references:
  - title: Deep Recurrent Q-Learning for Partially Observable MDPs
    authors: [Matthew Hausknecht, Peter Stone]
    year: 2015
    venue: AAAI Fall Symposium 2015
    arxiv: "1507.06527"
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [discrete]
  state_spaces: [large]
  flags: [recurrent]
ratings:
  stability: 2
  sample_efficiency: 3
  wall_clock: 3
  peak_performance: 3
  compute_efficiency: 4
  parallel_scaling: 2
  exploration: 2
  simplicity: 3
strengths:
  - Handles partial observability without hand-built frame stacks.
  - Small change to DQN; the rest of the pipeline stays the same.
weaknesses:
  - Replaying sequences with a zeroed or stale hidden state hurts the value estimates.
  - Recurrent backpropagation through time makes training slower and less stable than DQN.
  - Little gain over frame stacking on fully observable tasks.
when_to_use:
  - Discrete-action POMDPs where the needed history is longer than a few frames.
  - A simple recurrent value-based baseline before moving to R2D2.
pitfalls:
  - Use a burn-in prefix (or stored hidden states) when replaying sequences, as R2D2 does.
  - Sequence length and batch shape interact with episode boundaries; mask padded steps in the loss.
key_hyperparameters:
  - name: sequence_length
    typical: 10
    description: Steps per replayed sequence for backpropagation through time.
  - name: lstm_size
    typical: 512
    description: Hidden units of the LSTM layer.
  - name: learning_rate
    typical: 1.0e-4
    description: Optimiser step size.
implementations:
  - library: tianshou
    path: tianshou.algorithm.DQN
    notes: Tianshou trains Q-networks with a recurrent network on POMDPs (stacked sequence sampling); not a paper-exact DRQN. Tianshou 2.x name; 1.x called it tianshou.policy.DQNPolicy.
related:
  - id: dqn
    relation: improves_on
  - id: r2d2
    relation: alternative_to
    note: R2D2 is the distributed, burn-in-corrected successor.
  - id: recurrent_ppo
    relation: alternative_to
    note: On-policy alternative for partially observable tasks.
