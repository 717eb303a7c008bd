#!/usr/bin/python3
"""Overhead of neurohex.Env.step from Python over the C++ simulation step (docs/python.md).

Flat ground, seed 0, the stand posture as the fixed action, --steps steps per repetition from
a fresh reset (fewer than the 810 of the time limit, so no episode ends inside a loop).

Main number (same steps, so the physics' own jitter cancels): the wall time of the Python loop
`obs, reward, terminated, truncated, info = env.step(action)` minus the time the C++ Env spent
inside World::step during those very steps (Env._world_step_seconds, a steady_clock sum).
It contains everything Python adds: argument conversion, the observation array, the info dict,
the 5-tuple, the metrics and success judge, and the Python loop itself.

For reference, also separate loops: World::step in C++ (neurohex._bench_world_steps) and
Env::step in C++ (neurohex._bench_env_steps); their differences are noisy on a loaded machine.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/env_overhead.py [--reps 7]
"""

import argparse
import statistics
import time

import neurohex


def python_loop(env, action, n, seed):
    """(seconds per Env.step, seconds per World::step inside it) over n steps."""
    env.reset(seed=seed)
    step = env.step
    inside0 = env._world_step_seconds
    start = time.perf_counter()
    for _ in range(n):
        obs, reward, terminated, truncated, info = step(action)
    total = time.perf_counter() - start
    return total / n, (env._world_step_seconds - inside0) / n


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=800, help="steps per loop (< 810)")
    parser.add_argument("--reps", type=int, default=7)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    env = neurohex.Env(scenario="flat", seed=args.seed)
    env.reset(seed=args.seed)
    action = env.stand_action()
    python_loop(env, action, 100, args.seed)  # warm up
    us = 1e6
    overhead, py, world, cenv = [], [], [], []
    for _ in range(args.reps):
        total, inside = python_loop(env, action, args.steps, args.seed)
        py.append(total * us)
        overhead.append((total - inside) * us)
        world.append(neurohex._bench_world_steps(args.steps, "flat", args.seed) * us)
        cenv.append(neurohex._bench_env_steps(args.steps, "flat", args.seed) * us)
    med = statistics.median
    print(f"Env.step from Python          {med(py):8.1f} us/step")
    print(f"overhead beyond World::step   {med(overhead):8.2f} us/step "
          f"(median of {args.reps}; min {min(overhead):.2f}, max {max(overhead):.2f})")
    print(f"separate loops: World::step {med(world):.1f}, C++ Env::step {med(cenv):.1f}, "
          f"Python Env.step {med(py):.1f} us/step")


if __name__ == "__main__":
    main()
