#!/usr/bin/env python3
"""Validate asym JSON reports against the contract's JSON Schema (draft 2020-12).

    python3 scripts/validate_json.py schema/report.schema.json report.json [more.json ...]

Prints every violation as `file: path: message` and exits 1 if there is any; exits 2 when
the `jsonschema` package is missing (pip install jsonschema), so that a caller can tell a
missing tool from an invalid report.
"""

import json
import sys

try:
    from jsonschema import Draft202012Validator
except ImportError:
    print("validate_json.py: the Python package jsonschema is missing (pip install jsonschema)",
          file=sys.stderr)
    sys.exit(2)


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    # A broken schema must fail loudly, not validate everything.
    Draft202012Validator.check_schema(schema)
    validator = Draft202012Validator(schema)
    failures = 0
    for name in argv[2:]:
        with open(name, encoding="utf-8") as f:
            report = json.load(f)
        for error in sorted(validator.iter_errors(report), key=lambda e: list(e.absolute_path)):
            path = "/".join(str(p) for p in error.absolute_path) or "(root)"
            print(f"{name}: {path}: {error.message[:300]}")
            failures += 1
    if failures:
        print(f"{failures} violation(s) in {len(argv) - 2} file(s)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
