"""Rigorous second-order Taylor forms over a batch of boxes: what the certifier computes M with.

A :class:`Form` is an array-valued function of the box offsets ``delta`` (``|delta_k| <= r_k``,
``k = 1..d``) written as ``(c, g, h, e)``: for every ``delta`` in the box the exact real value
satisfies, element by element,

    | x(delta) - c - sum_k g_k delta_k - sum_{k,l} h_kl delta_k delta_l | <= e

(a Taylor model of order two with one remainder per element; ``h`` symmetric in ``k, l``). Every
operation returns a form with this property for the exact result of the exact operands:

- a product keeps its terms of degree up to two exactly (``h = a_c b_h + a_h b_c + (a_g b_g^T + b_g a_g^T) / 2``)
  and bounds the rest, ``|L_a| |Q_b| + |Q_a| |L_b| + |Q_a| |Q_b|`` plus the operands' remainders
  (``L``: the linear part, at most ``lin = sum_k |g_k| r_k``; ``Q``: the quadratic part, at most
  ``quad = sum_kl |h_kl| r_k r_l``), all of degree three or more in the radii;
- sine and cosine of ``t = t0 + u``: ``cos t0 - sin t0 u - cos t0 u^2 / 2`` with ``u`` replaced by its
  form's polynomial to degree two, the rest (Lagrange's ``|u|^3 / 6``, ``|u^2 - L^2|``, the operand's
  remainder) in ``e`` (:func:`cos_sin`);
- the floating-point round-off of computing ``c``, ``g`` and ``h``, summed over the box.

So near a box of radius ``r`` a form's remainder is ``O(r^3)``, and the quadratic part is the exact
second derivative: where M is constant (a vehicle's mass block, ``R m I R^T = m I``) its ``h``
cancels to round-off, which a first-order form (remainder ``|L_a| |L_b|``) cannot see.

Floating point (IEEE double, round to nearest, ``u = 2^-53``):

- a dot product of ``n`` terms computed in any order is within ``gamma_n |a|^T |b|`` of the
  exact one, ``gamma_n = n u / (1 - n u)`` (Higham, *Accuracy and Stability of Numerical
  Algorithms*, 2nd ed., eq. 3.5; any summation order, FMA included); :func:`gamma` over-estimates it.
  A product's coefficients are dot products of at most ``n + 3`` terms (``h``: three matrix products
  and a sum), and the errors of all of them, weighted by ``1, r_k, r_k r_l``, sum to at most
  ``gamma_{n+3} mag_a @ mag_b``;
- a bound (a non-negative quantity built from upper bounds by additions and products) computed in
  floating point with at most 4000 roundings is below its exact value by a factor of at most
  ``(1 - u)^4000 > 1 - 2^-41``; :func:`up` multiplies by ``1 + 2^-40`` and adds ``2^-1000``
  (which covers underflow: at most ``2^-1075`` per operation) so that every bound is an upper
  bound of the exact quantity. Every bound below passes through :func:`up` once it is computed
  (each from a few dozen roundings at most, ``d^2`` terms for ``quad``: ``d <= 10``);
- sine and cosine (numpy's) are within ``SINCOS_ERROR`` of the exact values for the arguments
  used here (angles within one turn, or a mimic multiple of one: ``|t| < 100``): an assumption,
  measured against long double (64-bit mantissa) sine and cosine in ``tests/test_certify.py``.

The model's numbers (link inertias, joint placements and axes, as Pinocchio holds them in double
precision) are taken as exact: the certificate is for that model.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Unit round-off of IEEE double precision (round to nearest).
U = 2.0 ** -53
#: An upper bound of the error of numpy's sin and cos on |t| < 100, as an absolute error
#: on values in [-1, 1]: 4 units in the last place of 1 (measured below 1 ulp; see the module doc).
SINCOS_ERROR = 2.0 ** -50
_UP = 1.0 + 2.0 ** -40
_TINY = 2.0 ** -1000


def gamma(n: int) -> float:
    """An upper bound of ``gamma_n = n u / (1 - n u)`` (valid for ``n u < 0.01``)."""
    return 1.01 * n * U


def up(x: np.ndarray) -> np.ndarray:
    """An upper bound of a non-negative quantity that floating point computed as ``x`` (see the
    module docstring: at most 4000 roundings behind it)."""
    return x * _UP + _TINY


def down(x: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """A lower bound of a quantity computed as ``x`` with a few dozen roundings on values of size
    at most ``scale`` (an upper bound of the magnitudes involved)."""
    return x - up(64 * U * np.abs(scale))


def _sym(h: np.ndarray) -> np.ndarray:
    """``(h + h^T) / 2`` over the two box-coordinate axes (1, 2): the quadratic form is unchanged."""
    return 0.5 * (h + np.swapaxes(h, 1, 2))


@dataclass
class Form:
    """``x(delta) in c + sum_k g_k delta_k + sum_kl h_kl delta_k delta_l + [-e, e]`` over each box.

    Shapes: ``c`` and ``e`` are ``(B, *shape)``, ``g`` is ``(B, d, *shape)``, ``h`` is
    ``(B, d, d, *shape)``, ``r`` is ``(B, d)`` (the boxes' radii, shared by every form of one evaluation)."""

    c: np.ndarray
    g: np.ndarray
    h: np.ndarray
    e: np.ndarray
    r: np.ndarray
    #: lin() and quad() once computed (a form's arrays are not changed after construction)
    _bounds: dict = field(default_factory=dict, repr=False, compare=False)

    # --- construction -----------------------------------------------------------------------
    @classmethod
    def constant(cls, value: np.ndarray, r: np.ndarray, error: np.ndarray | float = 0.0,
                 batched: bool = False) -> "Form":
        """The constant ``value`` (one for every box, or ``batched``: one per box), exact or within
        ``error``."""
        batch, d = r.shape
        value = np.asarray(value, dtype=float)
        c = value.copy() if batched else np.broadcast_to(value, (batch,) + value.shape).copy()
        e = np.broadcast_to(np.asarray(error, dtype=float), c.shape).copy()
        return cls(c, np.zeros((batch, d) + c.shape[1:]), np.zeros((batch, d, d) + c.shape[1:]), e, r)

    @classmethod
    def variable(cls, center: np.ndarray, k: int, r: np.ndarray, scale: float = 1.0, offset: float = 0.0) -> "Form":
        """``scale * (center + delta_k) + offset`` (shape ``(B,)``): a joint coordinate, or a mimic
        joint's ``scale * q_a + offset``."""
        batch, d = r.shape
        c = scale * center + offset
        g = np.zeros((batch, d))
        g[:, k] = scale
        e = up(2 * U * (np.abs(scale * center) + np.abs(c))) if (scale != 1.0 or offset != 0.0) else np.zeros(batch)
        return cls(c, g, np.zeros((batch, d, d)), e, r)

    @property
    def shape(self) -> tuple[int, ...]:
        return self.c.shape[1:]

    # --- bounds -----------------------------------------------------------------------------
    def lin(self) -> np.ndarray:
        """An upper bound of ``|sum_k g_k delta_k|`` over the box: ``sum_k |g_k| r_k``."""
        if "lin" not in self._bounds:
            batch, d = self.r.shape
            weights = np.abs(self.g).reshape(batch, d, self.c[0].size if batch else 0)
            self._bounds["lin"] = up((self.r[:, None, :] @ weights).reshape(self.c.shape))
        return self._bounds["lin"]

    def quad(self) -> np.ndarray:
        """An upper bound of ``|sum_kl h_kl delta_k delta_l|`` over the box: ``sum_kl |h_kl| r_k r_l``
        (a sum of ``d^2`` non-negative products, in whatever order the matrix product takes: ``up``
        covers any order)."""
        if "quad" not in self._bounds:
            batch, d = self.r.shape
            rr = (self.r[:, :, None] * self.r[:, None, :]).reshape(batch, 1, d * d)
            size = self.c[0].size if batch else 0
            self._bounds["quad"] = up((rr @ np.abs(self.h).reshape(batch, d * d, size)).reshape(self.c.shape))
        return self._bounds["quad"]

    def poly(self) -> np.ndarray:
        """An upper bound of ``|c + sum_k g_k delta_k + sum_kl h_kl delta_k delta_l|`` over the box."""
        return up(np.abs(self.c) + self.lin() + self.quad())

    def mag(self) -> np.ndarray:
        """An upper bound of ``|x(delta)|`` over the box."""
        return up(self.poly() + self.e)

    def width(self) -> np.ndarray:
        """An upper bound of ``|x(delta) - c|`` over the box."""
        return up(self.lin() + self.quad() + self.e)

    # --- exact rearrangements ---------------------------------------------------------------
    def __getitem__(self, index) -> "Form":
        index = index if isinstance(index, tuple) else (index,)
        return Form(self.c[(slice(None),) + index], self.g[(slice(None),) * 2 + index],
                    self.h[(slice(None),) * 3 + index], self.e[(slice(None),) + index], self.r)

    @property
    def T(self) -> "Form":
        """The transpose of a batch of matrices."""
        return Form(np.swapaxes(self.c, -1, -2), np.swapaxes(self.g, -1, -2), np.swapaxes(self.h, -1, -2),
                    np.swapaxes(self.e, -1, -2), self.r)

    def __neg__(self) -> "Form":
        return Form(-self.c, -self.g, -self.h, self.e.copy(), self.r)

    # --- arithmetic -------------------------------------------------------------------------
    def __add__(self, other: "Form") -> "Form":
        # each coefficient's sum is within u of its exact value: summed over the box, u (mag_a + mag_b)
        return Form(self.c + other.c, self.g + other.g, self.h + other.h,
                    up(self.e + other.e + U * (self.mag() + other.mag())), self.r)

    def __sub__(self, other: "Form") -> "Form":
        return self + (-other)

    def add_constant(self, value: np.ndarray) -> "Form":
        """``x + value`` for an exact constant ``value``."""
        c = self.c + value
        return Form(c, self.g.copy(), self.h.copy(), up(self.e + U * np.abs(c)), self.r)

    def times_constant(self, value: np.ndarray) -> "Form":
        """``x * value`` elementwise (``value`` exact, broadcast against ``x``'s shape)."""
        value = np.asarray(value, dtype=float)
        a = np.abs(value)
        return Form(self.c * value, self.g * value, self.h * value, up(self.e * a + U * self.mag() * a), self.r)

    def outer_constant(self, value: np.ndarray, error: np.ndarray | float = 0.0) -> "Form":
        """``x * value`` for a scalar form ``x`` (shape ``(B,)``) and a constant array ``value``, exact
        or within ``error`` of the exact one."""
        value = np.asarray(value, dtype=float)
        extra = (1,) * value.ndim
        a = np.abs(value)
        m = self.mag().reshape(self.e.shape + extra)
        return Form(self.c.reshape(self.c.shape + extra) * value, self.g.reshape(self.g.shape + extra) * value,
                    self.h.reshape(self.h.shape + extra) * value,
                    up(self.e.reshape(self.e.shape + extra) * a + U * m * a + m * error), self.r)

    def __matmul__(self, other: "Form") -> "Form":
        """The product of two batches of matrices (or a matrix and a vector stack ``(B, n, p)``)."""
        n = self.shape[-1]
        ac, bc = self.c, other.c
        c = ac @ bc
        g = ac[:, None] @ other.g + self.g @ bc[:, None]
        cross = self.g[:, :, None] @ other.g[:, None]              # (B, d, d, n, p): g_a,k g_b,l
        h = ac[:, None, None] @ other.h + self.h @ bc[:, None, None] + _sym(cross)
        la, lb, qa, qb = self.lin(), other.lin(), self.quad(), other.quad()
        pa, pb = up(np.abs(ac) + la + qa), up(np.abs(bc) + lb + qb)
        ma, mb = up(pa + self.e), up(pb + other.e)
        # degree >= 3 of the polynomials' product; the remainders' products; the coefficients' round-off
        e = up(la @ qb + qa @ lb + qa @ qb + pa @ other.e + self.e @ mb + gamma(n + 3) * (ma @ mb))
        return Form(c, g, h, e, self.r)

    def left_constant(self, C: np.ndarray) -> "Form":
        """``C @ x`` for an exact constant matrix ``C`` (``(m, n)`` or ``(B, m, n)``)."""
        n = C.shape[-1]
        A = np.abs(C)
        Cg = C[:, None] if C.ndim == 3 else C
        Ch = C[:, None, None] if C.ndim == 3 else C
        e = up(A @ self.e + gamma(n) * (A @ self.poly()))
        return Form(C @ self.c, Cg @ self.g, Ch @ self.h, e, self.r)

    def right_constant(self, C: np.ndarray) -> "Form":
        """``x @ C`` for an exact constant matrix ``C`` (``(n, p)`` or ``(B, n, p)``)."""
        n = C.shape[-2]
        A = np.abs(C)
        Cg = C[:, None] if C.ndim == 3 else C
        Ch = C[:, None, None] if C.ndim == 3 else C
        e = up(self.e @ A + gamma(n) * (self.poly() @ A))
        return Form(self.c @ C, self.g @ Cg, self.h @ Ch, e, self.r)

    def symmetric(self) -> "Form":
        """``(x + x^T) / 2``: an enclosure of a matrix known to be symmetric, with the two
        triangles' enclosures averaged (an exact symmetric value lies in both)."""
        c = 0.5 * (self.c + np.swapaxes(self.c, -1, -2))
        g = 0.5 * (self.g + np.swapaxes(self.g, -1, -2))
        h = 0.5 * (self.h + np.swapaxes(self.h, -1, -2))
        m = self.mag()
        e = up(0.5 * (self.e + np.swapaxes(self.e, -1, -2)) + U * (m + np.swapaxes(m, -1, -2)))
        return Form(c, g, h, e, self.r)


def cos_sin(t: Form) -> tuple[Form, Form]:
    """``cos t`` and ``sin t`` of a scalar form ``t`` (shape ``(B,)``).

    With ``u = t - t0`` (``t0 = t.c``), ``|u| <= w`` (:meth:`Form.width`), Taylor's theorem gives
    ``cos t = cos t0 - sin t0 u - cos t0 u^2 / 2 + rho``, ``|rho| <= w^3 / 6`` (likewise for sine with
    ``sin t0, cos t0, -sin t0``). ``u = L + Q + eps`` (linear part, quadratic part, ``|eps| <= e_t``):
    the form keeps ``- sin t0 (L + Q) - cos t0 L^2 / 2`` and bounds the rest,
    ``|sin t0| e_t + |cos t0| / 2 |u^2 - L^2|`` with ``|u^2 - L^2| = |u - L| |u + L| <= (quad_t + e_t)(w + lin_t)``.
    Where the form's half-width reaches 1 (wide boxes) the trivial enclosure ``0 +- 1`` is taken."""
    w, lt, qt, et = t.width(), t.lin(), t.quad(), t.e
    c0, s0 = np.cos(t.c), np.sin(t.c)
    lagrange = up(w * w * w / 6.0)
    square = np.einsum("bk,bl->bkl", t.g, t.g)                     # L^2's coefficients
    rest = up(up(qt + et) * up(w + lt) * 0.5)

    def form(value, slope, curve):
        # value + slope u + curve u^2 (curve = -value / 2): value, slope within SINCOS_ERROR of exact
        g = slope[:, None] * t.g
        h = slope[:, None, None] * t.h + curve[:, None, None] * square
        a, b = np.abs(slope), np.abs(curve)
        rounding = 4 * U * (a * up(lt + qt) + b * lt * lt)
        e = up(lagrange + a * et + 2 * b * rest + SINCOS_ERROR * (1.0 + w + w * w) + rounding)
        out = Form(value, g, h, e, t.r)
        wide = out.width() >= 1.0                                  # wider than [-1, 1]
        if np.any(wide):
            out = Form(np.where(wide, 0.0, value), np.where(wide[:, None], 0.0, g),
                       np.where(wide[:, None, None], 0.0, h), np.where(wide, 1.0, e), t.r)
        return out

    return form(c0, -s0, -0.5 * c0), form(s0, c0, -0.5 * s0)


def stack_blocks(rows: list[list[Form | None]], r: np.ndarray, sizes: tuple[list[int], list[int]]) -> Form:
    """A block matrix from forms (None: an exact zero block of the size in ``sizes``)."""
    batch, d = r.shape
    heights, widths = sizes
    c = np.zeros((batch, sum(heights), sum(widths)))
    g = np.zeros((batch, d, sum(heights), sum(widths)))
    h = np.zeros((batch, d, d, sum(heights), sum(widths)))
    e = np.zeros_like(c)
    i0 = 0
    for row, hh in zip(rows, heights):
        j0 = 0
        for block, w in zip(row, widths):
            if block is not None:
                c[:, i0:i0 + hh, j0:j0 + w] = block.c
                g[:, :, i0:i0 + hh, j0:j0 + w] = block.g
                h[:, :, :, i0:i0 + hh, j0:j0 + w] = block.h
                e[:, i0:i0 + hh, j0:j0 + w] = block.e
            j0 += w
        i0 += hh
    return Form(c, g, h, e, r)
