#pragma once
/// @file
/// Study files (YAML, docs/design-studies.md): validated like design files; every error is one
/// line "FILE:LINE:COLUMN: key 'a.b': expected ..., got ..." (io::DesignFileError).

#include <string>
#include <vector>

#include "msa/study/study.hpp"

namespace msa::study {

/// Reads and validates a study file (paths in it are relative to its folder). Warnings of the
/// base designs are appended to `warnings`.
Study load_study(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// The same from text; `source` names it in messages, `folder` resolves its relative paths.
Study parse_study(const std::string& text, const std::string& source, const std::string& folder,
                  std::vector<std::string>* warnings = nullptr);

/// The study as one self-contained study file (the base design and the poses inline, every
/// choice's alternative as written): what Python sends to Dask workers, which may not see the
/// files. parse_study of it gives the same study.
std::string study_to_yaml(const Study& study);

}  // namespace msa::study
