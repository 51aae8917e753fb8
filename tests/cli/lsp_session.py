#!/usr/bin/env python3
"""Drives mxlint --lsp over stdio as an editor would (tests/cli/test_mxlint_lsp.sh).

usage: lsp_session.py MXLINT PROJECT

PROJECT is a scratch copy of tests/data/lsp: doc.mtlx (a misnamed nodedef, after a comment with non-ASCII
characters on its line, so that its range shows UTF-16 columns), included.mtlx, lsplib/ and a .mxlint.json
that makes lsplib a library. Prints one line per failed check and exits 1 when any failed.
"""

import json
import os
import queue
import subprocess
import sys
import threading
import time
import urllib.parse

TIMEOUT = 60  # seconds per answer: sanitized builds on a loaded machine are slow

failures = []


def check(condition, what, detail=None):
    if not condition:
        failures.append(what)
        print(f"FAIL: {what}" + (f"\n  {detail}" if detail is not None else ""))
    return condition


def uri_of(path):
    return "file://" + urllib.parse.quote(os.path.abspath(path))


class Client:
    """One mxlint --lsp process: framed messages out on its stdin, in from its stdout."""

    def __init__(self, argv, cwd):
        self.proc = subprocess.Popen(argv, cwd=cwd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.inbox = queue.Queue()
        self.next_id = 0
        threading.Thread(target=self._read, daemon=True).start()
        self.stderr = b""
        threading.Thread(target=self._read_stderr, daemon=True).start()

    def _read_stderr(self):
        self.stderr = self.proc.stderr.read()

    def _read(self):
        out = self.proc.stdout
        while True:
            headers = {}
            while True:
                line = out.readline()
                if not line:
                    self.inbox.put(None)
                    return
                line = line.strip()
                if not line:
                    break
                name, _, value = line.decode().partition(":")
                headers[name.strip().lower()] = value.strip()
            body = out.read(int(headers["content-length"]))
            self.inbox.put(json.loads(body))

    def send_raw(self, data):
        self.proc.stdin.write(data)
        self.proc.stdin.flush()

    def send(self, message):
        message = dict(message, jsonrpc="2.0")
        body = json.dumps(message).encode()
        self.send_raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)

    def notify(self, method, params=None):
        self.send({"method": method, "params": params or {}})

    def receive(self, predicate, what):
        """The first message that satisfies predicate; those before it are dropped."""
        deadline = time.monotonic() + TIMEOUT
        while True:
            try:
                message = self.inbox.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                raise AssertionError(f"no answer within {TIMEOUT} s waiting for {what}")
            if message is None:
                raise AssertionError(f"the server ended while waiting for {what}")
            if predicate(message):
                return message

    def request(self, method, params=None):
        self.next_id += 1
        request_id = self.next_id
        self.send({"id": request_id, "method": method, "params": params or {}})
        return self.receive(lambda m: m.get("id") == request_id and "method" not in m, f"the answer to {method}")

    def diagnostics(self, uri):
        return self.receive(lambda m: m.get("method") == "textDocument/publishDiagnostics" and m["params"]["uri"] == uri,
                            f"diagnostics of {uri}")["params"]

    def wait(self):
        self.proc.stdin.close()
        return self.proc.wait(timeout=TIMEOUT)


def offset_of(text, position):
    """The index in text of an LSP position (UTF-16 columns)."""
    lines = text.splitlines(keepends=True)
    start = sum(len(line) for line in lines[: position["line"]])
    units = 0
    at = start
    while at < len(text) and text[at] not in "\r\n" and units < position["character"]:
        units += 2 if ord(text[at]) > 0xFFFF else 1
        at += 1
    return at


def apply_edits(text, edits):
    for edit in sorted(edits, key=lambda e: (e["range"]["start"]["line"], e["range"]["start"]["character"]), reverse=True):
        start, end = offset_of(text, edit["range"]["start"]), offset_of(text, edit["range"]["end"])
        text = text[:start] + edit["newText"] + text[end:]
    return text


def position_in(text, needle, offset=0):
    """The LSP position of the offset-th character of the first occurrence of needle."""
    index = text.index(needle) + offset
    line = text.count("\n", 0, index)
    line_start = text.rfind("\n", 0, index) + 1
    return {"line": line, "character": sum(2 if ord(c) > 0xFFFF else 1 for c in text[line_start:index])}


def session(mxlint, project):
    doc_path = os.path.join(project, "doc.mtlx")
    doc_uri = uri_of(doc_path)
    with open(doc_path, encoding="utf-8") as f:
        text = f.read()
    # The file on disk is already fixed; the editor's text, which is what is linted, is not.
    with open(doc_path, "w", encoding="utf-8") as f:
        f.write(text.replace("ND_twice_boolean4", "ND_twice_float"))
    client = Client([mxlint, "--lsp"], cwd="/")

    init = client.request("initialize", {"processId": os.getpid(), "rootUri": uri_of(project), "capabilities": {}})
    caps = init.get("result", {}).get("capabilities", {})
    check(caps.get("positionEncoding") == "utf-16", "initialize: positionEncoding utf-16", init)
    check(caps.get("textDocumentSync", {}).get("change") == 1, "initialize: full text sync", init)
    check(caps.get("hoverProvider") and caps.get("definitionProvider") and "codeActionProvider" in caps,
          "initialize: hover, definition and code actions", init)
    client.notify("initialized")

    # The editor's text, not the file: an unsaved edit that the file on disk does not have is linted.
    client.notify("textDocument/didOpen", {"textDocument": {"uri": doc_uri, "languageId": "mtlx", "version": 1, "text": text}})
    published = client.diagnostics(doc_uri)
    diagnostics = published["diagnostics"]
    # .mxlint.json makes lsplib a library: without it 'scale' would be spec/unknown-node.
    check([d["code"] for d in diagnostics] == ["naming/nodedef"], "didOpen: the one finding, with the project's configuration",
          diagnostics)
    naming = diagnostics[0] if diagnostics else {}
    # `  <!-- ä𝄞 --> <nodedef name="ND_twice_boolean4"`: code-point column 24, UTF-16 column 24 + 1 (the 𝄞 is two units).
    check(naming.get("range") == {"start": {"line": 3, "character": 24}, "end": {"line": 3, "character": 48}},
          "publishDiagnostics: the range of name=\"ND_twice_boolean4\" in UTF-16 columns", naming.get("range"))
    check(naming.get("severity") == 2 and naming.get("source") == "mxlint", "publishDiagnostics: severity and source", naming)
    check(published.get("version") == 1, "publishDiagnostics: the version linted", published)

    # Quick fix: the rename, with both references to the nodedef in the document.
    actions = client.request("textDocument/codeAction", {"textDocument": {"uri": doc_uri}, "range": naming.get("range"),
                                                         "context": {"diagnostics": diagnostics}}).get("result") or []
    check(len(actions) == 1 and actions[0].get("kind") == "quickfix" and
          actions[0].get("title") == "Rename ND_twice_boolean4 to ND_twice_float", "codeAction: the rename quick fix", actions)
    edits = actions[0]["edit"]["changes"].get(doc_uri, []) if actions else []
    fixed = apply_edits(text, edits)
    check(fixed == text.replace("ND_twice_boolean4", "ND_twice_float"),
          "codeAction: the edit renames the nodedef and every reference, and nothing else", fixed)
    check(actions and actions[0].get("diagnostics") == [naming], "codeAction: names the diagnostic it fixes", actions)
    uses = os.path.join(project, "uses.mtlx")
    with open(uses, encoding="utf-8") as f:
        uses_text = f.read()
    uses_edits = actions[0]["edit"]["changes"].get(uri_of(uses), []) if actions else []
    check(apply_edits(uses_text, uses_edits) == uses_text.replace("ND_twice_boolean4", "ND_twice_float"),
          "codeAction: the rename reaches a document under the project root that is not open", uses_edits)
    check(actions and sorted(actions[0]["edit"]["changes"]) == sorted([doc_uri, uri_of(uses)]),
          "codeAction: no other file changes", actions)
    nowhere = client.request("textDocument/codeAction", {"textDocument": {"uri": doc_uri},
                                                         "range": {"start": {"line": 0, "character": 0}, "end": {"line": 0, "character": 1}},
                                                         "context": {"diagnostics": []}})
    check(nowhere.get("result") == [], "codeAction: nothing where no finding is", nowhere)

    # Hover on the <scale> node's category: the nodedef from lsplib with its signature and doc.
    hover = client.request("textDocument/hover", {"textDocument": {"uri": doc_uri}, "position": position_in(text, "<scale", 3)})
    value = (hover.get("result") or {}).get("contents", {}).get("value", "")
    for expected in ["nodedef ND_scale_float (node scale, nodegroup math)", "input  in: float = 0.5",
                     "input  amount: float = 2  (uniform)", "output out: float", "Multiplies its input by an amount."]:
        check(expected in value, f"hover on <scale>: shows '{expected}'", value)
    check((hover.get("result") or {}).get("range") == {"start": position_in(text, "<scale", 1), "end": position_in(text, "<scale", 6)},
          "hover on <scale>: the range of the category", hover)
    hover = client.request("textDocument/hover", {"textDocument": {"uri": doc_uri},
                                                  "position": position_in(text, 'nodedef="ND_twice_boolean4"', 12)})
    value = (hover.get("result") or {}).get("contents", {}).get("value", "")
    check("nodedef ND_twice_boolean4 (node twice, nodegroup math)" in value and "Doubles its input." in value,
          "hover on nodedef=: the document's own nodedef", value)
    hover = client.request("textDocument/hover", {"textDocument": {"uri": doc_uri}, "position": {"line": 0, "character": 2}})
    check(hover.get("result") is None, "hover where nothing is named: null", hover)

    def definition(needle, offset):
        answer = client.request("textDocument/definition", {"textDocument": {"uri": doc_uri}, "position": position_in(text, needle, offset)})
        return answer.get("result") or []

    lib_defs = os.path.join(project, "lsplib", "lsplib_defs.mtlx")
    included = os.path.join(project, "included.mtlx")
    cases = [
        ("node category <scale>", "<scale", 2, lib_defs, 3, 2, 10),
        ("nodedef=", 'nodedef="ND_twice_boolean4"', 12, doc_path, 3, 15, 23),
        ("interfacename= (the nodedef's input)", 'interfacename="in"', 16, doc_path, 4, 4, 10),
        ("nodegraph=", 'nodegraph="NG_helper"', 12, included, 2, 2, 12),
    ]
    for what, needle, offset, path, line, start, end in cases:
        found = definition(needle, offset)
        check(found == [{"uri": uri_of(path), "range": {"start": {"line": line, "character": start}, "end": {"line": line, "character": end}}}],
              f"definition of {what}: {os.path.basename(path)}:{line + 1}", found)
    found = definition('href="included.mtlx"', 8)
    check(len(found) == 1 and found[0]["uri"] == uri_of(included), "definition of an XInclude href: the file", found)

    # A compound graph's own interface, and its hover, in another open document.
    included_uri = uri_of(included)
    with open(included, encoding="utf-8") as f:
        included_text = f.read()
    client.notify("textDocument/didOpen", {"textDocument": {"uri": included_uri, "languageId": "mtlx", "version": 1, "text": included_text}})
    check(client.diagnostics(included_uri)["diagnostics"] == [], "didOpen: a clean document has no diagnostics")
    answer = client.request("textDocument/definition", {"textDocument": {"uri": included_uri},
                                                        "position": position_in(included_text, 'interfacename="base"', 16)})
    check(answer.get("result") == [{"uri": included_uri, "range": {"start": {"line": 3, "character": 4}, "end": {"line": 3, "character": 10}}}],
          "definition of interfacename= (a compound graph's input)", answer)
    hover = client.request("textDocument/hover", {"textDocument": {"uri": doc_uri}, "position": position_in(text, 'nodegraph="NG_helper"', 12)})
    value = (hover.get("result") or {}).get("contents", {}).get("value", "")
    check("nodegraph NG_helper" in value and "input  base: float = 0.25" in value and "output out: float" in value,
          "hover on nodegraph=: the graph's interface", value)

    # A file the configuration excludes gets no diagnostics, though it has an unknown node.
    excluded = os.path.join(project, "excluded.mtlx")
    with open(excluded, encoding="utf-8") as f:
        client.notify("textDocument/didOpen", {"textDocument": {"uri": uri_of(excluded), "languageId": "mtlx", "version": 1, "text": f.read()}})
    check(client.diagnostics(uri_of(excluded))["diagnostics"] == [], "didOpen of an excluded file: no diagnostics")

    # The fix typed in: after the debounce, the document is clean.
    client.notify("textDocument/didChange", {"textDocument": {"uri": doc_uri, "version": 2},
                                             "contentChanges": [{"text": fixed}]})
    published = client.diagnostics(doc_uri)
    check(published.get("version") == 2 and published.get("diagnostics") == [], "didChange with the fix: no diagnostics", published)
    hover = client.request("textDocument/hover", {"textDocument": {"uri": doc_uri}, "position": position_in(fixed, 'nodedef="ND_twice_float"', 12)})
    value = (hover.get("result") or {}).get("contents", {}).get("value", "")
    check("nodedef ND_twice_float (node twice" in value, "hover after didChange: the changed text", value)

    # .mxlint.json changed on disk (lsplib no longer a library): the next lint reads it again.
    config = os.path.join(project, ".mxlint.json")
    with open(config, "w", encoding="utf-8") as f:
        f.write('{ "exclude": ["excluded.mtlx"] }\n')
    later = time.time() + 10
    os.utime(config, (later, later))
    client.notify("textDocument/didChange", {"textDocument": {"uri": doc_uri, "version": 3}, "contentChanges": [{"text": fixed}]})
    published = client.diagnostics(doc_uri)
    check([d["code"] for d in published.get("diagnostics", [])] == ["spec/unknown-node"],
          "a changed .mxlint.json is read again: 'scale' is unknown without lsplib", published)
    hover = client.request("textDocument/hover", {"textDocument": {"uri": doc_uri}, "position": position_in(fixed, "<scale", 3)})
    value = (hover.get("result") or {}).get("contents", {}).get("value", "")
    check(value == "no nodedef for node 'scale'", "hover after the configuration changed: without lsplib", value)

    unknown = client.request("workspace/executeCommand", {"command": "x"})
    check(unknown.get("error", {}).get("code") == -32601, "an unknown method: MethodNotFound", unknown)
    shutdown = client.request("shutdown")
    check("result" in shutdown and shutdown["result"] is None, "shutdown: a null result", shutdown)
    client.notify("exit")
    rc = client.wait()
    check(rc == 0, "shutdown then exit: exit code 0", f"exit code {rc}, stderr: {client.stderr.decode(errors='replace')}")


def bad_input(mxlint, project):
    client = Client([mxlint, "--lsp"], cwd=project)
    # Headers without a usable length, then a body that is no JSON: reported, and the server reads on.
    client.send_raw(b"Content-Length: many\r\n\r\n")
    client.send_raw(b"Content-Length: 9\r\n\r\nnot json!")
    parse_error = client.receive(lambda m: "error" in m, "the ParseError")
    check(parse_error["error"]["code"] == -32700 and parse_error["id"] is None, "a body that is no JSON: ParseError", parse_error)
    early = client.request("textDocument/hover", {"textDocument": {"uri": "file:///x.mtlx"}, "position": {"line": 0, "character": 0}})
    check(early.get("error", {}).get("code") == -32002, "a request before initialize: ServerNotInitialized", early)
    client.request("initialize", {"rootUri": uri_of(project), "capabilities": {}})
    bad = client.request("textDocument/hover", {"textDocument": {"uri": uri_of(os.path.join(project, "doc.mtlx"))}})
    check(bad.get("error", {}).get("code") == -32602, "hover without a position: InvalidParams", bad)
    client.notify("exit")
    rc = client.wait()
    check(rc == 1, "exit without shutdown: exit code 1", f"exit code {rc}")
    err = client.stderr.decode(errors="replace")
    check("Content-Length 'many' is not a byte count" in err, "the bad header is logged on stderr", err)

    # The input ending in the middle of a message: the server stops, exit code 1, no hang.
    client = Client([mxlint, "--lsp"], cwd=project)
    client.send_raw(b"Content-Length: 100\r\n\r\n{\"jsonrpc\"")
    rc = client.wait()
    check(rc == 1, "input ending inside a message: exit code 1", f"exit code {rc}")


def main():
    mxlint, project = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    for part in (session, bad_input):
        try:
            part(mxlint, project)
        except AssertionError as e:
            check(False, f"{part.__name__}: {e}")
    print(f"{'FAILED' if failures else 'passed'}: the LSP session ({len(failures)} failure(s))")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
