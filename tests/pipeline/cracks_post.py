#!/usr/bin/python3
"""crater-post's crack and fragment outputs through the stages.

cracked: crack_box.toml (an r-z cylinder on the axis, 8 mm radius, 4 mm high), two steps,
a crack added to the second checkpoint (add_crack.py: a 0.4 mm thin loop from beyond the
axis to the cylinder's side at z = 2.5 mm), one more step (the solver writes the level set
of its fronts: the body less the crack), then crater-post: metrics.cracks, two fragments,
cracks.csv, crack_summary.csv and the _cracks.vtp files read back by VTK.
intact: two_blocks.toml (planar, two bodies), three steps: no crack, one fragment per body.
In both, each body's fragments hold the mass the budget reports up to the difference of
the two measures (cells whose centre is inside against the budget's smoothed vertex
Heaviside): their mean densities agree (measured: 4.2e-7 cracked, 2.1e-10 and 7.3e-12
intact, after the masses differ by -2.99 %, -0.93 % and -1.34 %).
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET

p = argparse.ArgumentParser()
p.add_argument("--bin", required=True)
p.add_argument("--scenes", required=True)
p.add_argument("--work", required=True)
a = p.parse_args()
py = "/usr/bin/python3"
here = os.path.dirname(os.path.abspath(__file__))


def run(*cmd):
    subprocess.run([str(c) for c in cmd], check=True)


def level_metrics(post):
    (level,) = json.load(open(os.path.join(post, "summary.json")))["levels"]
    return level["metrics"]


def check_budget_measure(m, body, material):
    """The body's fragments against the budget: the same mean density over the two measures."""
    b = m["fragments"]["per_body"][body]
    # The budget's figure recomputed by crater-post is the solver's own (one body per material).
    assert math.isclose(b["budget_mass_kg"], m["materials"][material]["mass_kg"], rel_tol=1e-9), (b, material)  # 10 digits printed
    mass_rel = b["mass_kg"] / b["budget_mass_kg"] - 1
    measure_rel = b["volume_m3"] / b["budget_volume_m3"] - 1
    density_rel = (1 + mass_rel) / (1 + measure_rel) - 1
    assert abs(density_rel) < 2e-6, (body, mass_rel, measure_rel)
    print(f"  {body}: fragments' mass {100 * mass_rel:+.4f} % of the budget's, measure {100 * measure_rel:+.4f} %, "
          f"mean density {density_rel:+.2e}")


shutil.rmtree(a.work, ignore_errors=True)
os.makedirs(a.work)

# ---------- cracked ----------
rund, post = os.path.join(a.work, "crack", "run"), os.path.join(a.work, "crack", "post")
run(f"{a.bin}/crater-pre", f"{a.scenes}/crack_box.toml", "-o", rund, "-q")
run(f"{a.bin}/crater-solve", f"{rund}/0000.h5", "--steps", 2, "-q")
h, width, y0, opening = 0.25e-3, 8e-3, 2.5e-3, 0.4e-3
run(py, f"{here}/add_crack.py", f"{rund}/0001.h5", "--body", "disk", "--number", 1, "--x", -0.5 * h, width,
    "--y", y0, "--width", opening, "--spacing", h / 4, "--nucleation-time", 1e-7)
run(f"{a.bin}/crater-solve", f"{rund}/0001.h5", "--steps", 1, "-q")
run(f"{a.bin}/crater-post", rund, "-o", post, "-q", "--no-plot")
m = level_metrics(post)
cracks = m["cracks"]
assert cracks["count"] == 1, cracks
(c,) = cracks["list"]
assert (c["name"], c["body"], c["id"]) == ("disk.crack0001", "disk", 1), c
assert math.isclose(c["nucleation_time_us"], 0.1, rel_tol=1e-12), c  # the earliest marker's
# The loop clipped at the axis: two faces of 8 mm and the 0.4 mm end on the cylinder's side,
# halved: 8.2 mm (the markers moved 1e-6 mm in the last step).
assert abs(c["length_mm"] / (width * 1e3) - 1) < 0.03, c
assert math.isclose(c["length_mm"], 8.2, rel_tol=1e-6), c
assert math.isclose(c["opening_mm"], 0.4 * 8 / 8.2, rel_tol=1e-5), c
assert math.isclose(cracks["total_length_mm"], c["length_mm"], rel_tol=1e-12)

frag = m["fragments"]
assert frag["count"] == 2 and frag["per_body"]["disk"]["count"] == 2, frag
upper, lower = frag["list"]  # by descending mass: the upper piece is the larger
assert upper["mass_kg"] > lower["mass_kg"], frag
# The crack's two rows of cells (2.25 to 2.75 mm) are void: 9 and 5 rows of 32 cells.
assert (upper["z_min_mm"], upper["z_max_mm"], upper["cells"]) == (2.75, 5.0, 288), upper
assert (lower["z_min_mm"], lower["z_max_mm"], lower["cells"]) == (1.0, 2.25, 160), lower
# Their volumes are the cells' own, whole rings (2 pi r dr dz): the weighting checked apart
# from the budget's.
for f in (upper, lower):
    exact = math.pi * width**2 * (f["z_max_mm"] - f["z_min_mm"]) * 1e-3
    assert math.isclose(f["volume_m3"], exact, rel_tol=1e-9), (f, exact)
for f in (upper, lower):
    assert abs(f["v_m_s"] + 50) < 2 and abs(f["u_m_s"]) < 0.1, f  # falling at 50 m/s (measured -49.0, -49.5)
    assert f["z_min_mm"] < f["z_mm"] < f["z_max_mm"] and 0 < f["r_mm"] < 8, f
check_budget_measure(m, "disk", "al")

rows = list(csv.DictReader(open(os.path.join(post, "cracks.csv"))))
times = sorted({float(r["time_s"]) for r in rows})
assert len(times) == 2, times  # the checkpoints with the crack
for t in times:
    ks = [int(r["k"]) for r in rows if float(r["time_s"]) == t]
    assert ks == list(range(c["markers"])), (t, len(ks))
assert min(float(r["x_m"]) for r in rows) < 0  # the markers beyond the axis, as stored
summary_rows = list(csv.DictReader(open(os.path.join(post, "crack_summary.csv"))))
assert [r["crack"] for r in summary_rows] == ["disk.crack0001"] * 2, summary_rows
assert math.isclose(float(summary_rows[-1]["length_m"]), c["length_mm"] * 1e-3, rel_tol=1e-9), summary_rows[-1]
assert [r["self_crossings"] for r in summary_rows] == ["0", "0"], summary_rows  # a simple loop
assert c["self_crossings"] == 0, c

import vtk  # noqa: E402

pv = os.path.join(post, "paraview")
pvd = ET.parse(os.path.join(pv, "crack-box.pvd")).getroot()
parts = {}
for ds in pvd.iter("DataSet"):
    parts.setdefault(float(ds.get("timestep")), set()).add(int(ds.get("part")))
assert len(parts) == 3 and all(v == {0, 1, 2} for v in parts.values()), parts  # every time has the crack part
for ds in pvd.iter("DataSet"):
    if ds.get("part") != "2":
        continue
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(pv, ds.get("file")))
    r.Update()
    d = r.GetOutput()
    if float(ds.get("timestep")) not in times:  # before the crack: empty
        assert d.GetNumberOfPoints() == 0 and d.GetNumberOfCells() == 0, ds.get("file")
        continue
    assert d.GetNumberOfPoints() == c["markers"] and d.GetNumberOfLines() == 1, ds.get("file")
    ids = vtk.vtkIdList()
    d.GetCellPoints(0, ids)
    assert ids.GetNumberOfIds() == c["markers"] + 1 and ids.GetId(0) == ids.GetId(c["markers"])  # closed
    cd = d.GetCellData()
    assert cd.GetArray("crack_id").GetValue(0) == 1
    assert math.isclose(cd.GetArray("nucleation_time").GetValue(0), 1e-7, rel_tol=1e-12)
    assert math.isclose(cd.GetArray("length").GetValue(0), 8.2e-3, rel_tol=1e-6)
    assert math.isclose(cd.GetArray("opening").GetValue(0), 0.4e-3 * 8 / 8.2, rel_tol=1e-5)
    assert cd.GetArray("markers").GetValue(0) == c["markers"]
print(f"cracked: length {c['length_mm']:.6f} mm, opening {c['opening_mm']:.6f} mm, fragments "
      f"{upper['mass_kg']:.6e} + {lower['mass_kg']:.6e} kg")

# ---------- intact ----------
rund, post = os.path.join(a.work, "intact", "run"), os.path.join(a.work, "intact", "post")
run(f"{a.bin}/crater-pre", f"{a.scenes}/two_blocks.toml", "-o", rund, "-q")
run(f"{a.bin}/crater-solve", f"{rund}/0000.h5", "--steps", 3, "-q")
run(f"{a.bin}/crater-post", rund, "-o", post, "-q", "--no-plot")
m = level_metrics(post)
assert m["cracks"]["count"] == 0 and m["cracks"]["total_length_mm"] == 0, m["cracks"]
frag = m["fragments"]
assert frag["count"] == 2 and [f["body"] for f in frag["list"]] == ["flyer", "target"], frag  # by body name
assert all(frag["per_body"][b]["count"] == 1 for b in ("flyer", "target")), frag
flyer = frag["list"][0]
assert abs(flyer["u_m_s"] + 100) < 0.5 and abs(flyer["v_m_s"] - 20) < 0.5, flyer
assert (flyer["y_min_mm"], flyer["y_max_mm"]) == (1.5, 3.5), flyer
# Per metre of depth: the blocks' areas; the target at rest keeps its density (al1100, 2770 kg/m^3).
assert math.isclose(flyer["volume_m3"], 6e-6, rel_tol=1e-9) and math.isclose(frag["list"][1]["volume_m3"], 9e-6, rel_tol=1e-9)
assert math.isclose(frag["list"][1]["mass_kg"], 2770 * 9e-6, rel_tol=1e-9), frag["list"][1]
check_budget_measure(m, "target", "al")
check_budget_measure(m, "flyer", "cu")
assert not [f for f in os.listdir(os.path.join(post, "paraview")) if f.endswith("_cracks.vtp")]
assert open(os.path.join(post, "crack_summary.csv")).read().count("\n") == 1  # the header only
print("crack and fragment outputs OK")
