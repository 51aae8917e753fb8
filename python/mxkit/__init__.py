"""mxkit for Python: lint, evaluate, flatten and bake MaterialX documents, compare libraries (docs/python.md).

Every function calls mxkit's C++ library (the same code as mxlint, mxeval, mxflatten, mxbake and mxdiff), loading
the embedded standard libraries from beside libmxkit unless told otherwise. Failures raise an ``Error``
subclass whose message starts with the first error's ``file:line:col`` and whose ``diagnostics`` holds
every diagnostic.
"""

import numbers
import os
from dataclasses import asdict, dataclass

from . import _mxkit

__all__ = [
    "Diagnostic", "Error", "ReadError", "LintError", "EvalError", "FlattenError", "BakeError", "DiffError",
    "read", "lint", "lint_string", "evaluate", "flatten", "bake", "diff", "nodedef",
    "version", "materialx_version", "libraries_folder", "set_libraries_folder", "__version__",
]

__version__ = _mxkit.version()


@dataclass(frozen=True)
class Diagnostic:
    """One finding or error: ``rule`` is its stable id (``spec/unknown-node``), ``severity`` one of
    ``"error"``, ``"warning"``, ``"note"``; ``line`` and ``column`` are 1-based, 0 when unknown."""

    rule: str
    severity: str
    file: str
    line: int
    column: int
    message: str
    element: str = ""
    text: str = ""  # "file:line:col: severity: message [rule]", as the tools print it

    def __str__(self):
        return self.text

    def as_dict(self):
        """The diagnostic as a plain dict (for JSON), without the preformatted text."""
        d = asdict(self)
        del d["text"]
        return d


class Error(Exception):
    """A call could not do what it was asked; ``diagnostics`` says why and where."""

    def __init__(self, message, diagnostics):
        super().__init__(message)
        self.diagnostics = diagnostics


class ReadError(Error):
    """The document could not be read (malformed XML, a missing include, ...)."""


class LintError(Error):
    """Linting could not run at all: a bad configuration, the libraries missing."""


class EvalError(Error):
    """The element could not be evaluated."""


class FlattenError(Error):
    """The document could not be flattened."""


class BakeError(Error):
    """Nothing was baked (a failed bake writes no file)."""


class DiffError(Error):
    """A version of the library could not be read."""


def _diagnostics(dicts):
    return [Diagnostic(**d) for d in dicts]


def _raise(kind, what, diagnostics):
    errors = [d for d in diagnostics if d.severity == "error"] or diagnostics
    first = str(errors[0]) if errors else "no diagnostic"
    raise kind(f"{what}: {first}", diagnostics)


def _paths(value):
    if value is None:
        return []
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    return [os.fspath(v) for v in value]


def _existing(paths):
    """The paths as given; libmxkit collects the files below folders as mxlint does."""
    paths = _paths(paths)
    for path in paths:
        if not os.path.exists(path):
            raise FileNotFoundError(f"'{path}' does not exist")
    return paths


def version():
    """The version of libmxkit in use."""
    return _mxkit.version()


def materialx_version():
    """The MaterialX version mxkit reads and writes ("1.39")."""
    return _mxkit.materialx_version()


def libraries_folder():
    """The folder of the embedded standard libraries in use, or None when none was found."""
    folder = _mxkit.libraries_folder()
    return None if folder is None else os.fspath(folder)


def set_libraries_folder(folder):
    """Use ``folder`` as the embedded libraries from now on (``None``: back to the search; the
    environment variable MXKIT_LIBRARIES does the same for a whole process)."""
    _mxkit.set_libraries_folder(None if folder is None else os.fspath(folder))


def _lint_options(select, ignore, targets, config, use_config, warnings_as_errors, default_libraries,
                  libraries, search_path):
    return (None if select is None else list(select), list(ignore), list(targets),
            None if config is None else os.fspath(config), use_config, warnings_as_errors, default_libraries,
            _paths(libraries), _paths(search_path))


def _lint_result(report):
    if report["fatal"] is not None:
        fatal = Diagnostic(**report["fatal"])
        _raise(LintError, "cannot lint", [fatal])
    return _diagnostics(report["findings"])


def lint(paths, *, select=None, ignore=(), targets=(), config=None, use_config=True, warnings_as_errors=False,
         default_libraries=True, libraries=None, search_path=None, threads=0):
    """Lint files and folders as mxlint does; returns the findings, a list of Diagnostic, sorted by file,
    line and column. Findings are not errors: LintError is raised only when linting cannot run."""
    options = _lint_options(select, ignore, targets, config, use_config, warnings_as_errors, default_libraries,
                            libraries, search_path)
    return _lint_result(_mxkit.lint_files(_existing(paths), *options, threads))


def lint_string(text, file="string.mtlx", *, select=None, ignore=(), targets=(), config=None, use_config=True,
                warnings_as_errors=False, default_libraries=True, libraries=None, search_path=None):
    """Lint ``text`` as though it were the contents of ``file`` (which need not exist)."""
    options = _lint_options(select, ignore, targets, config, use_config, warnings_as_errors, default_libraries,
                            libraries, search_path)
    return _lint_result(_mxkit.lint_string(text, os.fspath(file), *options))


def evaluate(file, element, uv=(0.5, 0.5), output=None, *, position=None, normal=(0.0, 0.0, 1.0), frame=1.0,
             time=0.0, resolution=1024, set=None, geometry="uv", default_libraries=True, libraries=None,
             search_path=None):
    """The value of ``element`` ("n1", "graph1/n1", "graph1/out") of ``file`` at a point, as mxeval gives it:
    a float, int or bool, or a tuple for a vector or colour. A multi-output node without ``output`` gives a
    dict of its outputs. ``set`` overrides inputs: {"node.input": "value"}. ``geometry="quad"`` puts the point
    on mxbake's bake quad, as mxeval --geometry quad does. Raises EvalError."""
    if isinstance(resolution, int):
        resolution = (resolution, resolution)
    if geometry not in ("uv", "quad"):
        raise ValueError(f"geometry is 'uv' or 'quad', not {geometry!r}")
    overrides = [f"{k}={v}" for k, v in (set or {}).items()]
    result = _mxkit.evaluate(os.fspath(file), element, output or "", tuple(uv),
                             None if position is None else tuple(position), tuple(normal), frame, time,
                             tuple(resolution), overrides, default_libraries, _paths(libraries), _paths(search_path),
                             geometry == "quad")
    diagnostics = _diagnostics(result["diagnostics"])
    if not result["ok"]:
        _raise(EvalError, f"cannot evaluate '{element}'", diagnostics)
    outputs = result["outputs"]
    if len(outputs) == 1:
        return outputs[0]["value"]
    return {o["name"]: o["value"] for o in outputs}


def read(file, *, default_libraries=True, libraries=None, search_path=None):
    """Read ``file`` with its XIncludes expanded: a dict with ``version``, ``elements`` (the top-level
    elements: category, name, type, line, column), ``files`` (every file read) and ``diagnostics`` (the
    warnings and notes). Raises ReadError when the document has errors."""
    result = _mxkit.read(os.fspath(file), default_libraries, _paths(libraries), _paths(search_path))
    diagnostics = _diagnostics(result["diagnostics"])
    if not result["ok"]:
        _raise(ReadError, f"cannot read '{os.fspath(file)}'", diagnostics)
    return {"version": result["version"], "elements": result["elements"],
            "files": [os.fspath(f) for f in result["files"]], "diagnostics": diagnostics}


def nodedef(name, *, default_libraries=True, libraries=None):
    """The nodedef ``name`` of the loaded libraries as a dict (node, type, inputs with their inherited
    ones, outputs, file, line), or None."""
    return _mxkit.nodedef(name, default_libraries, _paths(libraries))


def flatten(input, output, *, keep_unused=False, flatten_graphs=False, absolute_paths=False,
            default_libraries=True, libraries=None, search_path=None):
    """Write ``input`` flattened to ``output`` as mxflatten does; returns the warnings and notes (a list of
    Diagnostic). Raises FlattenError, and then writes nothing."""
    result = _mxkit.flatten(os.fspath(input), os.fspath(output), keep_unused, flatten_graphs, absolute_paths,
                            default_libraries, _paths(libraries), _paths(search_path))
    diagnostics = _diagnostics(result["diagnostics"])
    if not result["ok"]:
        _raise(FlattenError, f"cannot flatten '{os.fspath(input)}'", diagnostics)
    return diagnostics


def _transform(matrix):
    """A placement given as 16 numbers or 4 rows of 4 (a MaterialX matrix44 row by row, numpy arrays too)
    as the flat list of 16 floats the library takes; None stays None. The values themselves (finite, not
    projective, not singular) are the library's to check, as for mxbake --transform."""
    if matrix is None:
        return None
    shape = ValueError(f"transform is 16 numbers or 4 rows of 4 (a MaterialX matrix44, row by row), not {matrix!r}")

    def number(x):
        return isinstance(x, numbers.Real) and not isinstance(x, bool)

    try:
        items = list(matrix)
        if len(items) == 4 and not any(number(x) for x in items):
            rows = [list(row) for row in items]
            if any(len(row) != 4 for row in rows):
                raise shape
            items = [x for row in rows for x in row]
    except TypeError:
        raise shape from None
    if len(items) != 16 or not all(number(x) for x in items):
        raise shape
    return [float(x) for x in items]


def bake(file, output, element=None, *, resolution=1024, node_output=None, format=None, depth=None, udims=None,
         geometry="quad", mesh=None, uv_set=0, padding=4, transform=None, samples=1, threads=0, name=None,
         fold_constants=True, allow_missing=False, shard=None, default_libraries=True, libraries=None,
         search_path=None):
    """Bake as mxbake does, with its options (its flag in brackets): every material of ``file`` into the
    folder ``output`` (with a baked document), or one node or "graph/out" ``element`` into the image file
    ``output``. ``resolution`` is N or (W, H) [--resolution, --size]; ``node_output`` [--node-output],
    ``format`` "png"/"exr"/"tif"/"jpg" [--format], ``depth`` "8"/"16"/"half"/"float" [--depth], ``udims`` a
    list of tiles, None for auto [--udims], ``geometry`` "quad" or "uv" [--geometry], ``mesh`` an .obj, .gltf
    or .glb to bake onto with ``uv_set`` and ``padding`` [--mesh, --uv-set, --padding], ``transform`` where
    the object lies in the world for world-space nodes, 16 numbers or 4 rows of 4 of a MaterialX matrix44
    (the numbers of a glTF node's ``matrix``) [--transform; ValueError for another shape], ``samples`` [--samples],
    ``threads`` [--threads], ``name`` the image name template [--name], ``fold_constants``
    [--no-fold-constants], ``allow_missing`` [--allow-missing], ``shard`` (I, N) [--shard I/N]. The options
    are checked as mxbake checks them. Returns a dict: ``outputs`` (one dict per image or folded constant),
    ``document`` (the baked document or None), ``diagnostics``. Raises BakeError, and then writes nothing."""
    width, height = (resolution, resolution) if isinstance(resolution, int) else resolution
    if geometry not in ("uv", "quad"):
        raise ValueError(f"geometry is 'uv' or 'quad', not {geometry!r}")
    shard_index, shard_count = (0, 1) if shard is None else shard
    settings = {
        "element": element or "", "node_output": node_output or "", "width": width, "height": height,
        "format": format or "", "depth": "" if depth is None else str(depth), "udims": list(udims or ()),
        "uv_geometry": geometry == "uv", "mesh": "" if mesh is None else os.fspath(mesh), "uv_set": uv_set,
        "padding": padding, "transform": _transform(transform), "samples": samples, "threads": threads, "name": name or "",
        "fold_constants": fold_constants, "allow_missing": allow_missing, "shard_index": shard_index,
        "shard_count": shard_count,
    }
    result = _mxkit.bake(os.fspath(file), os.fspath(output), settings, default_libraries, _paths(libraries),
                         _paths(search_path))
    diagnostics = _diagnostics(result["diagnostics"])
    if not result["ok"]:
        _raise(BakeError, f"cannot bake '{os.fspath(file)}'", diagnostics)
    return {"outputs": result["outputs"], "document": result["document"], "diagnostics": diagnostics}


def diff(old, new, *, looks=True, seed=1, default_libraries=True):
    """Compare two versions of a node library (.mtlx files, library folders or packages) as mxdiff OLD NEW
    does. Returns a dict: ``changes`` (one dict per change: kind, impact "breaking"/"look"/"compatible",
    nodedef, element, old, new, file, line, column, message, look_delta), the counts ``breaking``, ``look``,
    ``compatible`` and ``evaluated``, and ``diagnostics`` (what could not be compared). ``looks=False`` is
    --no-look. Raises DiffError when a version cannot be read."""
    result = _mxkit.diff(os.fspath(old), os.fspath(new), looks, seed, default_libraries)
    diagnostics = _diagnostics(result["diagnostics"])
    if not result["ok"]:
        _raise(DiffError, f"cannot compare '{os.fspath(old)}' with '{os.fspath(new)}'", diagnostics)
    return {"changes": result["changes"], "breaking": result["breaking"], "look": result["look"],
            "compatible": result["compatible"], "evaluated": result["evaluated"], "diagnostics": diagnostics}
