#!/usr/bin/python3
"""Random search over a few parameters of a CPG policy, through the Gymnasium API.

The loop is the one RL code writes: `env = neurohex.make(...)`, `obs, info = env.reset(seed=s)`,
then `obs, reward, terminated, truncated, info = env.step(policy(obs))` until the episode ends,
the return being the sum of the rewards (forward progress in metres). The policy is the
project's CPG (neurohex.Cpg, fed the observation) with four searched parameters:

  mi          the CPG's modulatory input (gait frequency), [0.02, 0.19]
  ctr_gain    scales the CTr (lift) joints' swing about the stand posture, [0.5, 1.5]
  fti_gain    scales the FTi (knee) joints' swing about the stand posture, [0.5, 1.5]
  tc_gain     scales the TC (protraction) joints' swing, [0.5, 1.5]

Every candidate is scored on the same `--episodes` seeds (a fair comparison); the actions are
normalised ([-1, 1] per joint) and clamped explicitly onto the joint ranges. Deterministic for
a given --seed. With the defaults it uses about 3 s of CPU (19 s of wall time on a
loaded 2-core machine) and prints, as its last line, `best return +0.429 m over 200 steps
with mi = 0.158, ctr_gain = 1.413, fti_gain = 1.107, tc_gain = 1.229`:

    PYTHONPATH=build/python /usr/bin/python3 examples/random_search.py
"""

import argparse
import time

import numpy as np

import neurohex

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--env", default="AmosFlat-v0", choices=list(neurohex.ENV_IDS))
parser.add_argument("--candidates", type=int, default=12, help="random parameter sets")
parser.add_argument("--episodes", type=int, default=1, help="episodes (seeds) per candidate")
parser.add_argument("--steps", type=int, default=200, help="max_episode_steps (1/27 s each)")
parser.add_argument("--seed", type=int, default=0, help="seed of the search")
args = parser.parse_args()

BOUNDS = {"mi": (0.02, 0.19), "ctr_gain": (0.5, 1.5), "fti_gain": (0.5, 1.5),
          "tc_gain": (0.5, 1.5)}
JOINT_KIND = np.array([name.split(".")[1] if "." in name else name
                       for name in neurohex.JOINT_NAMES])

env = neurohex.make(args.env, max_episode_steps=args.steps, action_mode="normalized",
                    out_of_range="clamp")
stand = env.to_radians(env.stand_action())


def policy_for(params):
    """A function obs -> action: the CPG's targets, their swing about the stand posture
    scaled per joint kind, as a normalised action."""
    cpg = neurohex.Cpg(mi=params["mi"])
    gain = np.ones(19)
    for kind, key in (("CTr", "ctr_gain"), ("FTi", "fti_gain"), ("TC", "tc_gain")):
        gain[JOINT_KIND == kind] = params[key]

    def act(obs):
        q = cpg.step(obs, mi=params["mi"])
        return env.from_radians(stand + gain * (q - stand))

    return act


def episode_return(params, seed):
    act = policy_for(params)
    obs, info = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(act(obs))
        total += reward
        done = terminated or truncated
    return total


rng = np.random.default_rng(args.seed)
start = time.perf_counter()
best, best_score = None, -np.inf
for i in range(args.candidates):
    params = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in BOUNDS.items()}
    score = float(np.mean([episode_return(params, s) for s in range(args.episodes)]))
    mark = ""
    if score > best_score:
        best, best_score, mark = params, score, "  <- best so far"
    print(f"candidate {i:2d}: " + " ".join(f"{k} {v:.3f}" for k, v in params.items())
          + f"  return {score:+.3f} m{mark}")
env.close()
print(f"best return {best_score:+.3f} m over {args.steps} steps with "
      + ", ".join(f"{k} = {v:.3f}" for k, v in best.items())
      + f" ({args.candidates} candidates in {time.perf_counter() - start:.1f} s)")
