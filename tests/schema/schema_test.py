#!/usr/bin/env python3
"""The JSON Schemas of tiltsim's files (schemas/*.schema.json, `tiltsim schema KIND`).

  schema_test.py TILTSIM SOURCE_DIR

Checks that each committed schema equals the command's output (so it cannot drift from the
loader's key tables), is a valid draft 2020-12 schema, that every shipped config and scenario file
names its schema in a `# yaml-language-server: $schema=...` first line and validates against it
(with the vehicle and gains files a scenario names), and that every bad-input case whose expected
message is about an unknown key, a missing key, a type, a length, a name or a range fails it.
Needs python3-jsonschema and python3-yaml (Debian); exits 77 (skipped) without them.
Prints "ok"/"FAIL" per check and "N passed, M failed" last.
"""
import os
import re
import subprocess
import sys

try:
    import jsonschema
    import yaml
except ImportError as e:
    print(f"skipped: {e.name} is missing (Debian packages python3-jsonschema, python3-yaml)")
    sys.exit(77)

import json
import tempfile

TILTSIM, SOURCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
SCRATCH = tempfile.mkdtemp(prefix="tiltsim_schema_test.")
KINDS = ("scenario", "vehicle", "gains", "gains_full_pose")
passed = failed = 0


def check(name, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
        print(f"ok   {name}")
    else:
        failed += 1
        print(f"FAIL {name}{': ' + detail if detail else ''}")


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML reads YAML 1.1, where 1e-3 is a string; tiltsim (yaml-cpp) and editors read it as a
    number, as YAML 1.2's core schema does."""


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$"
               r"|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$"),
    list("-+0123456789."))


def load_yaml(text):
    return yaml.load(text, Loader=Yaml12Loader)


# ---- the committed schemas are the command's output ----------------------------------------
schemas = {}
for kind in KINDS:
    out = subprocess.run([TILTSIM, "schema", kind], capture_output=True)
    path = os.path.join(SOURCE, "schemas", f"{kind}.schema.json")
    with open(path, "rb") as f:
        committed = f.read()
    check(f"schemas/{kind}.schema.json equals `tiltsim schema {kind}`",
          out.returncode == 0 and out.stdout == committed,
          "regenerate it: tiltsim schema KIND > schemas/KIND.schema.json")
    schemas[kind] = json.loads(committed)
    try:
        jsonschema.Draft202012Validator.check_schema(schemas[kind])
        check(f"{kind} schema is a valid draft 2020-12 schema", True)
    except jsonschema.SchemaError as e:
        check(f"{kind} schema is a valid draft 2020-12 schema", False, e.message)
validators = {k: jsonschema.Draft202012Validator(s) for k, s in schemas.items()}
bad = subprocess.run([TILTSIM, "schema", "scenarios"], capture_output=True)
check("tiltsim schema with an unknown kind exits 2", bad.returncode == 2)


def gains_kind(scenario):
    """The kind of a scenario's gains file: that of its controller.law (the loader reads the gains
    with the table of the law)."""
    controller = scenario.get("controller")
    law = controller.get("law") if isinstance(controller, dict) else None
    return "gains_full_pose" if law == "full_pose" else "gains"


def errors(kind, path, search):
    """The schema errors of the file `path` read as `kind`, and of the vehicle and gains files a
    scenario names (found relative to each directory of `search`, as the loader does relative to
    the scenario's)."""
    with open(path, "rb") as f:
        text = f.read().decode("utf-8")
    document = load_yaml(text)
    found = [f"{path}: {e.message}" for e in validators[kind].iter_errors(document)]
    if kind == "scenario" and isinstance(document, dict):
        for key in ("vehicle", "gains"):
            ref = document.get(key)
            if not isinstance(ref, str):
                continue
            for base in search:
                candidate = os.path.join(base, ref)
                if os.path.isfile(candidate):
                    kind_of_file = gains_kind(document) if key == "gains" else key
                    found += errors(kind_of_file, candidate, [])
                    break
    return found


# ---- every shipped file validates against the schema its first line names ------------------
MODELINE = re.compile(r"^# yaml-language-server: \$schema=(\S+)\n")
for folder, kind_of in (("configs", None), ("scenarios", "scenario")):
    for name in sorted(os.listdir(os.path.join(SOURCE, folder))):
        if not name.endswith(".yaml"):
            continue
        path = os.path.join(SOURCE, folder, name)
        with open(path) as f:
            first = f.readline()
        m = MODELINE.match(first)
        check(f"{folder}/{name} starts with the yaml-language-server modeline", m is not None)
        if m is None:
            continue
        target = os.path.normpath(os.path.join(os.path.dirname(path), m.group(1)))
        kind = os.path.basename(target).split(".")[0]
        check(f"{folder}/{name} names an existing schema ({m.group(1)})",
              os.path.isfile(target) and kind in KINDS and (kind_of is None or kind == kind_of))
        if kind not in KINDS:
            continue
        problems = errors(kind, path, [os.path.dirname(path)])
        check(f"{folder}/{name} validates against {kind}.schema.json", not problems,
              "; ".join(problems))

# ---- bad-input cases about keys, types and ranges fail the schema ---------------------------
# A case is chosen by its expected message (run_case.sh's "# expect:" lines). Cases whose file is
# not what is wrong (an --args value, a target other than the case, an unreadable file) and the
# checks a schema cannot make (finiteness, increasing times, cross-checks) are left out.
CHOSEN = re.compile(
    r": (unknown key|missing required key|expected (a |an |true|\d+ numbers|\[min)"
    r"|unknown (integrator|model|hover mode|control law) '|(element \d+ )?(min |max )?must (be [<>]=? |lie in )"
    r"|must not be empty|not allowed together with)")
NOT_A_SCHEMA_CHECK = {
    # 1e999 is a number to YAML; that it overflows a double is the loader's finiteness check.
    "overflow_number",
    # Billion-laughs alias bombs: Python's validator walks each alias as a copy (10^9 leaves).
    "alias_bomb",
    "alias_bomb_used",
}
corpus = os.path.join(SOURCE, "tests", "bad_inputs")
chosen = 0
for name in sorted(os.listdir(corpus)):
    if not name.endswith(".yaml"):
        continue
    case = name[:-5]
    with open(os.path.join(corpus, name), "rb") as f:
        raw = f.read()
    directives = {}
    for line in raw.decode("utf-8", "replace").splitlines():
        m = re.match(r"^# (expect|args|target|position|setup|command): (.*)$", line)
        if m:
            directives.setdefault(m.group(1), []).append(m.group(2))
    expects = directives.get("expect", [])
    if (case in NOT_A_SCHEMA_CHECK or "args" in directives or "target" in directives
            or "position" in directives or not any(CHOSEN.search(e) for e in expects)):
        continue
    text = raw
    for setup in directives.get("setup", []):
        kind, _, rest = setup.partition(" ")
        if kind != "append":
            break
        count, _, piece = rest.partition(" ")
        text += piece.encode().decode("unicode_escape").encode() * int(count)
    else:
        chosen += 1
        scratch_file = os.path.join(SCRATCH, name)
        with open(scratch_file, "wb") as f:
            f.write(text)
        # run_case.sh runs a case beside configs/ and companions/.
        problems = errors("scenario", scratch_file, [corpus, SOURCE])
        check(f"bad_inputs/{name} fails the schema ({expects[0].split(': ', 1)[-1][:60]})",
              bool(problems))
check(f"at least 45 bad-input cases were chosen (got {chosen})", chosen >= 45)

import shutil

shutil.rmtree(SCRATCH)
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
