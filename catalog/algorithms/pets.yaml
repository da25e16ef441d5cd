id: pets
name: Probabilistic Ensembles with Trajectory Sampling
aliases: [PETS]
family: model_based
year: 2018
summary: Ensemble of probabilistic neural dynamics models used by a CEM model-predictive controller that replans every step.
description: >-
  PETS learns an ensemble of neural networks that each predict a Gaussian over the next state,
  capturing both noise in the system (each network's variance) and uncertainty from limited data
  (disagreement between networks). There is no policy network: at every step a model-predictive
  controller uses the cross-entropy method to search for an action sequence, scoring candidates
  by propagating particles through randomly chosen ensemble members, executes the first action
  and replans. It reaches the final performance of strong model-free methods on several MuJoCo
  tasks with far fewer samples, which makes it a strong choice when samples are expensive and a
  reward function of the state is known.
references:
  - title: Deep Reinforcement Learning in a Handful of Trials using Probabilistic Dynamics Models
    authors: [Kurtland Chua, Roberto Calandra, Rowan McAllister, Sergey Levine]
    year: 2018
    venue: NeurIPS 2018
    arxiv: "1805.12114"
properties:
  model_access: learned
  regimes: [off_policy, planning]
  action_spaces: [continuous]
  state_spaces: [large]
ratings:
  stability: 4
  sample_efficiency: 5
  wall_clock: 2
  peak_performance: 3
  compute_efficiency: 2
  parallel_scaling: 2
  exploration: 3
  simplicity: 3
strengths:
  - Very sample-efficient; competitive results after tens of episodes on tasks like half-cheetah.
  - Separates aleatoric and epistemic uncertainty, which reduces model exploitation by the planner.
  - No policy to train; the planner adapts immediately to a changed reward function.
weaknesses:
  - Planning at every step is slow at deployment and needs a GPU for real-time control.
  - Asymptotic performance falls behind the best model-free methods on long-horizon or high-dimensional tasks.
  - Needs the reward as a known function of states and actions (or a learned reward model).
when_to_use:
  - Low- to medium-dimensional continuous control with expensive samples and a computable reward.
  - Settings where goals or costs change at test time and replanning is an advantage.
pitfalls:
  - Without input/output normalisation and variance bounds on the networks, predicted variances blow up.
  - A too-long planning horizon lets model errors compound; keep it short and replan.
key_hyperparameters:
  - name: ensemble_size
    typical: 5
    description: Number of probabilistic networks in the dynamics ensemble.
  - name: num_particles
    typical: 20
    description: Particles propagated per candidate action sequence.
  - name: planning_horizon
    typical: 30
    description: Steps the controller looks ahead.
  - name: cem_population / cem_elites
    typical: [500, 50]
    description: Candidate sequences per CEM iteration and how many are refitted.
  - name: cem_iterations
    typical: 5
    description: CEM refinement iterations per control step.
implementations:
  - library: other
    path: mbrl.algorithms.pets
    url: https://github.com/facebookresearch/mbrl-lib
    notes: mbrl-lib (pip package mbrl), module with a train() entry point; built on the older gym API.
related:
  - id: pilco
    relation: improves_on
    note: Replaces the Gaussian process with neural ensembles, so it scales to larger systems.
  - id: cem
    relation: uses
    note: The cross-entropy method optimises the action sequences.
  - id: mbpo
    relation: alternative_to
    note: Uses a similar ensemble but trains a SAC policy on model rollouts instead of planning online.
  - id: td_mpc
    relation: alternative_to
    note: Plans in a learned latent space with a value function at the horizon's end.
run:
  - runner: mbrl
    note: >-
      rlpick's PETS: CEM planning with TS-inf trajectory sampling through the same
      probabilistic ensemble MBPO uses (rlpick.mbrl). The reward of imagined steps is rlpick's
      formula for the standard envs when it has one (as in the paper), else learned.
    defaults:
      timesteps: 3000
    presets:
      Pendulum-v1:
        source: >-
          rlpick default, not tuned per env: the backend's defaults (horizon 25, population
          100, 3 CEM iterations, 5 TS-inf particles through 5 members of 2x32 units, as
          rl-blox's Pendulum example plans 25 steps) chosen for a planning step of some 25 ms
          on one CPU core; the paper has no Pendulum (benchmarks/mbrl.py).
        tuned: false
        values:
          timesteps: 3000
          eval_freq: 250
