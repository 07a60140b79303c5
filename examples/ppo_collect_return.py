#!/usr/bin/env python3
"""PPO on aif's collect-and-return task, single file, in the style of CleanRL's ppo.py.

The policy picks one of the nine motor primitives each step from the flattened observation
(goal bearing and distance, has_object, 17 rays, velocities); the scripted grasp, post-pickup
and escape routines still act when they trigger. The envs are aif's native vector env (the
C++ batch, gymnasium.make_vec(..., vectorization_mode="vector_entry_point")) under
Gymnasium's own vector wrappers. PyTorch is Debian's CPU build (python3-torch):

    scripts/python-venv.sh          # build/venv: Debian's python3 + Gymnasium from PyPI
    PYTHONPATH=build/python build/venv/bin/python examples/ppo_collect_return.py \\
        --total-steps 400000 --curve out/ppo_curve.csv

--smoke runs a few hundred steps (what CI runs). The learning curve (mean return of the
episodes that ended, per update) goes to --curve as CSV; docs/python.md shows one.
"""

import argparse
import csv
import os
import sys
import time

import gymnasium
import numpy as np
import torch
from gymnasium.wrappers import vector as vector_wrappers
from torch import nn
from torch.distributions.categorical import Categorical

import aif.gym  # noqa: F401  (registers aif/CollectReturn-v0)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--total-steps", type=int, default=400_000, help="env steps in all")
    p.add_argument("--num-envs", type=int, default=32)
    p.add_argument("--num-steps", type=int, default=128, help="steps per env per update")
    p.add_argument("--threads", type=int, default=2, help="threads stepping the batch")
    p.add_argument("--max-steps", type=int, default=600, help="step cap of an episode")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--gae-lambda", type=float, default=0.95)
    p.add_argument("--minibatches", type=int, default=4)
    p.add_argument("--epochs", type=int, default=4)
    p.add_argument("--clip", type=float, default=0.2)
    p.add_argument("--ent-coef", type=float, default=0.01)
    p.add_argument("--vf-coef", type=float, default=0.5)
    p.add_argument("--max-grad-norm", type=float, default=0.5)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--curve", default=None, help="CSV file for the learning curve")
    p.add_argument("--smoke", action="store_true", help="a few hundred steps (CI)")
    a = p.parse_args()
    if a.smoke:
        a.total_steps, a.num_envs, a.num_steps, a.max_steps = 2 * 4 * 32, 4, 32, 40
    return a


def layer(inputs, outputs, std=np.sqrt(2), bias=0.0):
    linear = nn.Linear(inputs, outputs)
    nn.init.orthogonal_(linear.weight, std)
    nn.init.constant_(linear.bias, bias)
    return linear


class Agent(nn.Module):
    def __init__(self, observations, actions):
        super().__init__()
        self.critic = nn.Sequential(layer(observations, 64), nn.Tanh(), layer(64, 64), nn.Tanh(),
                                    layer(64, 1, std=1.0))
        self.actor = nn.Sequential(layer(observations, 64), nn.Tanh(), layer(64, 64), nn.Tanh(),
                                   layer(64, actions, std=0.01))

    def value(self, x):
        return self.critic(x)

    def action_and_value(self, x, action=None):
        dist = Categorical(logits=self.actor(x))
        if action is None:
            action = dist.sample()
        return action, dist.log_prob(action), dist.entropy(), self.critic(x)


def make_envs(a):
    envs = gymnasium.make_vec("aif/CollectReturn-v0", num_envs=a.num_envs,
                              vectorization_mode="vector_entry_point", threads=a.threads,
                              max_steps=a.max_steps)
    envs = vector_wrappers.RecordEpisodeStatistics(envs)
    envs = vector_wrappers.FlattenObservation(envs)
    envs = vector_wrappers.NormalizeObservation(envs)
    envs = vector_wrappers.NormalizeReward(envs, gamma=a.gamma)
    return envs


def main():
    a = parse_args()
    torch.manual_seed(a.seed)
    torch.set_num_threads(1)  # the batch has the other core
    envs = make_envs(a)
    obs_size = envs.single_observation_space.shape[0]
    agent = Agent(obs_size, envs.single_action_space.n)
    optimizer = torch.optim.Adam(agent.parameters(), lr=a.lr, eps=1e-5)

    n, t_steps = a.num_envs, a.num_steps
    obs = torch.zeros((t_steps, n, obs_size))
    actions = torch.zeros((t_steps, n), dtype=torch.long)
    logprobs = torch.zeros((t_steps, n))
    rewards = torch.zeros((t_steps, n))
    dones = torch.zeros((t_steps, n))
    values = torch.zeros((t_steps, n))
    # Next-step autoreset: the step after an episode ended only restarts that env; it is not
    # a transition of the policy and is left out of the loss.
    valid = torch.zeros((t_steps, n))

    next_obs, _ = envs.reset(seed=a.seed)
    next_obs = torch.tensor(next_obs, dtype=torch.float32)
    next_done = torch.zeros(n)
    restarting = np.zeros(n, dtype=bool)
    updates = max(1, a.total_steps // (n * t_steps))
    curve = []
    start = time.time()
    step_count = 0
    for update in range(1, updates + 1):
        frac = 1.0 - (update - 1.0) / updates
        optimizer.param_groups[0]["lr"] = frac * a.lr
        returns_ended, lengths_ended, successes = [], [], 0
        for t in range(t_steps):
            step_count += n
            obs[t], dones[t] = next_obs, next_done
            valid[t] = torch.tensor(~restarting, dtype=torch.float32)
            with torch.no_grad():
                action, logprob, _, value = agent.action_and_value(next_obs)
            values[t], actions[t], logprobs[t] = value.flatten(), action, logprob
            o, r, terminated, truncated, infos = envs.step(action.numpy())
            restarting = terminated | truncated
            rewards[t] = torch.tensor(r, dtype=torch.float32)
            next_obs = torch.tensor(o, dtype=torch.float32)
            next_done = torch.tensor(restarting, dtype=torch.float32)
            if "episode" in infos:
                ended = infos["_episode"]
                returns_ended += list(infos["episode"]["r"][ended])
                lengths_ended += list(infos["episode"]["l"][ended])
                successes += int(terminated[ended].sum())

        with torch.no_grad():  # GAE over the rollout
            next_value = agent.value(next_obs).reshape(1, -1)
            advantages = torch.zeros_like(rewards)
            last = 0
            for t in reversed(range(t_steps)):
                if t == t_steps - 1:
                    not_done, after = 1.0 - next_done, next_value
                else:
                    not_done, after = 1.0 - dones[t + 1], values[t + 1]
                delta = rewards[t] + a.gamma * after * not_done - values[t]
                advantages[t] = last = delta + a.gamma * a.gae_lambda * not_done * last
            returns = advantages + values

        keep = valid.reshape(-1) > 0
        b_obs = obs.reshape((-1, obs_size))[keep]
        b_actions = actions.reshape(-1)[keep]
        b_logprobs = logprobs.reshape(-1)[keep]
        b_advantages = advantages.reshape(-1)[keep]
        b_returns = returns.reshape(-1)[keep]
        b_values = values.reshape(-1)[keep]
        size = b_obs.shape[0]
        minibatch = max(1, size // a.minibatches)
        for _ in range(a.epochs):
            order = torch.randperm(size)
            for s in range(0, size, minibatch):
                mb = order[s:s + minibatch]
                _, newlogprob, entropy, newvalue = agent.action_and_value(b_obs[mb], b_actions[mb])
                ratio = (newlogprob - b_logprobs[mb]).exp()
                adv = b_advantages[mb]
                adv = (adv - adv.mean()) / (adv.std() + 1e-8) if len(mb) > 1 else adv
                pg_loss = torch.max(-adv * ratio, -adv * ratio.clamp(1 - a.clip, 1 + a.clip)).mean()
                v_loss = 0.5 * ((newvalue.view(-1) - b_returns[mb]) ** 2).mean()
                loss = pg_loss - a.ent_coef * entropy.mean() + a.vf_coef * v_loss
                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), a.max_grad_norm)
                optimizer.step()
        del b_values

        mean_return = float(np.mean(returns_ended)) if returns_ended else float("nan")
        mean_length = float(np.mean(lengths_ended)) if lengths_ended else float("nan")
        elapsed = time.time() - start
        curve.append((update, step_count, round(elapsed, 1), len(returns_ended), mean_return,
                      mean_length, successes))
        print(f"update {update}/{updates}  steps {step_count}  {step_count / elapsed:,.0f} steps/s  "
              f"episodes {len(returns_ended)}  mean return {mean_return:.2f}  "
              f"mean length {mean_length:.0f}  successes {successes}", flush=True)
    envs.close()

    if a.curve:
        os.makedirs(os.path.dirname(os.path.abspath(a.curve)), exist_ok=True)
        with open(a.curve, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["update", "steps", "seconds", "episodes", "mean_return", "mean_length",
                        "successes"])
            w.writerows(curve)
    return 0


if __name__ == "__main__":
    sys.exit(main())
