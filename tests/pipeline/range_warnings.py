#!/usr/bin/python3
"""crater-pre (and --check) warn of values beyond the material models' range and go on:
one line on stderr per value ("crater-pre: warning: <scene>: body '<name>' (material <m>):
<what> <value> ... <range> (<where>)"), exit 0, the checkpoint written; an in-range scene
gets none. Cases on the copper-on-aluminium scene of tests/bad_input:
  copper projectile at 5000 K          above ofhc_copper's melt temperature, 1356 K
  copper projectile at 200 K           below its Johnson-Cook reference temperature, 293 K
  copper projectile at 1e7 m/s         beyond its EOS's calibration, c0 = 3940 m/s
  aluminium target moving at 6 km/s    beyond al1100's c0 = 5386 m/s
  range_warnings.py CRATER_PRE SCENE WORK_DIR"""
import os
import subprocess
import sys

pre, scene, work = sys.argv[1:4]
failures = []


def run(sets, check):
    out = os.path.join(work, "run")
    args = [pre, scene, "-q", "--force", "-o", out] + (["--check"] if check else [])
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    return p, os.path.exists(os.path.join(out, "0000.h5"))


def case(label, sets, expect):
    """expect: for each warning, the pieces its line must hold; [] for none."""
    for check in (True, False):
        how = "--check" if check else "write"
        p, wrote = run(sets, check)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        warn = [l for l in lines if l.startswith("crater-pre: warning: ")]
        if p.returncode != 0:
            failures.append("%s (%s): exit %d, expected 0: %s" % (label, how, p.returncode, p.stderr.strip()))
        if len(warn) != len(lines):
            failures.append("%s (%s): stderr lines other than warnings: %s" % (label, how, lines))
        if len(warn) != len(expect):
            failures.append("%s (%s): %d warnings, expected %d: %s" % (label, how, len(warn), len(expect), warn))
        for line, pieces in zip(warn, expect):
            for piece in [scene] + pieces:
                if piece not in line:
                    failures.append("%s (%s): '%s' missing from: %s" % (label, how, piece, line))
        if not check and not wrote:
            failures.append("%s: no checkpoint written" % label)
        print("%-26s %-7s exit %d, %d warning(s)%s" % (label, how, p.returncode, len(warn),
                                                       "".join("\n    " + w for w in warn) if check else ""))


os.makedirs(work, exist_ok=True)
case("in range", [], [])
case("copper at 5000 K", ["body.projectile.temperature=5000.0"],
     [["body 'projectile'", "material cu", "temperature 5000 K", "melt temperature 1356 K",
       "materials.cu.melt_temperature"]])
case("copper at 200 K", ["body.projectile.temperature=200.0"],
     [["body 'projectile'", "temperature 200 K", "reference temperature 293 K",
       "materials.cu.strength.reference_temperature"]])
case("copper at 1e7 m/s", ['body.projectile.velocity=[0, "-1e7 m/s"]'],
     [["body 'projectile'", "speed 1e+07 m/s", "up to 3940 m/s", "materials.cu.eos.c0"]])
case("both out of range", ['body.target.velocity=[0, "6 km/s"]', "body.projectile.temperature=5000.0"],
     [["body 'target'", "material al", "speed 6000 m/s", "up to 5386 m/s", "materials.al.eos.c0"],
      ["body 'projectile'", "temperature 5000 K"]])
# Just inside: at the bounds themselves no warning.
case("at the bounds", ['body.projectile.velocity=[0, "-3940 m/s"]', "body.projectile.temperature=1356.0"], [])
if failures:
    sys.exit("FAILED:\n  " + "\n  ".join(failures))
print("range warnings: all cases as expected")
