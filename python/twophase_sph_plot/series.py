"""Reading snapshot series: the XDMF index and the HDF5 file of each output time."""

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np


@dataclass
class snapshot:
    """One output time: positions (N x dim), per-particle fields and the root attributes."""

    time: float
    step: int
    dimension: int
    position: np.ndarray
    fields: dict = field(default_factory=dict)
    attributes: dict = field(default_factory=dict)

    def scalar(self, name):
        """A field as one value per particle (the magnitude for vector fields)."""
        if name not in self.fields:
            raise KeyError(f"no field '{name}' in this snapshot (it has: {', '.join(sorted(self.fields))})")
        values = self.fields[name]
        return np.linalg.norm(values, axis=1) if values.ndim == 2 else values


def read_snapshot(path):
    """Reads one ``<base>_NNNNNN.h5`` file written by twophase_sph::io::snapshot_series."""
    with h5py.File(path, "r") as f:
        attributes = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
        dim = int(attributes.get("dimension", 3))
        position = np.asarray(f["position"])[:, :dim]
        fields = {name: np.asarray(f[name]) for name in f if name not in ("position", "connectivity")}
        for name, values in fields.items():
            if values.ndim == 2:
                fields[name] = values[:, :dim]
    return snapshot(float(attributes.get("time", 0.0)), int(attributes.get("step", 0)), dim, position, fields,
                    attributes)


def read_series(path):
    """The (time, h5 file) pairs of a series, in time order.

    ``path`` is an ``.xdmf`` file or a folder holding exactly one (or pass the file)."""
    path = Path(path)
    if path.is_dir():
        found = sorted(path.glob("*.xdmf"))
        if not found:
            raise FileNotFoundError(f"no .xdmf file in {path}")
        if len(found) > 1:
            raise ValueError(f"several .xdmf files in {path}: {', '.join(p.name for p in found)}; name one")
        path = found[0]
    root = ET.parse(path).getroot()
    entries = []
    for grid in root.iter("Grid"):
        if grid.get("GridType") == "Collection":
            continue
        time = grid.find("Time")
        item = grid.find("Geometry/DataItem")
        if time is None or item is None:
            continue
        h5 = item.text.strip().split(":")[0]
        entries.append((float(time.get("Value")), path.parent / h5))
    if not entries:
        raise ValueError(f"{path} lists no snapshot")
    return sorted(entries, key=lambda e: e[0])
