"""Runs the shell parts of action.yml and ci/mxlint.gitlab-ci.yml the way GitHub's and GitLab's runners would,
for tests/cli/test_ci_recipes.sh: checks their YAML structure, substitutes the ${{ ... }} expressions the
steps use, runs each `run:` step (or the job's script) with bash and prints what the runner would see.

    ci_recipes.py github ACTION_YML WORKDIR KEY=VALUE...   (inputs; steps with `uses:` are listed, not run)
    ci_recipes.py gitlab TEMPLATE_YML WORKDIR KEY=VALUE... (job variables)
Exit code: the failing step's, else 0; 3 when a file's structure is wrong.
"""
import os
import re
import subprocess
import sys

import yaml


def die(message):
    print(f"ci_recipes.py: {message}", file=sys.stderr)
    sys.exit(3)


EXPRESSION = re.compile(r"\$\{\{\s*(.*?)\s*\}\}")


def github(path, workdir, overrides):
    with open(path) as f:
        action = yaml.safe_load(f)
    for key in ("name", "description", "runs"):
        if key not in action:
            die(f"{path}: no '{key}'")
    runs = action["runs"]
    if runs.get("using") != "composite":
        die(f"{path}: runs.using is not composite")
    inputs = {name: str(spec.get("default", "")) for name, spec in action.get("inputs", {}).items()}
    for name in overrides:
        if name not in inputs:
            die(f"{path}: no input '{name}'")
    inputs.update(overrides)
    outputs = {}  # step id -> {name: value}
    context = {"github.action_path": os.path.dirname(os.path.abspath(path)), "runner.temp": workdir}

    def value(expression):
        m = re.fullmatch(r"inputs\.([\w-]+)", expression)
        if m:
            if m.group(1) not in inputs:
                die(f"{path}: expression names no input: {expression}")
            return inputs[m.group(1)]
        m = re.fullmatch(r"steps\.([\w-]+)\.outputs\.([\w-]+)", expression)
        if m:
            return outputs.get(m.group(1), {}).get(m.group(2), "")
        if expression in context:
            return context[expression]
        die(f"{path}: an expression this runner does not know: {expression}")

    def substitute(text):
        return EXPRESSION.sub(lambda m: value(m.group(1)), str(text))

    def condition(text):
        # The conditions the action uses: always(), ==, != and && over the values above.
        text = EXPRESSION.sub(lambda m: m.group(1), text)
        terms = [t.strip() for t in text.split("&&")]
        for term in terms:
            if term == "always()":
                continue
            m = re.fullmatch(r"(\S+)\s*(==|!=)\s*'([^']*)'", term)
            if not m:
                die(f"{path}: a condition this runner does not know: {term}")
            equal = value(m.group(1)) == m.group(3)
            if equal != (m.group(2) == "=="):
                return False
        return True

    for output in action.get("outputs", {}).values():
        if "value" not in output:
            die(f"{path}: a composite action's output needs a value")
    failed = 0
    for step in runs["steps"]:
        label = step.get("name", step.get("id", "?"))
        if "if" in step:
            # A failed step skips the rest unless their condition says always().
            if failed and "always()" not in step["if"]:
                continue
            if not condition(step["if"]):
                print(f"step skipped: {label}")
                continue
        elif failed:
            continue
        if "uses" in step:
            inputs_of = {k: substitute(v) for k, v in step.get("with", {}).items()}
            print(f"step uses: {step['uses']} {inputs_of}")
            continue
        if "run" not in step or step.get("shell") != "bash":
            die(f"{path}: step '{label}' has no run or no shell: bash")
        github_output = os.path.join(workdir, "github_output")
        open(github_output, "w").close()
        env = dict(os.environ, GITHUB_OUTPUT=github_output)
        env.update({k: substitute(v) for k, v in step.get("env", {}).items()})
        if EXPRESSION.search(step["run"]):
            die(f"{path}: step '{label}' puts an expression into its script (pass it through env)")
        print(f"step runs: {label}", flush=True)
        # GitHub runs `shell: bash` steps as `bash --noprofile --norc -eo pipefail {0}`.
        rc = subprocess.run(["bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", step["run"]],
                            env=env, cwd=workdir).returncode
        with open(github_output) as f:
            values = dict(line.rstrip("\n").split("=", 1) for line in f if "=" in line)
        if "id" in step:
            outputs[step["id"]] = values
        if rc != 0:
            print(f"step failed: {label} (exit code {rc})")
            failed = rc
    return failed


def gitlab(path, workdir, overrides):
    with open(path) as f:
        template = yaml.safe_load(f)
    job = template.get(".mxlint")
    if not isinstance(job, dict) or template.get("mxlint", {}).get("extends") != ".mxlint":
        die(f"{path}: no hidden job .mxlint with a job mxlint extending it")
    report = job.get("artifacts", {}).get("reports", {}).get("codequality")
    if not report or job["artifacts"].get("when") != "always":
        die(f"{path}: the job keeps no Code Quality report whatever its result")
    variables = {k: str(v) for k, v in job.get("variables", {}).items()}
    for name in overrides:
        if name not in variables:
            die(f"{path}: no variable '{name}'")
    variables.update(overrides)
    env = dict(os.environ, CI_PROJECT_DIR=workdir, **variables)
    script = "\n".join(job["script"])
    # GitLab's runner starts bash scripts with `set -eo pipefail`.
    rc = subprocess.run(["bash", "-eo", "pipefail", "-c", script], env=env, cwd=workdir).returncode
    print(f"script exit code: {rc}; report: {report}")
    return rc


def main():
    kind, path, workdir = sys.argv[1:4]
    overrides = dict(arg.split("=", 1) for arg in sys.argv[4:])
    sys.exit(github(path, workdir, overrides) if kind == "github" else gitlab(path, workdir, overrides))


main()
