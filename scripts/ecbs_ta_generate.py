#!/usr/bin/python3
"""Writes random ECBS-TA instances in libMultiRobotPlanning's format, for ecbs_ta_suite beyond the bundled set.

    scripts/ecbs_ta_generate.py OUT_DIR [--count N] [--seed S] [--size 32] [--obstacles 204] [--agents 100]

Each instance: a size x size grid with the given number of obstacle cells drawn uniformly, starts and goals drawn
without repetition from the largest 4-connected free region (so every goal is reachable), and the three kinds of
the bundled set in turn: g5_ (groups of five agents share five goals), l_ (one goal per agent) and u_ (every agent
may take every goal). Instance k of a seed is always the same; names follow the bundled files
(KIND_gen_SIZEbySIZE_obstO_agentsN_exK.yaml), so the suite groups them by kind."""
import argparse
import os
import random
import sys
from collections import deque


def largest_region(size, blocked):
    unseen = {(x, y) for x in range(size) for y in range(size)} - blocked
    best = set()
    while unseen:
        seed = min(unseen)  # deterministic, unlike set.pop()
        unseen.discard(seed)
        region, queue = {seed}, deque([seed])
        while queue:
            x, y = queue.popleft()
            for n in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if n in unseen:
                    unseen.discard(n)
                    region.add(n)
                    queue.append(n)
        if len(region) > len(best):
            best = region
    return best


def instance(rng, size, obstacles, agents, kind):
    cells = [(x, y) for x in range(size) for y in range(size)]
    blocked = set(rng.sample(cells, obstacles))
    region = sorted(largest_region(size, blocked))
    if len(region) < 2 * agents:
        return None
    points = rng.sample(region, 2 * agents)
    starts, goals = points[:agents], points[agents:]
    lines = ["agents:"]
    for i in range(agents):
        if kind == "l":
            potential = [goals[i]]
        elif kind == "g5":
            potential = goals[i // 5 * 5:i // 5 * 5 + 5]
        else:
            potential = goals
        lines += ["- name: agent%d" % i, "  potentialGoals:"]
        lines += ["  - [%d, %d]" % goal for goal in potential]
        lines.append("  start: [%d, %d]" % starts[i])
    lines += ["map:", "  dimensions: [%d, %d]" % (size, size), "  obstacles:"]
    lines += ["  - [%d, %d]" % cell for cell in sorted(blocked)]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", help="folder to write into (created; existing instances are not overwritten)")
    parser.add_argument("--count", type=int, default=12)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--size", type=int, default=32)
    parser.add_argument("--obstacles", type=int, default=204)
    parser.add_argument("--agents", type=int, default=100)
    options = parser.parse_args()
    if not 1 <= options.count <= 10000 or not 2 <= options.size <= 1024 or options.agents < 1:
        sys.exit("ecbs_ta_generate.py: --count 1..10000, --size 2..1024, --agents >= 1")
    if not 0 <= options.obstacles < options.size * options.size:
        sys.exit("ecbs_ta_generate.py: --obstacles must be below size * size")
    os.makedirs(options.out, exist_ok=True)
    kinds = ["g5", "l", "u"]
    for k in range(options.count):
        rng = random.Random("%d/%d" % (options.seed, k))
        kind = kinds[k % 3]
        name = "%s_gen_%dby%d_obst%d_agents%d_ex%d.yaml" % (kind, options.size, options.size, options.obstacles,
                                                           options.agents, k)
        path = os.path.join(options.out, name)
        if os.path.exists(path):
            sys.exit("ecbs_ta_generate.py: %s exists; not overwritten" % path)
        text = instance(rng, options.size, options.obstacles, options.agents, kind)
        if text is None:
            sys.exit("ecbs_ta_generate.py: instance %d: the free region is too small for %d starts and goals"
                     % (k, options.agents))
        with open(path, "w") as out:
            out.write(text)
    print("wrote %d instances to %s" % (options.count, options.out), file=sys.stderr)


if __name__ == "__main__":
    main()
