"""Moving the objects of a home a little, as the plan-and-execute benchmark does: every
object standing on a surface (not inside a container) and the robot's start, each by a
random point in a disc, seeded."""

from __future__ import annotations

import math
import random

import numpy as np

from homekb.kb.computables import IN, ON
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects


def disc(rng: random.Random, radius: float) -> np.ndarray:
    """A point (x, y) uniform in the disc of ``radius`` round the origin."""
    r, a = radius * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
    return np.array([r * math.cos(a), r * math.sin(a)])


def jitter(kb: KnowledgeBase, seed: int, radius: float) -> tuple[float, float]:
    """Move every object standing on a surface in ``kb`` by up to ``radius`` (metres) in
    x and y, in the order of their IRIs, with the random numbers of ``seed``; the robot's
    default start moved the same way after them, returned."""
    from homekb.planning.navigation import default_start

    rng = random.Random(seed)
    kb.refresh()
    for obj in sorted(movable_objects(kb), key=str):
        if (obj, IN, None) in kb.derived or (obj, ON, None) not in kb.derived:
            continue
        pose = kb.pose(obj)
        if pose is None:
            continue
        pose = pose.copy()
        pose[:2, 3] += disc(rng, radius)
        kb.set_pose(obj, pose)
    x, y = default_start(kb)
    start = np.array([x, y]) + disc(rng, radius)
    return float(start[0]), float(start[1])
