"""A DreamerV3 agent for a gymnasium env with a flat Box observation and Box actions.

The modules are TorchRL's (``torchrl>=0.15``): :class:`~torchrl.modules.RSSMPriorV3` /
:class:`~torchrl.modules.RSSMPosteriorV3` for the world model, :class:`DreamerV3ModelLoss`,
:class:`DreamerV3ActorLoss` and :class:`DreamerV3ValueLoss` for the losses and
:class:`DreamerV3OptimizationStepper` for one update. Observations are vectors, so the
encoder and decoder are MLPs on symlog-scaled observations instead of the paper's CNNs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import torch
from tensordict.nn import (
    InteractionType,
    ProbabilisticTensorDictModule,
    ProbabilisticTensorDictSequential,
    TensorDictModule,
    TensorDictSequential,
)
from torchrl.data import Unbounded
from torchrl.envs import DoubleToFloat, InitTracker, StepCounter, TensorDictPrimer, TransformedEnv
from torchrl.envs.libs.gym import GymWrapper
from torchrl.envs.model_based.dreamer import DreamerEnv
from torchrl.modules import (
    DreamerV3MLP,
    RSSMPosteriorV3,
    RSSMPriorV3,
    RSSMRolloutV3,
    RSSMStateEstimatorV3,
    SymExpTwoHot,
    TanhNormal,
    WorldModelWrapper,
)
from torchrl.objectives import (
    DreamerV3ActorLoss,
    DreamerV3Loss,
    DreamerV3ModelLoss,
    DreamerV3ValueLoss,
    SoftUpdate,
    symexp,
    symlog,
)
from torchrl.objectives.utils import ValueEstimators
from torchrl.trainers.algorithms import DreamerV3OptimizationStepper, DreamerV3Optimizer

#: Two-hot bins of the reward and value heads (the paper's 255).
BINS = 255


@dataclass(frozen=True)
class DreamerConfig:
    """Model sizes and the update schedule (defaults: ``rlpick.backends.dreamer.spec``)."""

    hidden: int  # units of every MLP layer
    rnn_hidden: int  # deterministic belief (GRU) size
    categoricals: int  # stochastic latent: categoricals x classes one-hots
    classes: int
    lr: float
    lr_warmup: int  # optimizer steps of linear learning-rate warm-up
    horizon: int  # imagination horizon of the actor-critic
    gamma: float  # the discount of imagined returns (the continue head discounts too)
    lmbda: float
    slow_critic_tau: float
    batch_size: int  # sequences per update
    seq_len: int  # steps per sequence
    frames_per_batch: int  # env steps collected between update rounds
    updates_per_batch: int  # updates after each collected batch
    buffer_size: int  # replayed transitions kept

    @property
    def state_size(self) -> int:
        return self.categoricals * self.classes

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def torchrl_env(
    make_gym_env: Callable[[], Any],
    *,
    max_steps: int,
    seed: int,
    latent: tuple[int, int] | None = None,
) -> Any:
    """The gymnasium env as a TorchRL env: float observations, a step cap and ``is_init``;
    with ``latent`` (state, belief sizes) also the zero recurrent state the acting policy
    carries from step to step in the tensordict."""
    env = TransformedEnv(GymWrapper(make_gym_env(), device="cpu"), DoubleToFloat())
    env.append_transform(StepCounter(max_steps=max_steps))
    env.append_transform(InitTracker())
    if latent is not None:
        env.append_transform(
            TensorDictPrimer(
                random=False,
                default_value=0,
                state=Unbounded(latent[0]),
                belief=Unbounded(latent[1]),
                previous_action=Unbounded(env.action_spec.shape[-1]),
            )
        )
    env.set_seed(seed)
    return env


def _next(key: str) -> tuple[str, str]:
    return ("next", key)


class _ActorNet(torch.nn.Module):
    """Latent -> (loc, scale) of a TanhNormal; the scale kept in [0.1, 1] as in the paper."""

    def __init__(self, net: torch.nn.Module):
        super().__init__()
        self.net = net

    def forward(self, state: torch.Tensor, belief: torch.Tensor) -> tuple[torch.Tensor, ...]:
        mean, std = self.net(state, belief).chunk(2, -1)
        return mean, 0.9 * torch.sigmoid(std + 2) + 0.1


def _carry(
    state: torch.Tensor, belief: torch.Tensor, action: torch.Tensor
) -> tuple[torch.Tensor, ...]:
    return state, belief, action


class Agent:
    """World model, actor, critic, losses and optimizer for one env.

    ``policy`` acts in the real env (encode the observation, filter the latent with the
    posterior, sample the actor, carry the latent to the next step); ``update(batch)`` is
    one optimizer step of all three losses on a ``[batch_size, seq_len]`` replay sample.
    """

    def __init__(
        self, make_gym_env: Callable[[], Any], config: DreamerConfig, *, max_steps: int, seed: int
    ):
        self.make_gym_env = make_gym_env
        self.config = config
        self.max_steps = max_steps
        c = config
        latent = c.state_size + c.rnn_hidden
        env = self.env(seed)
        obs_dim = int(env.observation_spec["observation"].shape[-1])
        act_dim = int(env.action_spec.shape[-1])
        low, high = env.action_spec.space.low, env.action_spec.space.high
        env.close()

        def mlp(inputs: int, outputs: int, depth: int, **kw: Any) -> Any:
            return DreamerV3MLP(inputs, outputs, depth=depth, num_cells=c.hidden, **kw)

        encoder = mlp(obs_dim, c.hidden, 3)
        prior = RSSMPriorV3(
            action_shape=torch.Size([act_dim]),
            action_dim=act_dim,
            hidden_dim=c.hidden,
            rnn_hidden_dim=c.rnn_hidden,
            num_categoricals=c.categoricals,
            num_classes=c.classes,
            unimix=0.01,
            recurrent_model="block_gru",
        )
        posterior = RSSMPosteriorV3(
            hidden_dim=c.hidden,
            rnn_hidden_dim=c.rnn_hidden,
            num_categoricals=c.categoricals,
            num_classes=c.classes,
            obs_embed_dim=c.hidden,
            unimix=0.01,
            use_rms_norm=True,
        )
        reward_net = mlp(latent, BINS, 1, outscale=0.0)
        continue_net = mlp(latent, 1, 1)
        n = _next
        latent_next = [n("state"), n("belief")]
        world_model = TensorDictSequential(
            TensorDictModule(symlog, [n("observation")], [n("symlog_obs")]),
            TensorDictModule(encoder, [n("symlog_obs")], [n("encoded_latents")]),
            RSSMRolloutV3(
                TensorDictModule(
                    prior, ["state", "belief", "action"], [n("prior_logits"), *latent_next]
                ),
                TensorDictModule(
                    posterior,
                    [n("belief"), n("encoded_latents")],
                    [n("posterior_logits"), n("state")],
                ),
                reset_key="is_init",
            ),
            TensorDictModule(mlp(latent, obs_dim, 3), latent_next, [n("reco_symlog")]),
            # the model loss compares "reco_pixels" with the observation (set_keys below)
            TensorDictModule(symexp, [n("reco_symlog")], [n("reco_pixels")]),
            TensorDictModule(reward_net, latent_next, [n("reward_logits")]),
            TensorDictModule(SymExpTwoHot(BINS), [n("reward_logits")], [n("reward")]),
            TensorDictModule(continue_net, latent_next, [n("continue_pred")]),
        )
        imagination = WorldModelWrapper(
            TensorDictModule(prior, ["state", "belief", "action"], ["_", "state", "belief"]),
            TensorDictSequential(
                TensorDictModule(reward_net, ["state", "belief"], ["reward_logits"]),
                TensorDictModule(SymExpTwoHot(BINS), ["reward_logits"], ["reward"]),
            ),
        )
        continuation = TensorDictSequential(
            TensorDictModule(continue_net, ["state", "belief"], ["continue_logits"]),
            TensorDictModule(torch.nn.Sigmoid(), ["continue_logits"], ["continuation"]),
        )
        model_env = DreamerEnv(
            world_model=imagination,
            prior_shape=torch.Size([c.state_size]),
            belief_shape=torch.Size([c.rnn_hidden]),
        )
        model_env.set_specs_from_env(self.env(seed + 1))
        model_env.observation_spec = model_env.state_spec.clone()

        actor = ProbabilisticTensorDictSequential(
            TensorDictModule(
                _ActorNet(mlp(latent, 2 * act_dim, 3, outscale=0.01)),
                ["state", "belief"],
                ["loc", "scale"],
            ),
            ProbabilisticTensorDictModule(
                in_keys=["loc", "scale"],
                out_keys=["action"],
                distribution_class=TanhNormal,
                distribution_kwargs={"low": low, "high": high},
                default_interaction_type=InteractionType.RANDOM,
                return_log_prob=True,
                log_prob_key="action_log_prob",
            ),
        )
        value = TensorDictSequential(
            TensorDictModule(
                mlp(latent, BINS, 3, outscale=0.0), ["state", "belief"], ["state_value_logits"]
            ),
            TensorDictModule(SymExpTwoHot(BINS), ["state_value_logits"], ["state_value"]),
        )
        self.policy = TensorDictSequential(
            TensorDictModule(symlog, ["observation"], ["symlog_obs"]),
            TensorDictModule(encoder, ["symlog_obs"], ["encoded_latents"]),
            RSSMStateEstimatorV3(prior, posterior),
            actor,
            TensorDictModule(
                _carry,
                ["state", "belief", "action"],
                [n("state"), n("belief"), n("previous_action")],
            ),
        )
        model_loss = DreamerV3ModelLoss(
            world_model,
            num_reward_bins=BINS,
            kl_mode="separate",
            unimix=0.01,
            lambda_continue=1.0,
            continue_target_scale=1 - 1 / 333,
            detach_output=False,
        )
        model_loss.set_keys(pixels="observation")
        actor_loss = DreamerV3ActorLoss(
            actor,
            value,
            model_env,
            continuation_model=continuation,
            imagination_horizon=c.horizon,
            use_reinforce=False,
        )
        actor_loss.make_value_estimator(ValueEstimators.TDLambda, gamma=c.gamma, lmbda=c.lmbda)
        value_loss = DreamerV3ValueLoss(
            value,
            value_loss="two_hot",
            num_value_bins=BINS,
            actor_loss=actor_loss,
            slow_critic_regularization=1.0,
        )
        self.loss = DreamerV3Loss(model_loss, actor_loss, value_loss)
        optimizer = DreamerV3Optimizer(self.loss.parameters(), lr=c.lr, warmup_steps=c.lr_warmup)
        self._stepper = DreamerV3OptimizationStepper(
            self.loss,
            optimizer,
            SoftUpdate(value_loss, tau=c.slow_critic_tau),
            compile_train_step=False,
            cudagraph=False,
        )

    def env(self, seed: int) -> Any:
        """A fresh TorchRL env the policy can act in."""
        c = self.config
        return torchrl_env(
            self.make_gym_env,
            max_steps=self.max_steps,
            seed=seed,
            latent=(c.state_size, c.rnn_hidden),
        )

    def update(self, batch: Any) -> dict[str, float]:
        """One optimizer step on a ``[batch_size, seq_len]`` sample; the losses by name."""
        c = self.config
        batch["state"] = torch.zeros(c.batch_size, c.seq_len, c.state_size)
        batch["belief"] = torch.zeros(c.batch_size, c.seq_len, c.rnn_hidden)
        metrics = self._stepper.step(None, batch)
        return {k: float(v) for k, v in metrics.items() if k.startswith("loss_")}

    def save(self, path: Path) -> None:
        torch.save(
            {
                "config": self.config.to_dict(),
                "max_steps": self.max_steps,
                "weights": self.loss.state_dict(),
            },
            path,
        )

    @classmethod
    def load(cls, path: Path, make_gym_env: Callable[[], Any], *, seed: int) -> Agent:
        saved = torch.load(path, weights_only=True)
        agent = cls(
            make_gym_env,
            DreamerConfig(**saved["config"]),
            max_steps=int(saved["max_steps"]),
            seed=seed,
        )
        agent.loss.load_state_dict(saved["weights"])
        return agent

    @torch.no_grad()
    def evaluate(self, episodes: int, seed: int) -> list[tuple[float, int]]:
        """(return, length) of ``episodes`` episodes on the actor's mode (no exploration).

        The latent is still sampled from the posterior, so torch is seeded with ``seed`` (in
        a forked RNG: training's random stream is left as it was)."""
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        env = self.env(seed)
        found = []
        try:
            with torch.random.fork_rng(), set_exploration_type(ExplorationType.DETERMINISTIC):
                torch.manual_seed(seed)
                for _ in range(episodes):
                    rollout = env.rollout(self.max_steps, self.policy, break_when_any_done=True)
                    found.append((float(rollout[_next("reward")].sum()), int(rollout.numel())))
        finally:
            env.close()
        return found
