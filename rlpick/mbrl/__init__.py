"""Model-based RL: a probabilistic-ensemble dynamics model and the planners built on it.

``ensemble`` holds the shared dynamics model (an ensemble of Gaussian MLPs over the change in
observation and the reward, with holdout early stopping and elites); ``known`` the known
reward and termination functions of standard gymnasium envs (and ``module:function``
loading); ``cem`` the cross-entropy-method planner; ``pets`` the PETS loop (Chua et al.
2018); ``mbpo`` the pieces MBPO (Janner et al. 2019) needs: its rollout-length schedule and
branched model rollouts. Importing this package is cheap: torch and gymnasium are imported
by the modules that need them.
"""
