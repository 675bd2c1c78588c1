"""Loads a decomposed run's <base>.xdmf with ParaView's Xdmf3 reader (run under pvpython) and
checks that every time step is one data set holding every particle once.

Usage: pvpython check_distributed_xdmf.py <file.xdmf> --particles N|FILE --times K
(FILE: a text file holding N, as tests/mpi/test_distributed_output.cpp writes it)
Prints "check_distributed_xdmf: ok" on success; otherwise lists the problems and exits 1.
"""
import argparse
import sys


def leaves(data):
    """The non-composite blocks of a (possibly nested) multiblock data set."""
    if data.IsA("vtkMultiBlockDataSet"):
        for i in range(data.GetNumberOfBlocks()):
            b = data.GetBlock(i)
            if b is not None:
                yield from leaves(b)
    elif data.IsA("vtkMultiPieceDataSet"):
        for i in range(data.GetNumberOfPieces()):
            b = data.GetPiece(i)
            if b is not None:
                yield from leaves(b)
    else:
        yield data


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("xdmf")
    ap.add_argument("--particles", required=True)
    ap.add_argument("--times", type=int, required=True)
    args = ap.parse_args()
    args.particles = int(args.particles) if args.particles.isdigit() else int(open(args.particles).read().split()[0])
    from paraview import servermanager, simple

    errors = []
    reader = simple.Xdmf3ReaderS(FileName=[args.xdmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    if len(times) != args.times:
        errors.append(f"{len(times)} time steps, expected {args.times}")
    for t in times:
        reader.UpdatePipeline(t)
        ids = []
        points = 0
        for block in leaves(servermanager.Fetch(reader)):
            points += block.GetNumberOfPoints()
            arr = block.GetPointData().GetArray("id")
            if arr is None:
                errors.append(f"t={t}: a block has no 'id' array")
                continue
            ids.extend(int(arr.GetTuple1(i)) for i in range(arr.GetNumberOfTuples()))
        if points != args.particles or sorted(ids) != list(range(args.particles)):
            errors.append(f"t={t}: {points} points, {len(set(ids))} distinct ids; expected {args.particles} once each")
    if errors:
        print("check_distributed_xdmf: FAILED\n  " + "\n  ".join(errors))
        sys.exit(1)
    print(f"check_distributed_xdmf: ok ({len(times)} times, {args.particles} particles each)")


if __name__ == "__main__":
    main()
