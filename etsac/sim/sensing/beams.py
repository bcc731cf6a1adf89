"""The sonar's beam range sensor (not in the paper): K rays from the vehicle, the range to the first
surface along each, batched over N vehicles, K beams and M obstacle slots in one tensor expression.

Beams are fixed in the body frame. Beam k = e * count + a points at the body-frame azimuth alpha_a
and elevation beta_e (the conventions of Eq. (7)-(8): a point at bearing (alpha, beta) lies on the
beam of that bearing), so its body-frame direction is (cos beta cos alpha, cos beta sin alpha,
sin beta), (cos alpha, sin alpha) in 2D. The obstacles' offsets are turned into the body frame
(Eq. (5)); for the walls the beams are turned into the earth frame, T1(theta, psi) times the body
direction.

Along a unit direction D from the vehicle's position p, a circle or sphere of centre c and radius r
is first met at t = b - sqrt(b^2 - e), with b = D . (c - p) and e = |c - p|^2 - r^2, where
b^2 >= e and b > 0. Both parts are computed without cancellation: b^2 - e = r^2 - h^2, h the
distance of c from the beam's line, measured along the beam basis' other axes, and
t = e / (b + sqrt(b^2 - e)). A tangent ray (b^2 = e) hits at t = b; a vehicle inside an
obstacle (e <= 0) reads 0. The mission area's walls, where seen, are the faces of the box
[0, area_max]; from inside, a ray leaves it at min over the axes of the distance to the face it
points at. A reading is the nearest of them, clipped at rho_max: no hit within rho_max reads rho_max.

Distances in m, angles in rad, positions in the earth-fixed frame.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config.beams import BeamConfig
from etsac.sim.sensing.geometry import Attitude


def _spread(count: int, fov_deg: float, full_turn: bool) -> list[float]:
    """``count`` angles (rad) over a field of view of ``fov_deg``: 360 / count apart from -180 deg
    for a full turn, else edge to edge (one angle: 0)."""
    if full_turn:
        return [math.radians(-180.0 + 360.0 * j / count) for j in range(count)]
    if count == 1:
        return [0.0]
    return [math.radians(-fov_deg / 2 + fov_deg * j / (count - 1)) for j in range(count)]


def beam_angles(beams: BeamConfig) -> tuple[list[float], list[float]]:
    """Each beam's body-frame azimuth alpha and elevation beta (rad), K = ``beams.num_beams`` each,
    beam k = e * count + a (elevations from the lowest row up, azimuths from -fov/2 up)."""
    azimuths = _spread(beams.count, beams.fov_deg, beams.fov_deg == 360)
    elevations = _spread(beams.elevation_count, beams.elevation_fov_deg, False)
    alpha = [a for _ in elevations for a in azimuths]
    beta = [e for e in elevations for _ in azimuths]
    return alpha, beta


def beam_basis(alpha: torch.Tensor, beta: torch.Tensor | None) -> torch.Tensor:
    """Body-frame orthonormal bases (..., d, d) of beams at azimuth ``alpha`` and elevation ``beta``
    (...) (rad; ``beta`` ``None`` in 2D): row 0 the beam's direction (Eq. (7)-(8) inverted), row 1 the
    direction of growing azimuth, row 2 (3D) that of growing elevation. The rows beyond the first
    measure an obstacle's distance from the beam's line without cancellation."""
    cos_alpha, sin_alpha = torch.cos(alpha), torch.sin(alpha)
    if beta is None:
        return torch.stack(
            (torch.stack((cos_alpha, sin_alpha), dim=-1), torch.stack((-sin_alpha, cos_alpha), dim=-1)), dim=-2
        )
    cos_beta, sin_beta = torch.cos(beta), torch.sin(beta)
    direction = torch.stack((cos_beta * cos_alpha, cos_beta * sin_alpha, sin_beta), dim=-1)
    across = torch.stack((-sin_alpha, cos_alpha, torch.zeros_like(alpha)), dim=-1)
    up = torch.stack((-sin_beta * cos_alpha, -sin_beta * sin_alpha, cos_beta), dim=-1)
    return torch.stack((direction, across, up), dim=-2)


def earth_directions(body: torch.Tensor, attitude: Attitude) -> torch.Tensor:
    """Earth-frame vectors (N, ..., d) of body-frame vectors ``body`` (1 | N, ..., d) (shared by every
    vehicle, or one set per vehicle) for vehicles of ``attitude`` (columns (N,)): Eq. (5) inverted,
    T1(theta, psi) times the body vector."""
    ones = (1,) * (body.dim() - 2)
    cp, sp = attitude.cos_psi.view(-1, *ones), attitude.sin_psi.view(-1, *ones)
    if body.shape[-1] == 2:
        bx, by = body[..., 0], body[..., 1]
        return torch.stack((cp * bx - sp * by, sp * bx + cp * by), dim=-1)
    ct, st = attitude.cos_theta.view(-1, *ones), attitude.sin_theta.view(-1, *ones)
    bx, by, bz = body[..., 0], body[..., 1], body[..., 2]
    horizontal = ct * bx + st * bz  # along the heading, in the horizontal plane
    return torch.stack((cp * horizontal - sp * by, sp * horizontal + cp * by, ct * bz - st * bx), dim=-1)


def body_offsets(position: torch.Tensor, attitude: Attitude, center: torch.Tensor) -> tuple[torch.Tensor, ...]:
    """The offsets c - p of every obstacle slot in the body frame, Eq. (5): d columns, each (N, M), m.

    ``position`` (N, d) m, ``attitude`` the vehicles' (columns (N,)), ``center`` (N, M, d) m. Turning
    the M offsets into the body frame, rather than the K beams into the earth frame, keeps the beams
    constants of the step. The rotation is one batched product, (c - p)^T T1(theta, psi): a product's
    result is stored, where torch.compile would otherwise recompute the rotation for every beam of
    every slot (4x slower there)."""
    cp, sp = attitude.cos_psi, attitude.sin_psi
    if position.shape[1] == 2:
        t1 = torch.stack((torch.stack((cp, -sp), dim=-1), torch.stack((sp, cp), dim=-1)), dim=-2)  # Eq. (5), theta = 0
    else:
        ct, st = attitude.cos_theta, attitude.sin_theta
        zero = torch.zeros_like(cp)
        t1 = torch.stack(
            (
                torch.stack((ct * cp, -sp, st * cp), dim=-1),
                torch.stack((ct * sp, cp, st * sp), dim=-1),
                torch.stack((-st, zero, ct), dim=-1),
            ),
            dim=-2,
        )  # T1(theta, psi), the upper-left block of Eq. (2)
    body = (center - position[:, None, :]) @ t1  # (N, M, d): row i of it is T1^T (c_i - p), Eq. (5)
    return body.unbind(-1)


def obstacle_ranges(
    offset: tuple[torch.Tensor, ...], basis: torch.Tensor, radius: torch.Tensor, active: torch.Tensor
) -> torch.Tensor:
    """Range along each beam to the first circle / sphere it meets, (N, K), m (+inf: none).

    Args:
        offset: the obstacles' body-frame offsets from the vehicle (``body_offsets``), d columns (N, M), m.
        basis: (1 | N, K, d, d) the beams' body-frame bases (``beam_basis``), shared or per vehicle.
        radius: (N, M) radii, m. active: (N, M) bool, slots that hold an obstacle (the others are never hit).
    """
    dim, k = len(offset), basis.shape[1]
    n, slots = offset[0].shape
    if slots == 0:  # no obstacle slots: nothing to hit
        return torch.full((n, k), float("inf"), dtype=offset[0].dtype, device=offset[0].device)
    offset = [column[:, None, :] for column in offset]  # each (N, 1, M)

    def projected(axis: int) -> torch.Tensor:  # (N, K, M): c - p along the basis' row ``axis``
        # d products summed, elementwise over (N, K, M): torch.compile fuses them with the rest into one
        # loop (a batched matrix product of such small matrices was 2-5x slower there)
        return sum(basis[:, :, axis, i, None] * offset[i] for i in range(dim))

    along = projected(0)  # b = D . (c - p)
    off_line = sum(projected(axis) ** 2 for axis in range(1, dim))  # squared distance of c from the beam's line
    discriminant = radius[:, None, :] ** 2 - off_line  # b^2 - e
    excess = along * along - discriminant  # e = |c - p|^2 - r^2
    ahead = (discriminant >= 0) & (along > 0)
    root = torch.sqrt(discriminant.clamp(min=0.0))
    first = excess / torch.where(ahead, along + root, torch.ones_like(along))  # b - sqrt(b^2 - e), stably
    inf = torch.full_like(first, float("inf"))
    hit = torch.where(excess <= 0, torch.zeros_like(first), torch.where(ahead, first, inf))  # inside: 0
    return torch.where(active[:, None, :], hit, inf).amin(dim=-1)


def wall_ranges(position: torch.Tensor, directions: torch.Tensor, area_max: tuple[float, ...]) -> torch.Tensor:
    """Range along each beam to the boundary of the box [0, area_max], (N, K), m (0 on or outside a
    face the beam points out of). ``position`` (N, d), ``directions`` (N, K, d) earth-frame units."""
    best = None
    for axis, upper in enumerate(area_max):  # d = 2 or 3 faces' pairs, not a loop over beams
        step = directions[..., axis]
        coordinate = position[:, axis, None]
        gap = torch.where(step > 0, upper - coordinate, -coordinate)  # to the face it points at, signed
        safe = torch.where(step != 0, step, torch.ones_like(step))
        exit_distance = torch.where(step != 0, gap / safe, torch.full_like(step, float("inf"))).clamp(min=0.0)
        best = exit_distance if best is None else torch.minimum(best, exit_distance)
    return best


def true_ranges(
    position: torch.Tensor,
    attitude: Attitude,
    body: torch.Tensor,
    center: torch.Tensor,
    radius: torch.Tensor,
    active: torch.Tensor,
    area_max: tuple[float, ...] | None,
) -> torch.Tensor:
    """Range to the first surface along each beam, obstacles and (unless ``area_max`` is ``None``) the
    mission area's walls, (N, K), m, unclipped (+inf: nothing).

    Args:
        position: (N, d) m. attitude: the vehicles' pitch and yaw. body: (1 | N, K, d, d) the beams'
            body-frame bases (``beam_basis``). center: (N, M, d) m, radius: (N, M) m, active: (N, M)
            bool, the obstacle slots.
    """
    ranges = obstacle_ranges(body_offsets(position, attitude, center), body, radius, active)
    if area_max is not None:
        ranges = torch.minimum(ranges, wall_ranges(position, earth_directions(body[:, :, 0], attitude), area_max))
    return ranges


def beam_ranges(
    position: torch.Tensor,
    attitude: Attitude,
    body: torch.Tensor,
    center: torch.Tensor,
    radius: torch.Tensor,
    active: torch.Tensor,
    rho_max: float,
    area_max: tuple[float, ...] | None = None,
) -> torch.Tensor:
    """The readings of error-free beams, (N, K), m in [0, rho_max] (rho_max: no hit within range);
    arguments as in ``true_ranges``."""
    return true_ranges(position, attitude, body, center, radius, active, area_max).clamp(max=rho_max)
