// Bindings, design studies (docs/design-studies.md): Study, sweep_csv, optimize.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/errors.hpp"
#include "msa/parallel/design.hpp"
#include "msa/planar/design.hpp"
#include "msa/spm/design.hpp"
#include "msa/study/report.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"

namespace msa::python {
namespace {

// The ranges of the study file's optimize.seed and of optimize --evaluations (one definition:
// include/msa/study/study.hpp).
constexpr auto kMaxSeed = static_cast<std::int64_t>(study::kMaxSeed);
constexpr auto kMinEvaluations = static_cast<std::int64_t>(study::kMinEvaluations);
constexpr auto kMaxEvaluations = static_cast<std::int64_t>(study::kMaxEvaluations);

// A study's design as Python sees it: a Design, a PlanarDesign, or for a `robot: parallel` one
// the ParallelDesign it reads as (the study's values in).
py::object design_object(const study::RobotDesign& design) {
  if (const auto* parallel_design = std::get_if<study::ParallelStudyDesign>(&design)) {
    return py::cast(*parallel_design->design);
  }
  if (const auto* planar_design = std::get_if<planar::Design>(&design)) {
    return py::cast(*planar_design);
  }
  return py::cast(std::get<spm::Design>(design));
}

}  // namespace

// Design studies: Study, sweep_csv, optimize.
void expose_studies(py::module_& m) {
  // Design studies (docs/design-studies.md). A Study pickles as its self-contained text, so
  // that Dask can send it to workers that do not see the study's files.
  py::class_<study::Study>(m, "Study", "A validated design study (docs/design-studies.md).")
      .def_static(
          "from_yaml",
          [](const py::object& path) { return study::load_study(path_arg("path", path)); },
          py::arg("path"),
          "Reads and validates a study file; its paths are relative to its folder.")
      .def_static(
          "from_text",
          [](const py::object& text, const py::object& source, const py::object& folder) {
            return study::parse_study(text_arg("text", text), text_arg("source", source),
                                      path_arg("folder", folder));
          },
          py::arg("text"), py::arg("source") = "<text>", py::arg("folder") = ".",
          "Parses study text (YAML or JSON); relative paths from `folder`.")
      .def("to_yaml", &study::study_to_yaml,
           "The study as one self-contained study file (design and poses inline).")
      .def_property_readonly("name", [](const study::Study& s) { return s.name; })
      .def_property_readonly("sweep_size", &study::sweep_size,
                             "The number of designs of the study's sweep.")
      .def_property_readonly("columns", &study::record_columns, "The columns of designs.csv.")
      .def_property_readonly(
          "variables",
          [](const study::Study& s) {
            py::list out;
            for (const study::Variable& v : s.variables) {
              out.append(py::make_tuple(v.key->key, v.lower, v.upper));
            }
            return out;
          },
          "[(key, lower, upper)] in the design file's units (deg for angles, SI otherwise).")
      .def_property_readonly(
          "objectives",
          [](const study::Study& s) {
            py::list out;
            for (const study::Objective& o : s.objectives) {
              out.append(py::make_tuple(o.measure.name(), o.maximize ? "maximize" : "minimize",
                                        o.measure.unit()));
            }
            return out;
          })
      .def_property_readonly(
          "bases",
          [](const study::Study& s) {
            py::list out;
            for (const study::RobotDesign& base : s.bases) {
              out.append(design_object(base));
            }
            return out;
          },
          "The base design of each combination of the choices.")
      .def(py::pickle([](const study::Study& s) { return study::study_to_yaml(s); },
                      [](const std::string& text) {
                        return study::parse_study(text, "<pickled study>", ".");
                      }));
  m.def(
      "sweep_csv",
      [](const py::object& study_arg, const py::object& first_arg, const py::object& last_arg,
         const py::object& threads_arg_, const py::object& header_arg) {
        const study::Study& s = instance_arg<study::Study>("study", study_arg, "a Study");
        const auto size = static_cast<std::int64_t>(study::sweep_size(s));
        const auto first = static_cast<std::size_t>(whole_arg("first", first_arg, 0, size));
        const auto last = static_cast<std::size_t>(whole_arg("last", last_arg, 0, size));
        const int threads = threads_arg(threads_arg_);
        const bool header = flag_arg("header", header_arg);
        std::vector<study::DesignRecord> records;
        {
          py::gil_scoped_release release;
          records = study::sweep(s, first, last, threads);
        }
        return study::records_csv(s, records, header);
      },
      py::arg("study"), py::arg("first"), py::arg("last"), py::arg("threads") = 0,
      py::arg("header") = true,
      "Sweep designs [first, last) as the rows of designs.csv (text), without the GIL.");
  m.def(
      "optimize",
      [](const py::object& study_arg, const py::object& threads_arg_, const py::object& seed,
         const py::object& evaluations) {
        // A copy: the seed and the budget given here do not change the caller's study.
        study::Study s = instance_arg<study::Study>("study", study_arg, "a Study");
        const int threads = threads_arg(threads_arg_);
        if (!seed.is_none()) {  // the study file's range (optimize.seed)
          s.optimize.seed = static_cast<std::uint64_t>(whole_arg("seed", seed, 0, kMaxSeed));
        }
        if (!evaluations.is_none()) {  // optimize --evaluations' range
          s.optimize.evaluations = static_cast<std::size_t>(
              whole_arg("evaluations", evaluations, kMinEvaluations, kMaxEvaluations));
        }
        if (s.objectives.empty()) {
          throw InvalidInput("objectives", "at least one objective", "none");
        }
        study::OptimizeResult result;
        {
          py::gil_scoped_release release;
          result = study::optimize(s, threads);
        }
        nlohmann::json report = study::study_json(s, "python: msa_stiffness.optimize");
        const nlohmann::json best = study::record_json(s, result.best);
        for (const char* key : {"variables", "choices", "mode", "objectives", "constraints",
                                "reachable", "worst_pose", "worst_pose_zyx_deg"}) {
          if (best.contains(key)) {  // worst_pose_zyx_deg: the spherical robot's only
            report[key] = best[key];
          }
        }
        report["feasible"] = result.feasible;
        report["evaluations"] = result.evaluations;
        report["method"] = result.method;
        report["seed"] = s.optimize.seed;
        report.update(study::history_json(s, result));
        py::dict out;
        out["report"] = report.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        out["best_design"] = result.feasible ? design_object(result.best_design) : py::none();
        out["evaluations"] = study::records_csv(s, result.all, true);
        out["pareto"] = study::records_csv(s, result.pareto, true);
        return out;
      },
      py::arg("study"), py::arg("threads") = 0, py::arg("seed") = py::none(),
      py::arg("evaluations") = py::none(),
      "The study's optimum (one objective) or Pareto front (several), without the GIL.");
}

}  // namespace msa::python
