#include "core/json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace crater {

Json& Json::operator[](const std::string& key) {
  if (kind_ == Kind::null) kind_ = Kind::object;
  for (auto& kv : o_)
    if (kv.first == key) return kv.second;
  o_.emplace_back(key, Json());
  return o_.back().second;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& kv : o_)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

Json& Json::push(Json v) {
  if (kind_ == Kind::null) kind_ = Kind::array;
  a_.push_back(std::move(v));
  return a_.back();
}

double Json::number() const {
  if (kind_ == Kind::number) return d_;
  if (kind_ == Kind::integer) return double(i_);
  return std::nan("");
}

static void escape_into(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void Json::dump_to(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent <= 0) return;
    out += '\n';
    out.append(std::size_t(indent * d), ' ');
  };
  switch (kind_) {
    case Kind::null: out += "null"; break;
    case Kind::boolean: out += b_ ? "true" : "false"; break;
    case Kind::integer: out += std::to_string(i_); break;
    case Kind::number: {
      if (!std::isfinite(d_)) { out += "null"; break; }  // JSON has no NaN/Inf
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", d_);
      out += buf;
      break;
    }
    case Kind::string: escape_into(out, s_); break;
    case Kind::array: {
      // Short arrays of scalars stay on one line.
      bool flat = a_.size() <= 16;
      for (const auto& v : a_)
        if (v.kind_ == Kind::array || v.kind_ == Kind::object) flat = false;
      out += '[';
      for (std::size_t k = 0; k < a_.size(); ++k) {
        if (k) out += flat ? ", " : ",";
        if (!flat) newline(depth + 1);
        a_[k].dump_to(out, indent, depth + 1);
      }
      if (!flat && !a_.empty()) newline(depth);
      out += ']';
      break;
    }
    case Kind::object: {
      out += '{';
      for (std::size_t k = 0; k < o_.size(); ++k) {
        if (k) out += ',';
        newline(depth + 1);
        escape_into(out, o_[k].first);
        out += indent > 0 ? ": " : ":";
        o_[k].second.dump_to(out, indent, depth + 1);
      }
      if (!o_.empty()) newline(depth);
      out += '}';
      break;
    }
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  out += '\n';
  return out;
}

void write_text_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  fs::path tmp = p.parent_path() / ("." + p.filename().string() + ".tmp");
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw RunError(path + ": cannot write (" + tmp.string() + " not writable)");
    f << text;
    f.flush();
    if (!f) throw RunError(path + ": write failed");
  }
  fs::rename(tmp, p);
}

Json level_cost(int nx, int ny, double h, long steps, double wall) {
  Json level = Json::object();
  level["cells"] = std::vector<int>{nx, ny};
  level["h"] = h;
  level["steps"] = steps;
  level["wall_s"] = wall;
  const double updates = double(nx) * ny * double(steps);
  level["cell_updates_per_s"] = wall > 0 ? updates / wall : 0.0;
  return level;
}

}  // namespace crater
