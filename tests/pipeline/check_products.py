#!/usr/bin/python3
"""Checks what the translate pipeline left: summary.json figures and VTK files."""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

out = sys.argv[1]
post = os.path.join(out, "post")
summary = json.load(open(os.path.join(post, "summary.json")))
assert summary["case"] == "translate", summary["case"]
(level,) = summary["levels"]
assert level["cells"] == [40, 40], level["cells"]
assert abs(level["time"] - 1.0) < 1e-12, level["time"]
assert level["steps"] > 0 and level["wall_s"] > 0
disk = level["metrics"]["disk"]
# A uniform field is interpolated exactly and RK3 integrates it exactly: the returned
# disk keeps its area to round-off and sits on its initial position.
assert abs(disk["area_change_pct"]) < 1e-9, disk["area_change_pct"]
# Its L1 error against the exact circle is the polygon's own (inscribed) error, about
# d^2/(12 r) for links of length d = h/4; 2x that is the bound.
d = 0.25 / 40
assert 0 < disk["l1_error"] < 2 * d * d / (12 * 0.15), disk["l1_error"]

# The .pvd index lists every checkpoint's .vti and _fronts.vtu, and each file VTK can read;
# the fronts files meshio reads too.
pvd = ET.parse(os.path.join(post, "paraview", "translate.pvd")).getroot()
files = [ds.get("file") for ds in pvd.iter("DataSet")]
checkpoints = [f for f in os.listdir(os.path.join(out, "run")) if f.endswith(".h5")]
assert len(files) == 2 * len(checkpoints), (len(files), len(checkpoints))
import numpy as np  # noqa: E402
import vtk  # noqa: E402

for f in files:
    path = os.path.join(post, "paraview", f)
    r = vtk.vtkXMLImageDataReader() if f.endswith(".vti") else vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    data = r.GetOutput()
    if f.endswith(".vti"):
        assert data.GetDimensions() == (41, 41, 1), data.GetDimensions()
        phi = data.GetCellData().GetArray("levelset.disk")
        lo, hi = phi.GetRange()
        assert lo < 0 < hi, (lo, hi)
    else:
        n = data.GetNumberOfPoints()
        assert n > 100 and data.GetNumberOfCells() == n, (n, data.GetNumberOfCells())  # a closed loop: n links
        x0, x1, y0, y1, _, _ = data.GetBounds()
        assert math.isclose(x1 - x0, 0.3, rel_tol=0.02) and math.isclose(y1 - y0, 0.3, rel_tol=0.02)
        import meshio  # noqa: E402

        m = meshio.read(path)
        assert len(m.points) == n and sum(len(c.data) for c in m.cells if c.type == "line") == n
        assert set(np.ravel(m.cell_data["front"][0])) == {0}
assert os.path.getsize(os.path.join(post, "fronts.png")) > 1000
print("pipeline products OK:", len(files), "VTK files, area change", disk["area_change_pct"], "%, L1", disk["l1_error"])
