#include "solve/interfaces/crack_loops.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/levelset.hpp"

namespace crater {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct P {
  double x, y;
};
struct Box {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  void add(P p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  bool contains(P p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

P at(const Front& f, std::size_t k) { return {f.x[k % f.size()], f.y[k % f.size()]}; }

// Distance between two boxes (0 when they overlap).
double box_gap(const Box& a, const Box& b) {
  const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1});
  const double dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return std::hypot(dx, dy);
}

Box front_box(const Front& f) {
  Box b;
  for (std::size_t k = 0; k < f.size(); ++k) b.add(at(f, k));
  return b;
}

// Boxes of the links k -> k+1 of a closed loop.
std::vector<Box> link_boxes(const Front& f) {
  std::vector<Box> boxes(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) boxes[k].add(at(f, k)), boxes[k].add(at(f, k + 1));
  return boxes;
}

double orient(P a, P b, P c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool on_segment(P a, P b, P c) {  // c, collinear with a-b, lies within its box
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

// The closed segments p1-p2 and q1-q2 have a point in common.
bool segments_meet(P p1, P p2, P q1, P q2) {
  const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
  const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && on_segment(q1, q2, p1)) || (d2 == 0 && on_segment(q1, q2, p2)) ||
         (d3 == 0 && on_segment(p1, p2, q1)) || (d4 == 0 && on_segment(p1, p2, q2));
}

double point_segment_dist(P p, P a, P b) {
  const double ex = b.x - a.x, ey = b.y - a.y, ee = ex * ex + ey * ey;
  double s = ee > 0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / ee : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(p.x - a.x - s * ex, p.y - a.y - s * ey);
}

double segment_dist(P p1, P p2, P q1, P q2) {
  if (segments_meet(p1, p2, q1, q2)) return 0.0;
  return std::min({point_segment_dist(p1, q1, q2), point_segment_dist(p2, q1, q2),
                   point_segment_dist(q1, p1, p2), point_segment_dist(q2, p1, p2)});
}

// inside[k]: marker k of f lies inside loop g (g's box filters first).
std::vector<char> markers_inside(const Front& f, const Front& g, const Box& gbox) {
  std::vector<char> in(f.size(), 0);
  for (std::size_t k = 0; k < f.size(); ++k)
    in[k] = gbox.contains(at(f, k)) && point_inside(g, f.x[k], f.y[k]);
  return in;
}

// cut[k]: the link k -> k+1 of f meets a link of g.
std::vector<char> links_cut(const Front& f, const Front& g) {
  const std::vector<Box> fb = link_boxes(f), gb = link_boxes(g);
  const Box gbox = front_box(g);
  std::vector<char> cut(f.size(), 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (box_gap(fb[i], gbox) > 0) continue;
    for (std::size_t j = 0; j < g.size() && !cut[i]; ++j)
      cut[i] = box_gap(fb[i], gb[j]) == 0 && segments_meet(at(f, i), at(f, i + 1), at(g, j), at(g, j + 1));
  }
  return cut;
}

// A run of markers start, start+1, ... (cyclic) of loop `loop` (0: a, 1: b).
struct Arc {
  int loop;
  std::size_t start, len;
};

// The maximal runs of markers of f outside the other loop, broken where a marker lies
// inside it or a link meets it (a link whose ends are both outside but that the other
// loop pokes through is a break too: the outline detours along the other loop there).
void outside_arcs(int loop, const std::vector<char>& in, const std::vector<char>& cut,
                  std::vector<Arc>& arcs) {
  const std::size_t n = in.size();
  const auto prev = [n](std::size_t k) { return (k + n - 1) % n; };
  bool any_start = false;
  for (std::size_t s = 0; s < n; ++s) {
    if (in[s] || !(in[prev(s)] || cut[prev(s)])) continue;
    any_start = true;
    std::size_t len = 1;
    while (len < n && !cut[(s + len - 1) % n] && !in[(s + len) % n]) ++len;
    arcs.push_back({loop, s, len});
  }
  // No break at all: the whole loop is one arc.
  if (!any_start && std::find(in.begin(), in.end(), 1) == in.end()) arcs.push_back({loop, 0, n});
}

// out's attribute k is b's attribute map[k]; throws unless a and b carry the same names.
std::vector<std::size_t> attribute_map(const Front& a, const Front& b) {
  std::vector<std::size_t> map;
  bool same = a.attributes.size() == b.attributes.size();
  for (std::size_t k = 0; same && k < a.attributes.size(); ++k) {
    std::size_t j = 0;
    while (j < b.attributes.size() && b.attributes[j].first != a.attributes[k].first) ++j;
    same = j < b.attributes.size();
    map.push_back(j);
  }
  if (!same) {
    const auto names = [](const Front& f) {
      std::string s;
      for (const auto& at : f.attributes) s += (s.empty() ? "" : ",") + at.first;
      return "(" + s + ")";
    };
    throw RunError("merge of crack loops '" + a.name + "' " + names(a) + " and '" + b.name + "' " +
                   names(b) + ": their markers carry different attributes");
  }
  return map;
}

// The loop of the markers seq (0: of a, 1: of b; index) with a's name, body and flags.
Front assemble(const Front& a, const Front& b, const std::vector<std::pair<int, std::size_t>>& seq) {
  const std::vector<std::size_t> map = attribute_map(a, b);
  Front out;
  out.name = a.name, out.body = a.body, out.closed = a.closed;
  out.ends_on_axis = a.ends_on_axis, out.crack = a.crack;
  for (const auto& at : a.attributes) out.attributes.push_back({at.first, {}});
  for (const auto& [loop, k] : seq) {
    const Front& f = loop == 0 ? a : b;
    out.x.push_back(f.x[k]);
    out.y.push_back(f.y[k]);
    for (std::size_t q = 0; q < map.size(); ++q)
      out.attributes[q].second.push_back(f.attributes[loop == 0 ? q : map[q]].second[k]);
  }
  return out;
}

// The outline of the union of two overlapping loops from their outside arcs.
std::vector<std::pair<int, std::size_t>> union_outline(const Front& a, const Front& b,
                                                       const std::vector<Arc>& arcs) {
  const Front* f[2] = {&a, &b};
  const auto last = [&](const Arc& c) { return at(*f[c.loop], c.start + c.len - 1); };
  // Start from the arc holding the lowest (then leftmost) marker: on the outer outline.
  std::size_t first = 0;
  P low{kInf, kInf};
  for (std::size_t c = 0; c < arcs.size(); ++c)
    for (std::size_t k = 0; k < arcs[c].len; ++k) {
      const P p = at(*f[arcs[c].loop], arcs[c].start + k);
      if (p.y < low.y || (p.y == low.y && p.x < low.x)) low = p, first = c;
    }
  // At the end of each arc go on with the unused arc of the other loop whose first marker
  // is nearest, until the start arc comes round again. Arcs never reached bound holes
  // (material enclosed by both loops) and are dropped: the void is the union's inside.
  std::vector<char> used(arcs.size(), 0);
  std::vector<std::pair<int, std::size_t>> seq;
  std::size_t c = first;
  for (std::size_t step = 0; step < arcs.size(); ++step) {
    used[c] = 1;
    for (std::size_t k = 0; k < arcs[c].len; ++k)
      seq.push_back({arcs[c].loop, (arcs[c].start + k) % f[arcs[c].loop]->size()});
    const P end = last(arcs[c]);
    std::size_t next = arcs.size();
    double best = kInf;
    for (std::size_t d = 0; d < arcs.size(); ++d) {
      if (arcs[d].loop == arcs[c].loop || (used[d] && d != first)) continue;
      const P s = at(*f[arcs[d].loop], arcs[d].start);
      const double dist = std::hypot(s.x - end.x, s.y - end.y);
      if (dist < best) best = dist, next = d;
    }
    if (next == arcs.size() || next == first) break;
    c = next;
  }
  return seq;
}

// Links a and b at their closest markers (a_i, b_j): a_{i+1} ... a_i, b_j ... b_{j-1}.
std::vector<std::pair<int, std::size_t>> bridge(const Front& a, const Front& b) {
  const std::size_t n = a.size(), m = b.size();
  std::size_t i = 0, j = 0;
  double best = kInf;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < m; ++q) {
      const double d = std::hypot(a.x[p] - b.x[q], a.y[p] - b.y[q]);
      if (d < best) best = d, i = p, j = q;
    }
  // The bridges a_p -> b_q and b_{q-1} -> a_{p+1} must not cross, and the strip they
  // bound (a_p, b_q, b_{q-1}, a_{p+1}) must run counter-clockwise like the loops: of
  // the pairs next to (i, j) that do so, the one with the shortest bridges.
  std::size_t bi = i, bj = j;
  double shortest = kInf;
  for (std::size_t p : {i, i + n - 1})
    for (std::size_t q : {j, j + 1}) {
      const P a0 = at(a, p), a1 = at(a, p + 1), b0 = at(b, q), b1 = at(b, q + m - 1);
      const double strip = orient(a0, b0, b1) + orient(a0, b1, a1);
      if (segments_meet(a0, b0, b1, a1) || strip <= 0) continue;
      const double len = std::hypot(b0.x - a0.x, b0.y - a0.y) + std::hypot(a1.x - b1.x, a1.y - b1.y);
      if (len < shortest) shortest = len, bi = p % n, bj = q % m;
    }
  std::vector<std::pair<int, std::size_t>> seq;
  for (std::size_t k = 1; k <= n; ++k) seq.push_back({0, (bi + k) % n});
  for (std::size_t k = 0; k < m; ++k) seq.push_back({1, (bj + k) % m});
  return seq;
}

}  // namespace

Front crack_loop(const std::string& name, const std::string& body, double xc, double yc,
                 double radius, double spacing,
                 const std::vector<std::pair<std::string, double>>& attributes) {
  if (!(radius > 0) || !(spacing > 0))
    throw RunError("crack loop '" + name + "': radius " + std::to_string(radius) + " and spacing " +
                   std::to_string(spacing) + " must be positive");
  const int n = std::max(8, static_cast<int>(std::ceil(2 * kPi * radius / spacing)));
  Front f;
  f.name = name, f.body = body, f.closed = true, f.crack = true;
  for (int k = 0; k < n; ++k) {
    f.x.push_back(xc + radius * std::cos(2 * kPi * k / n));
    f.y.push_back(yc + radius * std::sin(2 * kPi * k / n));
  }
  for (const auto& [attr, value] : attributes) f.attributes.push_back({attr, std::vector<double>(n, value)});
  return f;
}

double loop_gap(const Front& a, const Front& b) {
  if (a.size() == 0 || b.size() == 0) return kInf;
  const std::vector<Box> ab = link_boxes(a), bb = link_boxes(b);
  const Box abox = front_box(a), bbox = front_box(b);
  double best = kInf;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (box_gap(ab[i], bbox) >= best) continue;
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (box_gap(ab[i], bb[j]) >= best) continue;
      best = std::min(best, segment_dist(at(a, i), at(a, i + 1), at(b, j), at(b, j + 1)));
      if (best == 0) return 0.0;
    }
  }
  // No link meets: one loop inside the other only if their boxes overlap.
  if (box_gap(abox, bbox) == 0 &&
      (point_inside(b, a.x[0], a.y[0]) || point_inside(a, b.x[0], b.y[0])))
    return 0.0;
  return best;
}

double point_gap(const Front& f, double x, double y) {
  double best = kInf;
  for (std::size_t k = 0; k < f.link_count(); ++k) best = std::min(best, point_segment_dist({x, y}, at(f, k), at(f, k + 1)));
  return best;
}

LoopMerge merge_loops(const Front& a, const Front& b, double merge_distance, Front& out) {
  attribute_map(a, b);  // the same attributes on both, whatever the outcome
  const std::vector<char> a_in = markers_inside(a, b, front_box(b));
  const std::vector<char> b_in = markers_inside(b, a, front_box(a));
  const std::size_t na = std::count(a_in.begin(), a_in.end(), 1);
  const std::size_t nb = std::count(b_in.begin(), b_in.end(), 1);
  std::vector<std::pair<int, std::size_t>> seq;
  LoopMerge how = LoopMerge::none;
  if (na == a.size() || nb == b.size()) {
    const int outer = na == a.size() ? 1 : 0;
    for (std::size_t k = 0; k < (outer ? b : a).size(); ++k) seq.push_back({outer, k});
    how = LoopMerge::swallowed;
  } else if (na > 0 || nb > 0) {
    std::vector<Arc> arcs;
    outside_arcs(0, a_in, links_cut(a, b), arcs);
    outside_arcs(1, b_in, links_cut(b, a), arcs);
    seq = union_outline(a, b, arcs);
    how = LoopMerge::joined;
    // The union is no smaller than the larger loop, less corner cuts far below the
    // smaller loop's area. Where the walk closes early it outlines a piece of them
    // instead (seen with a crack's long outline, folded by its faces' motion, and a new
    // loop: crack-2d at 20 cells/mm, a crack of 7798 markers and 0.316 mm^2 and a loop of
    // 1.6e-4 mm^2 gave a "union" of 23 markers and 8.3e-4 mm^2; the crack was gone and the
    // failed vertices it had covered nucleated again). Then the larger loop stands for
    // the union (what of the smaller lies outside it is lost).
    const double area_a = polygon_area(a), area_b = polygon_area(b), area_u = polygon_area(assemble(a, b, seq));
    // The outline of the union encloses the holes too (material enclosed by both loops),
    // so it exceeds the loops' summed area by at least the holes' area. A hole bigger than
    // a sliver (merge_distance^2) is a piece of material that the two loops cut loose: a
    // fragment, not void. The loops stay apart (the level set's union of the cracks keeps
    // the fragment inside them as material). Filled, it was void: crack-2d at 20 cells/mm
    // turned a 5.9-cell peninsula of its spall crack into void when a loop cut its neck,
    // its content went to the vertices beside that loop (density x 3.6 there) and the run
    // stopped on a non-physical state the next step.
    if (area_u > area_a + area_b + merge_distance * merge_distance) return LoopMerge::none;
    if (area_u < std::max(area_a, area_b) - std::min(std::fabs(area_a), std::fabs(area_b))) {
      const int larger = area_b > area_a ? 1 : 0;
      seq.clear();
      for (std::size_t k = 0; k < (larger ? b : a).size(); ++k) seq.push_back({larger, k});
      how = LoopMerge::swallowed;
    }
  } else {
    const double gap = loop_gap(a, b);
    if (gap == 0 || !(gap < merge_distance)) return LoopMerge::none;  // crossing: see header
    seq = bridge(a, b);
    how = LoopMerge::bridged;
  }
  out = assemble(a, b, seq);
  return how;
}

int merge_all(std::vector<Front>& cracks, double merge_distance) {
  std::vector<Box> boxes;
  for (const Front& f : cracks) boxes.push_back(front_box(f));
  int merges = 0;
  // Passes until one merges nothing: a bridge or a filled hole can bring a merged loop
  // within reach of a loop that an earlier pass found too far from both of its parts.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < cracks.size(); ++i)
      for (std::size_t j = i + 1; j < cracks.size();) {
        Front out;
        const double box_apart = box_gap(boxes[i], boxes[j]);  // a lower bound of loop_gap
        if ((box_apart > 0 && box_apart >= merge_distance) ||
            merge_loops(cracks[i], cracks[j], merge_distance, out) == LoopMerge::none) {
          ++j;
          continue;
        }
        cracks[i] = std::move(out);
        boxes[i] = front_box(cracks[i]);
        cracks.erase(cracks.begin() + j);
        boxes.erase(boxes.begin() + j);
        ++merges;
        merged = true;
        j = i + 1;  // the grown loop may now reach loops it was too far from
      }
  }
  return merges;
}

}  // namespace crater
