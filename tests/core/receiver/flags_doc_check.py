"""The measurement flags, defined once in include/vlp/receiver/measurement.h,
against their two other spellings: docs/impact-rows.md's "## Flags" table and
the value tables of every flags signal of firmware/can/vlp.dbc (read by
cantools, as a CAN user would).

usage: flags_doc_check.py SOURCE_DIR   (run with the .venv python: cantools)
"""
import re
import sys

import cantools


def norm(name):
    return re.sub(r"[ _]", "", name).lower()


def main():
    src = sys.argv[1]
    header = open(src + "/include/vlp/receiver/measurement.h").read()
    code = {1 << int(bit): norm(name) for name, bit in re.findall(r"kFlag(\w+) = 1u << (\d+)", header)}
    if not code:
        sys.exit("FAIL: no kFlag... = 1u << n in measurement.h")

    doc, inside = {}, False
    for line in open(src + "/docs/impact-rows.md"):
        if line.startswith("## "):
            inside = line.strip() == "## Flags"
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if inside and line.startswith("| ") and cells[0].isdigit():
            if 1 << int(cells[0]) != int(cells[1]):
                sys.exit("FAIL: docs/impact-rows.md: bit %s is not value %s" % (cells[0], cells[1]))
            doc[int(cells[1])] = norm(cells[2])
    if doc != code:
        sys.exit("FAIL: docs/impact-rows.md flags %s, measurement.h %s" % (sorted(doc.items()), sorted(code.items())))

    db = cantools.database.load_file(src + "/firmware/can/vlp.dbc", strict=True)
    checked = 0
    for message in db.messages:
        for signal in message.signals:
            if not signal.name.endswith("Flags"):
                continue
            got = {int(v): norm(str(n)) for v, n in (signal.choices or {}).items()}
            if got != code:
                sys.exit("FAIL: vlp.dbc %s.%s value table %s, measurement.h %s"
                         % (message.name, signal.name, sorted(got.items()), sorted(code.items())))
            if max(code) > (1 << signal.length) - 1:
                sys.exit("FAIL: vlp.dbc %s.%s: %d bits cannot carry flag %d"
                         % (message.name, signal.name, signal.length, max(code)))
            checked += 1
    if checked == 0:
        sys.exit("FAIL: no flags signal in vlp.dbc")
    print("PASS: %d flags agree in measurement.h, docs/impact-rows.md and %d DBC signals" % (len(code), checked))


main()
