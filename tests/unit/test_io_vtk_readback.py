#!/usr/bin/env python3
"""VTK's own reader reads what hmadem writes (issue 2: "the VTK files read back by VTK's own
reader"). Run by CTest as io.vtk_readback after io.vtk_readback.write (the gtest
VtkWriter.SampleReadsBackBitForBit with HMADEM_VTK_SAMPLE_DIR set) left its sample files in the
folder given as the only argument. Every value must match expected.json exactly (tolerance 0:
the files hold raw doubles, JSON holds round-trip digits)."""

import json
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

try:
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    import numpy as np
except ImportError as error:
    sys.exit(f"vtk_readback: needs VTK's Python module (Debian: python3-vtk9): {error}")

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: VTK reader error {reader.GetErrorCode()}")
    return reader.GetOutput()


def check_particles(path, expected, extra=True):
    data = read(path)
    n = len(expected["radius"])
    check(data.GetNumberOfPoints() == n, f"{path}: {data.GetNumberOfPoints()} points, want {n}")
    check(data.GetNumberOfVerts() == n, f"{path}: {data.GetNumberOfVerts()} vertices, want {n}")
    points = vtk_to_numpy(data.GetPoints().GetData())
    check(np.array_equal(points, np.array(expected["position"])), f"{path}: positions differ")
    point_data = data.GetPointData()
    names = {point_data.GetArrayName(i) for i in range(point_data.GetNumberOfArrays())}
    want = {"radius", "velocity", "body"} | ({"contacts"} if extra else set())
    check(names == want, f"{path}: point arrays {sorted(names)}, want {sorted(want)}")
    for name in sorted(want & names):
        array = point_data.GetArray(name)
        values = vtk_to_numpy(array)
        check(np.array_equal(values, np.array(expected[name])), f"{path}: '{name}' differs")
    check(point_data.GetArray("velocity").GetNumberOfComponents() == 3,
          f"{path}: velocity is not a 3-vector")
    check(point_data.GetArray("body").GetDataTypeAsString() == "int",
          f"{path}: body is {point_data.GetArray('body').GetDataTypeAsString()}, want int")


def check_walls(path, expected, cell_data=True):
    data = read(path)
    triangles = expected["triangles"]
    check(data.GetNumberOfPoints() == len(expected["corners"]), f"{path}: wrong point count")
    check(data.GetNumberOfPolys() == len(triangles), f"{path}: {data.GetNumberOfPolys()} polys")
    check(np.array_equal(vtk_to_numpy(data.GetPoints().GetData()), np.array(expected["corners"])),
          f"{path}: corners differ")
    for c, triangle in enumerate(triangles):
        cell = data.GetCell(c)
        ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        check(ids == triangle, f"{path}: triangle {c} is {ids}, want {triangle}")
    if not cell_data:
        return
    wall = data.GetCellData().GetArray("wall")
    check(wall is not None and np.array_equal(vtk_to_numpy(wall), np.array(expected["wall"])),
          f"{path}: cell array 'wall' missing or different")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: test_io_vtk_readback.py SAMPLE_DIR")
    folder = Path(sys.argv[1])
    expected = json.loads((folder / "expected.json").read_text())
    check_particles(folder / "particles.vtp", expected)
    check_walls(folder / "walls.vtp", expected)

    # The snapshot series: the .pvd collection lists each file with its time; the files open.
    snapshots = folder / "snapshots"
    collection = ElementTree.parse(snapshots / "snapshots.pvd").getroot()
    datasets = collection.findall("./Collection/DataSet")
    particle_sets = [d for d in datasets if d.get("part") == "0"]
    times = [float(d.get("timestep")) for d in particle_sets]
    check(times == expected["snapshot_times"], f"snapshots.pvd times {times}")
    check(len(datasets) == 3, f"snapshots.pvd has {len(datasets)} datasets, want 3")
    check_particles(snapshots / particle_sets[0].get("file"), expected, extra=False)
    check_particles(snapshots / particle_sets[1].get("file"), expected)
    check_walls(snapshots / "walls_0001.vtp", expected, cell_data=False)
    index = (snapshots / "index.csv").read_text().splitlines()
    check(index[0] == "index,time_s,cycle,height_mm,vtp,specimen", f"index header {index[0]}")
    check(index[2] == "1,0.25,1,118.5,snapshot_0001.vtp,specimen_0001.csv", f"index row {index[2]}")

    for failure in failures:
        print("vtk_readback: FAIL:", failure)
    if failures:
        sys.exit(1)
    print(f"vtk_readback: {len(expected['radius'])} particles, 10 triangles and 2 snapshots "
          "read back by VTK, all values exact")


main()
