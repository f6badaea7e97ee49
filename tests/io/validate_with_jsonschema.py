#!/usr/bin/env python3
"""Validate the example files under tests/data against schemas/ (needs python3-jsonschema).

Run by CTest when jsonschema is importable. Valid examples must pass; bad scenarios that the
schema can express must fail (the rest are loader-only checks: references, duplicates, ...).
"""
import glob
import json
import os
import sys

import jsonschema

root = sys.argv[1]
failures = 0


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def validator(name):
    schema = load(os.path.join(root, "schemas", name + ".schema.json"))
    jsonschema.Draft202012Validator.check_schema(schema)
    if name == "events":  # refers to the scenario schema's action definition
        from referencing import Registry, Resource
        scenario = load(os.path.join(root, "schemas", "scenario.schema.json"))
        registry = Registry().with_resource(scenario["$id"], Resource.from_contents(scenario))
        return jsonschema.Draft202012Validator(schema, registry=registry)
    return jsonschema.Draft202012Validator(schema)


def set_pointer(doc, pointer, value):
    """Set an RFC 6901 pointer, creating missing object members on the way (as nlohmann does)."""
    tokens = [t.replace("~1", "/").replace("~0", "~") for t in pointer.split("/")[1:]]
    node = doc
    for token in tokens[:-1]:
        node = node[int(token)] if isinstance(node, list) else node.setdefault(token, {})
    last = tokens[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


groups = [
    ("scenario", "tests/data/scenarios/*.json"),
    ("plan", "tests/data/plans/*_plan.json"),
    ("fleet_state", "tests/data/plans/*_state.json"),
]
for name, pattern in groups:
    v = validator(name)
    for path in sorted(glob.glob(os.path.join(root, pattern))):
        errors = list(v.iter_errors(load(path)))
        for e in errors:
            print(f"{path}: /{'/'.join(map(str, e.absolute_path))}: {e.message}")
        failures += bool(errors)

# Bad inputs the schema can express must be rejected by it too.
schema_expressible = ["bad_kind", "crew_zero", "foreign_kind_field", "missing_field", "negative_duration",
                      "position_arity", "unknown_field", "wrong_type", "zero_capacity"]
v = validator("scenario")
for stem in schema_expressible:
    if not list(v.iter_errors(load(os.path.join(root, "tests/data/bad", stem + ".json")))):
        print(f"schema accepts bad input {stem}.json")
        failures += 1

# Numeric bounds: the case table the C++ loaders are tested with (tests/io/test_bounds.cpp).
validators = {name: validator(name) for name in ("scenario", "plan", "fleet_state", "events")}
for case in load(os.path.join(root, "tests/data/bounds/cases.json"))["cases"]:
    doc = load(os.path.join(root, "tests/data", case["base"]))
    set_pointer(doc, case["pointer"], case["value"])
    errors = list(validators[case["schema"]].iter_errors(doc))
    if "error" in case and not errors:
        print(f"schema accepts out-of-range {case['schema']} {case['pointer']} = {case['value']}")
        failures += 1
    elif "error" not in case and errors:
        print(f"schema rejects in-range {case['schema']} {case['pointer']} = {case['value']}: "
              f"{errors[0].message}")
        failures += 1

# The campaign's files with huge numbers (tests/data/reliability) are out of range for the schema.
for stem in ["gantt-hang-huge-time/start_1e17", "sim-hang-frozen-clock/start_1e16",
             "extreme-numbers-svg-trace/start_neg_1e308", "extreme-numbers-svg-trace/capacity_1e308",
             "extreme-numbers-svg-trace/priority_1e308"]:
    if not list(validators["scenario"].iter_errors(load(os.path.join(root, "tests/data/reliability", stem + ".json")))):
        print(f"schema accepts out-of-range {stem}.json")
        failures += 1
if not list(validators["plan"].iter_errors(load(os.path.join(root, "tests/data/reliability/gantt-hang-huge-time/start_1e17.plan.json")))):
    print("schema accepts out-of-range start_1e17.plan.json")
    failures += 1
if list(validators["events"].iter_errors(load(os.path.join(root, "tests/data/bounds/events.json")))):
    print("schema rejects tests/data/bounds/events.json")
    failures += 1

sys.exit(1 if failures else 0)
