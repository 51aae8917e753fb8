"""The Python module mxkit, run by ctest ("python: unittest") with PYTHONPATH=build/python."""

import json
import os
import tempfile
import unittest

import mxkit

DATA = os.environ.get("MXKIT_TEST_DATA") or os.path.join(os.path.dirname(__file__), "..", "data")
GRAPH = os.path.join(DATA, "eval", "graph.mtlx")

UNKNOWN_NODE = """<?xml version="1.0"?>
<materialx version="1.39">
  <mystery name="m" type="float" />
</materialx>
"""


class Scratch(unittest.TestCase):
    def setUp(self):
        self._dir = tempfile.TemporaryDirectory(prefix="mxkit-python-")
        self.dir = self._dir.name

    def tearDown(self):
        self._dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path


class VersionTest(unittest.TestCase):
    def test_versions(self):
        self.assertRegex(mxkit.__version__, r"^\d+\.\d+\.\d+$")
        self.assertEqual(mxkit.version(), mxkit.__version__)
        self.assertEqual(mxkit.materialx_version(), "1.39")

    def test_libraries_are_found_from_libmxkit(self):
        folder = mxkit.libraries_folder()
        self.assertIsNotNone(folder)
        self.assertTrue(os.path.isdir(os.path.join(folder, "stdlib")))


class LintTest(Scratch):
    def test_findings_are_objects_with_their_place(self):
        path = self.write("m.mtlx", UNKNOWN_NODE)
        findings = mxkit.lint(path)
        unknown = [f for f in findings if f.rule == "spec/unknown-node"]
        self.assertEqual(len(unknown), 1)
        f = unknown[0]
        self.assertEqual((f.file, f.line, f.column, f.severity), (path, 3, 3, "error"))
        self.assertIn("mystery", f.message)
        self.assertTrue(str(f).startswith(f"{path}:3:3: error: "))
        self.assertEqual(json.loads(json.dumps(f.as_dict()))["rule"], "spec/unknown-node")

    def test_folders_are_walked_and_select_filters(self):
        self.write("a.mtlx", UNKNOWN_NODE)
        os.mkdir(os.path.join(self.dir, "sub"))
        self.write(os.path.join("sub", "b.mtlx"), UNKNOWN_NODE)
        files = {os.path.basename(f.file) for f in mxkit.lint(self.dir, select=["spec/unknown-node"])}
        self.assertEqual(files, {"a.mtlx", "b.mtlx"})
        self.assertEqual(mxkit.lint(self.dir, select=["naming"]), [])

    def test_lint_string_matches_lint_of_the_file(self):
        path = self.write("m.mtlx", UNKNOWN_NODE)
        from_file = [(f.rule, f.line, f.column) for f in mxkit.lint(path)]
        from_text = mxkit.lint_string(UNKNOWN_NODE, os.path.join(self.dir, "unsaved.mtlx"))
        self.assertEqual(from_file, [(f.rule, f.line, f.column) for f in from_text])
        self.assertTrue(all(f.file.endswith("unsaved.mtlx") for f in from_text))

    def test_bad_xml_is_a_finding_with_line_and_column(self):
        findings = mxkit.lint_string('<?xml version="1.0"?>\n<materialx version="1.39">\n  <add name="a"\n', "bad.mtlx")
        self.assertTrue(findings)
        self.assertEqual(findings[0].severity, "error")
        self.assertGreaterEqual(findings[0].line, 3)

    def test_a_missing_path_raises(self):
        with self.assertRaises(FileNotFoundError):
            mxkit.lint(os.path.join(self.dir, "nothing.mtlx"))

    def test_a_folder_is_collected_as_mxlint_collects_it(self):
        # Hidden folders and the configuration's exclude globs are skipped, as by `mxlint DIR`.
        for sub in (".hidden", "skipped", "kept"):
            os.makedirs(os.path.join(self.dir, sub))
            self.write(os.path.join(sub, "m.mtlx"), UNKNOWN_NODE)
        self.write(".mxlint.json", '{"exclude": ["skipped"]}')
        files = {os.path.relpath(f.file, self.dir) for f in mxkit.lint(self.dir, config=os.path.join(self.dir, ".mxlint.json"))}
        self.assertEqual(files, {os.path.join("kept", "m.mtlx")})

    def test_a_bad_configuration_raises_lint_error_with_its_place(self):
        config = self.write("bad.json", '{"select": [1, 2')
        path = self.write("m.mtlx", UNKNOWN_NODE)
        with self.assertRaises(mxkit.LintError) as caught:
            mxkit.lint(path, config=config)
        self.assertIn("bad.json", str(caught.exception))
        self.assertTrue(caught.exception.diagnostics)


class EvaluateTest(Scratch):
    def test_value_at_a_point(self):
        value = mxkit.evaluate(GRAPH, "g/out", uv=(0.25, 0.75))
        self.assertEqual(len(value), 3)
        for got, want in zip(value, (0.5, 0.75, 0.25)):
            self.assertAlmostEqual(got, want, places=6)
        self.assertAlmostEqual(mxkit.evaluate(GRAPH, "top"), 3.5)
        self.assertAlmostEqual(mxkit.evaluate(GRAPH, "top", set={"top.in2": "4"}), 5.5)

    def test_multi_output_nodes_give_a_dict_unless_one_output_is_asked_for(self):
        outputs = mxkit.evaluate(GRAPH, "g/parts", uv=(0.25, 0.75))
        self.assertEqual(set(outputs), {"outx", "outy"})
        self.assertAlmostEqual(mxkit.evaluate(GRAPH, "g/parts", uv=(0.25, 0.75), output="outy"), 0.75)

    def test_geometry_quad_is_the_point_mxbake_bakes(self):
        path = self.write("p.mtlx", '<?xml version="1.0"?>\n<materialx version="1.39">\n'
                                    '  <position name="p" type="vector3" />\n</materialx>\n')
        for geometry, want in (("uv", (0.25, 0.75, 0.0)), ("quad", (-0.5, 0.5, 0.0))):
            got = mxkit.evaluate(path, "p", uv=(0.25, 0.75), geometry=geometry)
            for g, w in zip(got, want):
                self.assertAlmostEqual(g, w, places=6)
        with self.assertRaises(ValueError):
            mxkit.evaluate(path, "p", geometry="sphere")

    def test_errors_raise_with_file_line_col(self):
        with self.assertRaises(mxkit.EvalError) as caught:
            mxkit.evaluate(GRAPH, "unknown")
        self.assertRegex(str(caught.exception), r"graph\.mtlx:29:\d+: error: ")
        self.assertTrue(any(d.severity == "error" for d in caught.exception.diagnostics))
        with self.assertRaises(mxkit.EvalError):
            mxkit.evaluate(GRAPH, "cycle_a")
        with self.assertRaises(mxkit.EvalError):
            mxkit.evaluate(os.path.join(self.dir, "missing.mtlx"), "top")
        with self.assertRaises(mxkit.EvalError) as caught:
            mxkit.evaluate(GRAPH, "top", set={"nosuchnode.in1": "1"})
        self.assertIn("nosuchnode", str(caught.exception))

    def test_a_library_folder_that_is_not_one_raises(self):
        missing = os.path.join(self.dir, "studio")
        with self.assertRaises(mxkit.EvalError) as caught:
            mxkit.evaluate(GRAPH, "top", libraries=[missing])
        self.assertIn(f"'{missing}' is not a folder or an archive", str(caught.exception))

    def test_missing_libraries_raise_libraries_not_found(self):
        mxkit.set_libraries_folder(os.path.join(self.dir, "none"))
        try:
            with self.assertRaises(mxkit.EvalError) as caught:
                mxkit.evaluate(GRAPH, "top")
            self.assertIn("libraries not found: ", str(caught.exception))
            with self.assertRaises(mxkit.LintError) as caught:
                mxkit.lint(GRAPH)
            self.assertIn("libraries not found: ", str(caught.exception))
        finally:
            mxkit.set_libraries_folder(None)
        self.assertAlmostEqual(mxkit.evaluate(GRAPH, "top"), 3.5)


class ReadTest(Scratch):
    def test_top_level_elements(self):
        doc = mxkit.read(GRAPH)
        self.assertEqual(doc["version"], "1.39")
        self.assertEqual([(e["category"], e["name"]) for e in doc["elements"]][:2], [("nodegraph", "g"), ("add", "top")])
        self.assertEqual(doc["elements"][1]["line"], 19)

    def test_malformed_xml_raises_read_error_with_its_place(self):
        bad = self.write("bad.mtlx", '<?xml version="1.0"?>\n<materialx version="1.39">\n  <add name="a"\n')
        with self.assertRaises(mxkit.ReadError) as caught:
            mxkit.read(bad)
        self.assertRegex(str(caught.exception), r"bad\.mtlx:\d+:\d+: error: ")
        self.assertIsInstance(caught.exception, mxkit.Error)


class NodeDefTest(unittest.TestCase):
    def test_lookup(self):
        nd = mxkit.nodedef("ND_add_float")
        self.assertEqual((nd["node"], nd["type"]), ("add", "float"))
        self.assertEqual([i["name"] for i in nd["inputs"]][:2], ["in1", "in2"])
        self.assertIsNone(mxkit.nodedef("ND_no_such_thing"))


class FlattenBakeTest(Scratch):
    def test_flatten_writes_the_document(self):
        out = os.path.join(self.dir, "flat.mtlx")
        mxkit.flatten(GRAPH, out)
        self.assertTrue(os.path.exists(out))
        self.assertAlmostEqual(mxkit.evaluate(out, "top"), 3.5)

    def test_flatten_of_bad_xml_raises_and_writes_nothing(self):
        bad = self.write("bad.mtlx", '<?xml version="1.0"?>\n<materialx version="1.39">\n  <add name="a"\n')
        out = os.path.join(self.dir, "flat.mtlx")
        with self.assertRaises(mxkit.FlattenError) as caught:
            mxkit.flatten(bad, out)
        self.assertRegex(str(caught.exception), r"bad\.mtlx:\d+:\d+: error: ")
        self.assertFalse(os.path.exists(out))

    def test_bake_one_output_to_an_image(self):
        # The graph's red passes 1 at some texels: a float image holds it.
        out = os.path.join(self.dir, "g.exr")
        result = mxkit.bake(GRAPH, out, "g/out", resolution=8)
        self.assertEqual(len(result["outputs"]), 1)
        self.assertEqual(os.path.realpath(result["outputs"][0]["path"]), os.path.realpath(out))
        self.assertTrue(os.path.exists(out))

    def test_a_value_an_8_bit_image_cannot_hold_raises_and_writes_nothing(self):
        out = os.path.join(self.dir, "g.png")
        with self.assertRaises(mxkit.BakeError) as caught:
            mxkit.bake(GRAPH, out, "g/out", resolution=8)
        self.assertIn("bake/range", str(caught.exception))
        self.assertFalse(os.path.exists(out))

    def test_bake_errors_raise_and_write_nothing(self):
        out = os.path.join(self.dir, "u.png")
        with self.assertRaises(mxkit.BakeError) as caught:
            mxkit.bake(GRAPH, out, "unknown", resolution=8)
        self.assertRegex(str(caught.exception), r"graph\.mtlx:29:\d+: error: ")
        self.assertFalse(os.path.exists(out))
        with self.assertRaises(mxkit.BakeError):
            mxkit.bake(GRAPH, out, "g/out", resolution=8, format="gif")

    def test_bake_takes_mxbakes_options(self):
        multi = os.path.join(DATA, "bake", "multioutput.mtlx")
        out = os.path.join(self.dir, "y.png")
        result = mxkit.bake(multi, out, "parts", node_output="outy", resolution=(4, 2), depth=16)
        self.assertEqual(result["outputs"][0]["type"], "float")
        self.assertEqual((result["outputs"][0]["width"], result["outputs"][0]["height"]), (4, 2))
        tiles = mxkit.bake(GRAPH, os.path.join(self.dir, "t.<UDIM>.exr"), "g/out", resolution=4, udims=[1001, 1002],
                           shard=(1, 2))
        self.assertEqual([o["udim"] for o in tiles["outputs"]], [1002])
        self.assertTrue(os.path.exists(os.path.join(self.dir, "t.1002.exr")))
        marble = os.path.join(DATA, "..", "..", "examples", "materials", "marble.mtlx")
        named = mxkit.bake(marble, os.path.join(self.dir, "named"), resolution=4, name="$INPUT-of-$MATERIAL.$EXT")
        images = [os.path.basename(o["path"]) for o in named["outputs"] if not o["folded"]]
        self.assertTrue(images and all(i.endswith("-of-M_marble.png") for i in images))
        mesh = self.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                      "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n")
        onto = mxkit.bake(GRAPH, os.path.join(self.dir, "mesh.exr"), "g/out", resolution=4, mesh=mesh, padding=1,
                          samples=2, threads=1)
        self.assertEqual(len(onto["outputs"]), 1)
        # geometry="uv" bakes positions (u, v, 0), which an 8-bit image holds; the quad's negative ones it refuses.
        position = self.write("p.mtlx", '<?xml version="1.0"?>\n<materialx version="1.39">\n'
                                        '  <position name="p" type="vector3" />\n</materialx>\n')
        mxkit.bake(position, os.path.join(self.dir, "uv.png"), "p", resolution=2, geometry="uv")
        with self.assertRaises(mxkit.BakeError):
            mxkit.bake(position, os.path.join(self.dir, "quad.png"), "p", resolution=2)

    def test_bake_options_are_refused_as_mxbake_refuses_them(self):
        out = os.path.join(self.dir, "x.jpg")
        with self.assertRaises(mxkit.BakeError) as caught:
            mxkit.bake(GRAPH, out, "g/out", format="jpg", depth="16")
        self.assertIn("jpg images cannot hold --depth 16 [bake/options]", str(caught.exception))
        # The format the file name gives is checked by the baker, for mxbake too.
        with self.assertRaises(mxkit.BakeError) as caught:
            mxkit.bake(GRAPH, out, "g/out", depth="16")
        self.assertIn("jpg images cannot hold --depth 16 [bake/usage]", str(caught.exception))
        with self.assertRaises(mxkit.BakeError) as caught:
            mxkit.bake(GRAPH, out, "g/out", mesh=os.path.join(self.dir, "quad.obj"), uv_set=-1)
        self.assertIn("--uv-set -1 is negative", str(caught.exception))
        with self.assertRaises(ValueError):
            mxkit.bake(GRAPH, out, "g/out", geometry="sphere")
        self.assertFalse(os.path.exists(out))

    WORLD = """<?xml version="1.0"?>
<materialx version="1.39">
  <position name="world" type="vector3"><input name="space" type="string" value="world" /></position>
  <position name="object" type="vector3"><input name="space" type="string" value="object" /></position>
  <multiply name="half" type="vector3"><input name="in1" type="vector3" nodename="object" /><input name="in2" type="float" value="0.5" /></multiply>
  <add name="moved" type="vector3"><input name="in1" type="vector3" nodename="half" /><input name="in2" type="vector3" value="0.25, 0.25, 0.2" /></add>
</materialx>
"""
    # Scale by 1/2, then move by (0.25, 0.25, 0.2): world = object / 2 + (0.25, 0.25, 0.2).
    PLACEMENT = [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.25, 0.25, 0.2, 1]

    def read_bytes(self, path):
        with open(path, "rb") as f:
            return f.read()

    def test_bake_transform_places_the_object_in_the_world(self):
        doc = self.write("world.mtlx", self.WORLD)
        baked = {}
        for name, element, transform in [("flat", "world", self.PLACEMENT), ("rows", "world", [self.PLACEMENT[i:i + 4] for i in (0, 4, 8, 12)]),
                                         ("none", "world", None), ("by_hand", "moved", None)]:
            out = os.path.join(self.dir, f"{name}.png")
            mxkit.bake(doc, out, element, resolution=4, geometry="uv", transform=transform, threads=1)
            baked[name] = self.read_bytes(out)
        # World space is the placed object, given flat or as rows; without a transform it is object space.
        self.assertEqual(baked["flat"], baked["by_hand"])
        self.assertEqual(baked["rows"], baked["by_hand"])
        self.assertNotEqual(baked["none"], baked["by_hand"])

    def test_bake_transform_bad_input_raises_and_writes_nothing(self):
        doc = self.write("world.mtlx", self.WORLD)
        out = os.path.join(self.dir, "w.png")
        for shape in ([1.0] * 15, [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]], 5, "1 0 0 0", [True] * 16):
            with self.assertRaises(ValueError) as caught:
                mxkit.bake(doc, out, "world", resolution=2, geometry="uv", transform=shape)
            self.assertIn("transform is 16 numbers or 4 rows of 4", str(caught.exception))
        nan = list(self.PLACEMENT)
        nan[5] = float("nan")
        flat = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]  # z flattened away: no normals
        projective = list(self.PLACEMENT)
        projective[3] = 1
        for matrix, reason in [(nan, "not finite"), (flat, "singular"), (projective, "projection")]:
            with self.assertRaises(mxkit.BakeError) as caught:
                mxkit.bake(doc, out, "world", resolution=2, geometry="uv", transform=matrix)
            self.assertIn("--transform: ", str(caught.exception))
            self.assertIn(reason, str(caught.exception))
        self.assertFalse(os.path.exists(out))


class DiffTest(unittest.TestCase):
    def test_changes_between_two_versions(self):
        kinds = os.path.join(DATA, "diff", "kinds")
        result = mxkit.diff(os.path.join(kinds, "old.mtlx"), os.path.join(kinds, "new.mtlx"), looks=False)
        self.assertGreater(result["breaking"], 0)
        self.assertEqual(result["breaking"] + result["look"] + result["compatible"], len(result["changes"]))
        removed = [c for c in result["changes"] if c["kind"] == "input-removed"]
        self.assertTrue(removed)
        self.assertEqual(removed[0]["impact"], "breaking")
        self.assertGreater(removed[0]["line"], 0)

    def test_looks_are_evaluated(self):
        look = os.path.join(DATA, "diff", "look")
        result = mxkit.diff(os.path.join(look, "old.mtlx"), os.path.join(look, "new.mtlx"))
        self.assertGreater(result["evaluated"], 0)
        deltas = [c["look_delta"] for c in result["changes"] if c["kind"] == "look-changed"]
        self.assertTrue(deltas and all(d > 0 for d in deltas))

    def test_a_version_that_cannot_be_read_raises(self):
        with self.assertRaises(mxkit.DiffError):
            mxkit.diff(os.path.join(DATA, "diff", "nowhere.mtlx"), GRAPH)


if __name__ == "__main__":
    unittest.main()
