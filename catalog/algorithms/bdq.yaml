id: bdq
name: Branching Dueling Q-Network
aliases: [BDQ, Branching DQN, Action Branching Architecture]
family: value_based
year: 2017
summary: Q-network with one output branch per action dimension, so the output grows linearly rather than combinatorially.
description: >-
  BDQ handles actions made of several sub-actions (each a discrete choice, or a discretised
  continuous joint) by giving a shared trunk one dueling-style branch per action dimension. Each
  branch estimates advantages for its own sub-action on top of a common state value, and the
  agent picks the best option in each branch independently, so the network output grows with
  the sum, not the product, of the branch sizes. This makes Q-learning practical on
  high-dimensional discretised control and other large multi-discrete action spaces, where flat
  DQN would need an output for every combination.
references:
  - title: Action Branching Architectures for Deep Reinforcement Learning
    authors: [Arash Tavakoli, Fabio Pardo, Petar Kormushev]
    year: 2017
    venue: AAAI 2018
    arxiv: "1711.08946"
properties:
  model_access: none
  regimes: [off_policy]
  action_spaces: [multi_discrete, continuous]
  state_spaces: [large]
ratings:
  stability: 3
  sample_efficiency: 3
  wall_clock: 3
  peak_performance: 3
  compute_efficiency: 4
  parallel_scaling: 2
  exploration: 2
  simplicity: 3
strengths:
  - Q-learning on multi-dimensional actions without a combinatorial output layer.
  - Competitive with DDPG-style methods on discretised continuous control.
  - Keeps DQN's replay-based sample reuse and simplicity of greedy action selection.
weaknesses:
  - Branches are chosen independently, so strong coupling between sub-actions is modelled only through the shared trunk.
  - Continuous actions must be discretised, losing precision.
when_to_use:
  - MultiDiscrete action spaces that are too large to flatten for DQN.
  - Continuous control where a value-based method with binned actions is preferred.
pitfalls:
  - Choose the bins per dimension with care; too coarse loses control precision, too fine slows learning.
  - Average (not sum) the per-branch TD losses, or the gradient scale grows with the number of branches.
key_hyperparameters:
  - name: bins_per_dimension
    typical: task dependent (tens of bins)
    description: Discrete options per action dimension when discretising continuous actions.
  - name: learning_rate
    typical: 1.0e-4
    description: Optimiser step size.
  - name: target_update_interval
    typical: 1000
    description: Steps between target-network syncs.
implementations:
  - library: tianshou
    path: tianshou.algorithm.BDQN
    notes: Continuous tasks need a wrapper that discretises each action dimension. Tianshou 2.x name; 1.x called it tianshou.policy.BranchingDQNPolicy.
related:
  - id: dueling_dqn
    relation: improves_on
    note: Extends the dueling value/advantage split to one advantage branch per action dimension.
  - id: ddpg
    relation: alternative_to
    note: For continuous control without discretisation.
  - id: ppo
    relation: alternative_to
    note: PPO handles multi-discrete actions natively with factorised categorical heads.
