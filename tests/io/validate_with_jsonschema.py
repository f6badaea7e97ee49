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
    return jsonschema.Draft202012Validator(schema)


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

sys.exit(1 if failures else 0)
