#pragma once
/// @file
/// Internal: the pieces of the file schemas that several schemas share (design files of every
/// robot, mechanism files): sections, materials, and the load of one YAML document.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "msa/elements/beam_theory.hpp"
#include "msa/material.hpp"
#include "msa/section.hpp"
#include "yaml_reader.hpp"

namespace msa::io::detail {

/// A `section:` mapping (shape rectangle, circle, tube or custom; docs/design-file.md). A
/// rectangle's sides are named by the schema: radial and normal for arcs (the spherical robot,
/// mechanism files), width (in the plane) and height for the planar robot, and so are the
/// custom section's second moments.
struct SectionKeys {
  const char* radial = "radial";
  const char* normal = "normal";
  const char* inertia_radial = "I_radial";
  const char* inertia_normal = "I_normal";
};
/// The planar robot's names: width (in the plane) and height (out of it), I_out_of_plane and
/// I_in_plane.
inline constexpr SectionKeys kPlanarSectionKeys{"width", "height", "I_out_of_plane", "I_in_plane"};
Section read_section(const Reader& reader, const YAML::Node& node, const std::string& key,
                     const SectionKeys& keys = SectionKeys());

/// A `material:` preset name or mapping {E, nu, density}.
Material read_material(const Reader& reader, const YAML::Node& node, const std::string& key);

/// One of a fixed set of words, e.g. `actuation: base | middle`: the value of the word given, or a
/// located error "expected A, B or C, got 'x'".
template <class Value>
Value read_choice(const Reader& reader, const YAML::Node& node, const std::string& key,
                  const std::vector<std::pair<std::string, Value>>& choices) {
  std::string expected;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    expected += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
  }
  const std::string value = reader.text(node, key, expected);
  for (const auto& [word, result] : choices) {
    if (value == word) {
      return result;
    }
  }
  reader.fail(node.Mark(), key, "expected " + expected + ", got " + sys::quoted(value));
}

/// `mode: +-+`, a design's working mode (the default of the commands' --mode; every robot's design
/// file): `parse` turns the text into the robot's mode and throws InvalidInput("mode", ...) when it
/// is not one, reported at the key.
template <class Parse>
auto read_working_mode(const Reader& reader, const YAML::Node& node, Parse&& parse) {
  const std::string text = reader.text(node, "mode", "a working mode such as +-+");
  return reader.located(node, "mode", [&] { return parse(text); });
}

/// `beam_theory: euler-bernoulli | timoshenko`.
BeamTheory read_beam_theory(const Reader& reader, const YAML::Node& node, const std::string& key);

/// Runs whole-document checks (`check` throws InvalidInput naming a dotted key path, e.g.
/// "proximal.shear_factor"): the error is reported at that key when the file has it, or as deep
/// as the file goes.
void located_document_check(const Reader& reader, const YAML::Node& root,
                            const std::function<void()>& check);

/// The node at a dotted key path ("proximal.section.radial"), as deep as the file has it, and
/// whether the whole path was found.
std::pair<YAML::Node, bool> locate(const YAML::Node& root, const std::string& path);

/// Parses `text` as one YAML document and runs `read` on its root; a YAML syntax error or a
/// yaml-cpp error while reading becomes the one-line located DesignFileError ("malformed YAML:",
/// "malformed WHAT:").
template <class Result>
Result read_document(const std::string& text, const std::string& source, const std::string& what,
                     const std::function<Result(const Reader&, const YAML::Node&)>& read) {
  const Reader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    reader.fail(error.mark, "", "malformed YAML: " + error.msg);
  }
  try {
    return read(reader, root);
  } catch (const YAML::Exception& error) {
    reader.fail(error.mark, "", "malformed " + what + ": " + error.msg);
  }
}

}  // namespace msa::io::detail
