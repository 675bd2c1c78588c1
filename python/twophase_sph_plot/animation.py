"""An animation of a snapshot series (GIF through Pillow, MP4 through ffmpeg when present)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib import animation

from .fields import field_label
from .frames import colour_range, draw_frame, frame_limits
from .series import read_series, read_snapshot


def animate_series(series_path, out, field="sediment_fraction", fps=8, title=None, dpi=100):
    """Writes an animation of every snapshot of the series; the writer follows the file suffix."""
    snaps = [read_snapshot(h5) for _, h5 in read_series(series_path)]
    limits = frame_limits(snaps)
    vmin, vmax = colour_range(snaps, field)
    fig, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    art = draw_frame(ax, snaps[0], field, limits, vmin, vmax)
    fig.colorbar(art, ax=ax, label=field_label(field), shrink=0.85)

    def update(k):
        for coll in list(ax.collections):
            coll.remove()
        draw_frame(ax, snaps[k], field, limits, vmin, vmax)
        if title:
            ax.set_title(f"{title}, t = {snaps[k].time:.3f} s")
        return ax.collections

    anim = animation.FuncAnimation(fig, update, frames=len(snaps), blit=False)
    out = str(out)
    if out.endswith(".mp4"):
        if not animation.FFMpegWriter.isAvailable():
            raise RuntimeError("writing MP4 needs ffmpeg (Debian: apt-get install ffmpeg); write a .gif instead")
        writer = animation.FFMpegWriter(fps=fps)
    else:
        writer = animation.PillowWriter(fps=fps)
    anim.save(out, writer=writer, dpi=dpi)
    plt.close(fig)
    return out, len(snaps)
