#include "core/scene_overrides.hpp"

#include <cctype>
#include <sstream>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/suggest.hpp"

namespace crater {

namespace {

// Keys of one section that exclude each other: setting one removes the other.
struct Alternatives {
  const char* section;
  const char* a;
  const char* b;
};
constexpr Alternatives kAlternatives[] = {{"grid", "cells", "cell_size"}};

[[noreturn]] void fail(const SceneOverride& o, const std::string& reason) {
  throw InputError("--set " + o.key + ": " + reason);
}

bool bare_key(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// One component of a key path: a name and, on the last one only, an optional [index].
struct Step {
  std::string name;
  long long index = -1;  // < 0: none
};

std::vector<Step> split_key(const SceneOverride& o) {
  std::vector<Step> steps;
  std::string::size_type start = 0;
  while (true) {
    auto dot = o.key.find('.', start);
    std::string part = o.key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    Step s;
    auto open = part.find('[');
    if (open != std::string::npos) {
      if (dot != std::string::npos) fail(o, "an index [i] is allowed on the last key only");
      std::string digits = part.substr(open + 1);
      if (digits.size() < 2 || digits.back() != ']') fail(o, "malformed index (expected KEY[i])");
      digits.pop_back();
      for (char c : digits)
        if (!std::isdigit(static_cast<unsigned char>(c))) fail(o, "malformed index (expected KEY[i], i >= 0)");
      if (digits.size() > 9) fail(o, "index " + digits + " is out of range");
      s.index = std::stoll(digits);
      part = part.substr(0, open);
    }
    if (!bare_key(part)) fail(o, "malformed key (expected names of letters, digits, '_' or '-' joined by '.')");
    s.name = part;
    steps.push_back(s);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return steps;
}

// The value as the only key of a one-key document; its nodes carry "--set KEY" as source.
// A bare word that is no TOML value (al1100, hydro) is taken as a string.
toml::table parse_value(const SceneOverride& o) {
  toml::table doc;
  try {
    doc = toml::parse("value = " + o.value + "\n", "--set " + o.key);
  } catch (const toml::parse_error& e) {
    if (bare_key(o.value)) return toml::parse("value = \"" + o.value + "\"\n", "--set " + o.key);
    bool unquoted_words = o.value.find('"') == std::string::npos && o.value.find('\'') == std::string::npos &&
                          o.value.find_first_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ") != std::string::npos;
    fail(o, "VALUE '" + o.value + "' is not a TOML value (" + std::string(e.description()) + ")" +
                (unquoted_words ? "; a string needs double quotes, e.g. '\"40 us\"'" : ""));
  }
  if (doc.size() != 1) fail(o, "VALUE '" + o.value + "' must be a single TOML value");
  return doc;
}

// An empty section the file lacks, with "--set KEY" as its source like the value's.
toml::table new_section(const SceneOverride& o) {
  toml::table doc = toml::parse("section = {}\n", "--set " + o.key);
  toml::table section = std::move(*doc.get_as<toml::table>("section"));
  section.is_inline(false);
  return section;
}

std::string body_name(const toml::table& body, std::size_t index) {
  if (const auto* n = body.get_as<std::string>("name")) return n->get();
  return "body" + std::to_string(index);  // the scene parser's default name
}

// [[body]] NAME: the body's table.
toml::table& find_body(toml::table& root, const SceneOverride& o, const std::string& name) {
  toml::array* bodies = root.get_as<toml::array>("body");
  if (!bodies || !bodies->is_array_of_tables()) fail(o, "the scene has no [[body]] to override");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < bodies->size(); ++k) {
    toml::table& b = *bodies->get(k)->as_table();
    names.push_back(body_name(b, k));
    if (names.back() == name) return b;
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  fail(o, "unknown body '" + name + "'" + did_you_mean(name, names) + "; the scene's bodies: " + list);
}

void apply_one(toml::table& root, const SceneOverride& o) {
  std::vector<Step> steps = split_key(o);
  toml::table doc = parse_value(o);
  toml::node& value = *doc.get("value");
  toml::table* t = &root;
  std::string where;  // the path walked so far, for messages
  std::size_t k = 0;
  if (steps[0].name == "body") {
    if (steps.size() < 3 || steps[0].index >= 0 || steps[1].index >= 0)
      fail(o, "a body's key is addressed as body.NAME.KEY");
    t = &find_body(root, o, steps[1].name);
    where = "body." + steps[1].name;
    k = 2;
  }
  for (; k + 1 < steps.size(); ++k) {
    const std::string& name = steps[k].name;
    where += (where.empty() ? "" : ".") + name;
    toml::node* n = t->get(name);
    if (!n) n = &t->insert(name, new_section(o)).first->second;
    if (!n->is_table()) fail(o, where + " is not a table");
    t = n->as_table();
  }
  const Step& last = steps.back();
  if (last.index >= 0) {
    toml::array* a = t->get_as<toml::array>(last.name);
    if (!a) fail(o, "an index needs an existing array " + last.name);
    if (std::size_t(last.index) >= a->size())
      fail(o, "index " + std::to_string(last.index) + " is past the end of " + last.name + " (" +
                  std::to_string(a->size()) + " elements)");
    a->replace(a->cbegin() + last.index, std::move(value));
    return;
  }
  t->insert_or_assign(last.name, std::move(value));
  for (const auto& alt : kAlternatives) {
    if (t != root.get_as<toml::table>(alt.section)) continue;
    if (last.name == alt.a) t->erase(alt.b);
    if (last.name == alt.b) t->erase(alt.a);
  }
}

}  // namespace

SceneOverride parse_override(const std::string& argument) {
  auto eq = argument.find('=');
  if (eq == std::string::npos)
    throw InputError("--set " + argument + ": expected KEY=VALUE (e.g. --set grid.cells=[80,208])");
  SceneOverride o{argument.substr(0, eq), argument.substr(eq + 1)};
  if (o.key.empty()) throw InputError("--set " + argument + ": expected KEY=VALUE, the KEY is empty");
  if (o.value.find_first_not_of(" \t") == std::string::npos)
    throw InputError("--set " + argument + ": expected KEY=VALUE, the VALUE is empty");
  return o;
}

SceneOverride next_override(int argc, char** argv, int& k) {
  if (k + 1 >= argc) throw InputError("--set needs KEY=VALUE (e.g. --set grid.cells=[80,208])");
  return parse_override(argv[++k]);
}

void apply_overrides(toml::table& root, const std::vector<SceneOverride>& overrides) {
  for (const auto& o : overrides) apply_one(root, o);
}

std::vector<SceneOverride> effective_overrides(const std::vector<SceneOverride>& overrides) {
  std::vector<SceneOverride> out;
  for (std::size_t k = 0; k < overrides.size(); ++k) {
    bool later = false;
    for (std::size_t j = k + 1; j < overrides.size(); ++j) later = later || overrides[j].key == overrides[k].key;
    if (!later) out.push_back(overrides[k]);
  }
  return out;
}

std::string overridden_scene_text(const toml::table& root, const std::string& path,
                                  const std::vector<SceneOverride>& overrides) {
  std::ostringstream os;
  auto one_line = [](std::string s) {  // a comment ends at the line's end
    for (char& c : s)
      if (c == '\n' || c == '\r') c = ' ';
    return s;
  };
  os << "# " << one_line(path) << " with overrides:\n";
  for (const auto& o : overrides) os << "#   --set " << one_line(o.text()) << "\n";
  os << toml::toml_formatter(root) << "\n";
  return os.str();
}

}  // namespace crater
