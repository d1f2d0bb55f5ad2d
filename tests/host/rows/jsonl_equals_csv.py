#!/usr/bin/python3
"""`vlp replay --format jsonl` against `vlp replay` (CSV) of the same capture,
read by Python's json and csv modules: every line a JSON object with the CSV's
columns as keys, in order, and the same values (as decimals, exactly).

  jsonl_equals_csv.py VLP CAPTURE RECEIVER_TOML
"""
import csv
import decimal
import io
import json
import subprocess
import sys


def replay(vlp, capture, toml, *extra):
    r = subprocess.run([vlp, "replay", capture, "--config", toml, "--quiet", *extra], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("FAIL: vlp replay %s exited %d: %s" % (" ".join(extra), r.returncode, r.stderr))
    return r.stdout


def main():
    vlp, capture, toml = sys.argv[1:4]
    for extra in ([], ["--channel-amplitudes"]):
        rows = list(csv.DictReader(io.StringIO(replay(vlp, capture, toml, *extra))))
        lines = replay(vlp, capture, toml, "--format", "jsonl", *extra).splitlines()
        if not rows or len(lines) != len(rows):
            sys.exit("FAIL: %d JSON lines, %d CSV rows" % (len(lines), len(rows)))
        for n, (line, row) in enumerate(zip(lines, rows), 1):
            obj = json.loads(line, parse_float=decimal.Decimal, parse_int=decimal.Decimal)
            if list(obj) != list(row):
                sys.exit("FAIL: line %d: keys %s, CSV columns %s" % (n, list(obj), list(row)))
            for k, v in row.items():
                if obj[k] != decimal.Decimal(v):
                    sys.exit("FAIL: line %d: %s is %s in JSON, %s in CSV" % (n, k, obj[k], v))
        print("PASS: %d JSON lines equal the CSV rows (%d columns)%s" % (len(lines), len(rows[0]), " ".join([""] + extra)))


if __name__ == "__main__":
    main()
