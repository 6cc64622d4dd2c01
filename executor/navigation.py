"""Base navigation: an occupancy grid of the simulated furniture and a grid path search.

:func:`occupancy` casts vertical rays (``rayTestBatch``, furniture only) on a grid
over the world: a cell is occupied when a ray from ``RAY_TOP`` down to the floor
hits furniture, so the map is the union of the furniture footprints as they are
now (an open drawer or door included), with everything that hangs above the
floor. :func:`plan_path` searches that grid (8-connected A*) for the robot's
centre, keeping a clearance of the robot's footprint radius from every occupied
cell and preferring a margin beyond it, then shortens the path by line of sight.
The result never passes closer to furniture than the footprint radius (up to
the grid resolution, which the margin covers).

:func:`base_pose_in_front` is MISSION.md's base pose in front of furniture:
``t_b = x + delta * n``, facing ``-n``, with ``x`` the centre of the front face
and ``n`` its outward normal.
"""

from __future__ import annotations

import heapq
import math
import weakref
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as p
import shapely
from scipy import ndimage

from homekb.executor.robot import FOOTPRINT_RADIUS
from homekb.executor.world import FURNITURE_GROUP, World
from homekb.kb.geometry import front_normal

#: Grid cell size (metres), ray start height and the wanted margin beyond the footprint.
RESOLUTION = 0.05
RAY_TOP = 2.0
MARGIN = 0.08
#: Cost weight of cells closer than the margin (they are passable but avoided).
NEAR_COST = 4.0
#: At most this many grid cells are expanded by one search.
MAX_EXPANSIONS = 400_000
#: The rooms' floor of each world (see :func:`room_floor`).
_FLOORS: weakref.WeakKeyDictionary[World, shapely.Geometry | None] = weakref.WeakKeyDictionary()


@dataclass
class Grid:
    """An occupancy grid: ``occupied[i, j]`` is the cell at x0 + i*res, y0 + j*res."""

    x0: float
    y0: float
    resolution: float
    occupied: np.ndarray
    clearance: np.ndarray  # distance (m) from each cell centre to the nearest occupied cell

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (int(round((x - self.x0) / self.resolution)),
                int(round((y - self.y0) / self.resolution)))

    def point(self, i: int, j: int) -> tuple[float, float]:
        return self.x0 + i * self.resolution, self.y0 + j * self.resolution

    def inside(self, i: int, j: int) -> bool:
        return 0 <= i < self.occupied.shape[0] and 0 <= j < self.occupied.shape[1]

    def clearance_at(self, x: float, y: float) -> float:
        """Distance from ``(x, y)`` to the nearest occupied cell (0 outside the grid)."""
        i, j = self.cell(x, y)
        return float(self.clearance[i, j]) if self.inside(i, j) else 0.0


def world_bounds(world: World, margin: float = 1.5) -> tuple[float, float, float, float]:
    """The x-y bounds of all furniture grown by ``margin``."""
    lows, highs = [], []
    for body in world.furniture:
        for link in range(-1, p.getNumJoints(body, physicsClientId=world.client)):
            low, high = p.getAABB(body, link, physicsClientId=world.client)
            lows.append(low[:2])
            highs.append(high[:2])
    lo = np.min(lows, axis=0) - margin
    hi = np.max(highs, axis=0) + margin
    return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


def occupancy(world: World, bounds: Sequence[float] | None = None,
              resolution: float = RESOLUTION, top: float = RAY_TOP) -> Grid:
    """The furniture occupancy grid of the world as it is now (see the module docstring);
    a lower ``top`` leaves out what hangs higher (a wall cupboard over the base)."""
    x_min, y_min, x_max, y_max = world_bounds(world) if bounds is None else bounds
    nx = int(math.ceil((x_max - x_min) / resolution)) + 1
    ny = int(math.ceil((y_max - y_min) / resolution)) + 1
    xs = x_min + np.arange(nx) * resolution
    ys = y_min + np.arange(ny) * resolution
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    starts = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, top)])
    ends = starts.copy()
    ends[:, 2] = 0.005
    hits = np.zeros(gx.size, dtype=bool)
    chunk = 8000
    for k in range(0, len(starts), chunk):
        results = p.rayTestBatch(starts[k:k + chunk].tolist(), ends[k:k + chunk].tolist(),
                                 collisionFilterMask=FURNITURE_GROUP,
                                 physicsClientId=world.client)
        hits[k:k + chunk] = [r[0] >= 0 and r[0] in world.furniture for r in results]
    occupied = hits.reshape(nx, ny)
    clearance = ndimage.distance_transform_edt(~occupied) * resolution
    return Grid(x_min, y_min, resolution, occupied, clearance)


def room_floor(world: World) -> shapely.Geometry | None:
    """The union of the map's room footprints (None without rooms), computed once per
    world. The grid has no walls (a unit may stand so near one that the base works at it
    partly beyond the wall's line); the planner keeps the base inside the rooms."""
    if world not in _FLOORS:
        from homekb.planning.navigation import room_floor

        floor = room_floor(world.kb)
        _FLOORS[world] = None if floor is None or floor.is_empty else floor
    return _FLOORS[world]


def _line_clear(grid: Grid, a: tuple[float, float], b: tuple[float, float],
                needed: float) -> bool:
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    n = max(2, int(length / (grid.resolution / 2)) + 1)
    for t in np.linspace(0.0, 1.0, n):
        if grid.clearance_at(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])) < needed:
            return False
    return True


def plan_path(grid: Grid, start: tuple[float, float], goal: tuple[float, float],
              radius: float = FOOTPRINT_RADIUS, margin: float = MARGIN
              ) -> list[tuple[float, float]] | None:
    """A path of waypoints from ``start`` to ``goal`` (both included), or None.

    Cells closer than ``radius`` (plus half a cell, for the grid's own error) to
    furniture are impassable; cells within ``radius + margin`` cost more. The
    start may lie in the costly band (the robot stands close to furniture after
    manipulating).
    """
    hard = radius + grid.resolution / 2
    soft = radius + margin
    si, sj = grid.cell(*start)
    gi, gj = grid.cell(*goal)
    if not (grid.inside(si, sj) and grid.inside(gi, gj)):
        return None
    if grid.clearance[gi, gj] < hard:
        return None
    # a start closer than ``hard`` (after manipulating) may leave through cells no worse
    escape = min(hard, float(grid.clearance[si, sj]) - 1e-9)
    escape_cells = int(math.ceil(0.5 / grid.resolution))

    def h(i: int, j: int) -> float:
        return math.hypot(i - gi, j - gj)

    moves = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0), (1, 1, math.sqrt(2)),
             (1, -1, math.sqrt(2)), (-1, 1, math.sqrt(2)), (-1, -1, math.sqrt(2))]
    best = {(si, sj): 0.0}
    parent: dict[tuple[int, int], tuple[int, int]] = {}
    frontier = [(h(si, sj), 0.0, si, sj)]
    expansions = 0
    found = False
    while frontier and expansions < MAX_EXPANSIONS:
        _, cost, i, j = heapq.heappop(frontier)
        if (i, j) == (gi, gj):
            found = True
            break
        if cost > best.get((i, j), math.inf):
            continue
        expansions += 1
        for di, dj, step in moves:
            ni, nj = i + di, j + dj
            if not grid.inside(ni, nj):
                continue
            c = grid.clearance[ni, nj]
            near_start = abs(ni - si) <= escape_cells and abs(nj - sj) <= escape_cells
            if c < (escape if near_start else hard):
                continue
            extra = NEAR_COST * (soft - c) / max(soft - radius, 1e-6) if c < soft else 0.0
            new = cost + step * (1.0 + max(extra, 0.0))
            if new < best.get((ni, nj), math.inf):
                best[(ni, nj)] = new
                parent[(ni, nj)] = (i, j)
                heapq.heappush(frontier, (new + h(ni, nj), new, ni, nj))
    if not found:
        return None
    cells = [(gi, gj)]
    while cells[-1] != (si, sj):
        cells.append(parent[cells[-1]])
    cells.reverse()
    points = [start] + [grid.point(i, j) for i, j in cells[1:-1]] + [goal]
    return shortcut(grid, points, hard)


def shortcut(grid: Grid, points: list[tuple[float, float]],
             needed: float) -> list[tuple[float, float]]:
    """Drop waypoints that a straight line with ``needed`` clearance can skip."""
    if len(points) <= 2:
        return points
    result = [points[0]]
    k = 0
    while k < len(points) - 1:
        nxt = len(points) - 1
        while nxt > k + 1 and not _line_clear(grid, points[k], points[nxt], needed):
            nxt -= 1
        result.append(points[nxt])
        k = nxt
    return result


def path_length(points: Iterable[tuple[float, float]]) -> float:
    """Total length of a polyline."""
    pts = list(points)
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:], strict=False))


def base_pose_in_front(pose: np.ndarray, size: Sequence[float], delta: float
                       ) -> tuple[float, float, float]:
    """``t_b = x + delta * n`` facing ``-n``: (x, y, yaw) in front of a box's front face."""
    normal = front_normal(pose)
    n = np.array([normal[0], normal[1], 0.0])
    n /= np.linalg.norm(n)
    face = pose[:3, 3] + normal * (float(size[0]) / 2)
    target = face + delta * n
    return float(target[0]), float(target[1]), math.atan2(-n[1], -n[0])
