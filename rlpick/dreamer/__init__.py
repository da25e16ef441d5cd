"""DreamerV3 on state vectors, built from TorchRL's library classes (the ``dreamer`` extra).

* :mod:`rlpick.dreamer.agent`: the world model (symlog MLP encoder, RSSM with categorical
  latents, decoder, two-hot reward and continue heads), the actor and the critic, their
  losses and optimizer, wired from ``torchrl.modules`` / ``torchrl.objectives`` classes;
* :mod:`rlpick.dreamer.training`: the collect-replay-update loop with evaluations.

Everything algorithmic (RSSM, symlog, two-hot, KL balancing and free bits, return
normalisation, slow critic, the optimizer) is TorchRL's; rlpick owns the glue. No rich, no
flags: progress goes through callbacks.
"""
