"""flow.pvtu and its pieces against the serial flow.vtu (used by mpi_run_compare.py).

Every cell of the serial mesh must be in exactly one piece, and every piece node must carry
the serial node's point values (to 1e-11 relative: 12 printed digits). Nodes are matched by
their printed coordinates, cells by their nodes' coordinates (both runs print the positions
from the same pointwise formula, so the text is identical).
"""
import os
import re


def read_vtu(path):
    """(points as coordinate strings, cells as tuples of point indices, {field: rows of floats})."""
    text = open(path).read()
    arrays = re.findall(r'<DataArray type="(\w+)"(?: Name="([^"]*)")?(?: NumberOfComponents="(\d+)")? format="ascii">\n(.*?)</DataArray>',
                        text, re.S)
    fields, points, cells = {}, None, None
    for kind, name, comps, body in arrays:
        rows = [l.split() for l in body.strip().splitlines()]
        if not name:
            points = [" ".join(r) for r in rows]
        elif name == "connectivity":
            cells = [tuple(int(v) for v in r) for r in rows]
        elif kind == "Float64":
            fields[name] = [[float(v) for v in r] for r in rows]
    return points, cells, fields


def compare(serial_vtu, pvtu):
    failures = []
    sp, sc, sf = read_vtu(serial_vtu)
    index = {x: i for i, x in enumerate(sp)}
    serial_cells = {frozenset(sp[i] for i in c) for c in sc}
    sources = re.findall(r'<Piece Source="([^"]+)"/>', open(pvtu).read())
    seen, worst = {}, 0.0
    for src in sources:
        pp, pc, pf = read_vtu(os.path.join(os.path.dirname(pvtu), src))
        if sorted(pf) != sorted(sf):
            failures.append(f"{src}: fields {sorted(pf)}, serial {sorted(sf)}")
            continue
        for c in pc:
            key = frozenset(pp[i] for i in c)
            seen[key] = seen.get(key, 0) + 1
        for j, x in enumerate(pp):
            i = index.get(x)
            if i is None:
                failures.append(f"{src}: node {x} is not a serial node")
                break
            for name, rows in pf.items():
                for a, b in zip(sf[name][i], rows[j]):
                    worst = max(worst, abs(a - b) / max(abs(a), 1.0))
    missing = len(serial_cells - set(seen))
    extra = len(set(seen) - serial_cells)
    twice = sum(1 for n in seen.values() if n > 1)
    print(f"flow.pvtu: {len(sources)} pieces, {sum(seen.values())} cells ({len(sc)} serial), "
          f"worst relative difference {worst:.3g}")
    if missing or extra or twice:
        failures.append(f"flow.pvtu: {missing} serial cells in no piece, {extra} cells not serial, {twice} in two pieces")
    if worst > 1e-11:
        failures.append(f"flow.pvtu: worst relative difference {worst:.3g} > 1e-11")
    return failures
