#!/usr/bin/env python3
"""Checks that the snapshots of an example's run describe themselves.

Usage: check_run_attributes.py <directory> [--option NAME=VALUE ...]

Every <base>_NNNNNN.h5 in <directory> must carry
  - a string attribute `units` on every dataset, with the SI units of the known fields
    (position m, velocity m/s, pressure Pa, densities kg/m^3, sediment_fraction 1, ...);
  - the root attributes `time_units` ("s"), `program`, `physics`, `twophase_sph_version`
    (MAJOR.MINOR.PATCH) and `git_commit`, and one `option.<name>` per command-line option of
    the run; each --option NAME=VALUE must be among them with that value (as a number if both
    read as numbers).
Exits 1 with one line per problem, 0 with "check_run_attributes: ok ..." otherwise.
"""
import argparse
import re
import sys
from pathlib import Path

import h5py

KNOWN_UNITS = {
    "position": "m", "connectivity": "1", "velocity": "m/s", "sediment_velocity": "m/s", "pressure": "Pa",
    "sediment_pressure": "Pa", "density": "kg/m^3", "water_partial_density": "kg/m^3", "water_density": "kg/m^3",
    "sediment_fraction": "1", "kind": "1", "id": "1",
}
REQUIRED_ROOT = ("time_units", "program", "physics", "twophase_sph_version", "git_commit")


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def same(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def check_file(path, expected_options, errors):
    with h5py.File(path, "r") as f:
        for name, ds in f.items():
            if not isinstance(ds, h5py.Dataset):
                continue
            if "units" not in ds.attrs:
                errors.append(f"{path.name}:/{name}: no 'units' attribute")
            elif name in KNOWN_UNITS and text(ds.attrs["units"]) != KNOWN_UNITS[name]:
                errors.append(f"{path.name}:/{name}: units '{text(ds.attrs['units'])}', expected '{KNOWN_UNITS[name]}'")
        root = {k: text(v) for k, v in f.attrs.items()}
        for key in REQUIRED_ROOT:
            if key not in root or not root[key]:
                errors.append(f"{path.name}: root attribute '{key}' missing or empty")
        if root.get("time_units") not in (None, "s"):
            errors.append(f"{path.name}: time_units '{root['time_units']}', expected 's'")
        if "twophase_sph_version" in root and not re.fullmatch(r"\d+\.\d+\.\d+", root["twophase_sph_version"]):
            errors.append(f"{path.name}: twophase_sph_version '{root['twophase_sph_version']}' is not MAJOR.MINOR.PATCH")
        options = {k[len("option."):]: v for k, v in root.items() if k.startswith("option.")}
        if not options:
            errors.append(f"{path.name}: no option.<name> root attributes (the run's parameters)")
        for name, value in expected_options.items():
            if name not in options:
                errors.append(f"{path.name}: no root attribute option.{name}")
            elif not same(options[name], value):
                errors.append(f"{path.name}: option.{name} = '{options[name]}', expected '{value}'")
        return root, options


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("directory", type=Path)
    ap.add_argument("--option", action="append", default=[], help="NAME=VALUE that the run's attributes must hold")
    a = ap.parse_args()
    expected = {}
    for item in a.option:
        if "=" not in item:
            sys.exit(f"check_run_attributes: --option takes NAME=VALUE, got '{item}'")
        k, v = item.split("=", 1)
        expected[k] = v
    files = sorted(p for p in a.directory.glob("*_[0-9][0-9][0-9][0-9][0-9][0-9]*.h5") if "checkpoint" not in p.name)
    if not files:
        print(f"check_run_attributes: no snapshot files in {a.directory}")
        return 1
    errors = []
    root, options = {}, {}
    for p in files:
        root, options = check_file(p, expected, errors)
    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"check_run_attributes: ok ({len(files)} files; {root.get('program')} {root.get('twophase_sph_version')} "
          f"at {root.get('git_commit')}, {len(options)} options, physics: {root.get('physics')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
