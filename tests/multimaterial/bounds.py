"""Checks shared by the coarse-level case scripts (check_spall.py, check_plugging.py): figures
inside measured bounds, conservation errors under limits. Each appends what fails to a list."""

# What each conservation figure is, for the messages.
WHAT = {
    "mass_pct": "mass error",
    "mass_pct_max_abs": "mass error along the way",
    "energy_pct": "energy error",
    "energy_pct_max_abs": "energy error along the way",
    "momentum_z_pct": "axial momentum error",
    "momentum_z_pct_max_abs": "axial momentum error along the way",
}


def check_bounds(m, bounds, fails):
    """Each figure m[k] must be a number in bounds[k] = (lo, hi)."""
    for k, (lo, hi) in bounds.items():
        v = m.get(k)
        if not isinstance(v, (int, float)) or not (lo <= v <= hi):
            fails.append("%s = %s outside [%.3f, %.3f]" % (k, v, lo, hi))


def check_conservation(c, limits, fails):
    """Each conservation figure c[k] (per cent) must not exceed limits[k] in size."""
    for k, limit in limits.items():
        v = c.get(k)
        if not isinstance(v, (int, float)) or not abs(v) <= limit:
            fails.append("%s %s %% above %g %%" % (WHAT.get(k, k), "%.3g" % v if isinstance(v, (int, float)) else v,
                                                     limit))
