"""Long-format CSV tables of RAOs and hydrodynamic coefficients: parsing and gridding.

Every problem is reported with the file name and line number (see :mod:`.rao_io` for the
column layout).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from ..waves.headings import heading_to_wave_direction
from .raos import DOF_NAMES, canonical_dof

__all__ = ["CSV_SUFFIXES", "Table", "grid_rows", "omega_from", "read_long_csv"]

CSV_SUFFIXES = {".csv", ".txt", ".dat"}
_FREQ_COLUMNS = ("omega", "frequency", "period")
_DIR_COLUMNS = ("heading_deg", "wave_direction", "wave_direction_deg")


class Table:
    """A parsed CSV: lower-case header -> list of raw strings, with line numbers."""

    def __init__(self, path: Path) -> None:
        self.path = path
        try:
            text = path.read_text(encoding="utf-8-sig")
        except FileNotFoundError:
            raise ValueError(f"{path}: file not found") from None
        except UnicodeDecodeError:
            raise ValueError(f"{path}: not a UTF-8 text (CSV) file") from None
        rows: list[tuple[int, list[str]]] = []
        for lineno, row in enumerate(csv.reader(text.splitlines()), start=1):
            if not row or not "".join(row).strip() or row[0].lstrip().startswith("#"):
                continue
            rows.append((lineno, [c.strip() for c in row]))
        if not rows:
            raise ValueError(f"{path}: no header line found (empty file?)")
        (self.header_line, header), *body = rows
        self.header = [h.lower() for h in header]
        if len(set(self.header)) != len(self.header):
            raise ValueError(f"{path}: duplicate column names in header {header}")
        if not body:
            raise ValueError(f"{path}: header found but no data rows")
        self.lines = [ln for ln, _ in body]
        for ln, row in body:
            if len(row) != len(self.header):
                raise ValueError(
                    f"{path}, line {ln}: expected {len(self.header)} fields "
                    f"({', '.join(self.header)}), got {len(row)}"
                )
        self.columns = {h: [row[i] for _, row in body] for i, h in enumerate(self.header)}

    def has(self, name: str) -> bool:
        return name in self.columns

    def one_of(self, names: tuple[str, ...], what: str) -> str:
        found = [n for n in names if self.has(n)]
        if len(found) != 1:
            raise ValueError(
                f"{self.path}: need exactly one {what} column among {', '.join(names)}; "
                f"found {found or 'none'} in header {self.header}"
            )
        return found[0]

    def floats(self, name: str) -> np.ndarray:
        out = np.empty(len(self.lines))
        for i, (ln, raw) in enumerate(zip(self.lines, self.columns[name], strict=False)):
            try:
                out[i] = float(raw)
            except ValueError:
                raise ValueError(
                    f"{self.path}, line {ln}: column {name!r} is not a number: {raw!r}"
                ) from None
            if not np.isfinite(out[i]):
                raise ValueError(f"{self.path}, line {ln}: column {name!r} is not finite: {raw!r}")
        return out

    def dofs(self, name: str) -> list[str]:
        out = []
        for ln, raw in zip(self.lines, self.columns[name], strict=False):
            try:
                out.append(canonical_dof(raw))
            except ValueError as exc:
                raise ValueError(f"{self.path}, line {ln}: {exc}") from None
        return out


def omega_from(table: Table) -> np.ndarray:
    col = table.one_of(_FREQ_COLUMNS, "frequency")
    x = table.floats(col)
    if np.any(x <= 0.0):
        ln = table.lines[int(np.argmax(x <= 0.0))]
        raise ValueError(f"{table.path}, line {ln}: {col} must be in (0, inf)")
    if col == "omega":
        return x
    if col == "frequency":
        return 2.0 * np.pi * x
    return 2.0 * np.pi / x


def direction_from(table: Table) -> np.ndarray:
    col = table.one_of(_DIR_COLUMNS, "direction")
    x = table.floats(col)
    if col == "heading_deg":
        return heading_to_wave_direction(x)
    if col == "wave_direction_deg":
        return np.mod(np.deg2rad(x), 2.0 * np.pi)
    return np.mod(x, 2.0 * np.pi)


def values_from(table: Table) -> np.ndarray:
    pair_ri = table.has("real") and table.has("imag")
    pair_ap = table.has("amplitude") and table.has("phase_deg")
    if pair_ri == pair_ap:
        raise ValueError(
            f"{table.path}: need either the columns real, imag or the columns amplitude, "
            f"phase_deg (exactly one pair); header is {table.header}"
        )
    if pair_ri:
        return table.floats("real") + 1j * table.floats("imag")
    amp = table.floats("amplitude")
    if np.any(amp < 0.0):
        ln = table.lines[int(np.argmax(amp < 0.0))]
        raise ValueError(f"{table.path}, line {ln}: amplitude must be in [0, inf)")
    return amp * np.exp(1j * np.deg2rad(table.floats("phase_deg")))


def grid_rows(
    path: Path,
    omega: np.ndarray,
    beta: np.ndarray,
    labels: list[str],
    values: np.ndarray,
    lines: list[int],
) -> tuple[np.ndarray, np.ndarray, list[str], np.ndarray]:
    """Scatter long-format rows onto the full (omega, direction, dof) grid."""
    w_keys = np.round(omega, 10)
    b_keys = np.round(np.mod(beta, 2.0 * np.pi), 10) % round(2.0 * np.pi, 10)
    w_u, iw = np.unique(w_keys, return_inverse=True)
    b_u, ib = np.unique(b_keys, return_inverse=True)
    d_u = [d for d in DOF_NAMES if d in set(labels)]
    idd = np.array([d_u.index(d) for d in labels])
    flat = (iw * b_u.size + ib) * len(d_u) + idd
    counts = np.bincount(flat, minlength=w_u.size * b_u.size * len(d_u))
    if np.any(counts > 1):
        dup = int(np.flatnonzero(counts > 1)[0])
        ln = [lines[i] for i in np.flatnonzero(flat == dup)]
        raise ValueError(f"{path}: duplicate (frequency, direction, dof) rows at lines {ln}")
    if np.any(counts == 0):
        n_missing = int(np.sum(counts == 0))
        first = int(np.flatnonzero(counts == 0)[0])
        i_w, rest = divmod(first, b_u.size * len(d_u))
        i_b, i_d = divmod(rest, len(d_u))
        raise ValueError(
            f"{path}: incomplete grid, {n_missing} (frequency, direction, dof) combinations "
            f"missing, e.g. omega={w_u[i_w]:g} rad/s, wave_direction={b_u[i_b]:g} rad, "
            f"dof={d_u[i_d]}"
        )
    data = np.empty(w_u.size * b_u.size * len(d_u), dtype=complex)
    data[flat] = values
    return w_u, b_u, d_u, data.reshape(w_u.size, b_u.size, len(d_u))


def read_long_csv(path: Path) -> tuple[np.ndarray, np.ndarray, list[str], np.ndarray]:
    table = Table(path)
    if not table.has("dof"):
        raise ValueError(f"{path}: missing column 'dof' in header {table.header}")
    omega = omega_from(table)
    beta = direction_from(table)
    labels = table.dofs("dof")
    values = values_from(table)
    return grid_rows(path, omega, beta, labels, values, table.lines)
