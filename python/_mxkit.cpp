// The compiled half of the Python module `mxkit` (docs/python.md): each function calls one function of the
// C++ facade (mxkit/mxkit.h, every capability header) and hands back plain Python values — dicts, lists, tuples. mxkit/__init__.py
// turns them into the module's objects and raises its exceptions; nothing is worked out here twice.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <type_traits>

#include "mxkit/mxkit.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

py::dict diagnosticDict(const mxkit::Diagnostic& d, const std::string& element = {}) {
    py::dict out;
    out["rule"] = d.code;
    out["severity"] = mxkit::severityName(d.severity);
    out["file"] = d.location.path();
    out["line"] = d.location.line;
    out["column"] = d.location.column;
    out["message"] = d.message;
    out["element"] = element;
    out["text"] = mxkit::formatDiagnostic(d);  // "file:line:col: severity: message [rule]"
    return out;
}

py::list diagnosticList(const mxkit::Diagnostics& diagnostics) {
    py::list out;
    for (const mxkit::Diagnostic& d : diagnostics) out.append(diagnosticDict(d));
    return out;
}

mxkit::LibrarySettings librarySettings(bool useDefault, const std::vector<fs::path>& folders,
                                       const std::vector<fs::path>& searchPaths) {
    mxkit::LibrarySettings s;
    s.useDefaultLibraries = useDefault;
    s.folders = folders;
    s.searchPaths = searchPaths;
    return s;
}

// Loading the libraries takes tens of milliseconds: a script evaluating many points loads them once per
// combination of settings (and of the embedded folder in force, which set_libraries_folder changes).
const mxkit::Libraries& librariesFor(const mxkit::LibrarySettings& s) {
    using Key = std::tuple<bool, std::vector<fs::path>, std::vector<fs::path>, std::optional<fs::path>>;
    static std::mutex mutex;
    static std::map<Key, std::unique_ptr<mxkit::Libraries>> cache;
    Key key{s.useDefaultLibraries, s.folders, s.searchPaths, mxkit::librariesFolder()};
    std::lock_guard<std::mutex> lock(mutex);
    std::unique_ptr<mxkit::Libraries>& slot = cache[key];
    if (!slot) slot = std::make_unique<mxkit::Libraries>(s);
    return *slot;
}

// A value as Python holds it: a float, int or bool for one component, a tuple for several.
py::object pythonValue(const mxkit::OutputValue& v) {
    if (v.type == "boolean" && v.components.size() == 1) return py::bool_(v.components[0] != 0.0f);
    if (v.type == "integer" && v.components.size() == 1) return py::int_(static_cast<long>(v.components[0]));
    if (v.components.size() == 1) return py::float_(v.components[0]);
    py::tuple t(v.components.size());
    for (std::size_t i = 0; i < v.components.size(); ++i) t[i] = py::float_(v.components[i]);
    return t;
}

// The libraries for a call, or null when they are unusable: then `out` says why (ok false, their
// diagnostics), and the call stops before it runs.
const mxkit::Libraries* usableLibraries(bool useDefault, const std::vector<fs::path>& folders,
                                        const std::vector<fs::path>& searchPaths, py::dict& out) {
    const mxkit::Libraries& libraries = librariesFor(librarySettings(useDefault, folders, searchPaths));
    if (libraries.ok()) return &libraries;
    out["ok"] = false;
    out["diagnostics"] = diagnosticList(libraries.diagnostics());
    return nullptr;
}

py::dict lintReport(const mxkit::LintReport& report) {
    py::dict out;
    py::list findings;
    for (const mxkit::LintFinding& f : report.findings) findings.append(diagnosticDict(f.diagnostic, f.element));
    out["findings"] = findings;
    out["fatal"] = report.fatal ? py::object(diagnosticDict(*report.fatal)) : py::none();
    return out;
}

mxkit::LintSettings lintSettings(const std::optional<std::vector<std::string>>& select, const std::vector<std::string>& ignore,
                                 const std::vector<std::string>& targets, const std::optional<fs::path>& config,
                                 bool useConfig, bool warningsAsErrors, bool useDefault, const std::vector<fs::path>& folders,
                                 const std::vector<fs::path>& searchPaths, unsigned threads) {
    mxkit::LintSettings s;
    s.libraries = librarySettings(useDefault, folders, searchPaths);
    s.select = select;
    s.ignore = ignore;
    s.targets = targets;
    s.configFile = config;
    s.useConfig = useConfig;
    s.warningsAsErrors = warningsAsErrors;
    s.threads = threads;
    return s;
}

}  // namespace

PYBIND11_MODULE(_mxkit, m) {
    m.doc() = "mxkit's C++ facade (mxkit/mxkit.h); use the `mxkit` package, not this module.";
    m.def("version", &mxkit::version);
    m.def("materialx_version", &mxkit::materialxVersion);
    m.def("libraries_folder", &mxkit::librariesFolder);
    m.def("set_libraries_folder", &mxkit::setLibrariesFolder);

    m.def("lint_files",
          [](const std::vector<fs::path>& files, const std::optional<std::vector<std::string>>& select,
             const std::vector<std::string>& ignore, const std::vector<std::string>& targets,
             const std::optional<fs::path>& config, bool useConfig, bool warningsAsErrors, bool useDefault,
             const std::vector<fs::path>& folders, const std::vector<fs::path>& searchPaths, unsigned threads) {
              mxkit::LintSettings s = lintSettings(select, ignore, targets, config, useConfig, warningsAsErrors,
                                                   useDefault, folders, searchPaths, threads);
              mxkit::LintReport report;
              {
                  py::gil_scoped_release unlocked;
                  report = mxkit::lintFiles(files, s);
              }
              return lintReport(report);
          });
    m.def("lint_string",
          [](const std::string& text, const fs::path& file, const std::optional<std::vector<std::string>>& select,
             const std::vector<std::string>& ignore, const std::vector<std::string>& targets,
             const std::optional<fs::path>& config, bool useConfig, bool warningsAsErrors, bool useDefault,
             const std::vector<fs::path>& folders, const std::vector<fs::path>& searchPaths) {
              mxkit::LintSettings s = lintSettings(select, ignore, targets, config, useConfig, warningsAsErrors,
                                                   useDefault, folders, searchPaths, 1);
              mxkit::LintReport report;
              {
                  py::gil_scoped_release unlocked;
                  report = mxkit::lintString(text, file, s);
              }
              return lintReport(report);
          });

    m.def("evaluate",
          [](const fs::path& file, const std::string& element, const std::string& output, std::array<float, 2> uv,
             std::optional<std::array<float, 3>> position, std::array<float, 3> normal, float frame, float time,
             std::array<int, 2> resolution, const std::vector<std::string>& overrides, bool useDefault,
             const std::vector<fs::path>& folders, const std::vector<fs::path>& searchPaths, bool bakeQuad) {
              py::dict out;
              const mxkit::Libraries* libraries = usableLibraries(useDefault, folders, searchPaths, out);
              if (!libraries) return out;
              mxkit::EvalSettings s;
              s.geometry = bakeQuad ? mxkit::Geometry::BakeQuad : mxkit::Geometry::Plane;
              s.output = output;
              s.uv = uv;
              s.position = position;
              s.normal = normal;
              s.frame = frame;
              s.time = time;
              s.resolution = resolution;
              s.overrides = overrides;
              mxkit::Evaluation e;
              {
                  py::gil_scoped_release unlocked;
                  e = mxkit::evaluate(file, element, s, *libraries);
              }
              out["ok"] = e.ok;
              out["diagnostics"] = diagnosticList(e.diagnostics);
              if (!e.ok) return out;
              py::list outputs;
              for (const mxkit::OutputValue& v : e.outputs) {
                  py::dict o;
                  o["name"] = v.name;
                  o["type"] = v.type;
                  o["value"] = pythonValue(v);
                  o["text"] = v.text;
                  outputs.append(o);
              }
              out["outputs"] = outputs;
              return out;
          });

    m.def("nodedef", [](const std::string& name, bool useDefault, const std::vector<fs::path>& folders) -> py::object {
        const mxkit::Libraries& libraries = librariesFor(librarySettings(useDefault, folders, {}));
        std::optional<mxkit::NodeDefInfo> found = mxkit::findNodeDef(libraries, name);
        if (!found) return py::none();
        auto ports = [](const std::vector<mxkit::Port>& list) {
            py::list out;
            for (const mxkit::Port& p : list) out.append(py::dict(py::arg("name") = p.name, py::arg("type") = p.type, py::arg("value") = p.value));
            return out;
        };
        return py::dict(py::arg("name") = found->name, py::arg("node") = found->node, py::arg("type") = found->type,
                        py::arg("version") = found->version, py::arg("inputs") = ports(found->inputs),
                        py::arg("outputs") = ports(found->outputs), py::arg("file") = found->location.path(),
                        py::arg("line") = found->location.line);
    });

    m.def("read", [](const fs::path& file, bool useDefault, const std::vector<fs::path>& folders,
                     const std::vector<fs::path>& searchPaths) {
        py::dict out;
        const mxkit::Libraries* libraries = usableLibraries(useDefault, folders, searchPaths, out);
        if (!libraries) return out;
        mxkit::DocumentInfo doc = mxkit::readDocument(file, *libraries);
        out["ok"] = doc.ok;
        out["diagnostics"] = diagnosticList(doc.diagnostics);
        out["version"] = doc.version;
        py::list elements;
        for (const mxkit::TopLevelElement& e : doc.elements)
            elements.append(py::dict(py::arg("category") = e.category, py::arg("name") = e.name, py::arg("type") = e.type,
                                     py::arg("line") = e.location.line, py::arg("column") = e.location.column));
        out["elements"] = elements;
        out["files"] = doc.files;
        return out;
    });

    m.def("flatten",
          [](const fs::path& input, const fs::path& output, bool keepUnused, bool flattenGraphs, bool absolutePaths,
             bool useDefault, const std::vector<fs::path>& folders, const std::vector<fs::path>& searchPaths) {
              py::dict out;
              const mxkit::Libraries* libraries = usableLibraries(useDefault, folders, searchPaths, out);
              if (!libraries) return out;
              mxkit::FlattenSettings s;
              s.keepUnused = keepUnused;
              s.flattenGraphs = flattenGraphs;
              s.absolutePaths = absolutePaths;
              mxkit::Flattening f;
              {
                  py::gil_scoped_release unlocked;
                  f = mxkit::flattenFile(input, output, s, *libraries);
              }
              out["ok"] = f.ok;
              out["diagnostics"] = diagnosticList(f.diagnostics);
              out["files"] = f.files;
              out["graphs_flattened"] = f.graphsFlattened;
              out["definitions_dropped"] = f.definitionsDropped;
              return out;
          });

    m.def("bake",
          [](const fs::path& file, const fs::path& output, const py::dict& settings, bool useDefault,
             const std::vector<fs::path>& folders, const std::vector<fs::path>& searchPaths) {
              py::dict out;
              const mxkit::Libraries* libraries = usableLibraries(useDefault, folders, searchPaths, out);
              if (!libraries) return out;
              // The keys are BakeSettings' fields as mxkit/__init__.py names them; a missing one keeps its default.
              mxkit::BakeSettings s;
              auto take = [&settings](const char* key, auto& field) {
                  if (settings.contains(key)) field = settings[key].cast<std::decay_t<decltype(field)>>();
              };
              take("element", s.element);
              take("node_output", s.nodeOutput);
              take("width", s.width);
              take("height", s.height);
              take("format", s.format);
              take("depth", s.depth);
              take("udims", s.udims);
              bool uvGeometry = false;
              take("uv_geometry", uvGeometry);
              s.geometry = uvGeometry ? mxkit::Geometry::Plane : mxkit::Geometry::BakeQuad;
              take("mesh", s.mesh);
              take("uv_set", s.uvSet);
              take("padding", s.padding);
              take("transform", s.transform);  // 16 numbers (mxkit/__init__.py checks the shape), None: none
              take("samples", s.samples);
              take("threads", s.threads);
              take("name", s.nameTemplate);
              take("fold_constants", s.foldConstants);
              take("allow_missing", s.allowMissing);
              take("shard_index", s.shardIndex);
              take("shard_count", s.shardCount);
              mxkit::Baking b;
              {
                  py::gil_scoped_release unlocked;
                  b = mxkit::bakeFile(file, output, s, *libraries);
              }
              out["ok"] = b.ok;
              out["diagnostics"] = diagnosticList(b.diagnostics);
              py::list outputs;
              for (const mxkit::BakedImage& o : b.outputs)
                  outputs.append(py::dict(py::arg("material") = o.material, py::arg("input") = o.input,
                                          py::arg("type") = o.type, py::arg("folded") = o.folded,
                                          py::arg("value") = o.value, py::arg("path") = o.path.string(),
                                          py::arg("width") = o.width, py::arg("height") = o.height,
                                          py::arg("udim") = o.udim, py::arg("colorspace") = o.colorspace));
              out["outputs"] = outputs;
              out["document"] = b.document ? py::object(py::str(b.document->string())) : py::none();
              return out;
          });

    m.def("diff", [](const fs::path& oldVersion, const fs::path& newVersion, bool looks, std::uint32_t seed, bool useDefault) {
        mxkit::DiffSettings s;
        s.looks = looks;
        s.seed = seed;
        s.useDefaultLibraries = useDefault;
        mxkit::LibraryDiff d;
        {
            py::gil_scoped_release unlocked;
            d = mxkit::diffLibraries(oldVersion, newVersion, s);
        }
        py::dict out;
        out["ok"] = d.ok;
        out["diagnostics"] = diagnosticList(d.diagnostics);
        py::list changes;
        for (const mxkit::LibraryChange& c : d.changes) {
            const char* impact = c.impact == mxkit::ChangeImpact::Breaking ? "breaking"
                                 : c.impact == mxkit::ChangeImpact::Look   ? "look"
                                                                           : "compatible";
            py::dict change;
            change["kind"] = c.kind;
            change["impact"] = impact;
            change["nodedef"] = c.nodedef;
            change["element"] = c.element;
            change["old"] = c.oldValue ? py::object(py::str(*c.oldValue)) : py::none();
            change["new"] = c.newValue ? py::object(py::str(*c.newValue)) : py::none();
            change["file"] = c.location.path();
            change["line"] = c.location.line;
            change["column"] = c.location.column;
            change["message"] = c.message;
            change["look_delta"] = c.lookDelta ? py::object(py::float_(*c.lookDelta)) : py::none();
            changes.append(change);
        }
        out["changes"] = changes;
        out["breaking"] = d.breaking;
        out["look"] = d.look;
        out["compatible"] = d.compatible;
        out["evaluated"] = d.evaluated;
        return out;
    });
}

