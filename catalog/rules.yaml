# The recommender's rules (rlpick/catalog/rules.py has the schema; rlpick/recommend.py the engine).
#
# `when` names answers (question id -> values; an unanswered question counts as `unsure`).
# A `match` names entries: ids, families, `properties` (model_access, regimes, action_spaces,
# state_spaces, horizons, domains, flags; a list means "any of"), runnable, implemented;
# all_of / any_of / unless combine matches.
#
# * constraints exclude: an entry failing `require` (or matching `exclude`) is out, with `reason`.
# * preferences score: a match adds `weight`; a rating adds weight * (rating - 3) / 2, so a 5
#   gains the full weight, a 3 nothing and a 1 loses it. `reason` is shown when it helped,
#   `caution` when it hurt.
# * cautions warn about matching entries, or (no match) about the answers themselves.
#
# Sources: the primer's "Which Algorithm Should You Use?" and its quick-reference table
# (shared/reference/rl-primer.txt), Stable-Baselines3's RL Tips guide (shared/reference/
# ecosystem.md, section 2), and the catalog's own properties for what both leave out.
# Rules that name ids say where the guidance comes from in their reason.

constraints:
  # -- the action space: an algorithm that cannot act in it is out -------------------------
  - id: actions_discrete
    when: {actions: [discrete]}
    require: {action_spaces: [discrete]}
    reason: does not handle discrete actions (actions=discrete)
  - id: actions_continuous
    when: {actions: [continuous]}
    require: {action_spaces: [continuous]}
    reason: does not handle continuous actions (actions=continuous)
  - id: actions_multi_discrete
    when: {actions: [multi_discrete]}
    require: {action_spaces: [multi_discrete]}
    reason: does not handle several discrete actions at once (actions=multi_discrete)
  - id: actions_hybrid
    when: {actions: [hybrid]}
    require: {action_spaces: [hybrid]}
    reason: does not handle hybrid discrete-continuous actions (actions=hybrid)

  # -- the state space ---------------------------------------------------------------------
  - id: states_single
    when: {states: [single]}
    require: {state_spaces: [single]}
    reason: is not a bandit algorithm; with one situation there are no states to learn across (states=single)
  # A table over states and actions needs discrete actions: with continuous, multi-discrete or
  # hybrid actions, even a small state space needs a policy network (only bandits are out).
  - id: states_small
    when: {states: [small], actions: [discrete, unsure]}
    require: {state_spaces: [small]}
    reason: is built for large or continuous state spaces, or for bandits; a small table needs neither (states=small)
  - id: states_small_no_bandits
    when: {states: [small], actions: [continuous, multi_discrete, hybrid]}
    require: {state_spaces: [small, large]}
    reason: is a bandit algorithm, and your problem has states (states=small)
  - id: states_large
    when: {states: [large]}
    require: {state_spaces: [large]}
    reason: keeps a table entry per state, which does not scale to continuous or huge state spaces (states=large)

  # -- the model ---------------------------------------------------------------------------
  - id: dynamics_needed
    when: {dynamics: [learnable, unknown], reset: ["no", unsure]}
    exclude: {model_access: [given]}
    reason: needs the true model (P and R) or a simulator it can plan in, and you do not have one (dynamics=learnable/unknown)
  - id: dynamics_needed_tables
    when: {dynamics: [learnable, unknown], reset: ["yes"]}
    exclude: {model_access: [given], unless: {flags: [tree_search]}}
    reason: needs the true model (P and R); a simulator you can restore is enough only for tree search (dynamics=learnable/unknown)

  # -- the horizon -------------------------------------------------------------------------
  - id: horizon_finite
    when: {horizon: [finite]}
    require: {horizons: [finite]}
    reason: solves only continuing (discounted) problems, not a fixed horizon T (horizon=finite)
  - id: horizon_infinite
    when: {horizon: [infinite]}
    require: {horizons: [infinite]}
    reason: solves only fixed-horizon problems (horizon=infinite)

  # -- the data ----------------------------------------------------------------------------
  - id: data_offline
    when: {data: [offline]}
    require: {regimes: [offline]}
    reason: learns by interacting, and you have only a fixed dataset (data=offline)
  - id: data_online_no_demonstrations
    when: {data: [online]}
    exclude: {flags: [imitation]}
    reason: learns from expert demonstrations, and you have none (data=online)
  - id: data_online_no_dataset
    when: {data: [online]}
    exclude: {regimes: [offline], unless: {regimes: [on_policy, off_policy, planning]}}
    reason: learns only from a fixed dataset, and you have none (data=online)

  # -- agents and domain -------------------------------------------------------------------
  - id: agents_single
    when: {agents: [single]}
    exclude: {flags: [multi_agent]}
    reason: is built for several agents learning together (agents=single)
  - id: agents_multi
    when: {agents: [multi]}
    # Self-play methods learn every seat of a game; in a one-state game (a repeated matrix
    # game) each player can run an adversarial bandit, which makes no assumption on the others;
    # from a dataset, cloning each agent's logged behaviour is the standard offline baseline
    # (Formanek et al. 2023, Off-the-Grid MARL, arXiv:2302.00521, report BC for every dataset).
    require:
      any_of:
        - {flags: [multi_agent]}
        - {flags: [self_play]}
        - {all_of: [{state_spaces: [single]}, {flags: [adversarial]}]}
        - {all_of: [{regimes: [offline]}, {flags: [reward_free]}]}
    reason: learns for one agent; with several learning agents the world is non-stationary from each one's view (agents=multi)
  - id: cooperative_no_self_play
    when: {agent_structure: [cooperative]}
    exclude: {flags: [self_play]}
    reason: learns by playing against itself, which suits competitive games, not a team that shares one reward (agent_structure=cooperative)
  - id: competitive_no_team_reward
    when: {agent_structure: [zero_sum, mixed]}
    exclude: {flags: [shared_reward]}
    reason: factorises one team reward, and competing agents have no shared reward (agent_structure=zero_sum/mixed)
  - id: imperfect_no_tree_search
    when: {information: [imperfect]}
    exclude: {flags: [tree_search], unless: {flags: [imperfect_information]}}
    reason: searches a tree of the states it sees; with hidden information one observation stands for many states and the search is misled (information=imperfect)
  - id: domain_llm
    when: {domain: [llm]}
    require: {domains: [llm]}
    reason: is not a method for fine-tuning language models (domain=llm)
  - id: domain_general
    when: {domain: [general]}
    require: {domains: [general]}
    reason: is made for fine-tuning language models (domain=general)

  - id: no_reward_needs_imitation
    when: {reward_signal: ["no"]}
    require: {flags: [reward_free]}
    reason: learns from a reward, and you have none; only imitation and inverse RL learn from demonstrations alone (reward_signal=no)
  - id: no_expert_queries
    when: {expert_queries: ["no"]}
    exclude: {flags: [interactive_expert]}
    reason: asks an expert to label the states it reaches during training, and yours cannot be queried (expert_queries=no)

  # -- goals -------------------------------------------------------------------------------
  - id: goals_needed
    when: {goal_conditioned: ["no"]}
    exclude: {flags: [goal_conditioned], unless: {flags: [hierarchical]}}
    reason: needs an environment whose observations carry the desired and the achieved goal (goal_conditioned=no)

preferences:
  # == what matters most (priority) =======================================================
  - id: default_quality
    when: {priority: [unsure]}
    rating: stability
    weight: 1.0
    reason: stable
    caution: can be unstable
  - id: default_simplicity
    when: {priority: [unsure]}
    rating: simplicity
    weight: 0.5
    reason: simple to set up
  - id: default_ppo
    when: {priority: [unsure, stability, wall_clock]}
    match: {ids: [ppo]}
    weight: 1.0
    reason: "the primer: PPO is the first choice for most problems where sample efficiency is not critical"

  - id: stability_rating
    when: {priority: [stability]}
    rating: stability
    weight: 3.0
    reason: stable and robust
    caution: known to be unstable or sensitive to tuning
  - id: stability_simplicity
    when: {priority: [stability]}
    rating: simplicity
    weight: 1.5
    reason: simple to implement, tune and debug
    caution: intricate to get right
  - id: primer_stability
    when: {priority: [stability]}
    match: {ids: [ppo]}
    weight: 2.0
    reason: "the primer's pick when you want simplicity and stability"

  - id: sample_efficiency_rating
    when: {priority: [sample_efficiency]}
    rating: sample_efficiency
    weight: 3.0
    reason: gets far with few environment samples
    caution: needs many environment samples
  - id: primer_sample_efficiency
    when: {priority: [sample_efficiency], actions: [continuous]}
    match: {ids: [sac]}
    weight: 2.5
    reason: "the primer's pick for continuous actions when sample efficiency matters"

  - id: wall_clock_rating
    when: {priority: [wall_clock]}
    rating: wall_clock
    weight: 3.0
    reason: trains fast when the simulator is fast
    caution: slow per environment step
  - id: wall_clock_parallel
    when: {priority: [wall_clock], parallel: ["yes", unsure]}
    rating: parallel_scaling
    weight: 1.0
    reason: turns parallel environments into speed

  - id: kl_trust_region
    when: {priority: [kl_guarantee]}
    match: {flags: [trust_region]}
    weight: 3.0
    reason: keeps every update inside a trust region around the old policy
  - id: primer_kl
    when: {priority: [kl_guarantee]}
    match: {ids: [trpo]}
    weight: 2.5
    reason: "the primer: TRPO's hard KL constraint comes with a monotonic improvement guarantee"
  - id: kl_stability
    when: {priority: [kl_guarantee]}
    rating: stability
    weight: 1.0
    reason: stable

  - id: peak_rating
    when: {priority: [peak_performance]}
    rating: peak_performance
    weight: 3.0
    reason: reaches top final performance
    caution: its final performance is usually beaten

  # == compute ============================================================================
  - id: compute_limited_rating
    when: {compute: [limited]}
    rating: compute_efficiency
    weight: 2.5
    reason: runs on modest hardware
    caution: needs heavy hardware to shine
  - id: compute_limited_distributed
    when: {compute: [limited]}
    match: {flags: [distributed]}
    weight: -3.0
    caution: needs many workers to pay off
  - id: primer_limited_compute
    when: {compute: [limited], actions: [discrete]}
    match: {ids: [dqn, double_dqn]}
    weight: 2.0
    reason: "the primer's pick for discrete actions and limited compute"
  - id: compute_ample_peak
    when: {compute: [ample]}
    rating: peak_performance
    weight: 1.0
    reason: uses extra compute for better final performance

  # == parallel environments and scale ====================================================
  - id: parallel_rating
    when: {parallel: ["yes"]}
    rating: parallel_scaling
    weight: 2.0
    reason: turns many parallel environments into speed
    caution: gains little from parallel environments
  - id: parallel_no_replay
    when: {parallel: ["no"]}
    match: {regimes: [off_policy]}
    weight: 1.0
    reason: reuses every sample from a replay buffer, which suits a single environment
  - id: parallel_no_distributed
    when: {parallel: ["no"]}
    match: {flags: [distributed]}
    weight: -3.0
    caution: built around many parallel actors
  - id: primer_many_cores
    when: {parallel: ["yes"], priority: [wall_clock]}
    match: {ids: [a2c, a3c, ppo]}
    weight: 2.5
    reason: "the primer: on-policy actor-critics for many CPU cores and a fast simulator"
  - id: scale_cluster
    when: {scale: [cluster]}
    match: {flags: [distributed]}
    weight: 3.0
    reason: separates many actors from the learner to use a whole cluster
  - id: scale_cluster_rating
    when: {scale: [cluster]}
    rating: parallel_scaling
    weight: 1.5
    reason: scales with workers
  - id: primer_distributed
    when: {scale: [cluster]}
    match: {ids: [impala, ape_x, appo]}
    weight: 2.5
    reason: "the primer's picks for distributed, massive-scale training (IMPALA, Ape-X; APPO is RLlib's successor to Ape-X)"
  - id: scale_unsure_distributed
    when: {scale: [unsure]}
    match: {flags: [distributed]}
    weight: -2.0
    caution: built for clusters; answer scale=cluster if you have one
  - id: scale_single_machine
    when: {scale: [single_machine]}
    match: {flags: [distributed]}
    weight: -1.5
    caution: designed for clusters; on one machine simpler methods are as fast

  # == SB3's guide: which algorithm for which action space and process count ===============
  - id: sb3_discrete_one_process
    when: {actions: [discrete], parallel: ["no"]}
    match: {ids: [dqn, qr_dqn, double_dqn]}
    weight: 1.5
    reason: "SB3's guide: discrete actions in one process: DQN with extensions, or QR-DQN"
  - id: sb3_discrete_parallel
    when: {actions: [discrete], parallel: ["yes"]}
    match: {ids: [ppo, a2c]}
    weight: 1.5
    reason: "SB3's guide: discrete actions with parallel environments: PPO or A2C"
  - id: sb3_continuous_one_process
    when: {actions: [continuous], parallel: ["no"]}
    match: {ids: [sac, td3, tqc, crossq]}
    weight: 1.5
    reason: "SB3's guide: continuous actions in one process: SAC, TD3, TQC or CrossQ"
  - id: sb3_continuous_parallel
    when: {actions: [continuous], parallel: ["yes"]}
    match: {ids: [ppo, trpo, a2c]}
    weight: 1.5
    reason: "SB3's guide: continuous actions with parallel environments: PPO, TRPO or A2C (normalise observations)"
  - id: sb3_sparse_ars
    when: {reward: [sparse], goal_conditioned: ["no", unsure]}
    match: {ids: [ars]}
    weight: 1.0
    reason: "SB3's guide: ARS is an option for sparse rewards"

  # == actions ============================================================================
  - id: primer_continuous
    when: {actions: [continuous]}
    match: {ids: [sac]}
    weight: 1.5
    reason: "the primer: SAC is the go-to for continuous actions (stable, sample-efficient, robust to hyperparameters)"
  - id: actions_unsure_breadth
    when: {actions: [unsure]}
    match: {all_of: [{action_spaces: [discrete]}, {action_spaces: [continuous]}]}
    weight: 1.0
    reason: handles discrete and continuous actions alike
  - id: policy_deterministic
    when: {policy: [deterministic]}
    match: {flags: [deterministic_policy]}
    weight: 3.0
    reason: learns a deterministic policy directly
  - id: primer_deterministic
    when: {policy: [deterministic], actions: [continuous, unsure]}
    match: {ids: [td3]}
    weight: 2.0
    reason: "the primer's pick for continuous actions when a deterministic policy is needed"
  - id: primer_deterministic_ddpg
    when: {policy: [deterministic], actions: [continuous, unsure]}
    match: {ids: [ddpg]}
    weight: 1.0
    reason: "the primer: TD3's predecessor, with a deterministic policy too"
  - id: deterministic_entropy
    when: {policy: [deterministic]}
    match: {flags: [entropy_regularised]}
    weight: -1.0
    caution: maximises entropy, so its policy is stochastic by design (deploy its mean action)
  - id: policy_stochastic
    when: {policy: [stochastic]}
    match: {flags: [deterministic_policy]}
    weight: -2.0
    caution: learns a deterministic policy, and you want a stochastic one
  - id: masking_yes
    when: {action_masking: ["yes"]}
    match: {flags: [action_masking]}
    weight: 5.0
    reason: masks invalid actions out of the policy
  - id: masking_maskable_ppo
    when: {action_masking: ["yes"]}
    match: {ids: [maskable_ppo]}
    weight: 1.0
    reason: "sb3-contrib's MaskablePPO takes the env's action_masks() directly"
  - id: masking_no
    when: {action_masking: ["no"]}
    match: {flags: [action_masking]}
    weight: -1.5
    caution: its masking machinery buys nothing when every action is valid
  - id: masking_unsure
    when: {action_masking: [unsure]}
    match: {flags: [action_masking]}
    weight: -2.0
    caution: needs the environment to report which actions are valid (action_masks())

  # == states and model ===================================================================
  - id: states_unsure_bandit
    when: {states: [unsure]}
    match: {state_spaces: [single], unless: {state_spaces: [small, large]}}
    weight: -3.0
    caution: only for bandits (one situation, repeated choices)
  - id: states_unsure_tabular
    when: {states: [unsure]}
    match: {state_spaces: [small], unless: {state_spaces: [large]}}
    weight: -1.5
    caution: only for small state spaces that fit in a table
  - id: known_small_exact
    when: {states: [small], dynamics: [known]}
    match: {model_access: [given]}
    weight: 3.0
    reason: plans exactly with your model; no samples, no exploration
  - id: primer_known_small
    when: {states: [small], dynamics: [known]}
    match: {ids: [policy_iteration, value_iteration]}
    weight: 2.0
    reason: "the primer: policy iteration and value iteration solve small known MDPs exactly"
  - id: primer_finite_horizon
    when: {states: [small], dynamics: [known], horizon: [finite]}
    match: {ids: [backward_induction]}
    weight: 3.0
    reason: "the primer: a finite horizon is solved exactly by backward induction, from the last step back"
  - id: constrained_mdp_lp
    when: {states: [small], dynamics: [known], constraints: ["yes"]}
    match: {ids: [linear_programming]}
    weight: 4.0
    reason: a constrained MDP is a linear program over occupancy measures, so LP meets cost limits exactly
  - id: known_large_planning
    when: {states: [large, unsure], dynamics: [known]}
    match: {model_access: [given, learned]}
    weight: 2.0
    reason: plans with the model or simulator instead of learning by trial alone
  - id: learnable_model
    when: {dynamics: [learnable]}
    match: {model_access: [learned]}
    weight: 3.0
    reason: learns a dynamics model and plans or trains in it, which saves real samples
  - id: primer_model_based
    when: {dynamics: [known, learnable], states: [large, unsure]}
    match: {ids: [mbpo, dreamer, dreamerv3]}
    weight: 2.0
    reason: "the primer's picks when the dynamics are known or learnable"
  - id: primer_pets
    when: {dynamics: [learnable], states: [large, unsure]}
    match: {ids: [pets]}
    weight: 1.0
    reason: "the primer's Question 1 names PETS beside MBPO and Dreamer for learnable dynamics"
  - id: world_model_on_state
    when: {observations: [state, unsure], dynamics: [learnable]}
    match: {flags: [pixels], model_access: [learned]}
    weight: -1.5
    caution: >-
      a latent world model built for images; on state vectors an ensemble of dynamics models
      (mbpo, pets) learns from fewer samples and far less compute
  - id: unknown_model
    when: {dynamics: [unknown]}
    match: {model_access: [learned]}
    weight: -1.5
    caution: learns a dynamics model, which is hard when the dynamics are hard to model
  - id: dynamics_unsure_given
    when: {dynamics: [unsure]}
    match: {model_access: [given]}
    weight: -2.0
    caution: needs the true model or a simulator to plan in, which you did not say you have
  - id: dynamics_unsure_learned
    when: {dynamics: [unsure]}
    match: {model_access: [learned]}
    weight: -0.5
    caution: pays off only when the dynamics can be learned
  - id: small_unknown_tabular
    when: {states: [small], dynamics: [learnable, unknown]}
    match: {families: [tabular, tabular_model_based]}
    weight: 2.0
    reason: learns a table (of values, or of a model) from interaction alone; exact in the limit
  - id: primer_tabular
    when: {states: [small], dynamics: [learnable, unknown]}
    match: {ids: [q_learning, sarsa]}
    weight: 1.5
    reason: the textbook methods for small state spaces without a model (Q-learning off-policy, SARSA on-policy)

  # == bandits ============================================================================
  - id: primer_bandits
    when: {states: [single], adversarial: ["no", unsure]}
    match: {ids: [thompson_sampling, ucb1]}
    weight: 2.0
    reason: "the primer: UCB and Thompson sampling reach logarithmic regret, the best possible"
  - id: bandit_exploration
    when: {states: [single], adversarial: ["no", unsure]}
    rating: exploration
    weight: 1.5
    reason: explores where it matters
    caution: explores blindly
  - id: bandit_epsilon_greedy
    when: {states: [single]}
    match: {ids: [epsilon_greedy]}
    weight: -1.0
    caution: "the primer: simple but not optimal; the baseline to beat, not the first pick"
  - id: context_yes
    tier: problem
    when: {context: ["yes"]}
    match: {flags: [contextual]}
    weight: 5.0
    reason: uses the context to choose the arm
  - id: context_no
    tier: problem
    when: {context: ["no"]}
    match: {flags: [contextual]}
    weight: -2.0
    caution: models a context you do not have
  - id: context_unsure
    when: {context: [unsure]}
    match: {flags: [contextual]}
    weight: -0.5
    caution: needs a context (features) each round
  - id: adversarial_yes
    tier: problem
    when: {adversarial: ["yes"]}
    match: {flags: [adversarial]}
    weight: 5.0
    reason: makes no assumption about how rewards are generated (adversarial bandits)
  - id: adversarial_stochastic_methods
    tier: problem
    when: {adversarial: ["yes", drifting]}
    match:
      state_spaces: [single]
      unless: {any_of: [{flags: [adversarial]}, {flags: [non_stationary]}, {ids: [epsilon_greedy]}]}
    weight: -2.0
    caution: assumes each arm's rewards come from a fixed distribution; once confident it stops exploring and misses drift
  - id: adversarial_epsilon_greedy
    when: {adversarial: ["yes", drifting]}
    match: {ids: [epsilon_greedy]}
    weight: 2.0
    reason: keeps exploring at a fixed rate forever, so it notices when rewards drift (optimistic methods stop exploring)
  - id: adversarial_no
    tier: problem
    when: {adversarial: ["no"]}
    match: {flags: [adversarial]}
    weight: -1.0
    caution: gives up efficiency to guard against adversaries you do not have
  - id: drifting_yes
    when: {adversarial: [drifting]}
    tier: problem
    match: {flags: [non_stationary]}
    weight: 5.0
    reason: forgets old rewards, so it tracks arms whose rewards drift or jump
  - id: drifting_exp3
    when: {adversarial: [drifting]}
    match: {flags: [adversarial]}
    weight: 1.5
    reason: makes no assumption on how rewards change, though it competes only with the best fixed arm
  - id: drifting_no
    when: {adversarial: ["no"]}
    match: {flags: [non_stationary]}
    weight: -1.0
    caution: discards old rewards that stay valid when every arm's distribution is fixed
  - id: drifting_unsure
    when: {adversarial: [unsure]}
    match: {flags: [non_stationary]}
    weight: -1.5
    caution: built for drifting rewards; it forgets what stays true when the arms are fixed
  - id: adversarial_unsure
    when: {adversarial: [unsure]}
    match: {flags: [adversarial]}
    weight: -0.3
    caution: built for adversarial rewards; slower on ordinary stochastic ones

  # == data ===============================================================================
  - id: offline_baselines
    when: {data: [offline]}
    match: {ids: [cql, iql, td3_bc, bcq]}
    weight: 2.0
    reason: a standard offline RL method that stays close to the data
  - id: offline_stability
    when: {data: [offline]}
    rating: stability
    weight: 1.0
    reason: stable on fixed datasets
  - id: demonstrations_imitation
    tier: problem
    when: {data: [demonstrations]}
    match: {flags: [imitation]}
    weight: 4.0
    reason: learns from your demonstrations
  - id: demonstrations_baselines
    when: {data: [demonstrations]}
    match: {ids: [bc, dagger, gail]}
    weight: 1.5
    reason: the standard imitation methods (BC to copy, DAgger to correct with an expert, GAIL to match behaviour)
  - id: offline_methods_online
    when: {data: [online, demonstrations, unsure]}
    match: {families: [offline]}
    weight: -1.5
    caution: designed to learn from a fixed dataset; with interaction, online methods usually do better
  - id: data_unsure_offline_only
    when: {data: [unsure]}
    match: {regimes: [offline], unless: {regimes: [on_policy, off_policy, planning]}}
    weight: -2.0
    caution: needs a fixed dataset
  - id: data_unsure_imitation
    when: {data: [unsure]}
    match: {flags: [imitation]}
    weight: -2.0
    caution: needs expert demonstrations

  # == reward and exploration ==============================================================
  - id: sparse_exploration
    when: {reward: [sparse]}
    rating: exploration
    weight: 2.0
    reason: copes with sparse rewards
    caution: struggles to find sparse rewards
  - id: goal_her
    tier: problem
    when: {goal_conditioned: ["yes"]}
    match: {flags: [goal_conditioned]}
    weight: 4.0
    reason: relabels goals in hindsight, turning failures into training signal
  - id: goal_off_policy
    when: {goal_conditioned: ["yes"]}
    match: {regimes: [off_policy]}
    weight: 1.0
    reason: off-policy, so it can learn from hindsight-relabelled replay
  - id: primer_sparse_goal
    when: {reward: [sparse, unsure], goal_conditioned: ["yes"]}
    match: {ids: [her, sac]}
    weight: 2.0
    reason: "the primer's pick for sparse, goal-conditioned rewards: SAC + HER"
  - id: goal_unsure
    when: {goal_conditioned: [unsure]}
    match: {flags: [goal_conditioned], unless: {flags: [hierarchical]}}
    weight: -1.5
    caution: needs a goal-conditioned environment (desired and achieved goals in the observation)
  - id: hard_exploration
    when: {exploration: [hard]}
    match: {flags: [intrinsic_motivation]}
    weight: 4.0
    reason: rewards novelty, so it explores on purpose
  - id: hard_exploration_rating
    when: {exploration: [hard]}
    rating: exploration
    weight: 2.0
    reason: copes with hard exploration
    caution: explores poorly
  - id: primer_hard_exploration
    when: {exploration: [hard]}
    match: {ids: [rnd, icm, go_explore]}
    weight: 1.5
    reason: "the primer's picks for hard exploration: curiosity (RND, ICM) or Go-Explore's archive"
  - id: easy_exploration
    when: {exploration: [easy]}
    match: {flags: [intrinsic_motivation]}
    weight: -1.5
    caution: an exploration bonus you do not need
  - id: dense_exploration
    when: {reward: [dense], exploration: [unsure]}
    match: {flags: [intrinsic_motivation]}
    weight: -1.0
    caution: an exploration bonus that dense rewards rarely need
  - id: exploration_unsure
    when: {exploration: [unsure], reward: [unsure]}
    match: {flags: [intrinsic_motivation]}
    weight: -0.5
    caution: pays off only when exploration is hard

  # == agents =============================================================================
  - id: multi_agent_baselines
    when: {agents: [multi]}
    match: {ids: [mappo, qmix, maddpg]}
    weight: 2.0
    reason: the standard multi-agent methods (MAPPO's shared critic, QMIX's value mixing, MADDPG's centralised critics)
  - id: zero_sum_self_play
    when: {agent_structure: [zero_sum]}
    tier: problem
    match: {flags: [self_play]}
    weight: 3.0
    reason: learns by playing against itself, the route to strong play in two-player zero-sum games
  - id: self_play_yes
    when: {self_play: ["yes"]}
    tier: problem
    match: {flags: [self_play]}
    weight: 3.0
    reason: learns by playing against copies of itself
  - id: self_play_no
    when: {self_play: ["no"]}
    tier: problem
    match: {flags: [self_play]}
    weight: -2.0
    caution: trains one policy against itself, and you train separate learners
  - id: imperfect_information
    when: {information: [imperfect]}
    tier: problem
    match: {flags: [imperfect_information]}
    weight: 4.0
    reason: built for hidden information, so its strategy cannot be exploited by what it does not see
  - id: perfect_information_search
    when: {information: [perfect]}
    tier: problem
    match: {flags: [tree_search]}
    weight: 2.0
    reason: searches the game tree ahead of every move, which perfect information allows
  - id: cooperative_team_reward
    when: {agent_structure: [cooperative]}
    match: {flags: [shared_reward]}
    weight: 1.0
    reason: exploits the one reward the team shares
  - id: matrix_game_no_regret
    when: {agents: [multi], states: [single]}
    match: {flags: [adversarial]}
    weight: 2.0
    reason: treats the other players as an adversary; no-regret play is the standard learner for repeated games
  - id: multi_agent_cloning
    when: {agents: [multi]}
    match: {all_of: [{regimes: [offline]}, {flags: [reward_free]}], unless: {flags: [multi_agent]}}
    weight: -1.0
    caution: clones each agent's logged behaviour on its own; offline multi-agent methods coordinate the agents better
  - id: agents_unsure
    when: {agents: [unsure]}
    match: {flags: [multi_agent]}
    weight: -2.0
    caution: only for several agents learning together

  # == what the data holds =================================================================
  - id: reward_with_demonstrations
    when: {data: [demonstrations], reward_signal: ["yes"]}
    tier: problem
    match: {flags: [imitation], unless: {flags: [reward_free]}}
    weight: 2.0
    reason: uses your reward as well as the demonstrations, so it can surpass the expert
  - id: interactive_expert_yes
    when: {expert_queries: ["yes"]}
    tier: problem
    match: {flags: [interactive_expert]}
    weight: 2.0
    reason: asks the expert to label the states the agent itself reaches, which stops errors from compounding
  - id: dataset_expert
    when: {dataset_quality: [expert]}
    match: {flags: [imitation]}
    weight: 3.0
    reason: copies expert data directly; offline RL rarely beats cloning on expert data
  - id: dataset_mixed
    when: {dataset_quality: [mixed]}
    match: {flags: [imitation]}
    weight: -1.0
    caution: copies the poor behaviour in the data along with the good
  - id: dataset_random
    when: {dataset_quality: [random]}
    tier: problem
    match: {flags: [imitation]}
    weight: -3.0
    caution: copies the behaviour in the data, and yours is mostly random
  - id: fine_tune_yes
    when: {fine_tune: ["yes"]}
    tier: problem
    match: {flags: [offline_to_online]}
    weight: 3.0
    reason: keeps improving once online fine-tuning starts, instead of first unlearning its conservatism

  # == observations and resets ==============================================================
  - id: pixels_yes
    when: {observations: [pixels]}
    match: {flags: [pixels]}
    weight: 2.5
    reason: built to learn from pixels (augmented images or a learned world model)
  - id: drq_without_pixels
    when: {observations: [state, unsure]}
    match: {ids: [drq_v2]}
    weight: -2.0
    caution: its image augmentation matters only for pixels; on state vectors it is DDPG with n-step returns
  - id: reset_yes
    when: {reset: ["yes"]}
    match: {any_of: [{flags: [tree_search]}, {ids: [go_explore]}]}
    weight: 3.0
    reason: plans or explores by restoring saved simulator states
  - id: reset_yes_learned_model
    when: {reset: ["yes"], dynamics: [known]}
    match: {model_access: [learned]}
    weight: -0.5
    caution: >-
      learns a model of dynamics you already have; with a simulator that can be saved and
      restored, search plans in the real thing

  # == observability ======================================================================
  - id: partial_memory
    tier: problem
    when: {observability: [partial]}
    match: {flags: [recurrent]}
    weight: 4.0
    reason: has memory (a recurrent network) for what it cannot see
  - id: partial_small_monte_carlo
    when: {observability: [partial], states: [small]}
    match: {ids: [monte_carlo_control]}
    weight: 2.0
    reason: "does not bootstrap, so a state that is not Markov hurts it less than TD methods (Sutton and Barto 2018, chapter 5 summary)"
  - id: partial_baselines
    when: {observability: [partial]}
    match: {ids: [recurrent_ppo, r2d2, drqn]}
    weight: 1.0
    reason: the standard recurrent methods (RecurrentPPO, R2D2, DRQN)
  - id: full_memory
    tier: problem
    when: {observability: [full]}
    match: {flags: [recurrent]}
    weight: -1.0
    caution: its memory costs speed and you do not need it
  - id: observability_unsure
    when: {observability: [unsure]}
    match: {flags: [recurrent]}
    weight: -0.5
    caution: recurrent; worth it only when observations hide part of the state

  # == constraints, risk, hierarchy ========================================================
  - id: constraints_yes
    tier: problem
    when: {constraints: ["yes"]}
    match: {flags: [constrained]}
    weight: 5.0
    reason: keeps expected costs under your limits
  - id: constraints_baselines
    when: {constraints: ["yes"]}
    match: {ids: [ppo_lagrangian, cpo]}
    weight: 1.5
    reason: "the standard constrained methods: PPO-Lagrangian (a learned penalty), CPO (a constrained trust region)"
  - id: constraints_no
    tier: problem
    when: {constraints: ["no"]}
    match: {flags: [constrained]}
    weight: -2.0
    caution: constraint machinery you do not need
  - id: constraints_unsure
    when: {constraints: [unsure]}
    match: {flags: [constrained]}
    weight: -1.0
    caution: for problems with safety constraints
  - id: constraint_state_wise
    when: {constraint_type: [state_wise]}
    tier: problem
    match: {flags: [state_wise]}
    weight: 3.0
    reason: corrects every action, so the constraint holds at each step, not only on average
  - id: constraint_training
    when: {constraint_phase: [training]}
    tier: problem
    match: {flags: [safe_exploration]}
    weight: 2.0
    reason: keeps every update near the feasible set, so training itself stays (nearly) within the limits
  - id: risk_yes
    tier: problem
    when: {risk: ["yes"]}
    match: {flags: [distributional]}
    weight: 3.0
    reason: learns the whole distribution of returns, not only its mean
  - id: risk_baselines
    when: {risk: ["yes"]}
    match: {ids: [qr_dqn, iqn, tqc]}
    weight: 1.0
    reason: "distributional value learning with quantiles: QR-DQN and IQN (discrete), TQC (continuous)"
  - id: risk_categorical_discrete
    when: {risk: ["yes"], actions: [discrete]}
    match: {ids: [c51]}
    weight: 1.0
    reason: "the first distributional DQN: a categorical distribution over 51 fixed returns (Bellemare et al., 2017)"
  - id: sample_efficient_discrete_actor_critic
    when: {actions: [discrete], priority: [sample_efficiency], parallel: ["no"]}
    match: {ids: [sac_discrete]}
    weight: 1.5
    reason: "SAC's discrete version (Christodoulou, 2019): an off-policy actor-critic that reuses replay, for discrete actions in one process"
  - id: hierarchical_yes
    tier: problem
    when: {hierarchical: ["yes"]}
    match: {flags: [hierarchical]}
    weight: 4.0
    reason: learns sub-tasks that last many steps
  - id: hierarchical_baselines
    when: {hierarchical: ["yes"]}
    match: {ids: [option_critic, hiro, feudal_networks]}
    weight: 1.0
    reason: "the standard hierarchical methods: option-critic, HIRO, FeUdal networks"
  - id: hierarchical_no
    tier: problem
    when: {hierarchical: ["no"]}
    match: {flags: [hierarchical]}
    weight: -2.0
    caution: hierarchy you do not need
  - id: hierarchical_unsure
    when: {hierarchical: [unsure]}
    match: {flags: [hierarchical]}
    weight: -1.0
    caution: worth it only for long tasks made of sub-tasks

  # == language models ====================================================================
  - id: llm_baselines
    when: {domain: [llm]}
    match: {ids: [rlhf_ppo, grpo, dpo]}
    weight: 2.0
    reason: the standard LLM post-training methods (RLHF with PPO, GRPO, DPO)
  - id: llm_preferences
    when: {llm_signal: [preferences]}
    tier: problem
    match: {flags: [paired_preferences]}
    weight: 4.0
    reason: learns from pairs of a preferred and a rejected answer
  - id: llm_labels
    when: {llm_signal: [labels]}
    tier: problem
    match: {flags: [unpaired_feedback]}
    weight: 4.0
    reason: learns from single answers labelled good or bad, no pairs needed
  - id: llm_verifiable
    when: {llm_signal: [verifiable]}
    tier: problem
    match: {flags: [verifiable_reward]}
    weight: 4.0
    reason: samples answers and learns from the score a program gives them
  - id: llm_reward_model
    when: {llm_signal: [reward_model]}
    tier: problem
    match: {flags: [reward_model]}
    weight: 4.0
    reason: optimises a learned reward model's scores by sampling
  - id: llm_demonstrations
    when: {llm_signal: [demonstrations]}
    tier: problem
    match: {flags: [imitation]}
    weight: 4.0
    reason: copies your good answers (supervised fine-tuning)
  - id: llm_unsure
    when: {domain: [unsure]}
    match: {unless: {domains: [general]}}
    weight: -3.0
    caution: only for fine-tuning language models

  # == the field's verdicts ==============================================================
  - id: ddpg_superseded
    match: {ids: [ddpg]}
    weight: -1.5
    caution: "the primer: notoriously unstable; TD3 (its direct fix) or SAC is the better pick"
  - id: trpo_cost
    when: {priority: [unsure, stability, sample_efficiency, wall_clock, peak_performance]}
    match: {ids: [trpo]}
    weight: -0.5
    caution: "the primer: rarely worth it over PPO unless you need its KL guarantee"
  - id: unimplemented
    match: {implemented: false}
    weight: -1.0
    caution: the catalog lists no implementation; you would have to write it

cautions:
  - id: ape_x_rllib
    match: {ids: [ape_x]}
    text: Ape-X is no longer in RLlib (it moved to rllib_contrib in Ray 2.9); APPO is the maintained alternative there
  - id: impala_discrete
    match: {ids: [impala]}
    when: {actions: [continuous, unsure]}
    text: "RLlib's algorithm table lists IMPALA for discrete actions only and APPO for both (checked against Ray 2.61, rlpick's target, where APPO's module is PPO's); use APPO for continuous actions"
  - id: masking_ignored
    when: {action_masking: ["yes"]}
    match: {unless: {flags: [action_masking]}}
    text: cannot use your action mask; invalid actions must be punished or mapped to valid ones
  - id: memory_missing
    when: {observability: [partial]}
    match: {unless: {flags: [recurrent]}}
    text: has no memory; stack recent observations (frame stacking) or use a recurrent variant
  - id: constraints_ignored
    when: {constraints: ["yes"]}
    match: {unless: {flags: [constrained]}}
    text: does not enforce constraints; costs must be folded into the reward as a penalty
  - id: context_ignored
    when: {context: ["yes"]}
    match: {unless: {flags: [contextual]}}
    text: ignores the context and learns one best arm for everybody
  - id: multi_agent_independent
    when: {agents: [multi]}
    match: {ids: [independent_q_learning, ippo]}
    text: treats the other agents as part of the environment; a baseline more than a solution

  - id: small_states_network
    when: {states: [small], actions: [continuous, multi_discrete, hybrid]}
    match: {state_spaces: [large], unless: {state_spaces: [small]}}
    text: built for large state spaces; with few states, give it a one-hot encoding of the state
  # -- about the answers themselves (contradictions) ----------------------------------------
  - id: matrix_game
    when: {agents: [multi], states: [single]}
    text: a one-state multi-agent problem is a repeated matrix game; each player can run a no-regret learner such as EXP3, whose average play approaches a coarse correlated equilibrium
  - id: bandit_offline
    when: {states: [single], data: [offline, demonstrations]}
    text: a single-state problem with only logged data is off-policy bandit evaluation; rlpick's bandit algorithms learn online, so use the log as a warm start or an evaluation set
  - id: known_model_offline
    when: {dynamics: [known], data: [offline, demonstrations]}
    text: with a known model you can plan, so the dataset is optional; planning methods ignore it
  - id: offline_parallel
    when: {data: [offline], parallel: ["yes"]}
    text: parallel environments do not help offline RL, which never interacts
  - id: offline_exploration
    when: {data: [offline], exploration: [hard]}
    text: offline RL cannot explore; hard exploration matters only with interaction
  - id: cluster_limited
    when: {scale: [cluster], compute: [limited]}
    text: a cluster with limited compute; the cluster answer was used for scale, the limited one for cost
  - id: cluster_one_env
    when: {scale: [cluster], parallel: ["no"]}
    text: a cluster without parallel environments gains little; distributed methods need many actors

companions:
  - id: her_base
    match: {flags: [goal_conditioned], unless: {flags: [hierarchical]}}
    partner: {regimes: [off_policy]}
    option: base
    reason: HER is a replay strategy that runs on top of an off-policy algorithm

engines:
  - id: cluster_rllib
    when: {scale: [cluster]}
    runner: rllib
    reason: RLlib spreads training over a Ray cluster

# Targets for the suggested `rlpick run` command (when --env is not given): the first example
# for the entry's runner whose match fits the entry and whose actions are the ones suggested
# (the answer, else the entry's only action space, else its partner's). Otherwise the entry's
# own run example or first preset, else the runner's usual target.
examples:
  # HER needs Dict observations with desired and achieved goals: SB3's bit-flipping env
  # (continuous=true gives it Box actions for a SAC/TD3 base).
  - runner: sb3
    match: {flags: [goal_conditioned]}
    actions: continuous
    target: stable_baselines3.common.envs:BitFlippingEnv
    args: [--env-kwargs, continuous=true]
  - runner: sb3
    match: {flags: [goal_conditioned]}
    target: stable_baselines3.common.envs:BitFlippingEnv
  # MaskablePPO needs an env with action_masks(): sb3-contrib's test env, 60 of 80 actions invalid.
  - runner: sb3
    match: {flags: [action_masking]}
    target: sb3_contrib.common.envs:InvalidActionEnvDiscrete
    args: [--env-kwargs, dim=80, --env-kwargs, n_invalid_actions=60]
  # Constrained methods need costs: rlpick's bundled tasks report info["cost"].
  - {runner: sb3, match: {flags: [constrained]}, actions: discrete, target: rlpick/SafeNavigationDiscrete-v0}
  - {runner: sb3, match: {flags: [constrained]}, target: rlpick/SafeNavigation-v0}
  - {runner: sb3, actions: discrete, target: CartPole-v1}
  - {runner: sb3, actions: continuous, target: Pendulum-v1}
  # Offline algorithms learn from a dataset: show how to make one first (a trained run folder
  # in place of `random` gives better data: rlpick collect logs/ppo/CartPole-v1_1 ...).
  # GAIL (Box actions in rlpick) imitates an expert's pairs: train one, roll it out, then imitate.
  - runner: tianshou
    match: {ids: [gail]}
    target: Pendulum-v1
    args: [--dataset, data.npz]
    first: rlpick run sac Pendulum-v1 && rlpick collect logs/sac/Pendulum-v1_1 Pendulum-v1 --episodes 20 -o data.npz
  - runner: tianshou
    match: {regimes: [offline]}
    actions: continuous
    target: Pendulum-v1
    args: [--dataset, data.npz]
    first: rlpick collect random Pendulum-v1 --episodes 50 -o data.npz
  - runner: tianshou
    match: {regimes: [offline]}
    target: CartPole-v1
    args: [--dataset, data.npz]
    first: rlpick collect random CartPole-v1 --episodes 50 -o data.npz
  - {runner: tianshou, actions: discrete, target: CartPole-v1}
  - runner: imitation
    actions: continuous
    target: Pendulum-v1
    args: [--expert, logs/sac/Pendulum-v1_1]
    first: rlpick run sac Pendulum-v1
  - runner: imitation
    target: CartPole-v1
    args: [--expert, logs/ppo/CartPole-v1_1]
    first: rlpick run ppo CartPole-v1
  - {runner: rllib, actions: discrete, target: CartPole-v1}
  - {runner: rllib, actions: continuous, target: Pendulum-v1}
