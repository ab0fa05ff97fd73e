#pragma once
// Crack growth by marker loops (Wu et al. 2014, section 3.3), the geometry alone: a grid
// point that fails gets a small closed loop of markers around it; loops that come close
// merge into one by surgery on their marker lists (not through a level set), so the crack
// grows as more points fail. A crack loop is a closed counter-clockwise Front with
// crack = true whose inside (crossing parity) is the void. Its markers may have x < 0: a
// crack meeting the axis continues into its mirror image, so nothing here assumes x >= 0.
#include <string>
#include <utility>
#include <vector>

#include "core/front.hpp"

namespace crater {

// A regular counter-clockwise polygon of n = max(8, ceil(2 pi radius / spacing)) markers
// on the circle of `radius` around (xc, yc), the first at angle 0; closed, crack = true.
// Every marker gets each of `attributes` (name, value), e.g. {"nucleation_time", t}.
// Throws RunError unless radius and spacing are positive.
Front crack_loop(const std::string& name, const std::string& body, double xc, double yc,
                 double radius, double spacing,
                 const std::vector<std::pair<std::string, double>>& attributes = {});

// Minimum distance between the links of two closed loops (segment to segment); 0 when
// they cross or one lies inside the other. Links whose bounding box is no nearer than
// the best distance so far are skipped, so far loops cost O(links), not O(links^2).
double loop_gap(const Front& a, const Front& b);

// Distance from (x, y) to the nearest link of a loop (infinite for a loop without links).
double point_gap(const Front& f, double x, double y);

enum class LoopMerge { none, swallowed, joined, bridged };

// Merges loop b into loop a by surgery on their marker lists; `out` gets a's name, body
// and flags, and every kept marker keeps its attribute values (a's attribute order).
//   joined:    some markers of one loop lie inside the other: the markers inside the
//              other loop are deleted and the remaining arcs are linked into the outline
//              of the union (holes enclosed by both loops, slivers of material up to
//              merge_distance^2 in all, are dropped: they become void);
//   swallowed: every marker of one loop lies inside the other: out is the outer loop;
//              also where the joined outline would enclose less than the larger loop
//              less the smaller's area (a walk that closed early): out is the larger loop;
//   bridged:   disjoint, loop_gap < merge_distance: both loops linked by two side-by-side
//              links at their closest marker pair (a thin strip of void is added);
//   none:      otherwise, out untouched. Also when the union would enclose holes of more
//              than merge_distance^2 (a fragment of material that the loops cut loose: it
//              stays material between the two loops). Also when the loops cross with no marker of
//              either inside the other (links longer than the overlap: not a case marker
//              spacings well below the loop radius produce); the level set union of the
//              cracks still holds both.
// Throws RunError naming both loops when their attribute names differ.
LoopMerge merge_loops(const Front& a, const Front& b, double merge_distance, Front& out);

// Merges pairs among `cracks` until no two loops lie within merge_distance of each other,
// but those whose union would enclose a fragment (see merge_loops; bounding boxes filter
// the pairs first); returns the number of merges. A merged loop
// takes the place and name of the earlier of the two, the later one is erased, the order
// of the others is kept; the result depends on the input alone (bit for bit).
int merge_all(std::vector<Front>& cracks, double merge_distance);

}  // namespace crater
