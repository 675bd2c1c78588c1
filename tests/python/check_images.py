#!/usr/bin/env python3
"""Checks pictures written by twophase_sph_plot: each file exists, is a non-empty PNG or GIF that
Pillow decodes, has the expected pixel size (--size W H, PNG) and, for a GIF, at least
--min-frames frames.

Usage: check_images.py FILE... [--size W H] [--min-frames K]
"""
import argparse
import sys
from pathlib import Path

from PIL import Image


def main():
    p = argparse.ArgumentParser()
    p.add_argument("files", nargs="+")
    p.add_argument("--size", type=int, nargs=2, default=None)
    p.add_argument("--min-frames", type=int, default=2)
    a = p.parse_args()
    errors = []
    for name in a.files:
        f = Path(name)
        if not f.is_file() or f.stat().st_size == 0:
            errors.append(f"{f}: missing or empty")
            continue
        with Image.open(f) as im:
            im.load()
            if f.suffix == ".png" and a.size and tuple(im.size) != tuple(a.size):
                errors.append(f"{f}: {im.size[0]} x {im.size[1]} pixels, expected {a.size[0]} x {a.size[1]}")
            if f.suffix == ".png" and len(set(im.convert("L").getdata())) < 8:
                errors.append(f"{f}: fewer than 8 grey levels: the picture is blank")
            if f.suffix == ".gif" and getattr(im, "n_frames", 1) < a.min_frames:
                errors.append(f"{f}: {getattr(im, 'n_frames', 1)} frames, expected at least {a.min_frames}")
    for e in errors:
        print(e)
    if errors:
        sys.exit(1)
    print(f"check_images: ok ({len(a.files)} files)")


if __name__ == "__main__":
    main()
