#pragma once
// A field the post-processor computes, at every interior node (first axis fastest), with
// its ParaView name; a vector or tensor stores its components per node, contiguous.
#include <string>
#include <vector>

namespace crater {

struct NamedValues {
  std::string name;
  std::vector<double> values;
  int components = 1;
};

}  // namespace crater
