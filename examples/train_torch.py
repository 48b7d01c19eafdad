"""Train a PyTorch allocation policy against mrta.VectorEnv with REINFORCE (docs/python.md).

The policy is the paper's MLP (eq. 3): per waypoint, features (F) -> hidden ReLU layers ->
K logits; a categorical policy samples one robot per waypoint. The update is `mrta train`'s
with its defaults (learners/reward.hpp, learners/trainer.cpp):
    R0'  = R0, or the penalty 10 for a degenerate allocation (unit-square units)
    z    = (R0' - mean R0') / (std R0' + 1e-8) over the batch       (paper eq. 10)
    R    = (lambda - 1) z - lambda Rc                                 (eq. 14, Rc of the policy's probabilities)
    loss = -mean_m R_m sum_n log pi(a_mn)                             (Adam, gradient norm clipped to 1)
Validation: the greedy allocation of the 128 instances of default_rng(20240101).random((128, N, 2)),
mean R0' in unit-square units: the validation set of `mrta train`, so the two costs compare.

    PYTHONPATH=build/python python3 examples/train_torch.py --steps 200
"""
import argparse
import time

import numpy as np
import torch

import mrta


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--waypoints", type=int, default=50, help="N of the training and validation instances")
    p.add_argument("--robots", type=int, default=3, help="K")
    p.add_argument("--batch", type=int, default=32, help="M, instances per update")
    p.add_argument("--steps", type=int, default=200, help="policy updates")
    p.add_argument("--hidden", type=int, default=128, help="units per hidden layer")
    p.add_argument("--layers", type=int, default=1, help="hidden layers")
    p.add_argument("--lr", type=float, default=0.01, help="Adam's learning rate")
    p.add_argument("--lam", type=float, default=0.5, help="lambda, the weight of the MinCut term")
    p.add_argument("--penalty", type=float, default=10.0, help="R0 of a degenerate allocation")
    p.add_argument("--seed", type=int, default=0, help="seeds the weights, the instances and the samples")
    p.add_argument("--validate-every", type=int, default=50, help="steps between validations")
    p.add_argument("--validation-size", type=int, default=128, help="validation instances")
    p.add_argument("--threads", type=int, default=0, help="planning threads (0: all cores)")
    return p.parse_args(argv)


class MlpPolicy(torch.nn.Module):
    """(M, N, F) float32 -> (M, N, K) logits, the same network for every waypoint."""

    def __init__(self, features, robots, hidden, layers):
        super().__init__()
        sizes = [features] + [hidden] * layers
        blocks = []
        for a, b in zip(sizes[:-1], sizes[1:]):
            blocks += [torch.nn.Linear(a, b), torch.nn.ReLU()]
        self.net = torch.nn.Sequential(*blocks, torch.nn.Linear(sizes[-1], robots))

    def forward(self, obs):
        return self.net(obs)


def batch_reward(info, lam, penalty):
    """R per instance (M,) from a step's info, as `mrta train` weighs it."""
    r0 = np.where(info["degenerate"], penalty, info["cost"])
    z = (r0 - r0.mean()) / (r0.std() + 1e-8)
    return (lam - 1.0) * z - lam * info["rc"]


def validate(policy, env, seed, penalty):
    """Mean R0' (unit square) of the greedy allocations of the validation instances."""
    obs, _ = env.reset(seed=seed)
    with torch.no_grad():
        actions = policy(torch.from_numpy(obs)).argmax(-1).numpy()
    _, _, _, _, info = env.step(actions)
    return float(np.where(info["degenerate"], penalty, info["cost"]).mean())


def main(argv=None):
    args = parse_args(argv)
    torch.manual_seed(args.seed)
    common = dict(waypoints=args.waypoints, robots=args.robots, threads=args.threads)
    env = mrta.VectorEnv(num_envs=args.batch, seed=args.seed, **common)
    val_env = mrta.VectorEnv(num_envs=args.validation_size, **common)
    features = env.single_observation_space.shape[1]
    policy = MlpPolicy(features, args.robots, args.hidden, args.layers)
    optimiser = torch.optim.Adam(policy.parameters(), lr=args.lr)
    sampler = torch.Generator().manual_seed(args.seed)

    obs, _ = env.reset()
    train_seconds = 0.0  # the updates' wall time, validation left out
    for step in range(1, args.steps + 1):
        start = time.perf_counter()
        logits = policy(torch.from_numpy(obs))                          # (M, N, K)
        probs = torch.softmax(logits, -1)
        actions = torch.multinomial(probs.reshape(-1, args.robots).detach(), 1, generator=sampler)
        actions = actions.reshape(obs.shape[0], obs.shape[1])           # (M, N)
        obs, _, _, _, info = env.step(actions.numpy(), probabilities=probs.detach().numpy())
        reward = torch.from_numpy(batch_reward(info, args.lam, args.penalty))
        log_p = torch.log_softmax(logits, -1).gather(-1, actions.unsqueeze(-1)).squeeze(-1).sum(-1)  # (M,)
        loss = -(reward * log_p.double()).mean()
        optimiser.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(policy.parameters(), 1.0)
        optimiser.step()
        train_seconds += time.perf_counter() - start
        if step % args.validate_every == 0 or step == args.steps:
            cost = validate(policy, val_env, 20240101, args.penalty)
            print(f"step {step}: train cost {info['cost'].mean():.4f}, validation cost {cost:.4f}, "
                  f"{step / train_seconds:.1f} steps/s", flush=True)
    return policy


if __name__ == "__main__":
    main()
