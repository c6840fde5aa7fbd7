"""Whether a program lays everything after what it rests on (issue 15 defect 1), shared by
tests/kbts/test_program.py and benchmarks/bench_program_supports.py."""
from __future__ import annotations

from kbts.program import Place, SetLintel


def support_violations(layout, program) -> list[str]:
    """Every task that comes before something it rests on (a brick on a brick or a lintel, a
    lintel on a brick), as "item before support" strings."""
    b = layout.bricks
    n = len(b)
    at = {}
    for k, t in enumerate(program.tasks):
        if isinstance(t, Place):
            at[t.brick] = k
        elif isinstance(t, SetLintel):
            at[t.lintel] = k
    item_id = [str(x) for x in b.id] + [lt.id for lt in layout.lintels]
    bad = []
    for i in range(n):
        for s_ in b.supports_of(i):
            if at[item_id[s_]] > at[item_id[i]]:
                bad.append(f"{item_id[i]} before {item_id[s_]}")
    for lt in layout.lintels:
        for s_ in lt.supports:
            if at[item_id[s_]] > at[lt.id]:
                bad.append(f"{lt.id} before {item_id[s_]}")
    assert len(at) == n + len(layout.lintels)  # every brick and lintel once
    return bad
