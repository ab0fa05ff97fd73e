#!/usr/bin/python3
"""The ParaView files of the coarse Taylor cylinder, read back with VTK.

  check_vti.py --bin DIR --scene SCENE.toml --materials data/materials.toml --run RUN --post POST --work DIR

POST holds crater-post's products of RUN (taylor.sh writes both). Checked:
  * the arrays: per material cu.<quantity>_<unit> (README.md lists them), "material", the
    FieldData TIME, CYCLE and material_index.cu; no raw CE/SE unknown without --raw;
  * the mask: where the node is cu's, every cu.* value is finite; elsewhere NaN; at t = 0
    cu's nodes are exactly those inside the cylinder (r < radius, z < length);
  * the values at t = 0 are the scene's: density of the material table, the body's
    velocity and temperature, no pressure, stress or plastic strain;
  * the derived arrays agree with the stored ones: the hoop deviator is -(rr + zz), the
    stress tensor is the deviator minus p I, von Mises is sqrt(3/2 s:s);
  * von Mises is plausible: never above the Johnson-Cook flow stress at the node's own
    plastic strain and temperature and a strain rate of 1e5 /s (the measured peak is
    equivalent to 4.4e4 /s at 20 x 52), and above the static flow stress somewhere during
    the impact (the rod flows plastically);
  * crater-post --raw adds the CE/SE unknowns as stored: U, U_x, U_y of the 9 conserved
    components (27 arrays), the dormant state outside the body included; the physical
    arrays stay the same.
"""
import argparse
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tomllib

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

CONSERVED = ["rho", "rho_u", "rho_v", "E", "sxx", "syy", "sxy", "eps_p", "T"]  # copper's
SCALARS = ["density_kg_m3", "pressure_Pa", "deviator_rr_Pa", "deviator_zz_Pa", "deviator_rz_Pa",
           "deviator_hoop_Pa", "von_mises_Pa", "plastic_strain", "temperature_K"]
VECTORS = {"velocity_m_s": 3, "stress_Pa": 9}
RATE_BOUND = 1e5  # 1/s

failures = []


def need(ok, msg):
    if not ok:
        failures.append(msg)
    return ok


def metres(text):
    value, unit = str(text).split()
    return float(value) * {"mm": 1e-3, "m": 1.0}[unit]


def read(path):
    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput()
    pd, fd = d.GetPointData(), d.GetFieldData()
    point = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    field = {fd.GetArrayName(i): vtk_to_numpy(fd.GetArray(i)) for i in range(fd.GetNumberOfArrays())}
    nx, ny, _ = d.GetDimensions()
    x0, y0, _ = d.GetOrigin()
    hx, hy, _ = d.GetSpacing()
    r_node = np.tile(x0 + hx * np.arange(nx), ny)
    z_node = np.repeat(y0 + hy * np.arange(ny), nx)
    return point, field, r_node, z_node


def check_file(path, first, scene, table):
    name = os.path.basename(path)
    point, field, r, z = read(path)
    expected = {"cu." + q for q in SCALARS} | {"cu." + q for q in VECTORS} | {"material"}
    need(set(point) == expected, "%s: point arrays %s, expected %s" % (name, sorted(point), sorted(expected)))
    need(set(field) == {"TIME", "CYCLE", "material_index.cu"} and field["material_index.cu"].tolist() == [0],
         "%s: field data %s" % (name, field))
    if failures:
        return None
    own = point["material"] == 0
    need(set(np.unique(point["material"])) <= {-1, 0}, "%s: material takes %s" % (name, np.unique(point["material"])))
    for q in expected - {"material"}:
        a = point[q]
        need(np.isfinite(a[own]).all(), "%s: %s is not finite everywhere inside the body" % (name, q))
        need(np.isnan(a[~own]).all(), "%s: %s is not NaN everywhere outside the body" % (name, q))
    g = {k: v[own] for k, v in point.items()}
    rr, zz, rz, hoop = (g["cu.deviator_%s_Pa" % k] for k in ("rr", "zz", "rz", "hoop"))
    p = g["cu.pressure_Pa"]
    need(np.array_equal(hoop, -(rr + zz)), "%s: the hoop deviator is not -(rr + zz)" % name)
    sigma = g["cu.stress_Pa"].reshape(-1, 3, 3)
    zero = np.zeros_like(p)
    want = np.stack([rr - p, rz, zero, rz, zz - p, zero, zero, zero, hoop - p], axis=1).reshape(-1, 3, 3)
    need(np.allclose(sigma, want, rtol=1e-15, atol=0), "%s: stress_Pa is not the deviator minus p I" % name)
    vm = np.sqrt(1.5 * (rr**2 + zz**2 + hoop**2 + 2 * rz**2))
    need(np.allclose(g["cu.von_mises_Pa"], vm, rtol=1e-14, atol=0), "%s: von_mises_Pa is not sqrt(3/2 s:s)" % name)

    jc = table["ofhc_copper"]["strength"]
    ts = np.clip((g["cu.temperature_K"] - jc["reference_temperature"])
                 / (table["ofhc_copper"]["melt_temperature"] - jc["reference_temperature"]), 0.0, 1.0)
    static = (jc["A"] + jc["B"] * g["cu.plastic_strain"] ** jc["n"]) * (1.0 - ts ** jc["m"])
    ratio = g["cu.von_mises_Pa"] / static
    bound = 1.0 + jc["c"] * math.log(RATE_BOUND / jc["reference_rate"])
    need(ratio.max() <= bound, "%s: von Mises %.4g of the static flow stress, above %.4g (strain rate %.0e /s)"
         % (name, ratio.max(), bound, RATE_BOUND))

    if first:
        body = scene["body"][0]
        radius, length = metres(body["radius"]), metres(body["length"])
        inside = (r < radius) & (z < length)
        need(np.array_equal(own, inside), "%s: cu's nodes are not those inside the cylinder (%d against %d)"
             % (name, own.sum(), inside.sum()))
        rho0 = table[scene["materials"]["cu"]["use"]]["density"]
        v = [float(str(c).split()[0]) for c in body["velocity"]]  # m/s
        vel = g["cu.velocity_m_s"].reshape(-1, 3)
        need((g["cu.density_kg_m3"] == rho0).all(), "%s: density is not %g" % (name, rho0))
        need((vel == [v[0], v[1], 0.0]).all(), "%s: velocity is not the body's %s" % (name, v))
        need((g["cu.temperature_K"] == body["temperature"]).all(), "%s: temperature is not the body's" % name)
        for q in ("pressure_Pa", "von_mises_Pa", "plastic_strain", "deviator_rr_Pa", "deviator_rz_Pa"):
            need((g["cu." + q] == 0).all(), "%s: %s is not zero at rest" % (name, q))
    return ratio.max(), own.sum(), float(field["TIME"][0])


def check_raw(bin_dir, run, work, post):
    out = os.path.join(work, "raw")
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.run([os.path.join(bin_dir, "crater-post"), run, "-o", out, "--case", "taylor", "--raw",
                        "-q", "--no-plot"], stderr=subprocess.PIPE, text=True)
    if not need(p.returncode == 0, "crater-post --raw exited %d: %s" % (p.returncode, p.stderr)):
        return
    last = sorted(glob.glob(os.path.join(out, "paraview", "*.vti")))[-1]
    raw_point, _, _, _ = read(last)
    plain, _, _, _ = read(os.path.join(post, "paraview", os.path.basename(last)))
    raw = {k for k in raw_point if k.startswith("materials.")}
    expected = {"materials.cu.%s%s" % (c, d) for c in CONSERVED for d in ("", "_x", "_y")}
    need(raw == expected, "--raw: arrays %s, expected %s" % (sorted(raw), sorted(expected)))
    need(set(raw_point) - raw == set(plain), "--raw: the physical arrays changed")
    for k in plain:
        need(np.array_equal(raw_point[k], plain[k], equal_nan=True), "--raw: %s differs from the plain file's" % k)
    if raw == expected:
        own = plain["material"] == 0
        rho = raw_point["materials.cu.rho"]
        need(np.isfinite(rho[~own]).all(), "--raw: the stored density is not finite outside the body")
        need(np.array_equal(rho[own], plain["cu.density_kg_m3"][own]), "--raw: rho differs from density_kg_m3")
    print("--raw: %d CE/SE arrays added (%s), the dormant state outside the body included"
          % (len(raw), ", ".join(CONSERVED)))


def main():
    ap = argparse.ArgumentParser()
    for k in ("--bin", "--scene", "--materials", "--run", "--post", "--work"):
        ap.add_argument(k, required=True)
    o = ap.parse_args()
    scene = tomllib.loads(open(o.scene).read())
    table = tomllib.loads(open(o.materials).read())
    files = sorted(glob.glob(os.path.join(o.post, "paraview", "*.vti")), key=lambda f: int(re.findall(r"\d+", f)[-1]))
    if not need(len(files) >= 3, "only %d .vti files in %s" % (len(files), o.post)):
        files = []
    peak = 0.0
    for k, f in enumerate(files):
        res = check_file(f, k == 0, scene, table)
        if res is None:
            break
        peak = max(peak, res[0])
        print("%s: t = %.3g s, %d nodes of cu, von Mises up to %.4f of the static flow stress"
              % (os.path.basename(f), res[2], res[1], res[0]))
    need(peak > 1.0, "von Mises never above the static flow stress: no plastic flow shows (peak %.4f)" % peak)
    check_raw(o.bin, o.run, o.work, o.post)
    for f in failures:
        print("FAILED: " + f)
    if not failures:
        print("ParaView files OK: %d .vti, peak von Mises %.4f of the static flow stress" % (len(files), peak))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
