"""Axis-aligned grids: world <-> cell transforms and resampling between grids.

Cell (row i, col j) covers x in [x0 + j*res, x0 + (j+1)*res) and y in [y0 + i*res, ...):
rows grow with y (the ROS map convention; images are shown with origin="lower").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Grid:
    """A rows x cols grid of square cells of side `resolution`, lower-left corner (x0, y0)."""

    x0: float  # metres
    y0: float  # metres
    resolution: float  # metres per cell
    rows: int
    cols: int

    @classmethod
    def covering(cls, bounds: tuple[float, float, float, float], resolution: float) -> Grid:
        """The grid of `resolution` cells covering `bounds` = (xmin, xmax, ymin, ymax)."""
        xmin, xmax, ymin, ymax = bounds
        cols = int(math.ceil((xmax - xmin) / resolution - 1e-9))
        rows = int(math.ceil((ymax - ymin) / resolution - 1e-9))
        return cls(float(xmin), float(ymin), float(resolution), rows, cols)

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols)."""
        return (self.rows, self.cols)

    def cell_centers(self) -> np.ndarray:
        """[rows, cols, 2] world coordinates (x, y) of every cell centre."""
        xs = self.x0 + (np.arange(self.cols) + 0.5) * self.resolution
        ys = self.y0 + (np.arange(self.rows) + 0.5) * self.resolution
        gx, gy = np.meshgrid(xs, ys)
        return np.stack([gx, gy], axis=-1)

    def to_cell(self, points: np.ndarray) -> np.ndarray:
        """World points [..., 2] -> integer cells [..., 2] as (row, col); may lie off the grid."""
        p = np.asarray(points, dtype=np.float64)
        col = np.floor((p[..., 0] - self.x0) / self.resolution).astype(np.int64)
        row = np.floor((p[..., 1] - self.y0) / self.resolution).astype(np.int64)
        return np.stack([row, col], axis=-1)

    def to_world(self, cells: np.ndarray) -> np.ndarray:
        """Cells [..., 2] as (row, col) -> world coordinates of their centres [..., 2]."""
        c = np.asarray(cells, dtype=np.float64)
        x = self.x0 + (c[..., 1] + 0.5) * self.resolution
        y = self.y0 + (c[..., 0] + 0.5) * self.resolution
        return np.stack([x, y], axis=-1)

    def contains(self, cells: np.ndarray) -> np.ndarray:
        """Bool [...]: whether each (row, col) lies on the grid."""
        c = np.asarray(cells)
        return (c[..., 0] >= 0) & (c[..., 0] < self.rows) & (c[..., 1] >= 0) & (c[..., 1] < self.cols)

    def resample_to(self, target: Grid, values: np.ndarray, fill: float = 0.0) -> np.ndarray:
        """Nearest-cell lookup of `values` ([rows, cols, ...] on this grid) at `target`'s cells.

        Both grids are axis-aligned, so rows and columns are looked up apart (no [rows, cols, 2]
        table of centres): the same cells as `to_cell(target.cell_centers())`.
        """
        xs = target.x0 + (np.arange(target.cols) + 0.5) * target.resolution
        ys = target.y0 + (np.arange(target.rows) + 0.5) * target.resolution
        col = np.floor((xs - self.x0) / self.resolution).astype(np.int64)
        row = np.floor((ys - self.y0) / self.resolution).astype(np.int64)
        ok_row, ok_col = (row >= 0) & (row < self.rows), (col >= 0) & (col < self.cols)
        out = np.full(target.shape + values.shape[2:], fill, dtype=values.dtype)
        out[np.ix_(ok_row, ok_col)] = values[np.ix_(row[ok_row], col[ok_col])]
        return out
