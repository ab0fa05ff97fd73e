#pragma once
// Marker fronts: linked marker particles that bound a body (closed polylines) or trace a
// crack while it grows (open polylines). Links follow array order: marker k is linked to
// k+1, and, for a closed front, the last to the first.
// Orientation: a closed front runs counter-clockwise around its body, so the outward
// normal of the link k -> k+1 is (dy, -dx)/|d|. A body that touches the symmetry axis of
// an axisymmetric scene has an open front whose two ends lie on the axis (no markers on
// the axis itself); its inside is closed by the mirror image across the axis.
#include <string>
#include <utility>
#include <vector>

namespace crater {

struct Front {
  std::string name;             // unique front name (checkpoint group /fronts/<name>)
  std::string body;             // the body it bounds
  bool closed = true;           // closed polyline
  bool ends_on_axis = false;    // open front closed by its mirror image across r = 0
  // A crack of its body (solve/multimaterial/cracks.hpp): a closed counter-clockwise loop
  // whose inside is a traction-free void cut out of the body (the body's region is the
  // inside of its other fronts less the inside of its cracks). Its markers may lie in the
  // ghost layer beyond a mirror side (the axis, a wall): a crack meeting the axis continues
  // into its mirror image there.
  bool crack = false;
  std::vector<double> x, y;     // marker coordinates (m), in link order
  // Per-marker attributes (same length as x), e.g. "label", "damage".
  std::vector<std::pair<std::string, std::vector<double>>> attributes;

  std::size_t size() const { return x.size(); }
  std::size_t link_count() const {
    return closed ? x.size() : (x.empty() ? 0 : x.size() - 1);
  }
};

}  // namespace crater
