"""Offscreen ParaView render of a twophase_sph snapshot series (run with pvpython).

    pvpython python/paraview/render_particles.py results/case/series.xdmf --out render.png \
        [--field sediment_fraction] [--time -1] [--iso 0.05] [--size 1600 900]

Reads the XDMF index with ParaView's Xdmf3ReaderS, draws the fluid particles as points coloured
by --field (walls thinned out and grey), with a labelled colour bar and the simulated time; with
--iso A it adds the iso-surface alpha_s = A of the field resampled onto an image grid (3-D
series). Adapt it freely: every step is a plain paraview.simple call. Debian's ParaView renders
through GLX: on a machine without a display run it as `xvfb-run -a pvpython ...` (package xvfb).
"""
import argparse
import os
import sys

from paraview.simple import (ColorBy, Contour, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetActiveCamera, GetScalarBar, Xdmf3ReaderS, ResampleToImage, ResetCamera, SaveScreenshot,
                             Show, Text, Threshold, UpdatePipeline)

LABELS = {"sediment_fraction": "sediment fraction alpha_s (-)", "pressure": "pressure p (Pa)",
          "velocity": "water speed |u_f| (m/s)", "sediment_velocity": "sediment speed |u_s| (m/s)",
          "water_density": "water density rho_f (kg/m^3)", "density": "density rho (kg/m^3)"}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("xdmf")
    p.add_argument("--out", required=True)
    p.add_argument("--field", default="sediment_fraction")
    p.add_argument("--time", type=float, default=-1.0, help="simulated time to draw (s); -1: the last")
    p.add_argument("--iso", type=float, default=None, help="add the iso-surface field = ISO (3-D)")
    p.add_argument("--size", type=int, nargs=2, default=[1600, 900])
    p.add_argument("--plane", action="store_true", help="a 2-D series: parallel projection seen from +z")
    a = p.parse_args()

    path = os.path.abspath(a.xdmf)  # the reader resolves the .h5 names against the index's folder
    if not os.path.isfile(path):
        sys.exit(f"render_particles: no file {a.xdmf}")
    reader = Xdmf3ReaderS(FileName=[path])
    times = list(reader.TimestepValues) if hasattr(reader, "TimestepValues") and reader.TimestepValues else [0.0]
    if not isinstance(times, list):
        times = [times]
    t = times[-1] if a.time < 0 else min(times, key=lambda v: abs(v - a.time))
    UpdatePipeline(time=t, proxy=reader)
    names = reader.PointData.keys()
    if a.field not in names:
        sys.exit(f"render_particles: no point field '{a.field}' in {a.xdmf} (it has: {', '.join(names)})")

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = a.size
    view.ViewTime = t
    view.OrientationAxesVisibility = 1
    fluid = Threshold(Input=reader)
    fluid.Scalars = ["POINTS", "kind"]
    fluid.LowerThreshold, fluid.UpperThreshold = 0, 0
    walls = Threshold(Input=reader)
    walls.Scalars = ["POINTS", "kind"]
    walls.LowerThreshold, walls.UpperThreshold = 1, 255
    wd = Show(walls, view)
    wd.SetRepresentationType("Points")
    wd.AmbientColor = wd.DiffuseColor = [0.6, 0.6, 0.6]
    wd.Opacity = 0.15
    fd = Show(fluid, view)
    fd.SetRepresentationType("Points")
    fd.PointSize = 5 if a.plane else 3
    ColorBy(fd, ("POINTS", a.field))
    lut = GetColorTransferFunction(a.field)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    fd.RescaleTransferFunctionToDataRange(False, True)
    bar = GetScalarBar(lut, view)
    bar.Title = LABELS.get(a.field, a.field)
    bar.ComponentTitle = ""
    fd.SetScalarBarVisibility(view, True)
    if a.iso is not None:
        grid = ResampleToImage(Input=fluid)
        grid.SamplingDimensions = [96, 48, 48]
        iso = Contour(Input=grid)
        iso.ContourBy = ["POINTS", a.field]
        iso.Isosurfaces = [a.iso]
        idisp = Show(iso, view)
        idisp.Opacity = 0.5
        idisp.AmbientColor = idisp.DiffuseColor = [0.85, 0.55, 0.2]
    label = Text(Text=f"t = {t:.3f} s")
    Show(label, view).WindowLocation = "Upper Left Corner"
    ResetCamera(view)
    if int(reader.PointData["kind"].GetRange()[1]) >= 0 and a.plane:
        view.CameraParallelProjection = 1  # a 2-D series, seen from +z
        view.CameraPosition, view.CameraViewUp = [view.CameraFocalPoint[0], view.CameraFocalPoint[1], 10.0], [0, 1, 0]
        ResetCamera(view)
        GetActiveCamera().Zoom(1.5)
    SaveScreenshot(a.out, view, ImageResolution=a.size)
    print(f"render_particles: wrote {a.out} (t = {t:.3f} s, field {a.field})")


if __name__ == "__main__":
    main()
