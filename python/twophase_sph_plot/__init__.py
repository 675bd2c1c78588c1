"""Post-processing of twophase_sph results with matplotlib and h5py.

Reads the HDF5/XDMF particle snapshots (``<base>.xdmf`` + ``<base>_NNNNNN.h5``) and the CSV
files the examples write, and draws report-ready figures: particle frames coloured by a field
with a labelled colour bar, an animation of a run, and the measured curves beside their
reference curves.  Run ``python3 -m twophase_sph_plot --help`` for the command line.
"""

from .series import read_series, read_snapshot, snapshot
from .fields import field_label

__all__ = ["read_series", "read_snapshot", "snapshot", "field_label"]
