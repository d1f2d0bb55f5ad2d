#!/usr/bin/python3
"""Genetic-algorithm peer of the weak calibration (seed003), set like MATLAB `ga`
defaults as far as DEAP allows: population 50, elite ceil(5%) = 3, crossover
fraction 0.8 (scattered/uniform crossover), Gaussian mutation with an adaptive step
(x2 after a generation that improved the best, /2 otherwise) clipped to the bounds, rank fitness scaling with
stochastic-universal selection, at most 100 x nvars generations, stop after 50
stall generations (relative change of the best < 1e-6). Objective: the paper's
eq. 6 (mean distance between reprojected and distortion-corrected impact
points), receiver poses fixed at their measured values.

Input (text): lines `lower v...`, `upper v...`, `pose x y z yaw_deg`,
`impact pose_index emitter_slot x y`. Parameters: e0 xyz, e1 xyz (mm),
alpha beta gamma (rad), f cx cy (mm), k1 (1/mm^2).
Output (text): `param i value` lines, `fitness_mm`, `generations`, `wall_s`.
Usage: ga_calibrate.py IN OUT [--seed S] [--max-generations G]
"""
import argparse
import math
import random
import sys
import time

import numpy as np
from deap import base, creator, tools


def read_input(path):
    lower = upper = None
    poses, impacts = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts or parts[0].startswith('#'):
                continue
            if parts[0] == 'lower':
                lower = np.array([float(v) for v in parts[1:]])
            elif parts[0] == 'upper':
                upper = np.array([float(v) for v in parts[1:]])
            elif parts[0] == 'pose':
                poses.append([float(v) for v in parts[1:5]])
            elif parts[0] == 'impact':
                impacts.append([int(parts[1]), int(parts[2]), float(parts[3]), float(parts[4])])
            else:
                sys.exit(f'{path}: unknown line kind {parts[0]!r}')
    if lower is None or upper is None or len(lower) != 13 or len(upper) != 13:
        sys.exit(f'{path}: need 13 lower and upper bounds')
    return lower, upper, np.array(poses), impacts


def make_objective(poses, impacts):
    idx = np.array([i[0] for i in impacts])
    slot = np.array([i[1] for i in impacts])
    mx = np.array([i[2] for i in impacts])
    my = np.array([i[3] for i in impacts])
    px, py, pz = poses[idx, 0], poses[idx, 1], poses[idx, 2]
    yaw = np.radians(poses[idx, 3])
    cyaw, syaw = np.cos(yaw), np.sin(yaw)

    def objective(pop):  # pop: (n, 13) -> (n,) mean eq. 6 distance
        e = np.where(slot[None, :] == 0, 0, 3)
        ex = np.take_along_axis(pop, e + 0, axis=1)
        ey = np.take_along_axis(pop, e + 1, axis=1)
        ez = np.take_along_axis(pop, e + 2, axis=1)
        a, b, g = pop[:, 6:7], pop[:, 7:8], pop[:, 8:9]
        f, cx, cy, k1 = pop[:, 9:10], pop[:, 10:11], pop[:, 11:12], pop[:, 12:13]
        vx, vy, vz = ex - px, ey - py, ez - pz
        # body = Rz(yaw)^T v
        bx = cyaw * vx + syaw * vy
        by = -syaw * vx + cyaw * vy
        bz = vz
        # psd = (Rz(g) Ry(b) Rx(a))^T body = Rx^T Ry^T Rz^T body
        ca, sa, cb, sb, cg, sg = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(g), np.sin(g)
        ux = cg * bx + sg * by
        uy = -sg * bx + cg * by
        uz = bz
        wx = cb * ux - sb * uz
        wy = uy
        wz = sb * ux + cb * uz
        qx = wx
        qy = ca * wy + sa * wz
        qz = -sa * wy + ca * wz
        bad = qz <= 0
        qz = np.where(bad, 1.0, qz)
        xp = cx - f * qx / qz
        yp = cy - f * qy / qz
        dx, dy = mx - cx, my - cy
        s = 1.0 - k1 * (dx * dx + dy * dy)
        xc, yc = cx + dx * s, cy + dy * s
        d = np.hypot(xp - xc, yp - yc)
        d = np.where(bad, 1e3, d)
        return d.mean(axis=1)

    return objective


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('input')
    ap.add_argument('output')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--max-generations', type=int, default=0)
    args = ap.parse_args()
    lower, upper, poses, impacts = read_input(args.input)
    objective = make_objective(poses, impacts)
    nvars, pop_size = 13, 50
    elite = math.ceil(0.05 * pop_size)
    n_cross = round(0.8 * (pop_size - elite))
    n_mut = pop_size - elite - n_cross
    max_gen = args.max_generations or 100 * nvars
    stall_limit, tol = 50, 1e-6
    random.seed(args.seed)
    np.random.seed(args.seed)

    creator.create('FitnessMin', base.Fitness, weights=(-1.0,))
    creator.create('Individual', list, fitness=creator.FitnessMin)
    span = upper - lower

    def evaluate(pop):
        values = objective(np.array(pop, dtype=float))
        for ind, v in zip(pop, values):
            ind.fitness.values = (float(v),)

    def select(pop, k):
        # MATLAB: rank scaling (expectation ~ 1/sqrt(rank)) + stochastic uniform.
        ranked = sorted(pop, key=lambda ind: ind.fitness.values[0])
        weights = np.array([1.0 / math.sqrt(r + 1) for r in range(len(ranked))])
        cum = np.cumsum(weights / weights.sum())
        step = 1.0 / k
        start = random.random() * step
        return [ranked[min(int(np.searchsorted(cum, start + i * step)), len(ranked) - 1)] for i in range(k)]

    t0 = time.perf_counter()
    pop = [creator.Individual(list(lower + span * np.random.rand(nvars))) for _ in range(pop_size)]
    evaluate(pop)
    best_history = []
    step = 0.1  # mutation sigma as a fraction of each parameter's range
    gen = 0
    for gen in range(1, max_gen + 1):
        pop.sort(key=lambda ind: ind.fitness.values[0])
        children = [creator.Individual(list(ind)) for ind in pop[:elite]]
        parents = select(pop, 2 * n_cross + n_mut)
        for i in range(n_cross):
            c1, c2 = creator.Individual(list(parents[2 * i])), creator.Individual(list(parents[2 * i + 1]))
            tools.cxUniform(c1, c2, 0.5)
            children.append(c1)
        for i in range(n_mut):
            c = creator.Individual(list(parents[2 * n_cross + i]))
            tools.mutGaussian(c, mu=[0.0] * nvars, sigma=list(step * span), indpb=1.0)
            children.append(c)
        for c in children:
            for k in range(nvars):
                c[k] = min(max(c[k], lower[k]), upper[k])
            del c.fitness.values
        evaluate(children)
        pop = children
        best = min(ind.fitness.values[0] for ind in pop)
        # Adaptive step (in the spirit of mutationadaptfeasible): grow on success, shrink otherwise.
        if best_history and best < best_history[-1]:
            step = min(step * 2.0, 0.25)
        else:
            step = max(step * 0.5, 1e-6)
        best_history.append(best)
        if len(best_history) > stall_limit:
            old = best_history[-stall_limit - 1]
            if old - best <= tol * max(abs(old), 1e-300):
                break
    wall = time.perf_counter() - t0
    best = min(pop, key=lambda ind: ind.fitness.values[0])
    with open(args.output, 'w') as out:
        for i, v in enumerate(best):
            out.write(f'param {i} {v:.17g}\n')
        out.write(f'fitness_mm {best.fitness.values[0]:.17g}\n')
        out.write(f'generations {gen}\n')
        out.write(f'wall_s {wall:.6f}\n')


if __name__ == '__main__':
    main()
