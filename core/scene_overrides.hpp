#pragma once
// Scene overrides from the command line: `crater-pre SCENE --set KEY=VALUE ...`.
// KEY is a dotted path into the scene's TOML (grid.cells, scene.end_time,
// materials.cu.use, materials.cu.eos.c0); bodies are addressed by name
// (body.projectile.velocity; an unnamed body by its default name body0, body1, ...);
// a last component KEY[i] replaces one element of an existing array (grid.upper[0]).
// VALUE is a TOML value, parsed as the value of a one-key document ([80, 208],
// '"40 us"', '[0, "-250 m/s"]', '{ friction = 0.2 }'); a bare word that is no TOML value
// is a string (materials.cu.use=al1100).
// An override replaces a key the file has or adds one it lacks (sections too); what is
// added is then checked by the scene parser like the file's own keys, and its errors name
// "--set KEY". grid.cells and grid.cell_size are alternatives: setting one drops the other.
// Overrides apply in order; a later one of the same key wins.
#include <string>
#include <vector>

namespace toml {
inline namespace v3 {
class table;
}  // namespace v3
}  // namespace toml

namespace crater {

struct SceneOverride {
  std::string key;    // as given: "body.projectile.velocity"
  std::string value;  // the TOML value text: "[0, \"-250 m/s\"]"
  std::string text() const { return key + "=" + value; }
};

// Splits "KEY=VALUE" (InputError naming the argument when it is malformed).
SceneOverride parse_override(const std::string& argument);

// The argument after "--set" at argv[k] (k advances past it), for the programs' option loops.
SceneOverride next_override(int argc, char** argv, int& k);

// Applies the overrides in order to a parsed scene. Every value node keeps "--set KEY" as
// its source, so that the scene parser's messages about it name the override.
// Throws InputError: a value that is not TOML, an unknown body, a path through a key that
// is not a table, an array index out of range.
void apply_overrides(toml::table& root, const std::vector<SceneOverride>& overrides);

// The overrides that take effect: the last of each key, in the order given.
std::vector<SceneOverride> effective_overrides(const std::vector<SceneOverride>& overrides);

// The scene text of what runs (stored in checkpoints): the overridden scene, written out
// by toml++ (numbers round-trip exactly), headed by comments naming the file and the
// overrides applied to it.
std::string overridden_scene_text(const toml::table& root, const std::string& path,
                                  const std::vector<SceneOverride>& overrides);

}  // namespace crater
