"""``navlab bench serve`` runs end to end against a real ``navlab serve`` child process (slow: two model loads)."""

from __future__ import annotations

import pytest

from lab.bench import serve


@pytest.mark.slow
def test_bench_serve_measures_every_path():
    res = serve.run(n=4, clients=2, cameras=(1,))
    (row,) = res["rows"]
    assert row["cameras"] == 1 and row["jpeg_kb"] > 0
    for key in ("inproc", "seq", "seq_model", "seq_overhead", "seq_in_server", "conc", "replay"):
        p50, p99 = row[key]
        assert 0 <= p50 <= p99, key
    assert row["seq"][0] >= row["seq_model"][0]  # a round trip contains the model time it reports
